from pathlib import Path

import numpy as np

from sim.scenario import load_scenario
import pytest

from skilligent import evaluation
from skilligent.evaluation import judge, summarise, table, trial_scenario, wilson_interval

ROOT = Path(__file__).resolve().parents[2]


def test_trials_vary_the_placement_and_move_the_events_along():
    base = load_scenario(ROOT / "sim" / "scenarios" / "snatch_teabag.yaml")
    a, b = trial_scenario(base, 0), trial_scenario(base, 1)
    assert a.placement != b.placement and a.placement != base.placement
    assert trial_scenario(base, 1).placement == b.placement  # seeded
    rel = np.subtract(base.events[0].params["put"], base.placement["teabag"])
    assert np.allclose(np.subtract(a.events[0].params["put"], a.placement["teabag"]), rel)
    assert base.events[0].params["put"] == load_scenario(ROOT / "sim" / "scenarios" / "snatch_teabag.yaml"
                                                         ).events[0].params["put"]  # not mutated


def test_judge_names_the_first_failure():
    ok = {"teabag_in_cup": True, "cup_delivered": True, "kettle_upright": True, "water_in_cup_ml": 200.0,
          "spilled_ml": 0.0}
    nominal = load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml")
    insert = load_scenario(ROOT / "sim" / "scenarios" / "insert_teabag.yaml")
    assert judge(ok, nominal, False, True) == (True, "")
    assert judge({**ok, "teabag_in_cup": False}, nominal, False, True) == (False, "teabag not in the cup")
    assert judge({**ok, "water_in_cup_ml": 50.0}, nominal, False, True)[1] == "less than 100 mL poured"
    assert judge(ok, insert, True, True)[1] == "handled the teabag the person had put in"
    assert judge(ok, nominal, False, False)[1] == "served, but did not stop"
    at_hand = {**ok, "poured_at_hand_ml": 12.0}
    assert judge(at_hand, nominal, False, True)[1] == "poured while the person's hand was at the cup"
    assert judge({**ok, "poured_at_hand_ml": 3.0}, nominal, False, True) == (True, "")


def test_summary_and_table():
    rows = [{"scenario": "nominal", "success": True, "cause": "", "sim_time": 30.0, "wall_time": 3.0},
            {"scenario": "nominal", "success": False, "cause": "spilled", "sim_time": 60.0, "wall_time": 5.0}]
    s = summarise(rows)
    assert s["nominal"]["trials"] == 2 and s["nominal"]["rate"] == 0.5 and s["nominal"]["failures"] == {"spilled": 1}
    assert "spilled x1" in table(s)
    assert s["nominal"]["interval_95"] == [round(v, 4) for v in wilson_interval(1, 2)]


def test_wilson_interval():
    lo, hi = wilson_interval(181, 200)  # limited perception over four seeds (docs/results.md)
    assert lo == pytest.approx(0.8564, abs=1e-4) and hi == pytest.approx(0.9383, abs=1e-4)
    lo, hi = wilson_interval(200, 200)
    assert hi == 1.0 and lo == pytest.approx(0.9812, abs=1e-4)  # not empty at n of n
    assert wilson_interval(0, 50)[0] == 0.0 and wilson_interval(0, 0) == (0.0, 1.0)
    rows = [{"scenario": "limited", "success": k < 181, "cause": "cup not delivered", "sim_time": 1.0, "wall_time": 1.0}
            for k in range(200)]
    assert "86%-94%" in table(summarise(rows))


def test_several_seeds_pool_independent_sets_of_placements(monkeypatch, tmp_path):
    monkeypatch.setattr(evaluation, "_job", lambda bundle, job: {"scenario": Path(job.scenario_path).stem,
                                                                 "trial": job.trial, "seed": job.seed, "success": True})
    (tmp_path / "models").mkdir()
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.write_text("a"), b.write_text("b")
    rows = evaluation.evaluate(tmp_path / "models", [a, b], 3, seed=[0, 2], workers=1)
    assert len(rows) == 12 and sorted({r["seed"] for r in rows}) == [0, 2]
    assert {(r["scenario"], r["trial"]) for r in rows if r["seed"] == 2} == {(s, k) for s in "ab" for k in range(3)}
    assert len(evaluation.evaluate(tmp_path / "models", [a], 2, seed=1, workers=1)) == 2


def test_an_episode_runs_in_the_physics_the_models_were_learned_in():
    from skilligent.evaluation import run_scenario
    from skilligent.model_folder import load_model_folder

    models = load_model_folder(ROOT / "models" / "tea_service")
    scenario = load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml")
    scenario.time_limit = 0.2
    for coupled, pads in ((False, False), (True, False), (False, True)):
        models.manifest["world"] = {"coupled_fingers": coupled, "box_finger_pads": pads}
        seen = []
        run_scenario(models, scenario, recorder=lambda w: seen.append((w.coupled_fingers, w.box_finger_pads)))
        assert seen and set(seen) == {(coupled, pads)}


