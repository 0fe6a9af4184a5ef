"""The skill-inference loop on the committed models.

Most tests here hold a mechanism of the loop on the default models, ``models/tea_service``
(learned from the single-order classic teacher); the tests at the end run
``models/tea_service_mixed``, learned from demonstrations in both orders by the varied teacher.
What the method claims (the tea served, a snatched teabag fetched again, a moved cup followed) is
tested on models learned in the test, in test_method.py."""
import copy
from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from sim.scenario import load_scenario
from affordance.inference import novelty_posterior
from skilligent.agent import OUTLIER, Agent, feels_load
from skilligent.episode import run_episode
from skilligent.model_folder import load_model_folder

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def models():
    return load_model_folder(ROOT / "models" / "tea_service")


@pytest.fixture(scope="module")
def mixed():
    return load_model_folder(ROOT / "models" / "tea_service_mixed")


def _gripper_changes(models, closing: bool) -> list[str]:
    """Primitives, in library order, whose gripper goal is narrower (closing) or wider than their start."""
    return [p.name for p in models.library.primitives_ if (p.dmp.goal_[-1] < p.dmp.start_[-1]) == closing
            and p.dmp.goal_[-1] != p.dmp.start_[-1]]


def _episode(models, seconds, name="nominal.yaml"):
    scenario = load_scenario(ROOT / "sim" / "scenarios" / name)
    scenario.time_limit = seconds
    world = scenario.world()
    agent = Agent(models, world.ik, unavailable=scenario.unavailable_sensors, fk=world.fk)
    return world, agent, scenario


def test_a_short_episode_leaves_a_full_trace(models, tmp_path):
    world, agent, scenario = _episode(models, 3.0)
    try:
        trace = run_episode(agent, world, scenario)
    finally:
        world.close()
    assert len(trace.t) == 75 and np.all(np.diff(trace.t) > 0)
    assert trace.events[0].startswith("start ") and trace.running[0]
    mhat, m = np.array(trace.mhat), np.array(trace.m)
    n_options = sum(len(a.actions) for a in models.affordances)
    assert mhat.shape == (75, n_options) and np.all((mhat >= 0) & (mhat <= 1))
    assert np.all(np.isfinite(m)) and np.all(m >= 0)
    # the selected skill is the most motivated one when it starts
    k = trace.names.index(trace.running[0])
    assert m[0, k] == m[0].max()
    trace.to_csv(tmp_path / "trace.csv")
    header = (tmp_path / "trace.csv").read_text().splitlines()[0].split(",")
    assert header[:4] == ["t", "running", "primitive", "events"] and len(header) == 4 + 2 * len(trace.names)


def test_asked_ticks_are_explained_without_changing_the_episode(models):
    """skilligent.explain: at the first tick at or after each asked time, the running option, the
    demonstrated successors and the most motivated options, each with its answers below LOW from
    the same tick's arrays; the episode itself is the one run without asking."""
    from skilligent.explain import LOW

    traces = []
    for explain_at in ((), (0.0, 1.3, 1.31, 2.5)):
        scenario = load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml")
        scenario.time_limit = 3.0
        world = scenario.world()
        agent = Agent(models, world.ik, fk=world.fk, explain_at=explain_at)
        try:
            traces.append(run_episode(agent, world, scenario))
        finally:
            world.close()
    plain, explained = traces
    assert plain.events == explained.events and np.array_equal(np.array(plain.m), np.array(explained.m))
    assert not plain.explanations
    ticks = [e.t for e in explained.explanations]
    # 1.3 and 1.31 share their first tick at or after: one explanation for both.
    first_at = [min(t for t in explained.t if t >= asked - 1e-9) for asked in (0.0, 1.3, 2.5)]
    assert ticks == first_at and len(set(ticks)) == 3
    first = explained.explanations[0]
    assert first.options[0].why == "running" and first.options[0].option == explained.running[0]
    k = explained.t.index(ticks[1])
    for o in explained.explanations[1].options:
        r = explained.names.index(o.option)
        assert o.mhat == pytest.approx(explained.mhat[k][r]) and o.m == pytest.approx(explained.m[k][r])
        assert all(p < LOW for _, p, _ in o.low) and [p for _, p, _ in o.low] == sorted(p for _, p, _ in o.low)
    assert {o.why for e in explained.explanations for o in e.options} >= {"running", "motivated"}
    assert "last executed" in explained.explanations[1].lines()[0]


def test_the_first_skill_moves_the_hand_to_the_teabag_and_follows_it(models):
    world, agent, _ = _episode(models, 10.0)
    try:
        r = world.read()
        q, g = agent.act(r.t, r.q, r.ee_pos, r.positions, r.entities)
        run = agent.running
        assert run.skill.goal.frame == "teabag"
        assert np.allclose(run.stepper.start[:7], r.q)  # a new skill starts from the current state
        goal_before = run.stepper.goal_target.copy()
        tb = world.bodies["teabag"]
        pos, orn = p.getBasePositionAndOrientation(tb, physicsClientId=world.cid)
        p.resetBasePositionAndOrientation(tb, [pos[0] + 0.04, pos[1], pos[2]], orn, physicsClientId=world.cid)
        while agent.running is run:
            world.command(q, g / 2)
            r = world.step()
            q, g = agent.act(r.t, r.q, r.ee_pos, r.positions, r.entities)
        assert not np.allclose(run.stepper.goal_target, goal_before)
        # the hand ended above the teabag's new place, not its old one
        offset = r.ee_pos - world.grasp_point("teabag")
        assert np.linalg.norm(offset[:2]) < 0.015
    finally:
        world.close()


