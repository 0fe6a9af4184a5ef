"""Properties of the method, on models learned in the test from ten new demonstrations.

What the project claims of the method (the tea is served, a snatched teabag is fetched again, a
moved cup is followed, the cup taken from under the pouring kettle filled where it is put, nothing
pre-empted without a cause, the hand's state read without contact sensors, the carried kettle kept
clear of a cup set down near it) is checked on models nobody chose: ten demonstrations of demo seed
21 (one per placement), learned here, run on development placements or on a placement written
here. test_agent.py holds the loop's mechanisms on the committed models."""
from pathlib import Path

import pytest

from sim.demo_format import load_demo_folder
from sim.generate import generate_demos
from sim.scenario import load_scenario
from skilligent.evaluation import run_scenario, trial_scenario
from skilligent.executor import make_executor
from skilligent.model_folder import load_model_folder, write_model_folder
from skilligent.pipeline import learn_models

ROOT = Path(__file__).resolve().parents[2]
TRIALS = (0, 1, 2)  # development placements of seed 3


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    folder = tmp_path_factory.mktemp("method")
    with make_executor(2) as executor:
        summary = generate_demos(folder / "demos", configs=10, per_config=1, seed=21, executor=executor)
    assert summary["complete"] == 10
    demos = load_demo_folder(folder / "demos")
    write_model_folder(folder / "models", learn_models(demos), demos, seed=0)
    return load_model_folder(folder / "models")


def closing_primitives(models) -> set[str]:
    """Primitives whose gripper goal is narrower than their start: the grasps."""
    return {p.name for p in models.library.primitives_ if p.dmp.goal_[-1] < p.dmp.start_[-1]}


_RUNS: dict = {}  # (models, scenario) -> the trials' (result, trace): two tests read one scenario's runs


def trials(models, name):
    key = (id(models), name)
    if key not in _RUNS:
        _RUNS[key] = [run_scenario(models, trial_scenario(load_scenario(ROOT / "sim" / "scenarios" / f"{name}.yaml"),
                                                           k, seed=3)) for k in TRIALS]
    return _RUNS[key]


def test_models_learned_from_ten_demonstrations_serve_the_tea_and_stop(learned):
    for result, trace in trials(learned, "nominal"):
        assert result.success and result.done, result.cause
        started = [p for _, _, p in trace.skills()]
        assert all(a != b for a, b in zip(started, started[1:]))  # no immediate repeat


def fetched_again(learned, scenario: str) -> None:
    """Every trial serves the tea, and after the person lets go of the teabag a grasp starts again."""
    grasps = closing_primitives(learned)
    for result, trace in trials(learned, scenario):
        assert result.success, result.cause
        back = next(k for k, e in enumerate(trace.events) if "hand releases teabag" in e)
        again = [o for k, o in enumerate(trace.running) if k > back and "start " in trace.events[k]]
        assert any(o.split("/")[-1] in grasps for o in again), again


def test_a_snatched_teabag_is_fetched_again(learned):
    fetched_again(learned, "snatch_teabag")


def test_a_moved_cup_is_followed(learned):
    # Success means the water went into the cup where the person set it down, and it was delivered.
    for result, trace in trials(learned, "move_cup"):
        assert result.success, result.cause
        set_down = next(k for k, e in enumerate(trace.events) if "hand releases cup" in e)
        assert any("start " in e for e in trace.events[set_down:])  # skills ran after the move


def test_the_cup_taken_from_under_the_pouring_kettle_is_followed_and_filled(learned):
    # Success means the water went into the cup where the person put it, not onto the table.
    for result, trace in trials(learned, "move_cup_while_pouring"):
        assert result.success, result.cause
        assert any("yield " in e for e in trace.events)  # the pour gave way while the cup left


def test_a_teabag_snatched_while_lifted_is_fetched_again(learned):
    fetched_again(learned, "snatch_while_lifting")


def test_after_a_snatch_while_lifting_the_open_hand_rises_before_it_goes_back(learned):
    """Without the rise (rule ``rise_first``) the approach from the low pose where the lift
    yielded pushed or tipped the teabag: 0 of these 3 served (docs/design.md, "Rise first")."""
    for result, trace in trials(learned, "snatch_while_lifting"):
        back = next(k for k, e in enumerate(trace.events) if "hand releases teabag" in e)
        assert any(e.startswith("risen ") or "; risen " in e for e in trace.events[back:])


def test_with_pre_emption_on_and_nobody_intervening_nothing_is_pre_empted(learned):
    # A skill that opens the hand loses the contact it lets go of by its own command: that is no
    # surprise (the efference copy). Without it a release was pre-empted, the moves clear of the
    # kettle were skipped and the open hand dragged it.
    from skilligent.rules import RULES

    for k in TRIALS:
        scenario = trial_scenario(load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml"), k, seed=3)
        result, trace = run_scenario(learned, scenario, rules=RULES)
        assert result.success, result.cause
        assert not any("preempt" in e for e in trace.events)


def test_without_contact_and_weight_the_cup_is_grasped_before_it_is_handed_over(learned):
    # Without contact and weight, "at the cup, open" and "at the cup, holding it" read alike from
    # distances; the hand's own state rules out the hand-over with an open hand.
    names = [p.name for p in learned.library.primitives_]
    grasps = [n for n in names if n in closing_primitives(learned)]
    for result, trace in trials(learned, "limited_perception"):
        assert result.success and result.done, result.cause
        started = [p for _, _, p in trace.skills()]
        later = [k for k, p in enumerate(started) if names.index(p) > names.index(grasps[-1])]
        assert grasps[-1] in started and later and started.index(grasps[-1]) < later[0], started


def test_the_carried_kettle_keeps_clear_of_a_cup_set_down_near_it(learned):
    # The person sets the cup down 15 cm from the kettle, nearer than any demonstration put it
    # (17-27 cm). Carried along its joint DMP the kettle's body strikes the cup; along the grasp
    # point's path (lift, travel, come down from above) it keeps clear and arrives beside it,
    # without swinging past the pouring place towards the cup on the way down (the similarity
    # map of the path tilted its descent into a sideways swing: the hand came to 9.3 cm).
    import numpy as np
    import pybullet as p

    from skilligent.agent import Agent
    from skilligent.episode import run_episode

    scenario = load_scenario(ROOT / "sim" / "scenarios" / "move_cup.yaml")
    scenario.placement = {"teabag": [0.412, -0.237], "cup": [0.553, 0.045], "kettle": [0.493, 0.218],
                          "hand": [0.732, -0.038, 0.239]}
    scenario.events[0].params["to"] = [0.583, 0.095]
    scenario.time_limit = 17.0  # past the kettle's arrival

    def run(fk: bool) -> tuple[bool, float]:
        world = scenario.world()
        touched, nearest = [False], [np.inf]

        def watch(w):
            touched[0] = touched[0] or bool(p.getContactPoints(w.bodies["kettle"], w.bodies["cup"],
                                                               physicsClientId=w.cid))
            if w.pose("kettle")[0][2] > 0.01:  # carried; the hand, for the kettle hangs off its centre
                nearest[0] = min(nearest[0], float(np.linalg.norm((w.grasp_pose()[0] - w.grasp_point("cup"))[:2])))

        try:
            world.sample_hooks.append(watch)
            run_episode(Agent(learned, world.ik, fk=world.fk if fk else None), world, scenario)
        finally:
            world.close()
        return touched[0], nearest[0]

    touched, nearest = run(fk=True)
    assert not touched and 0.10 < nearest < 0.12  # at the pouring place beside the cup (demos: 11 cm)
    touched, _ = run(fk=False)
    assert touched
