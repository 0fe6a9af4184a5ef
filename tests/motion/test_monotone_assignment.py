import itertools

import numpy as np

from motion.library import monotone_assignment


def test_matches_brute_force_on_small_matrices():
    rng = np.random.default_rng(0)
    for _ in range(30):
        n, m = rng.integers(1, 6), rng.integers(1, 5)
        C = rng.uniform(0, 1, (n, m))
        best = min((sum(C[k, j] for k, j in enumerate(lab)), lab)
                   for lab in itertools.product(range(m), repeat=n) if all(a <= b for a, b in zip(lab, lab[1:])))
        got = monotone_assignment(C)
        assert np.all(np.diff(got) >= 0)
        assert np.isclose(C[np.arange(n), got].sum(), best[0])


def test_order_keeps_a_look_alike_in_its_place():
    # segment 2 is nearest to primitive 0 (it looks like the first motion) but comes after 1
    C = np.array([[0.0, 1.0, 1.0], [1.0, 0.0, 1.0], [0.1, 1.0, 0.2]])
    assert monotone_assignment(C).tolist() == [0, 1, 2]
    assert np.argmin(C, axis=1).tolist() == [0, 1, 0]


def test_dtw_path_is_monotone_and_complete():
    from motion.dtw import dtw_distance, dtw_path

    a = np.sin(np.linspace(0, 3, 40))[:, None]
    b = np.sin(np.linspace(0, 3, 70) ** 1.3 / 3**0.3)[:, None]
    path = dtw_path(a, b)
    assert path[0].tolist() == [0, 0] and path[-1].tolist() == [39, 69]
    assert np.all(np.diff(path, axis=0) >= 0) and np.all(np.abs(np.diff(path, axis=0)).sum(axis=1) >= 1)
    cost = np.abs(a[path[:, 0], 0] - b[path[:, 1], 0]).sum() / (40 + 70)
    assert np.isclose(cost, dtw_distance(a, b))
