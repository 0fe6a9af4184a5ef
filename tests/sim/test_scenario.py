from pathlib import Path

import numpy as np
import pytest
import yaml

from modelio import ModelFileError
from sim.predicates import teabag_in_cup
from sim.scenario import load_scenario
from sim.teacher import Teacher

SCENARIOS = Path(__file__).parents[2] / "sim" / "scenarios"


def idle(world, seconds):
    for _ in range(int(seconds * 25)):
        world.step()


def test_every_committed_scenario_loads():
    names = sorted(p.stem for p in SCENARIOS.glob("*.yaml"))
    assert {"nominal", "snatch_teabag", "move_cup", "insert_teabag", "limited_perception"} <= set(names)
    for p in SCENARIOS.rglob("*.yaml"):  # the folders of variants (sensors, reach, person) too
        assert load_scenario(p).time_limit > 0


def test_snatch_pulls_the_teabag_out_of_the_grip():
    world = load_scenario(SCENARIOS / "snatch_teabag.yaml").world()
    try:
        demo = Teacher(np.random.default_rng(0)).demonstrate(world)
        log = world.scenario_driver.log
        assert [e["event"] for e in log][:2] == ["snatch_teabag started", "hand grabs teabag"]
        grabbed = next(e["t"] for e in log if e["event"] == "hand grabs teabag")
        readings = [r for r in demo.readings if grabbed - 0.2 <= r.t <= grabbed + 1.0]
        contact = [r.entities["teabag_contact"] for r in readings]
        distance = [r.entities["teabag_distance"] for r in readings]
        assert contact[0] == 1 and contact[-1] == 0  # contact falls
        assert distance[0] < 0.03 and distance[-1] > 0.1  # distance rises
        assert not teabag_in_cup(world)  # the teacher, who does not react, drops nothing in
    finally:
        world.close()


def test_move_cup_moves_it_physically():
    world = load_scenario(SCENARIOS / "move_cup.yaml").world()
    try:
        idle(world, 6.0)
        assert [e["event"] for e in world.scenario_driver.log][-1] == "move_cup finished"
        assert np.allclose(world.pose("cup")[0][:2], [0.56, 0.05], atol=0.01)
    finally:
        world.close()


def test_insert_teabag_puts_it_in_the_cup():
    world = load_scenario(SCENARIOS / "insert_teabag.yaml").world()
    try:
        assert not teabag_in_cup(world)
        idle(world, 4.0)
        assert teabag_in_cup(world)
    finally:
        world.close()


def test_limited_perception_masks_sensors():
    scenario = load_scenario(SCENARIOS / "limited_perception.yaml")
    masked = scenario.mask({"teabag_contact": 1, "teabag_distance": 0.2})
    assert np.isnan(masked["teabag_contact"]) and masked["teabag_distance"] == 0.2


@pytest.mark.parametrize("edit, field", [
    (lambda d: d["events"][0].__setitem__("type", "dance"), "events[0].type"),
    (lambda d: d["events"][0]["trigger"].__setitem__("while", "sleeping"), "events[0].trigger.while"),
    (lambda d: d.__setitem__("unavailable_sensors", ["teabag_smell"]), "unavailable_sensors"),
    (lambda d: d["placement"].__setitem__("cup", [0.5]), "placement.cup"),
    (lambda d: d.__setitem__("time_limit", -1), "time_limit"),
])
def test_bad_scenario_names_file_and_field(tmp_path, edit, field):
    data = yaml.safe_load((SCENARIOS / "snatch_teabag.yaml").read_text())
    edit(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError) as info:
        load_scenario(path)
    assert info.value.field == field and "bad.yaml" in str(info.value)


@pytest.mark.parametrize("name", ["move_cup_while_pouring", "hand_at_cup_while_pouring"])
def test_a_hand_at_the_cup_during_the_pour_is_counted(name):
    """The teacher does not react: it pours on while the person's hand is at the cup, and the
    water model counts what was poured meanwhile (the judge's check for these scenarios)."""
    world = load_scenario(SCENARIOS / f"{name}.yaml").world()
    try:
        cup = {}
        world.sample_hooks.append(lambda w: cup.__setitem__(round(w.t, 2), w.pose("cup")[0][:2].copy()))
        Teacher(np.random.default_rng(0)).demonstrate(world)
        log = {e["event"]: e["t"] for e in world.scenario_driver.log}
        started = next(t for e, t in log.items() if e.endswith("started"))
        assert started > 5.0  # when the kettle tilted, not at the start
        assert world.water.at_hand_ml > 20.0
        if name == "move_cup_while_pouring":
            # Grabbed from under the spout and set down elsewhere.
            assert np.linalg.norm(cup[log["hand releases cup"]] - cup[started]) > 0.02
    finally:
        world.close()


def test_no_water_counts_at_the_hand_in_a_nominal_demo():
    world = load_scenario(SCENARIOS / "nominal.yaml").world()
    try:
        Teacher(np.random.default_rng(1)).demonstrate(world)
        assert world.water.cup_ml > 200.0 and world.water.at_hand_ml == 0.0
    finally:
        world.close()


def test_a_key_typo_is_refused_naming_it(tmp_path):
    from modelio import ModelFileError

    text = (SCENARIOS / "nominal.yaml").read_text()
    for typo, field in (("unavailable_sensors:", "unavailable_sensor"), ("time_limit:", "timelimit")):
        path = tmp_path / "typo.yaml"
        path.write_text(text.replace(typo, field + ":"))
        with pytest.raises(ModelFileError, match=field):
            load_scenario(path)
    path.write_text(text.replace("events: []", "events:\n  - {type: insert_teabag, trigger: {time: 1.0}, when: 2}"))
    with pytest.raises(ModelFileError, match="when"):
        load_scenario(path)


