"""Every loader against mutated copies of valid files: a key dropped, a value of the wrong type,
NaN, a negative or huge number, a list emptied, the text cut short. A loader either loads the
file or raises ``ModelFileError`` naming the file; it never raises anything else.

Where a loader has a writer (DMPs, rhythmic DMPs, affordances), a file whose value was replaced
and that still loads must also load *faithfully*: written back, the model is the mutated file, so
no value was silently cast, clipped or ignored. (Dropped keys are not checked so: an optional key
dropped loads its default.)
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from modelio import ModelFileError

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "models" / "tea_service"
BAD_VALUES = [None, "x", [], {}, math.nan, -1.0, -1e9, 1e300, 0, True, [1, "a"], {"a": 1}]


def _paths(node, prefix=()):
    """Every path (tuple of keys and indices) into a nested mapping/list, the root excluded."""
    out = []
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        out.append(prefix + (k,))
        out += _paths(v, prefix + (k,))
    return out


def _mutate(data, path, value, delete: bool):
    parent = data
    for k in path[:-1]:
        parent = parent[k]
    if delete:
        del parent[path[-1]]
    else:
        parent[path[-1]] = value


def _check(loader, path: Path) -> None:
    try:
        loader(path)
    except ModelFileError as err:
        # It names the file, or the file beside it that disagrees with it (a demo's CSV).
        assert str(path.parent) in str(err), f"the error does not name the file: {err}"


@st.composite
def mutations(draw, data):
    paths = _paths(data)
    path = paths[draw(st.integers(0, len(paths) - 1))]
    return path, draw(st.sampled_from(BAD_VALUES)), draw(st.booleans())


def _fuzz_yaml(source: Path, loader, tmp_path_factory, examples: int, dump=None):
    """A hypothesis test of ``loader`` over mutations of ``source`` (a YAML mapping)."""
    _fuzz_text(source.read_text(), tmp_path_factory.mktemp("fuzz") / source.name, loader, examples, dump)


def _same(a, b) -> bool:
    """Equal as a model file says it: numbers by value (an int and its float alike, NaN unequal)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return float(a) == float(b)
    return a == b


def _fuzz_text(text: str, target: Path, loader, examples: int, dump=None):
    """Write mutations of the YAML ``text`` to ``target`` and load each with ``loader``; with
    ``dump`` (model -> mapping), a replaced value that loads must write back as the mutated file."""
    original = yaml.safe_load(text)

    # No shrinking: a failure is reported as drawn (shrinking a YAML mutation took minutes).
    # Derandomised, so that CI tries the same cases every run; SKILLIGENT_FUZZ_RANDOM=1 explores new ones.
    @settings(max_examples=examples, deadline=None, suppress_health_check=list(HealthCheck), database=None,
              phases=[Phase.explicit, Phase.generate], derandomize=not os.environ.get("SKILLIGENT_FUZZ_RANDOM"))
    @given(mutation=mutations(original), cut=st.integers(0, len(text)), truncate=st.booleans())
    def run(mutation, cut, truncate):
        if truncate:
            target.write_text(text[:cut])
        else:
            data = yaml.safe_load(text)
            path, value, delete = mutation
            _mutate(data, path, value, delete)
            target.write_text(yaml.safe_dump(data, sort_keys=False))
            if dump is not None and not delete:
                try:
                    model = loader(target)
                except ModelFileError:
                    pass
                else:
                    assert _same(dump(model), yaml.safe_load(target.read_text())), f"{path} = {value!r} loaded unfaithfully"
                    return
        _check(loader, target)

    run()


def test_scenario_files(tmp_path_factory):
    from sim.scenario import load_scenario

    for name in ("snatch_teabag.yaml", "move_cup_while_pouring.yaml", "sensors/nominal_noise_x2.yaml"):
        _fuzz_yaml(ROOT / "sim" / "scenarios" / name, load_scenario, tmp_path_factory, 80)


def test_affordance_files(tmp_path_factory):
    from affordance.files import affordance_to_dict, load_affordance

    _fuzz_yaml(MODELS / "affordances" / "aff13.yaml", load_affordance, tmp_path_factory, 120, affordance_to_dict)


def test_calibration_files(tmp_path_factory):
    from affordance.calibration_file import calibration_to_dict, load_calibration

    _fuzz_yaml(MODELS / "calibration.yaml", load_calibration, tmp_path_factory, 60, calibration_to_dict)


def test_skill_files(tmp_path_factory):
    from skilligent.skills import load_skills

    _fuzz_yaml(MODELS / "skills.yaml", lambda p: load_skills(p, frames=["world", "start", "teabag", "cup", "kettle",
                                                                          "hand"]), tmp_path_factory, 60)


def test_dmp_files(tmp_path_factory):
    from motion.dmp_file import dmp_to_dict, load_dmp_with_meta

    _fuzz_yaml(MODELS / "library" / "primitives" / "m13.yaml", load_dmp_with_meta, tmp_path_factory, 120,
               lambda loaded: dmp_to_dict(loaded[0], **loaded[1]))


def test_graph_yaml_files(tmp_path_factory):
    from graphs.files import read_yaml

    _fuzz_yaml(MODELS / "graph.yaml", read_yaml, tmp_path_factory, 80)