def test_missing_sensors_are_missing_in_the_evidence(models):
    world, agent, scenario = _episode(models, 1.0, "limited_perception.yaml")
    try:
        r = world.read()
        ev = agent.decider.evidence(scenario.mask(r.entities))
        assert scenario.unavailable_sensors
        assert all(ev[name] is None for name in scenario.unavailable_sensors)
    finally:
        world.close()


def _second_skill(models_dir):
    models = load_model_folder(models_dir)
    world, agent, scenario = _episode(models, 2.5)
    try:
        trace = run_episode(agent, world, scenario)
    finally:
        world.close()
    return [o for _, o, _ in trace.skills()]


def test_editing_a_model_file_changes_the_selection(tmp_path):
    import shutil

    import yaml

    shutil.copytree(ROOT / "models" / "tea_service", tmp_path / "m")
    before = _second_skill(tmp_path / "m")
    assert len(before) >= 2
    aff, action = before[1].split("/")
    path = tmp_path / "m" / "affordances" / f"{aff}.yaml"
    data = yaml.safe_load(path.read_text())
    # Say the second skill leaves the teabag 5 m away: it is then never afforded here.
    data["cpds"]["teabag_distance"]["postcondition"][action] = [5.0, 6.0]
    path.write_text(yaml.safe_dump(data))
    after = _second_skill(tmp_path / "m")
    assert after[0] == before[0] and after[1] != before[1]


def test_the_agent_senses_entity_pair_distances_from_tracked_positions(models):
    world, agent, scenario = _episode(models, 1.0)
    try:
        r = world.read()
        ev = agent.sense(r.entities, r.positions)
        expected = np.linalg.norm(r.positions["teabag"] - r.positions["cup"])
        assert ev["teabag_cup_distance"] == expected
        assert set(ev) == {v.name for v in agent.decider.evaluator.variables}
    finally:
        world.close()


def test_an_open_hand_rules_out_the_skills_that_start_holding_something(models):
    world, agent, _ = _episode(models, 1.0)
    world.close()
    starts = {p.name: p.dmp.start_[-1] for p in models.library.primitives_}
    closed = {name for name, g in starts.items() if g < agent._half_open}
    # Those that start holding something: the move on from every grasp (carrying the teabag, ...),
    # never the first approach.
    names = [p.name for p in models.library.primitives_]
    after_grasps = {names[names.index(g) + 1] for g in _gripper_changes(models, closing=True)}
    assert after_grasps <= closed and names[0] not in closed
    agent._x = np.concatenate([np.zeros(7), [max(starts.values())]])  # commanded open
    ruled_out = {agent.decider.primitives[r] for r in np.flatnonzero(agent._hand_rules_out())}
    assert ruled_out == closed
    agent._x[-1] = min(starts.values())  # commanded closed: nothing is ruled out by the hand
    assert not agent._hand_rules_out().any()


def test_a_closed_hand_the_arm_feels_no_load_in_backs_off_without_going_down(models):
    # After a snatch the hand is closed on nothing. A retreat whose chain ends on the teabag the
    # person put down must not take it down there: closed on nothing it pushed the teabag along
    # the table towards the robot's base (development seed 7, the snatch).
    from types import SimpleNamespace

    world, agent, _ = _episode(models, 1.0)
    world.close()
    assert feels_load({"teabag_weight": 0, "kettle_weight": None, "cup_distance": 0.2}) is False
    assert feels_load({"teabag_weight": 1, "kettle_weight": 0}) is True
    assert feels_load({"teabag_weight": None, "cup_distance": 0.2}) is None  # no weight read
    grasp = SimpleNamespace(skill=SimpleNamespace(goal=SimpleNamespace(frame="teabag", goal=lambda o: o + [0, 0, 0.02])),
                            previous=None, origin=None)
    teabag, floor = {"teabag": np.array([0.40, 0.10, 0.015])}, 0.12
    agent._x = np.concatenate([np.zeros(7), [0.0]])  # commanded closed
    heights = {}
    for loaded in (True, False, None):
        agent._loaded = loaded
        heights[loaded] = agent._chain_end(grasp, teabag, set(), floor)[2]
    assert heights[False] == floor  # empty: keeps to the height it yielded at
    assert heights[True] == heights[None] == 0.035  # a load, or no weight read and closed: goes down
    agent._x[-1], agent._loaded = agent._half_open, None  # commanded open: empty by its command
    assert agent._chain_end(grasp, teabag, set(), floor)[2] == floor


def test_with_no_option_motivated_the_robot_continues_or_starts_over(models):
    world, agent, _ = _episode(models, 1.0)
    world.close()
    n = len(agent.names)
    assert agent.names[agent.decider.start] == models.graph.graph.get("nominal", [None])[0]
    robust = np.full(n, 1e-12)
    # The approach to the cup: in the nominal order, the step before the last one that closes the hand.
    closes = set(_gripper_changes(models, closing=True))
    nominal = models.graph.graph["nominal"]
    active = [a for a, b in zip(nominal, nominal[1:]) if b.split("/")[1] in closes][-1]
    succ = [r for r, _ in agent._successors[active]]
    after = [r2 for r in succ for r2, _ in agent._successors.get(agent.names[r], [])]
    # The successor, and the step after it (rule pass_over), far less probable than the first step.
    robust[after] = 1e-18
    robust[succ] = 1e-18
    # Every motivation zero (effect intervals that miss their postconditions give exactly 0):
    # the first step of the task, not whatever option is row 0 or the robust view's best.
    robust[5] = 1e-3
    assert agent._next(np.zeros(n), robust, active) == agent.decider.start
    robust[succ] = 1e-13  # within the margin of the first step: continue the demonstrated order
    assert agent._next(np.zeros(n), robust, active) in succ
    m = np.zeros(n)
    other = next(k for k in range(n) if k != agent.decider.start)
    m[other] = 0.2
    # At the episode's start, without rule first_step, a motivated option wins by motivation;
    # with it (the default) the demonstrations' first step does while it is within the margin.
    assert "first_step" in agent.rules
    plain = Agent(models, world.ik, rules=agent.rules - {"first_step"})
    assert plain._next(m, np.full(n, 1e-12), None) == other
    assert agent._next(m, np.full(n, 1e-12), None) == agent.decider.start


