import numpy as np
import pytest
import yaml

from modelio import ModelFileError
from motion.library import MotionLibrary
from motion.library_file import load_library, save_library
from motion.ramps import bound_by_ramps, end_at_ramps, keep_ramps_whole, ramp_around, ramps, start_at_ramps
from motion.synthetic import task_demonstrations

# A command at rest, closing over samples 10-20, at rest, opening over 30-34.
COMMAND = np.r_[np.full(10, 8.0), np.linspace(8.0, 0.0, 11), np.zeros(9), np.linspace(0.0, 8.0, 5), np.full(5, 8.0)]


def segs(*bounds):
    return np.array([[a, b] for a, b in zip(bounds[:-1], bounds[1:])])


def test_ramp_around_finds_the_run_of_monotone_change():
    assert ramp_around(COMMAND, 15) == (10, 20)
    assert ramp_around(COMMAND, 32) == (30, 34)
    # The ends of a ramp and samples at rest are not inside one.
    assert ramp_around(COMMAND, 10) is None and ramp_around(COMMAND, 20) is None
    assert ramp_around(COMMAND, 25) is None and ramp_around(COMMAND, 0) is None


def test_a_boundary_inside_a_ramp_moves_to_its_nearer_end():
    X = np.column_stack([np.arange(len(COMMAND)), COMMAND])
    out = keep_ramps_whole(segs(0, 13, 18, 32, 39), X, [1])
    assert out.tolist() == segs(0, 10, 20, 34, 39).tolist()
    # On a tie the later end: the segment that started the change finishes it.
    assert keep_ramps_whole(segs(0, 15, 39), X, [1]).tolist() == segs(0, 20, 39).tolist()
    # Boundaries outside ramps, and channels not named, are left alone.
    assert keep_ramps_whole(segs(0, 25, 39), X, [1]).tolist() == segs(0, 25, 39).tolist()
    assert keep_ramps_whole(segs(0, 13, 39), X, [0]).tolist() == segs(0, 13, 39).tolist()
    assert keep_ramps_whole(segs(0, 13, 39), X, []).tolist() == segs(0, 13, 39).tolist()


def test_a_boundary_goes_to_the_far_end_or_stays_when_a_neighbour_would_vanish():
    X = COMMAND[:, None]
    # The nearer end (10) is the previous boundary: the far end takes it.
    assert keep_ramps_whole(segs(0, 10, 12, 39), X, [0]).tolist() == segs(0, 10, 20, 39).tolist()
    # Both ends are taken by the neighbours: it stays.
    assert keep_ramps_whole(segs(0, 10, 15, 20, 39), X, [0]).tolist() == segs(0, 10, 15, 20, 39).tolist()


def test_ramps_lists_every_run_of_change_from_its_last_sample_at_rest():
    assert ramps(COMMAND) == [(10, 20), (30, 34)]
    assert ramps(np.full(5, 1.0)) == []


def test_a_ramp_begins_the_segment_it_starts_in():
    X = COMMAND[:, None]
    # The closing starts from sample 10, inside the segment 4-20: its start moves there, and the
    # motion of samples 4-10 joins the segment before. The opening already starts a segment.
    out = start_at_ramps(segs(0, 4, 20, 30, 39), X, [0])
    assert out.tolist() == segs(0, 10, 20, 30, 39).tolist()
    # A ramp in the first segment leaves the demo's first sample alone; no channel, no change.
    assert start_at_ramps(segs(0, 25, 39), X, [0]).tolist() == segs(0, 30, 39).tolist()
    assert start_at_ramps(segs(0, 4, 39), X, []).tolist() == segs(0, 4, 39).tolist()
    # Boundaries already at the onsets stay, and the segment count never changes.
    assert start_at_ramps(segs(0, 10, 30, 39), X, [0]).tolist() == segs(0, 10, 30, 39).tolist()
    # The closing runs past its segment's end (15: a channel not kept whole), so 4 stays; the
    # opening lies inside 15-39 and moves 15 to its start.
    assert start_at_ramps(segs(0, 4, 15, 39), X, [0]).tolist() == segs(0, 4, 30, 39).tolist()


