import re

import numpy as np
import pytest
import yaml

from modelio import ModelFileError
from motion.dmp import DMP
from motion.dtw import dtw_distance
from motion.library import MotionLibrary
from motion.library_file import load_library, save_library
from motion.synthetic import task_demonstrations, true_labels


@pytest.fixture(scope="module")
def library_and_demos():
    demos, truths = task_demonstrations(n_demos=3, n_motions=6, noise=0.005, seed=1)
    return MotionLibrary().fit(demos), demos, truths


def test_labels_match_ground_truth(library_and_demos):
    lib, demos, truths = library_and_demos
    r = lib.representative_
    rep_truth = true_labels(lib.segments_[r], truths[r], len(demos[r][0]))
    for k, ((t, _), truth) in enumerate(zip(demos, truths)):
        assert np.array_equal(rep_truth[lib.labels_[k]], true_labels(lib.segments_[k], truth, len(t)))
    assert len(lib.primitives_) == 6
    assert lib.segment_names(r) == [p.name for p in lib.primitives_]


def test_library_round_trip(tmp_path, library_and_demos):
    lib = library_and_demos[0]
    save_library(tmp_path / "lib", lib, dimensions=[f"j{k}" for k in range(7)])
    back = load_library(tmp_path / "lib")
    assert [p.name for p in back.primitives_] == [p.name for p in lib.primitives_]
    for a, b in zip(back.primitives_, lib.primitives_):
        assert np.array_equal(a.dmp.weights_, b.dmp.weights_)
        assert a.source == b.source
    assert [list(x) for x in back.labels_] == [list(x) for x in lib.labels_]


def test_library_manifest_errors_name_the_field(tmp_path, library_and_demos):
    save_library(tmp_path / "lib", library_and_demos[0])
    manifest = tmp_path / "lib" / "library.yaml"
    data = yaml.safe_load(manifest.read_text())
    data["demos"][0]["labels"][0] = "nonexistent"
    manifest.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError, match=r"demos\[0\].labels"):
        load_library(tmp_path / "lib")
    data["primitives"][1]["name"] = data["primitives"][0]["name"]
    manifest.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError, match="duplicate"):
        load_library(tmp_path / "lib")


def test_dtw_properties():
    t = np.linspace(0, 1, 40)
    a = np.sin(2 * np.pi * t)[:, None]
    warped = np.sin(2 * np.pi * t**1.5)[:, None]
    assert dtw_distance(a, a) == 0.0
    assert dtw_distance(a, warped) < 0.1 * dtw_distance(a, -a)
    assert dtw_distance(a, warped) == pytest.approx(dtw_distance(warped, a))
    with pytest.raises(ValueError, match="dimension"):
        dtw_distance(a, np.zeros((5, 2)))


def test_dtw_matches_brute_force_recurrence():
    rng = np.random.default_rng(0)
    A, B = rng.normal(size=(7, 2)), rng.normal(size=(5, 2))
    D = np.full((8, 6), np.inf)
    D[0, 0] = 0
    for i in range(1, 8):
        for j in range(1, 6):
            D[i, j] = np.linalg.norm(A[i - 1] - B[j - 1]) + min(D[i - 1, j], D[i, j - 1], D[i - 1, j - 1])
    assert dtw_distance(A, B) == pytest.approx(D[7, 5] / 12)


@pytest.mark.parametrize("labelling", ["align", "task", "free"])
def test_every_labelling_finds_the_motions(labelling):
    demos, truths = task_demonstrations(n_demos=3, n_motions=6, noise=0.005, seed=1)
    lib = MotionLibrary(labelling=labelling).fit(demos)
    r = lib.representative_
    rep_truth = true_labels(lib.segments_[r], truths[r], len(demos[r][0]))
    for k, ((t, _), truth) in enumerate(zip(demos, truths)):
        assert np.array_equal(rep_truth[lib.labels_[k]], true_labels(lib.segments_[k], truth, len(t)))
    if labelling == "align":
        assert all(len(s) == len(lib.primitives_) for s in lib.segments_)
        assert all(np.array_equal(lab, np.arange(len(lib.primitives_))) for lab in lib.labels_)


def test_a_loaded_library_segments_new_demos_like_the_training_ones(tmp_path, library_and_demos):
    lib, demos, _ = library_and_demos
    save_library(tmp_path / "lib", lib)
    back = load_library(tmp_path / "lib")
    t, X = demos[2]
    segs, labels = back.segment_like(t, X)
    assert np.array_equal(segs, lib.segments_[2]) and np.array_equal(labels, lib.labels_[2])