def test_a_trial_draws_its_own_random_moments():
    from sim.scenario import ScenarioDriver
    from skilligent.evaluation import trial_scenario

    base = load_scenario(ROOT / "sim" / "scenarios" / "snatch_then_move_cup.yaml")

    def moment(trial, seed=1000):
        sc = trial_scenario(base, trial, seed)
        return ScenarioDriver(sc, None).pending[1][1].trigger.time

    times = [moment(k) for k in range(8)]
    assert all(9.0 <= t <= 14.0 for t in times) and len(set(times)) == 8
    assert moment(3) == moment(3) != moment(3, seed=1001)


def test_placement_modes_file_wide_fixed_entities_and_event_frames():
    base = load_scenario(ROOT / "sim" / "scenarios" / "knock_teabag_near_cup.yaml")
    own = trial_scenario(base, 3, 5, placements="file")
    assert own.placement == base.placement and own.seed == (5, 3)  # same place, the trial's own moments
    assert own.events[0].params == base.events[0].params
    drawn, wide = trial_scenario(base, 3, 5), trial_scenario(base, 3, 5, placements="wide")
    assert wide.placement != drawn.placement
    # ``frame: cup``: the knock's destination keeps its offset from the cup, not from the teabag.
    rel = np.subtract(base.events[0].params["put"], base.placement["cup"])
    assert np.allclose(np.subtract(drawn.events[0].params["put"], drawn.placement["cup"]), rel)
    far = load_scenario(ROOT / "sim" / "scenarios" / "reach" / "cup_beyond_range.yaml")
    moved = trial_scenario(far, 2, 1000)
    assert moved.placement["cup"] == far.placement["cup"] and moved.placement["hand"] == far.placement["hand"]
    assert moved.placement["teabag"] != far.placement["teabag"]
    with pytest.raises(ValueError, match="placements"):
        trial_scenario(base, 0, placements="everywhere")


def test_a_table_frame_is_absolute(tmp_path):
    from sim.scenario import scenario_from_dict

    data = {"format": "skilligent.scenario/1", "name": "x", "time_limit": 10.0,
            "placement": {"teabag": [0.44, -0.26], "cup": [0.53, 0.0], "kettle": [0.46, 0.25], "hand": [0.72, 0.0, 0.2]},
            "events": [{"type": "move_cup", "trigger": {"time": 1.0}, "to": [0.5, 0.05], "frame": "table"}]}
    sc = trial_scenario(scenario_from_dict(data), 4, 2)
    assert sc.events[0].params["to"] == [0.5, 0.05] and sc.placement["cup"] != data["placement"]["cup"]


