"""Properties of the method, on models learned in the test from ten new demonstrations.

The other closed-loop tests hold mechanisms on the committed models; these check that what the
project claims of the method (the tea is served, a snatched teabag is fetched again, a moved cup is
followed, the cup taken from under the pouring kettle filled where it is put) holds for models
nobody chose: ten demonstrations of demo seed 21 (one per placement), learned here, run on
development placements."""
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


def trials(models, name):
    for k in TRIALS:
        scenario = trial_scenario(load_scenario(ROOT / "sim" / "scenarios" / f"{name}.yaml"), k, seed=3)
        yield run_scenario(models, scenario)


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
