import numpy as np
import pytest

from motion.baselines import zero_velocity_boundaries
from motion.gmm_segmentation import crossing_times, time_responsibilities
from motion.metrics import boundary_f1
from motion.piecewise import optimal_partition, segment_costs, window_basis
from motion.reduction import AdaptivePCA, noise_std
from motion.segmentation import Segmenter
from motion.synthetic import motion_sequence


@pytest.mark.parametrize("noise", [0.005, 0.02])
def test_default_finds_boundaries_of_resting_motions(noise):
    f1s = []
    for seed in range(4):
        t, X, truth = motion_sequence(noise=noise, seed=seed)
        seg = Segmenter().fit(t, X)
        f1s.append(boundary_f1(seg.boundaries_, truth)[0])
    assert np.mean(f1s) >= 0.95


def test_default_beats_baselines_on_blended_motions():
    ours, paper, zero_vel = [], [], []
    for seed in range(4):
        t, X, truth = motion_sequence(noise=0.005, blend=True, seed=seed)
        ours.append(boundary_f1(Segmenter().fit(t, X).boundaries_, truth)[0])
        paper.append(boundary_f1(Segmenter("gmm").fit(t, X).boundaries_, truth)[0])
        zero_vel.append(boundary_f1(zero_velocity_boundaries(t, X), truth)[0])
    assert np.mean(ours) > max(np.mean(paper), np.mean(zero_vel))


def test_segments_share_boundaries_and_cover_the_trajectory():
    t, X, _ = motion_sequence(n_motions=5, noise=0.005, seed=3)
    seg = Segmenter().fit(t, X)
    assert seg.segments_[0, 0] == 0 and seg.segments_[-1, 1] == len(t) - 1
    assert np.array_equal(seg.segments_[1:, 0], seg.segments_[:-1, 1])
    assert len(seg.segment_models_) == seg.n_components_ == len(seg.boundaries_) + 1
    assert 0.9 <= seg.pca_share_ <= 1.0 and 1 <= seg.n_pca_dims_ <= 7


def test_paper_method_exposes_gaussians_and_responsibilities():
    t, X, _ = motion_sequence(n_motions=6, noise=0.005, seed=1)
    seg = Segmenter("gmm", random_state=0).fit(t, X)
    h = seg.responsibilities(t)
    assert h.shape == (len(t), seg.n_components_)
    assert np.allclose(h.sum(axis=1), 1.0)
    assert min(seg.bic_, key=seg.bic_.get) == seg.n_components_
    assert np.all(np.diff(seg.time_means_) > 0)


def test_paper_method_is_deterministic_for_a_seed():
    t, X, _ = motion_sequence(n_motions=6, noise=0.005, seed=1)
    a = Segmenter("gmm", random_state=4).fit(t, X).boundaries_
    b = Segmenter("gmm", random_state=4).fit(t, X).boundaries_
    assert np.array_equal(a, b)


def test_crossings_are_where_adjacent_responsibilities_are_equal():
    w, m, v = np.array([0.3, 0.7]), np.array([1.0, 3.0]), np.array([0.2, 0.6])
    (tc,) = crossing_times(w, m, v)
    assert 1.0 < tc < 3.0
    h = time_responsibilities(np.array([tc]), w, m, v)[0]
    assert abs(h[0] - h[1]) < 1e-9


def test_piecewise_costs_match_direct_least_squares():
    rng = np.random.default_rng(0)
    Y = rng.normal(size=(60, 3))
    C = segment_costs(Y, 7, 5, (1,))
    Yc = Y - Y.mean(axis=0)
    for i, j in [(0, 7), (5, 40), (20, 60)]:
        Q = window_basis(j - i, 5, (1,))
        r = Yc[i:j] - Q @ (Q.T @ Yc[i:j])
        assert np.isclose(C[i, j], np.sum(r**2), rtol=1e-8, atol=1e-8)
    assert np.isinf(C[0, 6])


def test_costs_of_rescaled_data_are_the_costs_rescaled():
    from motion.piecewise import model_selected_costs, select_models, window_costs

    rng = np.random.default_rng(2)
    Y = np.cumsum(rng.normal(size=(80, 2)), axis=0)
    direct, direct_choice = model_selected_costs(Y / 3.0)
    C, choice = select_models(window_costs(Y), Y.shape, scale=3.0)
    finite = np.isfinite(direct)
    assert np.array_equal(finite, np.isfinite(C))
    assert np.allclose(C[finite], direct[finite], rtol=1e-9)
    assert np.array_equal(choice[finite], direct_choice[finite])


def test_window_basis_respects_end_constraints():
    Q = window_basis(30, 5, (1, 2))
    assert Q.shape == (30, 2)
    assert np.allclose(Q.T @ Q, np.eye(2))
    # a rest-to-rest basis has zero slope at the ends (finite differences of a dense grid)
    dense = window_basis(2001, 5, (1, 2))
    assert np.abs(dense[1] - dense[0]).max() < 1e-5


def test_optimal_partition_recovers_a_step():
    C = np.full((11, 11), np.inf)
    y = np.array([0.0] * 5 + [10.0] * 5)
    for i in range(11):
        for j in range(i + 1, 11):
            C[i, j] = float(np.sum((y[i:j] - y[i:j].mean()) ** 2))
    cuts, value = optimal_partition(C, 1.0)
    assert cuts.tolist() == [5] and value == pytest.approx(2.0)