def test_fixed_entities_and_event_frames_are_validated():
    from modelio import ModelFileError
    from sim.scenario import scenario_from_dict

    base = {"format": "skilligent.scenario/1", "name": "x", "time_limit": 10.0,
            "placement": {"teabag": [0.44, -0.26], "cup": [0.53, 0.0], "kettle": [0.46, 0.25], "hand": [0.72, 0.0, 0.2]}}
    assert scenario_from_dict({**base, "fixed": ["cup"]}).fixed == ["cup"]
    with pytest.raises(ModelFileError, match="fixed"):
        scenario_from_dict({**base, "fixed": ["spoon"]})
    knock = {"type": "knock_teabag", "trigger": {"time": 1.0}, "put": [0.5, -0.1], "frame": "cup"}
    assert scenario_from_dict({**base, "events": [knock]}).events[0].params == {"put": [0.5, -0.1], "frame": "cup"}
    with pytest.raises(ModelFileError, match="frame"):
        scenario_from_dict({**base, "events": [{**knock, "frame": "saucer"}]})
    with pytest.raises(ModelFileError, match="frame"):
        scenario_from_dict({**base, "events": [{"type": "reach_cup", "trigger": {"time": 1.0}, "frame": "cup"}]})


def test_the_persons_speed_scales_every_move_but_not_a_stay():
    from types import SimpleNamespace

    from sim.scenario import ScenarioDriver, scenario_from_dict

    data = {"format": "skilligent.scenario/1", "name": "x", "time_limit": 10.0,
            "placement": {"teabag": [0.44, -0.26], "cup": [0.53, 0.0], "kettle": [0.46, 0.25], "hand": [0.72, 0.0, 0.2]},
            "events": [{"type": "reach_cup", "trigger": {"time": 1.0}, "stay": 1.5},
                       {"type": "reach_cup", "trigger": {"time": 1.0}, "stay": 1.5, "speed": 2.0}]}
    scenario = scenario_from_dict(data)
    world = SimpleNamespace(placement=SimpleNamespace(hand=(0.72, 0.0, 0.2)))
    driver = ScenarioDriver(scenario, world)
    normal, quick = (driver._make(world, ev) for ev in scenario.events)
    for a, b in zip(normal.phases, quick.phases):
        assert b.duration == (a.duration if a.hold else a.duration / 2)
    assert [p.duration for p in quick.phases if p.hold] == [1.5]
    with pytest.raises(ModelFileError, match="speed"):
        scenario_from_dict({**data, "events": [{**data["events"][0], "speed": 0}]})


def test_whether_the_person_gives_way_is_read_and_refused_naming_the_field():
    from types import SimpleNamespace

    from sim.scenario import ScenarioDriver, scenario_from_dict

    data = {"format": "skilligent.scenario/1", "name": "x", "time_limit": 10.0,
            "placement": {"teabag": [0.44, -0.26], "cup": [0.53, 0.0], "kettle": [0.46, 0.25], "hand": [0.72, 0.0, 0.2]},
            "events": [{"type": "reach_cup", "trigger": {"time": 1.0}},
                       {"type": "reach_cup", "trigger": {"time": 1.0}, "gives_way": False}]}
    scenario = scenario_from_dict(data)
    world = SimpleNamespace(placement=SimpleNamespace(hand=(0.72, 0.0, 0.2)))
    driver = ScenarioDriver(scenario, world)
    assert [driver._make(world, ev).gives_way for ev in scenario.events] == [True, False]
    with pytest.raises(ModelFileError, match=r"events\[0\]\.gives_way"):
        scenario_from_dict({**data, "events": [{**data["events"][0], "gives_way": "maybe"}]})


def test_the_direction_the_hand_comes_from_is_read_and_refused_naming_the_field():
    from types import SimpleNamespace

    from sim.perturbations import APPROACH_DISTANCE, APPROACH_TIME
    from sim.scenario import ScenarioDriver, scenario_from_dict

    data = {"format": "skilligent.scenario/1", "name": "x", "time_limit": 10.0,
            "placement": {"teabag": [0.44, -0.26], "cup": [0.53, 0.0], "kettle": [0.46, 0.25], "hand": [0.72, 0.0, 0.2]},
            "events": [{"type": "reach_cup", "trigger": {"time": 1.0}},
                       {"type": "reach_cup", "trigger": {"time": 1.0}, "approach": [0, 0, 2], "speed": 2.0}]}
    scenario = scenario_from_dict(data)
    world = SimpleNamespace(placement=SimpleNamespace(hand=(0.72, 0.0, 0.2)),
                            pose=lambda entity: (np.array([0.5, 0.0, 0.0]), None))
    driver = ScenarioDriver(scenario, world)
    straight, above = (driver._make(world, ev) for ev in scenario.events)
    assert len(above.phases) == len(straight.phases) + 1
    start = np.zeros(3)
    # First to the point out from the first target along the (normalised) direction, then in.
    out = above.phases[0].target(world, start) - straight.phases[0].target(world, start)
    assert out == pytest.approx([0.0, 0.0, APPROACH_DISTANCE])
    assert above.phases[1].target(world, start) == pytest.approx(straight.phases[0].target(world, start))
    assert not above.phases[0].at_grip  # the palm keeps clear of the arm on its way round
    assert above.phases[1].duration == APPROACH_TIME / 2  # the person's speed scales the move in too
    for bad in ([0, 0, 0], [0, 1], [0, "up", 1], [0, float("nan"), 1]):
        with pytest.raises(ModelFileError, match=r"events\[0\]\.approach"):
            scenario_from_dict({**data, "events": [{**data["events"][0], "approach": bad}]})
