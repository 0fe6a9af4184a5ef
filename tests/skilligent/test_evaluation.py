from pathlib import Path

import numpy as np

from sim.scenario import load_scenario
from skilligent.evaluation import judge, summarise, table, trial_scenario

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


def test_summary_and_table():
    rows = [{"scenario": "nominal", "success": True, "cause": "", "sim_time": 30.0, "wall_time": 3.0},
            {"scenario": "nominal", "success": False, "cause": "spilled", "sim_time": 60.0, "wall_time": 5.0}]
    s = summarise(rows)
    assert s["nominal"]["trials"] == 2 and s["nominal"]["rate"] == 0.5 and s["nominal"]["failures"] == {"spilled": 1}
    assert "spilled x1" in table(s)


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
