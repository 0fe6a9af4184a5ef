"""The stirring recording: data with marked phases for the motion layer's benchmarks."""
import numpy as np

from sim.stirring import RATE_HZ, record_stirring


def test_a_stirring_recording_is_reproducible_and_its_marks_are_where_the_phases_change():
    a = record_stirring(3, strokes=4)
    b = record_stirring(3, strokes=4)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.boundaries, b.boundaries)
    assert a.q.shape == (len(a.t), 7) and a.pose.shape == (len(a.t), 7)
    assert np.allclose(np.diff(a.t), 1.0 / RATE_HZ)
    begin, end = a.boundaries
    pos = a.pose[:, :3]
    speed = np.linalg.norm(np.diff(pos, axis=0), axis=1) * RATE_HZ
    # The reach travels tens of centimetres; the stir stays within a few of its centre and
    # reverses direction twice per stroke; the withdrawal leaves again.
    assert np.linalg.norm(pos[begin] - pos[0]) > 0.2
    centre = np.median(pos[begin:end], axis=0)
    assert np.max(np.linalg.norm(pos[begin:end] - centre, axis=1)) < 0.05
    velocity = np.diff(pos[begin:end, :2], axis=0)
    axis = np.linalg.svd(velocity - velocity.mean(0), full_matrices=False)[2][0]
    along = velocity @ axis
    reversals = np.sum(np.diff(np.sign(along[np.abs(along) > 0.2 * np.abs(along).max()])) != 0)
    assert 2 * 4 - 2 <= reversals <= 2 * 4 + 1
    assert np.linalg.norm(pos[-1] - centre) > 0.2 and speed[end:].max() > speed[begin:end].max()