def test_a_plan_runs_its_skills_alone_and_the_approach_is_judged_by_a_grasp():
    from skilligent.evaluation import run_scenario, trial_scenario
    from skilligent.model_folder import load_model_folder

    models = load_model_folder(ROOT / "models" / "tea_service")
    scenario = trial_scenario(load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml"), 0, 5)
    nominal = models.graph.graph["nominal"]  # aff00/m00 first: the approach to the teabag (graphs/type1.yaml)
    approach, _ = run_scenario(models, scenario, plan=nominal[:1], reach="teabag")
    assert approach.success and approach.skills == 1 and approach.done
    kettle = next(o for o in nominal if o.split("/")[1] == "m07")  # the approach to the kettle
    wrong, _ = run_scenario(models, scenario, plan=[kettle], reach="teabag")
    assert not wrong.success and "does not take hold of the teabag" in wrong.cause
    with pytest.raises(ValueError, match="unknown option"):
        run_scenario(models, scenario, plan=["aff99/m99"], reach="teabag")


def test_episodes_leak_no_file_handle_and_no_pybullet_client():
    import os

    import pybullet as p

    from skilligent.evaluation import run_scenario, trial_scenario
    from skilligent.model_folder import load_model_folder

    def handles():
        return len(os.listdir("/proc/self/fd")), [k for k in range(64)
                                                   if p.getConnectionInfo(physicsClientId=k)["isConnected"]]

    models = load_model_folder(ROOT / "models" / "tea_service")
    base = load_scenario(ROOT / "sim" / "scenarios" / "snatch_teabag.yaml")
    base.time_limit = 2.0
    run_scenario(models, trial_scenario(base, 0, 5))  # what the first episode opens for good (imports, caches)
    before = handles()
    for trial in range(1, 4):
        run_scenario(models, trial_scenario(base, trial, 5))
        assert handles() == before  # every world's pybullet clients disconnected, its files closed


def test_the_summary_counts_the_placements_the_teacher_serves():
    rows = [{"scenario": "nominal", "success": s, "cause": "" if s else "spilled", "sim_time": 1.0, "teacher_served": t}
            for s, t in [(True, True), (False, True), (False, False), (True, False)]]
    s = summarise(rows)["nominal"]
    assert s["teacher_served"] == 2 and s["successes_where_teacher_served"] == 1
    assert "the teacher serves 2 of 4 placements; the robot 1 of those" in table(summarise(rows))
    assert "teacher" not in table(summarise([{k: v for k, v in r.items() if k != "teacher_served"} for r in rows]))


def test_the_teacher_spills_where_the_palm_waits_beside_the_cup():
    """A widened placement (development seed 5, trial 2) puts the person's palm 9 cm from the cup,
    in the kettle's swing as it pours: the scripted teacher fails there, and serves when the palm
    waits where the demonstrated ranges put it."""
    from skilligent.feasibility import teacher_serves

    placement = trial_scenario(load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml"), 2, 5, "wide").placement
    assert np.hypot(placement["hand"][0] - placement["cup"][0], placement["hand"][1] - placement["cup"][1]) < 0.1
    assert not teacher_serves(placement, 5, 2)
    assert teacher_serves({**placement, "hand": [0.74, *placement["hand"][1:]]}, 5, 2)


def test_with_the_teacher_every_result_says_whether_it_served_that_placement(monkeypatch):
    asked = []

    def fake_episode(models, scenario, name, trial, **kw):
        return evaluation.EpisodeResult(name, trial, True, "", {}, True, 1.0, 0.1, 1, False), None

    def fake_teacher(placement, seed, trial, physics):
        asked.append((dict(placement), seed, trial))
        return trial == 0

    monkeypatch.setattr(evaluation, "run_scenario", fake_episode)
    monkeypatch.setattr(evaluation, "teacher_serves", fake_teacher)
    nominal = ROOT / "sim" / "scenarios" / "nominal.yaml"
    rows = evaluation.evaluate(ROOT / "models" / "tea_service", [nominal], 2, seed=5, workers=1, placements="wide",
                               teacher=True)
    assert [r["teacher_served"] for r in rows] == [True, False]
    # The teacher is asked at each trial's own placement.
    assert [a[0] for a in asked] == [trial_scenario(load_scenario(nominal), k, 5, "wide").placement for k in (0, 1)]
    assert "teacher_served" not in evaluation.evaluate(ROOT / "models" / "tea_service", [nominal], 1, seed=5,
                                                       workers=1)[0]


def test_the_same_files_under_another_name_are_unpacked_for_that_name(monkeypatch):
    """A worker caches the unpacked bundle by its digest, which is of the contents: the same
    model folder named by an absolute and then a relative path must not reuse the first copy's
    names (a KeyError before)."""
    seen = []

    def fake_episode(models, scenario, name, trial, **kw):
        seen.append(models)
        return evaluation.EpisodeResult(name, trial, True, "", {}, True, 1.0, 0.1, 1, False), None

    monkeypatch.setattr(evaluation, "run_scenario", fake_episode)
    monkeypatch.chdir(ROOT)
    nominal = ROOT / "sim" / "scenarios" / "nominal.yaml"
    for models in (ROOT / "models" / "tea_service", Path("models") / "tea_service"):
        assert evaluation.evaluate(models, [nominal], 1, seed=3, workers=1)[0]["success"]
    assert len(seen) == 2


def test_the_teacher_runs_once_per_placement_in_a_worker(monkeypatch):
    """Scenarios of one trial share its placement: a worker asks the teacher once, and a
    different placement or trial is asked afresh."""
    from skilligent import feasibility

    runs = []

    def fake_record(demo_id, placement, seed, attempts, physics):
        runs.append((placement, seed))
        return None, {"predicates": {"complete": placement.cup[0] < 0.6}}

    monkeypatch.setattr(feasibility, "record_demo", fake_record)
    feasibility._served.cache_clear()
    place = {"teabag": [0.4, -0.25], "cup": [0.55, 0.0], "kettle": [0.46, 0.25], "hand": [0.72, 0.0, 0.2]}
    assert feasibility.teacher_serves(place, 1000, 3) and feasibility.teacher_serves(dict(place), 1000, 3)
    assert len(runs) == 1
    assert not feasibility.teacher_serves({**place, "cup": [0.61, 0.0]}, 1000, 3)
    assert feasibility.teacher_serves(place, 1000, 4) and len(runs) == 3
    feasibility._served.cache_clear()