def test_unknown_labelling_is_refused(library_and_demos):
    with pytest.raises(ValueError, match="labelling"):
        MotionLibrary(labelling="guess").fit(library_and_demos[1])


def test_paths_are_learned_per_primitive_and_round_trip(tmp_path):
    demos, _ = task_demonstrations(n_demos=2, n_motions=4, noise=0.005, seed=3)
    paths = [np.column_stack([np.cos(X[:, 0]), np.sin(X[:, 0]), X[:, 1]]) for _, X in demos]
    lib = MotionLibrary().fit(demos, paths=paths)
    plain = MotionLibrary().fit(demos)
    # Segmentation never sees the paths.
    assert [s.tolist() for s in lib.segments_] == [s.tolist() for s in plain.segments_]
    for prim in lib.primitives_:
        a, b = prim.source["start"], prim.source["end"]
        ref = paths[lib.representative_]
        assert np.allclose(prim.path.start_, ref[a]) and np.allclose(prim.path.goal_, ref[b])
    save_library(tmp_path / "lib", lib, path_dimensions=["ee_x", "ee_y", "ee_z"])
    back = load_library(tmp_path / "lib")
    for p, q in zip(back.primitives_, lib.primitives_):
        assert np.array_equal(p.path.weights_, q.path.weights_)
    assert yaml.safe_load((tmp_path / "lib" / "library.yaml").read_text())["path_dimensions"] == ["ee_x", "ee_y", "ee_z"]
    assert all(p.path is None for p in plain.primitives_)
    with pytest.raises(ValueError, match="one array per demo"):
        MotionLibrary().fit(demos, paths=paths[:1])


def test_a_broken_path_file_names_the_file(tmp_path):
    demos, _ = task_demonstrations(n_demos=2, n_motions=3, noise=0.005, seed=3)
    lib = MotionLibrary().fit(demos, paths=[X[:, :3] for _, X in demos])
    save_library(tmp_path / "lib", lib)
    bad = tmp_path / "lib" / "primitives" / f"{lib.primitives_[1].name}.path.yaml"
    bad.write_text(re.sub(r"goal_scaling: \w+", "goal_scaling: sideways", bad.read_text()))
    with pytest.raises(ModelFileError, match=r"path\.yaml.*goal_scaling"):
        load_library(tmp_path / "lib")


def test_library_segments_must_be_sample_indices(tmp_path):
    import shutil
    from pathlib import Path

    root = Path(__file__).resolve().parents[2] / "models" / "tea_service" / "library"
    for bad in (2.5, -1, 1e300):
        folder = tmp_path / f"lib{bad}"
        shutil.copytree(root, folder)
        data = yaml.safe_load((folder / "library.yaml").read_text())
        data["demos"][0]["segments"][0][1] = bad
        (folder / "library.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
        with pytest.raises(ModelFileError, match="segments"):
            load_library(folder)


def test_a_rhythmic_segment_becomes_a_rhythmic_primitive_and_survives_its_file(tmp_path):
    from motion.rhythmic import RhythmicDMP
    from sim.stirring import record_stirring

    recordings = [record_stirring(4, strokes=8), record_stirring(3, strokes=14)]
    lib = MotionLibrary().fit([(r.t, r.pose[:, :3]) for r in recordings])
    kinds = [type(p.dmp) for p in lib.primitives_]
    assert RhythmicDMP in kinds and DMP in kinds  # the stir beside the reach and the withdrawal
    # Each demo's stir, whatever its number of strokes, is labelled with the rhythmic primitive.
    for k, r in enumerate(recordings):
        stir = [seg for seg, name in zip(lib.segments_[k], lib.segment_names(k))
                if isinstance(next(p.dmp for p in lib.primitives_ if p.name == name), RhythmicDMP)]
        assert len(stir) == 1 and np.abs(stir[0] - r.boundaries).max() <= 0.05 * len(r.t)
    save_library(tmp_path / "lib", lib)
    again = load_library(tmp_path / "lib")
    assert [type(p.dmp) for p in again.primitives_] == kinds
    for p, q in zip(lib.primitives_, again.primitives_):
        assert np.array_equal(p.reproduction(0.02), q.reproduction(0.02))