def test_an_excluded_option_is_not_chosen_while_another_may_start(models):
    """A ruled-out step (a broken loop's, one that just ended) stays out when nothing is motivated:
    not by the fallback to the first step, not by the demonstrated order, not by start_over
    (the trace that found it: the loop's first step started again at once)."""
    from skilligent.rules import DEFAULT_RULES

    world, agent, _ = _episode(models, 1.0)
    world.close()
    agent = Agent(models, world.ik, rules=[*DEFAULT_RULES, "start_over"])
    n = len(agent.names)
    start = agent.decider.start
    active = next(a for a, s in agent._successors.items() if s and all(r != start for r, _ in s))
    succ = [r for r, _ in agent._successors[active]]
    robust = np.zeros(n)
    robust[start] = 0.1
    excluded = np.zeros(n, dtype=bool)
    excluded[[start, *succ]] = True
    other = next(k for k in range(n) if not excluded[k])
    robust[other] = 1e-30
    # Without the exclusion, the demonstrated order or the first step.
    assert agent._next(np.zeros(n), robust, active) in {start, *succ}
    chosen = agent._next(np.zeros(n), robust, active, excluded)
    assert not excluded[chosen]
    assert chosen == other  # the least unlikely step allowed
    # Everything excluded: the choice is the unexcluded one's.
    assert agent._next(np.zeros(n), robust, active, np.ones(n, dtype=bool)) in {start, *succ}


def test_a_best_the_lenient_view_rules_out_counts_as_nothing_motivated(models):
    """Rule start_over: models learned from noisy readings leave an option outside a fixed
    interval 1e-39, not 0; argmax then picks it over a first step the lenient view backs."""
    from skilligent.rules import DEFAULT_RULES

    world, agent, _ = _episode(models, 1.0)
    world.close()
    n = len(agent.names)
    start = agent.decider.start
    # At the episode's start (no option executed yet) first_step would choose the first step too.
    base = [r for r in DEFAULT_RULES if r != "first_step"]
    with_rule = Agent(models, world.ik, rules=[*base, "start_over"])
    without = Agent(models, world.ik, rules=[r for r in base if r != "start_over"])
    tiny = next(k for k in range(n) if k != start)
    m = np.zeros(n)
    m[tiny] = 1e-39
    robust = np.full(n, 1e-12)
    robust[tiny], robust[start] = 1e-32, 0.1
    assert with_rule._next(m, robust, None) == start
    assert without._next(m, robust, None) == tiny
    # A best the lenient view puts within the margin of its own best keeps its place.
    robust[tiny] = 0.02
    assert with_rule._next(m, robust, None) == tiny
    # Nothing motivated still weighs the demonstrated successor against starting over.
    active = next(a for a, s in with_rule._successors.items() if s and all(r != start for r, _ in s))
    succ = with_rule._successors[active][0][0]
    robust[tiny], robust[succ] = 1e-32, 0.05
    assert with_rule._next(m, robust, active) == succ
    # The demonstrated order stands: a best that is a successor of the active option is not overruled
    # (the last step of a service, 2e-44 in both views, is still the step to take).
    m, robust = np.zeros(n), np.zeros(n)
    m[succ], robust[succ], robust[start] = 1e-39, 1e-32, 0.1
    assert with_rule._next(m, robust, active) == succ


def test_with_first_step_the_episode_starts_as_the_demonstrations_did(mixed):
    """Rule first_step: at the episode's start the order rule's successors are the steps the
    demonstrations began with, by how many began so; a best that is none of them but no more than
    the margin more probable gives way (traced: the mixed-order seed-1 models closed the hand at
    home, a kettle grasp learned from near the kettle alone reading as afforded from there)."""
    from skilligent.rules import DEFAULT_RULES

    world = load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml").world()
    world.close()
    assert "first_step" in DEFAULT_RULES
    on = Agent(mixed, world.ik)
    off = Agent(mixed, world.ik, rules=[r for r in DEFAULT_RULES if r != "first_step"])
    G = mixed.graph
    begun = {on.names.index(on.decider.option_of_node[n]): G.nodes[n]["starts"]
             for n in G.nodes if G.nodes[n].get("starts", 0) > 0}
    assert len(begun) >= 2 and sorted(begun) == sorted(r for r, _ in on._first_steps)  # both orders begin
    assert off._first_steps == []
    n = len(on.names)
    best = next(k for k in range(n) if k not in begun)
    m, robust = np.zeros(n), np.full(n, 1e-9)
    m[best], robust[best] = 0.8, 0.8
    first, second = sorted(begun, key=begun.get, reverse=True)[:2]
    robust[first], robust[second] = 0.1, 0.1
    assert off._next(m, robust, None) == best
    assert on._next(m, robust, None) == first  # the more common beginning, the evidence alike
    robust[second] = 0.1 * begun[first] / begun[second] * 1.5
    assert on._next(m, robust, None) == second  # evidence times count
    robust[first] = robust[second] = 0.01  # more than the margin below the best: the best starts
    assert on._next(m, robust, None) == best
    # Once a person has intervened the situation is no longer the demonstrated start.
    robust[first] = 0.1
    assert on._next(m, robust, None) == first
    on._yielded()
    assert on._first_steps == [] and on._next(m, robust, None) == best