def test_a_ramp_ends_the_segment_it_ends_in_unless_that_boundary_starts_the_next_act():
    X = COMMAND[:, None]
    # The closing ends at 20, inside 10-25: 25 moves back to 20; the opening ends at 34 inside 25-39,
    # the demo's last segment, whose end stays.
    assert end_at_ramps(segs(0, 10, 25, 39), X, [0]).tolist() == segs(0, 10, 20, 39).tolist()
    assert end_at_ramps(segs(0, 5, 25, 36, 39), X, [0]).tolist() == segs(0, 5, 20, 34, 39).tolist()
    # Started and ended: with one boundary between the two acts (25), it serves the opening's start.
    assert bound_by_ramps(segs(0, 5, 25, 36, 39), X, [0]).tolist() == segs(0, 10, 30, 34, 39).tolist()
    # With two, each act is bounded on both sides.
    assert bound_by_ramps(segs(0, 5, 24, 26, 36, 39), X, [0]).tolist() == segs(0, 10, 20, 30, 34, 39).tolist()


def with_ramp(demos, boundaries):
    """The demos plus a command channel that ramps across the given sample of each."""
    out = []
    for (t, X), b in zip(demos, boundaries):
        c = np.zeros(len(t))
        c[b - 12:b + 9] = np.linspace(0.0, 0.2, 21)
        c[b + 9:] = 0.2
        out.append((t, np.column_stack([X, c])))
    return out


def test_the_library_keeps_every_ramp_inside_one_primitive(tmp_path):
    demos, _ = task_demonstrations(n_demos=3, n_motions=6, noise=0.005, seed=1)
    plain = MotionLibrary().fit(demos)
    ramped = with_ramp(demos, [int(s[2, 0]) for s in plain.segments_])
    d = ramped[0][1].shape[1] - 1
    split = MotionLibrary().fit(ramped)
    assert any(ramp_around(X[:, d], int(b)) for s, (_, X) in zip(split.segments_, ramped) for b in s[1:, 0])
    lib = MotionLibrary(whole_ramps=[d]).fit(ramped)
    for s, (t, X) in zip(lib.segments_, ramped):
        assert len(s) == len(lib.primitives_)
        assert not any(ramp_around(X[:, d], int(b)) for b in s[1:, 0])
    save_library(tmp_path / "lib", lib)
    back = load_library(tmp_path / "lib")
    assert back.whole_ramps == [d] and not back.ramp_bounds
    t, X = ramped[1]
    assert np.array_equal(back.segment_like(t, X)[0], lib.segments_[1])


def test_with_ramp_bounds_every_ramp_is_a_primitive_of_its_own_in_every_demo(tmp_path):
    demos, _ = task_demonstrations(n_demos=3, n_motions=6, noise=0.005, seed=1)
    plain = MotionLibrary().fit(demos)
    # The ramp starts 12 samples before the third boundary, inside a segment in every demo.
    ramped = with_ramp(demos, [int(s[2, 0]) for s in plain.segments_])
    d = ramped[0][1].shape[1] - 1
    lib = MotionLibrary(whole_ramps=[d], ramp_bounds=True).fit(ramped)
    for s, (t, X) in zip(lib.segments_, ramped):
        assert len(s) == len(lib.primitives_)
        # Each ramp starts a primitive and ends one (no second act stands in the way here).
        bounds = set(int(b) for b in s[1:, 0])
        assert all(first in bounds and last in bounds for first, last in ramps(X[:, d]))
        assert not any(ramp_around(X[:, d], int(b)) for b in s[1:, 0])
    save_library(tmp_path / "lib", lib)
    back = load_library(tmp_path / "lib")
    assert back.ramp_bounds
    t, X = ramped[1]
    assert np.array_equal(back.segment_like(t, X)[0], lib.segments_[1])


def test_a_bad_ramp_bounds_field_is_named(tmp_path):
    demos, _ = task_demonstrations(n_demos=2, n_motions=3, noise=0.005, seed=0)
    ramped = with_ramp(demos, [int(s[1, 0]) + 12 for s in MotionLibrary().fit(demos).segments_])
    d = ramped[0][1].shape[1] - 1
    save_library(tmp_path / "lib", MotionLibrary(whole_ramps=[d], ramp_bounds=True).fit(ramped))
    manifest = tmp_path / "lib" / "library.yaml"
    data = yaml.safe_load(manifest.read_text())
    data["ramp_bounds"] = "yes"
    manifest.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError, match="ramp_bounds"):
        load_library(tmp_path / "lib")


@pytest.mark.parametrize("bad", [[-1], ["7"], 7, [True], [99]])
def test_a_bad_whole_ramps_field_is_named(tmp_path, bad):
    demos, _ = task_demonstrations(n_demos=2, n_motions=3, noise=0.005, seed=0)
    save_library(tmp_path / "lib", MotionLibrary(whole_ramps=[0]).fit(demos))
    manifest = tmp_path / "lib" / "library.yaml"
    data = yaml.safe_load(manifest.read_text())
    data["whole_ramps"] = bad
    manifest.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError, match="whole_ramps"):
        load_library(tmp_path / "lib")