def test_noise_estimate_and_adaptive_pca():
    t, X, _ = motion_sequence(noise=0.01, seed=2)
    assert np.allclose(noise_std(X), 0.01, rtol=0.25)
    pca = AdaptivePCA().fit(X)
    assert pca.n_components_ == 7  # every joint moves well above the noise
    flat = np.column_stack([X[:, :2], np.random.default_rng(0).normal(0, 0.01, (len(X), 5))])
    assert AdaptivePCA().fit(flat).n_components_ == 2  # noise-only columns are dropped


def test_bad_input_is_a_clear_error():
    t, X, _ = motion_sequence(n_motions=3, seed=0)
    with pytest.raises(ValueError, match="method"):
        Segmenter("magic").fit(t, X)
    bad = X.copy()
    bad[4, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        Segmenter().fit(t, bad)
    with pytest.raises(ValueError, match="uniformly"):
        Segmenter().fit(np.sort(np.random.default_rng(0).uniform(0, 3, len(t))), X)
    with pytest.raises(RuntimeError, match="gmm"):
        Segmenter().fit(t, X).responsibilities(t)


def test_boundary_f1():
    assert boundary_f1([10, 20], [11, 22]) == (1.0, 1.5)
    assert boundary_f1([10], [10, 30])[0] == pytest.approx(2 / 3)
    assert boundary_f1([], [])[0] == 1.0
    assert boundary_f1([5], [])[0] == 0.0


def test_candidate_window_costs_equal_the_full_matrix():
    from motion.piecewise import candidate_costs

    rng = np.random.default_rng(4)
    Y = np.cumsum(rng.normal(size=(140, 3)), axis=0) + 40.0  # far from zero: moments must stay exact
    P = np.unique(np.concatenate([[0, 140], rng.choice(np.arange(1, 140), 40, replace=False)]))
    for vanishing in ((), (1,), (1, 2)):
        full = segment_costs(Y, 7, 5, vanishing)
        C = candidate_costs(Y, P, 7, 5, (vanishing,))[0]
        expected = full[np.ix_(P, P)]
        finite = np.isfinite(expected)
        assert np.array_equal(finite, np.isfinite(C))
        assert np.allclose(C[finite], expected[finite], rtol=1e-7, atol=1e-7 * np.sum(Y**2) / 1e6)


def test_a_stir_is_one_rhythmic_segment_and_its_strokes_stay_available():
    from motion.metrics import boundary_f1
    from sim.stirring import record_stirring

    r = record_stirring(4, strokes=10)
    seg = Segmenter().fit(r.t, r.pose)
    rhythmic = [k for k, kind in enumerate(seg.segment_kinds_) if kind == "rhythmic"]
    assert len(rhythmic) == 1
    a, b = seg.segments_[rhythmic[0]]
    tolerance = 0.05 * len(r.t)  # the tolerance: 5 % of the demonstration
    assert abs(a - r.boundaries[0]) <= tolerance and abs(b - r.boundaries[1]) <= tolerance
    assert boundary_f1(seg.boundaries_, r.boundaries, int(tolerance))[0] >= 0.8
    assert len(seg.pieces_) > 2 * r.strokes - 2  # the kinematic pieces still cut every stroke
    assert np.array_equal(Segmenter(rhythmic=False).fit(r.t, r.pose).boundaries_, seg.pieces_)


def test_motions_that_do_not_repeat_stay_discrete():
    t, X, truth = motion_sequence(noise=0.005, seed=2)
    seg = Segmenter().fit(t, X)
    assert set(seg.segment_kinds_) == {"discrete"}
    assert np.array_equal(seg.boundaries_, seg.pieces_)


def test_still_stretches_that_look_alike_are_no_rhythm():
    from motion.rhythm import rhythmic_runs

    Z = np.zeros((200, 2))
    edges = np.arange(0, 200, 20)
    edges[-1] = 199
    assert rhythmic_runs(Z, edges) == []


def test_per_coordinate_speed_noise_is_an_option_and_checked():
    t, X, truth = motion_sequence(noise=0.005, seed=3)
    seg = Segmenter(speed_noise="per_coordinate").fit(t, X)
    assert boundary_f1(seg.boundaries_, truth)[0] >= 0.95  # alike channels: as good as pooled
    with pytest.raises(ValueError, match="speed_noise"):
        Segmenter(speed_noise="loud").fit(t, X)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_standing_still_before_and_after_the_motion_is_no_segment(seed):
    """A recording that starts and ends at rest: the onset and the stop are no boundaries, the
    motions' own boundaries are found as without the rests."""
    t, X, truth = motion_sequence(n_motions=6, noise=0.005, seed=seed)
    rng = np.random.default_rng(seed)
    lead, tail = 12, 15
    still = np.vstack([X[0] + rng.normal(0, 0.005, (lead, X.shape[1])), X,
                       X[-1] + rng.normal(0, 0.005, (tail, X.shape[1]))])
    t2 = np.arange(len(still)) * (t[1] - t[0])
    seg = Segmenter().fit(t2, still)
    assert boundary_f1(seg.boundaries_, truth + lead)[0] >= 0.95
    assert seg.boundaries_.min() > lead + 3 and seg.boundaries_.max() < len(X) + lead - 3
    assert len(seg.segment_models_) == len(seg.boundaries_) + 1
    # A first and a last piece that do move stay segments of their own.
    moving = Segmenter().fit(t, X)
    assert abs(moving.boundaries_[0] - truth[0]) <= 2 and abs(moving.boundaries_[-1] - truth[-1]) <= 2
    assert boundary_f1(moving.boundaries_, truth)[0] >= 0.95