def test_a_successor_that_cannot_run_is_passed_over_for_the_step_after_it(models):
    """Rule pass_over: with no successor within the margin of the best, the successors' own
    successors are weighed the same way; without the rule the best starts."""
    from skilligent.rules import DEFAULT_RULES

    world, on, _ = _episode(models, 1.0)
    world.close()
    n = len(on.names)
    assert "pass_over" in on.rules  # on by default
    agent = Agent(models, world.ik, rules=[r for r in DEFAULT_RULES if r != "pass_over"])
    def later(s):  # the successors' own successors that are not successors themselves
        return [r2 for r, _ in s for r2, _ in on._successors.get(on.names[r], []) if r2 not in {q for q, _ in s}]

    active, succ = next((a, s) for a, s in on._successors.items() if s and later(s))
    after = later(succ)[0]
    best = next(k for k in range(n) if k not in {r for r, _ in succ} | {after})
    m = np.zeros(n)
    m[best] = 0.5
    robust = np.full(n, 1e-9)
    robust[best], robust[after] = 0.5, 0.4
    assert on._next(m, robust, active) == after
    assert agent._next(m, robust, active) == best
    # A successor within the margin is still the demonstrated way on.
    robust[succ[0][0]] = 0.3
    assert on._next(m, robust, active) in {r for r, _ in succ}
    # The step after it must itself be within the margin of the best.
    robust[succ[0][0]], robust[after] = 1e-9, 0.01
    assert on._next(m, robust, active) == best


def test_successors_that_look_alike_are_told_apart_by_the_demonstrated_order(models):
    world, agent, _ = _episode(models, 1.0)
    world.close()
    n = len(agent.names)
    active, succ = next((a, s) for a, s in agent._successors.items() if len({c for _, c in s}) > 1)
    (often, most), (rare, fewest) = max(succ, key=lambda rc: rc[1]), min(succ, key=lambda rc: rc[1])
    robust = np.zeros(n)
    # Alike (a sensor missing): the step the demonstrations took more often next.
    robust[[often, rare]] = 0.5
    assert agent._next(robust, robust, active) == often
    # A reading that rules the frequent one out still does: the evidence outweighs the counts.
    robust[often] = 0.5 * fewest / most / 2
    assert agent._next(robust, robust, active) == rare


def test_a_skill_with_a_path_puts_the_grasp_point_on_it(models):
    world, agent, _ = _episode(models, 10.0)
    try:
        errors = []
        r = world.read()
        for _ in range(60):
            q, g = agent.act(r.t, r.q, r.ee_pos, r.positions, r.entities)
            assert agent.running.path is not None
            errors.append(np.linalg.norm(world.fk(q)[0] - agent.running.path.x))
            world.command(q, g / 2.0)
            r = world.step()
    finally:
        world.close()
    assert max(errors) < 2e-3


def test_each_rule_switches_off_alone(models):
    """With a rule off, its part of the decision is gone and nothing else changes."""
    from skilligent.rules import RULES

    world, agent, _ = _episode(models, 1.0)
    world.close()
    n = len(agent.names)
    starts = {p.name: p.dmp.start_[-1] for p in models.library.primitives_}
    agent._x = np.concatenate([np.zeros(7), [max(starts.values())]])  # commanded open
    agent._recent = [agent.decider.primitives[0]]
    assert agent._unavailable_now().any()
    off = {r: Agent(models, world.ik, rules=[x for x in RULES if x != r]) for r in ("hand_state", "no_repeat")}
    for a in off.values():
        a._x, a._recent = agent._x.copy(), list(agent._recent)
    assert np.array_equal(off["hand_state"]._unavailable_now(), np.isin(agent._uses, agent._recent))
    assert np.array_equal(off["no_repeat"]._unavailable_now(), agent._hand_rules_out())
    # Without the order rule the most motivated option starts, even with a successor within the margin.
    active, succ = next(iter((a, s) for a, s in agent._successors.items() if s))
    m = np.zeros(n)
    m[succ[0][0]], best = 0.5, next(k for k in range(n) if k not in {r for r, _ in succ})
    m[best] = 0.6
    assert agent._next(m, m, active) == succ[0][0]
    assert Agent(models, world.ik, rules=[r for r in RULES if r != "order"])._next(m, m, active) == best
    with pytest.raises(ValueError, match="unknown rules"):
        Agent(models, world.ik, rules=["order", "hysteresis"])
    with pytest.raises(ValueError, match="outliers"):
        Agent(models, world.ik, outliers="per_variable")


def _transition(rec, row, signs):
    """Readings before and after that show ``signs`` (n_variables,) by the bands of ``row``."""
    pre, post = {}, {}
    for name, sign, band in zip(rec.variables, signs, rec.bands[row]):
        step = 1.0 if band == 0.5 else 2.0 * band if np.isfinite(band) else 0.0
        pre[name], post[name] = (step, 0.0) if sign < 0 else (0.0, step * (sign > 0))
    return pre, post


