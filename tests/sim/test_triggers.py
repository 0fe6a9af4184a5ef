"""Scenario triggers: moments, conditions that start or stop holding, delays, random moments."""
from types import SimpleNamespace

import numpy as np
import pytest

from modelio import Fields, ModelFileError
from sim import triggers
from sim.scenario import Event, Scenario, ScenarioDriver
from sim.triggers import Trigger, TriggerWatch, trigger_from_fields


def _watch_over(monkeypatch, trigger: Trigger, holds: list[bool]) -> list[bool]:
    """Whether ``trigger`` is due at each of 25 Hz samples where a fake condition ``c`` holds as in ``holds``."""
    world = SimpleNamespace(t=0.0, now=False)
    monkeypatch.setitem(triggers.CONDITIONS, "c", lambda w: w.now)
    watch = TriggerWatch(trigger)
    out = []
    for k, h in enumerate(holds):
        world.t, world.now = k / 25.0, h
        out.append(watch.due(world))
    return out


def test_while_fires_when_the_condition_first_holds_and_stays_due(monkeypatch):
    holds = [False] * 5 + [True] * 3 + [False] * 5
    due = _watch_over(monkeypatch, Trigger("while", condition="c"), holds)
    assert due.index(True) == 5 and all(due[5:])  # due from then on (an intervention may be waiting)


def test_after_fires_when_the_condition_stops_holding_plus_its_delay(monkeypatch):
    holds = [False] * 5 + [True] * 10 + [False] * 30
    due = _watch_over(monkeypatch, Trigger("after", condition="c", delay=0.4), holds)
    assert due.index(True) == 15 + 10  # stopped at sample 15, 0.4 s = 10 samples later
    # Never holding means never "after".
    assert not any(_watch_over(monkeypatch, Trigger("after", condition="c"), [False] * 20))


def test_while_with_delay(monkeypatch):
    due = _watch_over(monkeypatch, Trigger("while", condition="c", delay=0.2), [False, True] + [False] * 10)
    assert due.index(True) == 1 + 5


def test_time_between_is_drawn_per_trial_and_repeatable():
    trig = Trigger("time_between", between=(2.0, 9.0))
    times = [trig.resolve(np.random.default_rng([6007, 0, k])).time for k in range(50)]
    assert all(2.0 <= t <= 9.0 for t in times) and len(set(times)) == 50
    assert trig.resolve(np.random.default_rng([6007, 0, 3])).time == times[3]
    with pytest.raises(ValueError):
        TriggerWatch(trig)  # an undrawn moment cannot be watched


def test_the_driver_draws_the_moments_from_the_scenario_seed():
    def moment(seed):
        sc = Scenario("x", {}, 60.0, [], [Event("move_cup", Trigger("time_between", between=(1.0, 5.0)),
                                                 {"to": [0.5, 0.0], "grip": "rim"})], seed)
        return ScenarioDriver(sc, None).pending[0][1].trigger.time

    assert moment((0, 1)) == moment((0, 1)) != moment((0, 2))


def test_an_event_due_while_the_hand_is_busy_waits_for_it(monkeypatch):
    class Busy:
        done, log = False, []

        def start(self, world):
            pass

    sc = Scenario("x", {}, 60.0, [], [Event("a", Trigger("time", time=0.0)), Event("b", Trigger("time", time=0.0))])
    driver = ScenarioDriver(sc, None)
    started = []
    monkeypatch.setattr(driver, "_make", lambda world, event: started.append(event.type) or Busy())
    world = SimpleNamespace(t=0.0)
    driver.sample(world)
    driver.sample(world)
    assert started == ["a"]
    driver.active[0].done = True
    driver.sample(world)
    driver.sample(world)
    assert started == ["a", "b"]


@pytest.mark.parametrize("raw, field", [
    ({"time": 1.0, "while": "pouring"}, "events[0].trigger"),
    ({}, "events[0].trigger"),
    ({"while": "dancing"}, "events[0].trigger.while"),
    ({"after": "pouring", "delay": -1}, "events[0].trigger.delay"),
    ({"time_between": [5.0, 2.0]}, "events[0].trigger.time_between"),
    ({"time_between": [1.0]}, "events[0].trigger.time_between"),
    ({"time": 1.0, "delay": 2.0}, "events[0].trigger"),
    ({"while": "pouring", "dleay": 2.0}, "events[0].trigger"),
])
def test_a_bad_trigger_names_its_field(raw, field):
    with pytest.raises(ModelFileError) as info:
        trigger_from_fields(Fields(raw, "s.yaml", "events[0].trigger"))
    assert info.value.field == field and "s.yaml" in str(info.value)


def test_a_trigger_reads_back_as_written():
    for raw in ({"time": 1.5}, {"time_between": [1.0, 2.0]}, {"while": "pouring"},
                {"after": "carrying_teabag", "delay": 0.5}):
        assert trigger_from_fields(Fields(raw)).as_dict() == raw