@pytest.mark.parametrize("name", ["graph.graphml"])
def test_graphml_cut_short(tmp_path, name):
    from graphs.files import read_graphml

    text = (MODELS / name).read_text()
    for cut in range(0, len(text), max(1, len(text) // 60)):
        target = tmp_path / name
        target.write_text(text[:cut])
        _check(read_graphml, target)


def test_demo_manifests(tmp_path_factory):
    import numpy as np

    from sim.demo_format import Demo, load_demo, save_demo
    from sim.noise import SensorModel
    from sim.recording import columns

    cols = columns()
    data = np.zeros((4, len(cols)))
    data[:, 0] = np.arange(4) / 25.0
    meta = {"rate_hz": 25, "placement": {"teabag": [0.4, -0.2], "cup": [0.5, 0.0], "kettle": [0.45, 0.25],
                                         "hand": [0.7, 0.0, 0.2]}, "seed": 1, "attempts": 1,
            "world": {"coupled_fingers": False, "box_finger_pads": False}, "sensors": SensorModel().as_dict()}
    manifest = save_demo(tmp_path_factory.mktemp("demo"), Demo("d", data, cols, meta))
    # The CSV stays beside the mutated manifest: copy it next to the fuzzed file.
    folder = tmp_path_factory.mktemp("fuzzdemo")
    (folder / "d.csv").write_bytes((manifest.parent / "d.csv").read_bytes())
    _fuzz_text(manifest.read_text(), folder / "d.yaml", load_demo, 80)


def test_library_files(tmp_path_factory):
    import shutil

    from motion.library_file import load_library

    folder = tmp_path_factory.mktemp("fuzzlib") / "library"
    shutil.copytree(MODELS / "library", folder)  # the primitives stay; library.yaml is mutated in place
    _fuzz_text((MODELS / "library" / "library.yaml").read_text(), folder / "library.yaml",
               lambda p: load_library(p.parent), 40)


def test_demo_csv_cells(tmp_path_factory):
    """A cell of a demo's CSV replaced (a word, nothing, NaN, infinity, a huge number) or a row cut
    short: the demo loads or the error names the CSV."""
    import numpy as np

    from sim.demo_format import Demo, load_demo, save_demo
    from sim.recording import columns

    cols = columns()
    data = np.tile(np.linspace(0.0, 1.0, len(cols)), (6, 1))
    data[:, 0] = np.arange(6) / 25.0
    meta = {"rate_hz": 25, "placement": {"teabag": [0.4, -0.2], "cup": [0.5, 0.0], "kettle": [0.45, 0.25],
                                         "hand": [0.7, 0.0, 0.2]}, "seed": 1, "attempts": 1}
    manifest = save_demo(tmp_path_factory.mktemp("demo"), Demo("d", data, cols, meta))
    lines = (manifest.parent / "d.csv").read_text().splitlines()
    folder = tmp_path_factory.mktemp("fuzzcsv")
    (folder / "d.yaml").write_text(manifest.read_text())
    target = folder / "d.csv"

    @settings(max_examples=60, deadline=None, database=None, phases=[Phase.explicit, Phase.generate],
              derandomize=not os.environ.get("SKILLIGENT_FUZZ_RANDOM"))
    @given(row=st.integers(0, len(lines) - 1), col=st.integers(0, len(cols) - 1),
           cell=st.sampled_from(["x", "", "nan", "inf", "-inf", "1e400", "1,2", " "]), cut=st.booleans())
    def run(row, col, cell, cut):
        cells = lines[row].split(",")
        if cut:
            cells = cells[:col]
        else:
            cells[col] = cell
        target.write_text("\n".join(lines[:row] + [",".join(cells)] + lines[row + 1:]) + "\n")
        _check(load_demo, folder / "d.yaml")

    run()


def test_model_folder_manifests(tmp_path_factory):
    """The model folder's manifest.yaml mutated in place, every other file as committed."""
    import shutil

    from skilligent.model_folder import load_model_folder

    folder = tmp_path_factory.mktemp("fuzzmodels") / "tea_service"
    shutil.copytree(MODELS, folder)
    _fuzz_text((MODELS / "manifest.yaml").read_text(), folder / "manifest.yaml",
               lambda p: load_model_folder(p.parent), 25)


def test_rhythmic_dmp_files(tmp_path_factory):
    import numpy as np

    from modelio import read_mapping
    from motion.rhythmic import RhythmicDMP
    from motion.rhythmic_file import rhythmic_from_dict, rhythmic_to_dict, save_rhythmic_dmp

    t = np.arange(0, 3, 0.01)
    source = tmp_path_factory.mktemp("rhythmic") / "stir.yaml"
    save_rhythmic_dmp(source, RhythmicDMP().fit(t, np.column_stack([np.sin(4 * t), np.cos(4 * t)])), name="stir")
    _fuzz_yaml(source, lambda p: rhythmic_from_dict(read_mapping(p), str(p)), tmp_path_factory, 80,
               lambda loaded: rhythmic_to_dict(loaded[0], **loaded[1]))


def test_a_manifest_whose_affordance_list_holds_no_file_name_names_the_field(tmp_path):
    # Found by the fuzzing above: a null in files.affordances raised TypeError.
    import shutil

    from skilligent.model_folder import load_model_folder

    folder = tmp_path / "tea_service"
    shutil.copytree(MODELS, folder)
    data = yaml.safe_load((folder / "manifest.yaml").read_text())
    data["files"]["affordances"][3] = None
    (folder / "manifest.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(ModelFileError, match=r"manifest\.yaml.*affordances"):
        load_model_folder(folder)
