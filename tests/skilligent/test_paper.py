"""The paper's experiments in one command: the quick campaign end to end, resumable, its report
made of its JSON's numbers."""
import json
import re
from pathlib import Path

import pytest

from modelio import ModelFileError
from skilligent.campaign import load_campaign
from skilligent.cli import main

ROOT = Path(__file__).resolve().parents[2]
CAMPAIGN = ROOT / "experiments" / "paper.yaml"


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    assert main(["paper", "--out", str(out), "--quick", "--workers", "2"]) == 0
    return out


def test_the_quick_campaign_writes_every_table_and_figure(quick):
    results = json.loads((quick / "results.json").read_text())
    campaign = load_campaign(CAMPAIGN, quick=True)
    table = results["table1"][str(campaign.demo_seeds[0])]
    assert table["demos"] == campaign.configs * campaign.per_config
    assert table["clusters"] == len(table["rows"]) and sum(r["count"] for r in table["rows"]) == table["tuples"]
    assert 0 < table["purity_teacher"] <= 1
    pooled = results["perturbations_pooled"]
    assert sum(s["trials"] for s in pooled.values()) == len(campaign.scenarios) * campaign.trials
    assert set(results["decay"]) == {str(d) for d in campaign.decays}
    assert set(results["graphs"]) == set(campaign.graph_types)
    assert all((quick / "models" / "seed_0" / "graphs" / f"{t}.yaml").exists() for t in campaign.graph_types)
    curve = results["training"]
    assert [int(n) for n in curve] == list(campaign.training_sizes)
    for n, point in curve.items():
        assert point["task"]["trials"] == campaign.training_subsets * campaign.training_trials
        assert point["approach"]["trials"] == campaign.training_subsets * campaign.training_trials
        chosen = next(iter(point["demos"].values()))
        assert chosen == "all" or len(chosen) == int(n)
    # Affordance quality: the quick demos' 2 placements, one learns and one is held out.
    q = results["quality"][str(campaign.demo_seeds[0])]
    assert q["first_held_out_placement"] == 1 and q["held_out_tuples"] > 0
    assert q["calibration"]["pairs"] == q["calibration_isotonic"]["pairs"] > 0
    assert set(q["hidden_nodes"]) and all(0 <= h["accuracy"] <= 1 for h in q["hidden_nodes"].values())
    for name in ("report.md", "perturbations.png", "decay.png", "graphs.png", "training.png", "reliability.png",
                 "episodes.jsonl", "quality_seed_0.json"):
        assert (quick / name).stat().st_size > 0


def test_the_report_shows_the_json_numbers(quick):
    results = json.loads((quick / "results.json").read_text())
    report = (quick / "report.md").read_text()
    for name, s in results["perturbations_pooled"].items():
        row = re.search(rf"^\| {re.escape(name)} \|.*\| (\d+) of (\d+) \(", report, re.M)
        assert row and (int(row[1]), int(row[2])) == (s["successes"], s["trials"])
    t = next(iter(results["table1"].values()))
    assert f"| {t['tuples']} | {t['clusters']} | {t['affordances']} |" in report
    for seed, q in results["quality"].items():
        assert (f"| {seed} | {q['held_out_tuples']} | {q['calibration']['ece']:.3f} | "
                f"{q['calibration_isotonic']['ece']:.3f} |") in report


def test_a_rerun_resumes_and_plot_only_rebuilds(quick):
    lines = (quick / "episodes.jsonl").read_text().splitlines()
    stamp = (quick / "models").stat().st_mtime_ns
    assert main(["paper", "--out", str(quick), "--quick"]) == 0
    assert (quick / "episodes.jsonl").read_text().splitlines() == lines  # nothing run again
    assert (quick / "models").stat().st_mtime_ns == stamp
    (quick / "report.md").unlink()
    assert main(["paper", "--out", str(quick), "--plot-only"]) == 0 and (quick / "report.md").exists()


def test_a_bad_campaign_names_the_field(tmp_path):
    (tmp_path / "experiments").mkdir()
    good = CAMPAIGN.read_text().replace("sim/scenarios/", str(ROOT / "sim" / "scenarios") + "/").replace(
        "scenarios: sim/scenarios,", f"scenarios: {ROOT / 'sim' / 'scenarios'},")
    path = tmp_path / "experiments" / "paper.yaml"
    path.write_text(good)
    assert load_campaign(path).trials == 50
    for old, new, field in (("values: [0.1,", "values: [1.5,", "decay.values"), ("trials: 50", "trials: 0", "trials"),
                            ("name:", "nmae:", "nmae")):
        path.write_text(good.replace(old, new, 1))
        with pytest.raises(ModelFileError, match=re.escape(field)):
            load_campaign(path)
    assert main(["paper", "--out", str(tmp_path / "none"), "--plot-only"]) == 2


def test_the_committed_report_is_its_json_rebuilt(tmp_path):
    """docs/paper holds the full campaign's report: rebuilt from its results.json alone it is the same text."""
    import shutil

    committed = ROOT / "docs" / "paper"
    shutil.copy(committed / "results.json", tmp_path / "results.json")
    assert main(["paper", "--out", str(tmp_path), "--plot-only"]) == 0
    assert (tmp_path / "report.md").read_text() == (committed / "report.md").read_text()
    results = json.loads((committed / "results.json").read_text())
    assert results["campaign"]["quick"] is False
    assert sum(s["trials"] for s in results["perturbations_pooled"].values()) == 3000
