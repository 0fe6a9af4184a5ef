import subprocess
import sys

import yaml

from motion.library_file import load_library
from skilligent.cli import main


def test_demo_writes_library_and_plots(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--demos", "2"]) == 0
    out = capsys.readouterr().out
    assert "label accuracy" in out
    for name in ("segmentation.png", "dmp.png", "library/library.yaml"):
        assert (tmp_path / name).stat().st_size > 0
    lib = load_library(tmp_path / "library")
    assert len(lib.primitives_) >= 10
    manifest = yaml.safe_load((tmp_path / "library" / "library.yaml").read_text())
    assert manifest["format"] == "skilligent.motion-library/1"


def test_console_script_help():
    result = subprocess.run([sys.executable, "-m", "skilligent.cli", "--help"], capture_output=True, text=True)
    assert result.returncode == 0 and "demo" in result.stdout


def test_demos_and_render_verbs(tmp_path, capsys):
    out = tmp_path / "demos"
    assert main(["demos", "--out", str(out), "--configs", "1", "--per-config", "1", "--workers", "1"]) == 0
    assert "1/1 demonstrations complete the task" in capsys.readouterr().out
    manifest = out / "demo_c00_00.yaml"
    assert manifest.exists() and (out / "truth" / "demo_c00_00.yaml").exists() and (out / "index.yaml").exists()
    assert main(["render", str(manifest), "--out", str(tmp_path / "run.gif"), "--every", "50"]) == 0
    assert (tmp_path / "run.gif").stat().st_size > 1000
    assert "task complete: True" in capsys.readouterr().out


def test_run_writes_a_trace_and_a_plot(tmp_path, capsys):
    from pathlib import Path

    import yaml

    from skilligent.cli import main

    root = Path(__file__).resolve().parents[2]
    data = yaml.safe_load((root / "sim" / "scenarios" / "nominal.yaml").read_text())
    data["time_limit"] = 2.0
    (tmp_path / "short.yaml").write_text(yaml.safe_dump(data))
    code = main(["run", "--models", str(root / "models" / "tea_service"), "--scenario", str(tmp_path / "short.yaml"),
                 "--trace", str(tmp_path / "t.csv"), "--plot", str(tmp_path / "m.png"), "--record", str(tmp_path / "e.gif"),
                 "--explain", "1.0"])
    assert code == 1  # two seconds cannot serve tea: reported as a failure, not hidden
    assert "  1.00 s  last executed" in capsys.readouterr().out
    assert len((tmp_path / "t.csv").read_text().splitlines()) == 51
    assert (tmp_path / "m.png").stat().st_size > 1000
    assert (tmp_path / "e.gif").read_bytes()[:6] == b"GIF89a"


def test_run_replays_a_trial_of_any_placement_seed(monkeypatch):
    from pathlib import Path

    import pytest

    from sim.scenario import load_scenario
    from skilligent import evaluation
    from skilligent.cli import main

    class Stop(Exception):
        pass

    seen = []

    def capture(models, scenario, **kw):
        seen.append(scenario.placement)
        raise Stop

    monkeypatch.setattr(evaluation, "run_scenario", capture)
    path = Path(__file__).resolve().parents[2] / "sim" / "scenarios" / "limited_perception.yaml"
    for seed in (0, 1):
        with pytest.raises(Stop):
            main(["run", "--scenario", str(path), "--trial", "16", "--seed", str(seed)])
    base = load_scenario(path)
    assert seen == [evaluation.trial_scenario(base, 16, s).placement for s in (0, 1)] and seen[0] != seen[1]


def test_a_users_mistake_is_one_line_and_exit_2(tmp_path, capsys):
    """A bad or missing file prints ``skilligent VERB: error: ...`` naming it, no traceback; a
    bad scenario is reported before the models load."""
    import pytest

    root = __import__("pathlib").Path(__file__).resolve().parents[2]
    bad = tmp_path / "bad.yaml"
    bad.write_text((root / "sim" / "scenarios" / "nominal.yaml").read_text().replace("time_limit:", "timelimit:"))
    cases = [
        ["eval", "--models", str(tmp_path / "nowhere"), "--scenarios", str(bad), "--trials", "1"],
        ["eval", "--models", str(root / "models" / "tea_service"), "--scenarios", str(tmp_path / "none.yaml")],
        ["learn", str(tmp_path / "no_demos"), "--out", str(tmp_path / "m")],
        ["run", "--models", str(tmp_path / "nowhere"), "--scenario", str(root / "sim" / "scenarios" / "nominal.yaml")],
    ]
    for argv in cases:
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith(f"skilligent {argv[0]}: error:") and "Traceback" not in err, err
    assert "timelimit" in _err(main, ["eval", "--scenarios", str(bad), "--trials", "1"], capsys)
    assert "unknown relations ['vertical']" in _err(
        main, ["learn", str(tmp_path), "--out", str(tmp_path / "m"), "--relations", "distance", "vertical"], capsys)
    nominal = str(root / "sim" / "scenarios" / "nominal.yaml")
    assert ".mp4" in _err(main, ["run", "--scenario", nominal, "--record", str(tmp_path / "ep.mp4")], capsys)
    assert not (tmp_path / "ep.mp4").exists()
    for argv in (["eval", "--trials", "0"], ["demos", "--out", str(tmp_path), "--configs", "-3"]):
        with pytest.raises(SystemExit) as stop:
            main(argv)
        assert stop.value.code == 2 and "at least 1" in capsys.readouterr().err


def _err(main, argv, capsys) -> str:
    assert main(argv) == 2
    return capsys.readouterr().err


def test_ctrl_c_during_eval_keeps_the_finished_episodes(tmp_path, monkeypatch):
    import json
    from pathlib import Path

    from skilligent import evaluation

    root = Path(__file__).resolve().parents[2]
    calls = []
    real = evaluation._job

    def job(bundle, j):
        if calls:
            raise KeyboardInterrupt
        calls.append(j)
        return real(bundle, j)

    monkeypatch.setattr(evaluation, "_job", job)
    out = tmp_path / "r.json"
    scenario = root / "sim" / "scenarios" / "nominal.yaml"
    code = main(["eval", "--scenarios", str(scenario), "--trials", "3", "--workers", "1", "--json", str(out)])
    report = json.loads(out.read_text())
    assert code == 130 and report["interrupted"] and len(report["episodes"]) == 1
    assert report["summary"]["nominal"]["trials"] == 1
    # The report names the decision it ran: the agent's defaults when none is given.
    from skilligent.rules import DEFAULT_OUTLIERS, DEFAULT_RULES
    assert report["outliers"] == DEFAULT_OUTLIERS and report["rules"] == list(DEFAULT_RULES)


def test_run_prints_skills_and_the_persons_moves_in_time_order(tmp_path, capsys):
    import re
    from pathlib import Path

    import yaml

    root = Path(__file__).resolve().parents[2]
    data = yaml.safe_load((root / "sim" / "scenarios" / "snatch_teabag.yaml").read_text())
    data["time_limit"] = 5.0
    (tmp_path / "short.yaml").write_text(yaml.safe_dump(data))
    main(["run", "--models", str(root / "models" / "tea_service"), "--scenario", str(tmp_path / "short.yaml")])
    lines = [line for line in capsys.readouterr().out.splitlines() if re.match(r"^\s*\d+\.\d\d s  ", line)]
    times = [float(line.split(" s  ")[0]) for line in lines]
    assert times == sorted(times) and any("snatch_teabag started" in line for line in lines)
    assert any("started" in line for line in lines[1:-1])  # between skills, not after them


def test_eval_help_names_every_rule_and_the_defaults(capsys):
    import pytest

    from skilligent.rules import DEFAULT_RULES, RULES

    with pytest.raises(SystemExit):
        main(["eval", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert f"default: {' '.join(DEFAULT_RULES)};" in text and f"known: {' '.join(RULES)})" in text