def test_a_completed_skill_is_the_sibling_option_whose_effect_it_showed(models):
    """Rule recognise: the option of a primitive that happened is the one whose effect pattern the
    skill's transition shows; the started one when it fits, or when none does."""
    world, agent, _ = _episode(models, 1.0)
    world.close()
    rec = agent._recognition
    by_primitive = {}
    for r, prim in enumerate(agent.decider.primitives):
        by_primitive.setdefault(prim, []).append(r)
    a, b = next(rows[:2] for rows in by_primitive.values()
                if len(rows) > 1 and not np.array_equal(rec.patterns[rows[0]], rec.patterns[rows[1]]))
    pre, post = _transition(rec, b, rec.patterns[b])
    assert rec.happened(a, pre, post) == b and rec.happened(b, pre, post) == b
    # Unread after the skill, a variable fits any sign: with every reading gone the started option stands.
    assert rec.happened(a, pre, {name: None for name in post}) == a
    siblings = {tuple(rec.patterns[r]) for r in by_primitive[agent.decider.primitives[a]]}
    odd = next(s for s in (np.where(np.isfinite(rec.bands[a]), v, 0) for v in (1, -1)) if tuple(s) not in siblings)
    assert rec.happened(a, *_transition(rec, a, odd)) == a  # no sibling shows it: the started option stands


def test_the_held_frame_shifts_the_goal_by_how_the_object_held_sits_in_the_hand(models):
    """Rule held_frame: an object sitting 1 cm higher in the hand than the demonstrations' puts the
    hand's goal 1 cm lower (so the object ends where theirs did); nothing without the fingers'
    contact, for a goal relative to the skill's start, or with the rule off."""
    world, agent, scenario = _episode(models, 0.2)
    try:
        run_episode(agent, world, scenario)
        row = next(r for r, o in enumerate(agent.names)
                   if (agent.models.skills.get(o) or agent.models.skills[agent.decider.primitives[r]]).goal.frame == "cup")
        key = agent.names[row] if agent.names[row] in agent.models.skills else agent.decider.primitives[row]
        plain = agent.models.skills[key]
        held = copy.copy(plain)
        held.holds = {"kettle": np.array([0.0, 0.0, 0.05])}
        ee = np.array([0.5, 0.0, 0.3])
        where = {"kettle": ee - [0.01, 0.0, 0.04], "cup": np.array([0.6, 0.1, 0.05])}
        agent.rules = agent.rules | {"held_frame"}
        agent._evidence = {"kettle_contact": 1}
        assert np.allclose(agent._held_shift(held, ee, where), [0.0, 0.0, -0.01])
        agent.models.skills[key] = held
        try:
            agent._start(row, ee, where, None, rise=False)
            shifted = agent.running.origin.copy()
            agent._evidence = {"kettle_contact": None}
            agent._start(row, ee, where, None, rise=False)
            assert np.allclose(shifted - agent.running.origin, [0.0, 0.0, -0.01])
        finally:
            agent.models.skills[key] = plain
    finally:
        world.close()
    assert not agent._held_shift(held, ee, where).any()
    agent._evidence = {"kettle_contact": 1}
    start = copy.copy(held)
    start.goal = copy.copy(held.goal)
    start.goal.frame = "start"
    assert not agent._held_shift(start, ee, where).any()
    agent.rules = agent.rules - {"held_frame"}
    assert not agent._held_shift(held, ee, where).any()


def test_the_successors_view_asks_the_next_steps_whether_the_placement_is_new(models):
    world, _, _ = _episode(models, 1.0)
    try:
        reading = world.read()
        placement, judged = (Agent(models, world.ik, outliers=o) for o in ("placement", "successors"))
    finally:
        world.close()
    evidence = placement.sense(dict(reading.entities), reading.positions)
    # Every distance 0.3 m off: a placement none of the options knows.
    far = {k: (v + 0.3 if k.endswith("distance") and v is not None else v) for k, v in evidence.items()}
    active = next(a for a, s in judged._successors.items() if s)
    for ev in (evidence, far):
        held, learned, novel = placement._lenient.placement_terms(ev)
        # Without a step before it, the view is the placement view's (the prior alone).
        assert np.allclose(judged._order_view(ev, None), placement._order_view(ev, None), rtol=1e-12, atol=0)
        w = np.zeros(len(judged.names))
        for r, c in judged._successors[active]:
            w[r] += c
        new = novelty_posterior(held, learned, novel, OUTLIER, w)
        assert np.allclose(judged._order_view(ev, active), held * ((1 - new) * learned + new * novel),
                           rtol=1e-12, atol=0)
    # An option afforded at the start but none of whose learned placements is 0.3 m off: as the
    # only next step, it says the placement is new, and its answer is the novel one.
    held, learned, novel = placement._lenient.placement_terms(far)
    only = np.flatnonzero((held > 1e-6) & (learned < 1e-9))
    assert len(only)
    judged._successors["before"] = [(int(only[0]), 3.0)]
    view = judged._order_view(far, "before")
    assert view[only[0]] == pytest.approx(held[only[0]] * novel[only[0]], rel=1e-9)
    assert view[only[0]] > 100 * placement._order_view(far, "before")[only[0]]


def test_the_calibrated_rule_passes_the_action_probabilities_through_the_models_map(models):
    """Off by default; on, MVP sees the calibrated probabilities, in the raw ones' order."""
    world, agent, scenario = _episode(models, 0.2)
    on = Agent(models, world.ik, unavailable=scenario.unavailable_sensors, fk=world.fk,
               rules=[*agent.rules, "calibrated"])
    run_episode(on, world, scenario)
    world.close()
    world, agent, scenario = _episode(models, 0.2)
    run_episode(agent, world, scenario)
    world.close()
    raw, calibrated = np.asarray(agent.trace.mhat[0]), np.asarray(on.trace.mhat[0])
    assert "calibrated" not in agent.rules and not models.calibration.identity
    assert np.allclose(calibrated, models.calibration.transform(raw)) and not np.allclose(calibrated, raw)
    order = np.argsort(raw)
    assert np.all(np.diff(calibrated[order]) >= 0)
    from dataclasses import replace

    with pytest.raises(ValueError, match="calibration map"):  # a folder written before the map
        Agent(replace(models, calibration=None), world.ik, rules=["calibrated"])


def test_without_pre_emption_a_skill_whose_teabag_is_snatched_runs_to_its_end(models):
    """The rule is what reacts mid-skill: with it off the carry runs on with an empty hand."""
    from skilligent.rules import RULES

    scenario = load_scenario(ROOT / "sim" / "scenarios" / "snatch_teabag.yaml")
    scenario.time_limit = 9.0
    world = scenario.world()
    try:
        agent = Agent(models, world.ik, fk=world.fk, rules=[r for r in RULES if r != "preemption"])
        trace = run_episode(agent, world, scenario)
    finally:
        world.close()
    assert any("hand grabs teabag" in e for e in trace.events)
    assert not any(e.startswith("preempt") or "; preempt" in e for e in trace.events)


def test_models_from_both_orders_hold_both_in_one_graph(mixed):
    """Demonstrations in both orders: two kinds of demonstration, primitives shared between them,
    and the graph holds every kind's sequence of primitives as a path, with both first steps."""
    kinds = mixed.library.kinds_
    assert len(kinds) == 2
    assert len(set(kinds[0]) & set(kinds[1])) >= len(kinds[0]) // 2
    names = [p.name for p in mixed.library.primitives_]
    G = mixed.graph
    prim = {n: n.split("/")[-1] for n in G.nodes}
    steps = {(prim[u], prim[v]) for u, v in G.edges}
    starts = {prim[n] for n in G.nodes if G.nodes[n].get("starts", 0) > 0}
    for seq in kinds:
        path = [names[p] for p in seq]
        assert all((a, b) in steps for a, b in zip(path, path[1:])), path
    first = {names[seq[0]] for seq in kinds}
    assert len(first) == 2 and first <= starts


def test_models_from_both_orders_serve_the_tea_on_most_placements(mixed):
    """A majority, not every placement: these models serve 49 of 50 nominal report trials and 6
    of 6 on development seed 5 (docs/results.md, "Models learned from demonstrations in both
    orders"); which placement fails moves with the machine's floating point (the BLAS kernel)."""
    from skilligent.evaluation import run_scenario, trial_scenario

    served, causes = 0, []
    for k in range(3):
        scenario = trial_scenario(load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml"), k, seed=5)
        result, _ = run_scenario(mixed, scenario)
        served += result.success and result.done
        causes.append(result.cause)
        if served == 2:
            break
    assert served == 2, causes


def _pour_episode(models, name: str, rules):
    """One episode of a scenario that intervenes during the pour, with the kettle's tilt and the
    cup's position at every sample (the judge's eye)."""
    import math

    from skilligent.evaluation import run_scenario

    samples = []

    def look(w):
        pos, orn = w.pose("kettle")
        up = np.array(p.getMatrixFromQuaternion(orn))[8]
        samples.append((w.t, math.degrees(math.acos(float(np.clip(up, -1.0, 1.0)))), w.pose("cup")[0][:2].copy()))

    result, trace = run_scenario(models, load_scenario(ROOT / "sim" / "scenarios" / name), recorder=look, rules=rules)
    return result, trace, samples


def test_the_pour_pauses_while_the_persons_hand_is_at_the_cup(models):
    """The paper's Fig. 10a: the robot yields the pour (tilts back), waits while the hand is at the
    cup, and finishes after; with the rule off it pours onto the hand."""
    from skilligent.rules import DEFAULT_RULES

    result, trace, _ = _pour_episode(models, "hand_at_cup_while_pouring.yaml", (*DEFAULT_RULES, "yield"))
    assert result.success, result.cause
    assert result.predicates["poured_at_hand_ml"] < 1.0 and result.predicates["water_in_cup_ml"] > 200.0
    yields = [k for k, e in enumerate(trace.events) if "yield " in e]
    assert yields and "hand" in trace.events[yields[0]]
    assert any("clear " in e for e in trace.events[yields[0]:])
    off, _, _ = _pour_episode(models, "hand_at_cup_while_pouring.yaml", tuple(r for r in DEFAULT_RULES if r != "yield"))
    assert off.predicates["poured_at_hand_ml"] > 10.0


def test_the_kettle_tilts_back_as_the_cup_leaves_and_follows_it(models):
    """The cup taken from under the spout: by the time it starts to leave, the kettle is already
    tilting back (the person's hand coming to the cup broke what the pour keeps); the robot
    follows the cup and pours into it where it was put down."""
    from skilligent.rules import DEFAULT_RULES

    result, trace, samples = _pour_episode(models, "move_cup_while_pouring.yaml", (*DEFAULT_RULES, "yield"))
    assert result.success, result.cause
    cup0 = samples[0][2]
    leave = next(k for k, (_, _, cup) in enumerate(samples) if np.linalg.norm(cup - cup0) > 0.005)
    t_leave = samples[leave][0]
    before = [tilt for t, tilt, _ in samples if t_leave - 0.2 <= t <= t_leave]
    after = next(tilt for t, tilt, _ in samples if t >= t_leave + 0.12)
    assert after < max(before) or max(before) < 40.0  # tilting back, or already below the spout's threshold



def test_noisy_sensors_with_hidden_markers_neither_stop_nor_startle_the_robot(models):
    """Under the default sensor noise with motion capture hiding markers 30 % of ticks, a nominal
    episode runs: hidden positions are read at their last seen place for a few ticks, then as
    missing evidence, and goals keep the last seen position; no skill yields without anyone
    intervening (noise alone is below what a skill keeps)."""
    from sim.noise import SensorModel

    scenario = load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml")
    scenario.time_limit = 14.0
    world = scenario.world(sensors=SensorModel().scaled(1.0, dropout=0.3))
    try:
        agent, hidden = Agent(models, world.ik, fk=world.fk), []
        act = agent.act

        def sees(t, q, ee, positions, *rest, **kw):
            hidden.append(any(v is None for v in positions.values()))
            return act(t, q, ee, positions, *rest, **kw)

        agent.act = sees
        trace = run_episode(agent, world, scenario)
    finally:
        world.close()
    assert np.mean(hidden) > 0.5  # some marker hidden on most ticks
    assert len(trace.skills()) >= 8 and not any("yield" in e for e in trace.events)


def test_a_briefly_hidden_marker_is_read_at_its_last_seen_place_then_as_missing(models):
    from skilligent.agent import FILL_TICKS
    from skilligent.rules import DEFAULT_RULES

    world, _, _ = _episode(models, 1.0)
    try:
        r = world.read()
    finally:
        world.close()
    hidden = {**r.positions, "cup": None}
    blind = {**r.entities, "cup_distance": float("nan")}
    seen = {}
    for on in (True, False):
        rules = DEFAULT_RULES if on else [x for x in DEFAULT_RULES if x != "fill_gaps"]
        agent = Agent(models, lambda point, orientation, rest: np.asarray(rest, dtype=float)[:7], rules=rules)
        agent.act(r.t, r.q, r.ee_pos, r.positions, r.entities)
        full = dict(agent._evidence)
        seen[on] = []
        for k in range(FILL_TICKS + 1):
            agent.act(r.t + 0.04 * (k + 1), r.q, r.ee_pos, hidden, blind)
            seen[on].append({n: agent._evidence.get(n) for n in full if "cup" in n and "distance" in n})
    filled, missing = seen[True], seen[False]
    names = [n for n in full if "cup" in n and "distance" in n]
    assert len(names) >= 3 and all(full[n] is not None for n in names)  # the cup's and its pairs'
    # FILL_TICKS hidden ticks read as when last seen (the arm stood still), the next as missing.
    assert all(f == {n: full[n] for n in names} for f in filled[:FILL_TICKS])
    assert all(v is None for v in filled[FILL_TICKS].values())
    assert all(v is None for m in missing for v in m.values())  # without the rule: missing at once


def test_a_marker_hidden_from_the_first_tick_is_waited_for_not_aimed_at(models):
    """Motion capture may drop a marker before the robot has ever seen it: no skill whose goal
    hangs on an entity never seen starts (nothing fails meanwhile; it crashed on the missing
    position before)."""
    world, _, _ = _episode(models, 1.0)
    try:
        r = world.read()
    finally:
        world.close()
    hidden = {e: None for e in r.positions}
    blind = {n: (float("nan") if n.endswith("_distance") else v) for n, v in r.entities.items()}
    agent = Agent(models, lambda point, orientation, rest: np.asarray(rest, dtype=float)[:7])
    for k in range(3):
        agent.act(r.t + 0.04 * k, r.q, r.ee_pos, hidden, blind)
        assert agent.running is None or agent.running.skill.goal.frame in ("world", "start")
    # Seen, the same tick aims at the teabag.
    agent = Agent(models, lambda point, orientation, rest: np.asarray(rest, dtype=float)[:7])
    agent.act(r.t, r.q, r.ee_pos, r.positions, r.entities)
    assert agent.running is not None and agent.running.skill.goal.frame == "teabag"


def test_the_open_hand_turns_a_quarter_for_a_teabag_beside_the_cup_and_turns_back_with_it(models):
    from skilligent.evaluation import hand_geometry
    from skilligent.grasp_yaw import QUARTER, finger_axis

    asked = []

    def ik(point, orientation, rest):
        asked.append(np.asarray(orientation, dtype=float))
        return np.asarray(rest, dtype=float)[:7]

    agent = Agent(models, ik, hand=hand_geometry())
    teabag = np.array([0.56, -0.11, 0.014])
    positions = {"teabag": teabag, "cup": teabag + [0.0, 0.078, 0.046], "kettle": np.array([0.46, 0.25, 0.12]),
                 "hand": np.array([0.72, 0.0, 0.2])}
    agent.sense({}, positions)  # learns which entity pairs are variables (a running skill's watch reads them)
    agent._x = np.concatenate([models.library.primitives_[0].dmp.start_[:7], [0.0]])  # the hand closed
    agent._xd = np.zeros(8)
    opening = agent._half_open / agent.scale
    rows = {o: r for r, o in enumerate(agent.names)}
    to_teabag = [o for o, s in models.skills.items() if "/" in o and s.goal.frame == "teabag"
                 and s.gripper_command >= opening and o in rows]
    moves_on = [o for o, s in models.skills.items() if "/" in o and s.goal.frame == "start" and o in rows]
    assert to_teabag and moves_on
    ee = np.array([0.49, -0.25, 0.30])
    agent._start(rows[to_teabag[0]], ee, positions, 0.0)
    assert agent._yaw == QUARTER  # the demonstrated yaw would put the hand's length over the cup
    axis = finger_axis(asked[-1])
    assert abs(axis[1]) < 0.01  # the fingers now travel across the line to the cup
    agent._x[-1] = 2 * agent._half_open  # arrived open: the descent keeps the turn
    agent._start(rows[moves_on[0]], ee, positions, 0.04)
    assert agent._yaw == QUARTER
    agent._x[-1] = 0.0  # closed on the teabag: the lift turns back to the demonstrated yaw
    agent._start(rows[moves_on[0]], ee, positions, 0.0)
    assert agent._yaw == 0.0
    far = dict(positions, cup=teabag + [0.0, 0.25, 0.046])
    agent._start(rows[to_teabag[0]], ee, far, 0.0)
    assert agent._yaw == 0.0  # nothing in the way: the demonstrated yaw
    off = Agent(models, ik, hand=hand_geometry(), rules=["order", "no_repeat", "hand_state", "yield"])
    off.sense({}, positions)
    off._x, off._xd = agent._x.copy(), np.zeros(8)
    off._start(rows[to_teabag[0]], ee, positions, 0.0)
    assert off._yaw == 0.0  # the rule switched off


def test_a_loop_is_ruled_out_and_a_second_one_gives_up(models):
    """Rule break_loops: a primitive completed a third time with nothing new between, nobody
    intervening, rules out every option of the rounds' primitives, a sibling's as well; a second
    loop ends the episode as given up; a yield starts both afresh; with the rule off the robot goes on."""
    world, agent, _ = _episode(models, 1.0)
    world.close()
    a, b, c = list(dict.fromkeys(agent._uses))[:3]
    loop = np.isin(agent._uses, [a, b])
    assert loop.sum() > 2  # the primitives' sibling options are ruled out with them
    agent.rules = agent.rules - {"hand_state", "no_repeat"}  # what is unavailable is the loop's alone
    tags = []
    for primitive in [a, b] * 2 + [a]:
        agent._note_completed(primitive, tags)
    assert not agent.done and not tags and not agent._unavailable_now().any()
    agent._note_completed(b, tags)
    assert not agent.done and tags[-1].startswith("loop")
    assert np.array_equal(agent._unavailable_now(), loop)
    agent._yielded()
    assert not agent._unavailable_now().any()
    for primitive in [a, b] * 3 + [c] * 3:
        agent._note_completed(primitive, tags)
    assert agent.done and agent.gave_up == (c,) and tags[-1].startswith("give up")
    off = Agent(models, world.ik, rules=agent.rules - {"break_loops"})
    for primitive in [a, b] * 6:
        off._note_completed(primitive, [])
    assert not off.done and off.gave_up is None and not off._unavailable_now().any()


def test_a_let_go_that_leaves_its_object_touched_is_done_again_then_the_way_on(models):
    """Rule let_go_again: a skill that opened the hand on the kettle and completed with the kettle
    still read as touched makes its own demonstrated movement once more from where the hand is,
    open, at its own pace; still touched after that, the demonstrated next step of most counts
    starts. A missing contact reading, or none, is no failure; with the rule off nothing follows."""
    from skilligent.rules import DEFAULT_RULES

    world = load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml").world()
    try:
        agent = Agent(models, world.ik, fk=world.fk, rules=[*DEFAULT_RULES, "let_go_again"])
        names = [v.name for v in agent.decider.evaluator.variables]
        kettle = names.index("kettle_contact")
        # The options whose effect ends the kettle's contact, and one of them that opens the hand.
        ends = np.flatnonzero(agent._ends_contact[:, kettle])
        opens = [r for r in ends if agent.primitives[agent._uses[r]].dmp.goal_[-1] > agent._half_open]
        assert opens and not agent._ends_contact[:, names.index("teabag_contact")][opens].any()
        row = opens[0]
        q = world.joint_positions()
        ee = np.asarray(world.grasp_pose()[0], dtype=float)
        agent._x, agent._xd = np.concatenate([q, [0.0]]), np.zeros(8)
        positions = {e: np.asarray(world.pose(e)[0], dtype=float) for e in ("teabag", "cup", "kettle", "hand")}
        agent.sense({}, positions)  # learns which entity pairs are variables
        agent._start(row, ee, positions, gripper=0.0)
        run = agent.running
        assert run.lets_go and not run.again
        touched, free = {"kettle_contact": 1.0}, {"kettle_contact": 0.0}
        for evidence in (free, {"kettle_contact": None}, {}):
            tags = []
            agent._let_go_check(run, evidence, positions, tags)
            assert agent._again is None and not tags
        tags = []
        agent._let_go_check(run, touched, positions, tags)
        assert agent._again is run and tags == ["kettle still touched"]
        agent._let_go_again(run, ee)
        redo = agent.running
        prim = agent.primitives[run.primitive]
        assert redo.again and redo.fixed and redo.duration == run.duration
        np.testing.assert_allclose(redo.origin, ee + prim.path.goal_ - prim.path.start_)
        assert redo.stepper.goal_target[-1] == pytest.approx(prim.dmp.goal_[-1])  # the hand stays open
        agent._again = None
        agent._let_go_check(redo, free, positions, [])
        assert agent._again is None  # let go at last: the decision goes on as usual
        agent._let_go_check(redo, touched, positions, [])
        way_on = max(agent._successors[run.option_id], key=lambda rc: rc[1])[0]
        assert agent._again == way_on
        off = Agent(models, world.ik, fk=world.fk)
        assert "let_go_again" not in off.rules
    finally:
        world.close()
