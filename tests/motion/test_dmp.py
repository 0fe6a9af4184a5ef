import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import solve_ivp

from motion.datasets import lasa_demos, lasa_names
from motion.dmp import DMP, DMPStepper, least_deformation_weight, shape_transform, upright_transform
from motion.metrics import goal_offset_deviation
from motion.phase import phase


def min_jerk(t):
    r = np.clip(t / t[-1], 0, 1)
    return 10 * r**3 - 15 * r**4 + 6 * r**5


def demo(n=26, T=1.0):
    """2-D rest-to-rest demo: a reach (0 -> 1) and a hump whose start equals its goal."""
    t = np.linspace(0, T, n)
    r = min_jerk(t)
    return t, np.stack([r, 0.3 * np.sin(np.pi * r) ** 2], axis=1)


def sample(tt, xx, t):
    return np.stack([np.interp(t, tt, xx[:, j]) for j in range(xx.shape[1])], axis=1)


def test_reproduces_demo_at_25hz():
    t, X = demo()
    dmp = DMP().fit(t, X)
    tt, xx, _ = dmp.rollout(0.001)
    assert np.sqrt(np.mean((sample(tt, xx, t) - X) ** 2)) < 2e-3


def test_ridge_is_more_accurate_than_lwr():
    t, X = demo()
    errs = {}
    for method in ("ridge", "lwr"):
        tt, xx, _ = DMP(fit_method=method).fit(t, X).rollout(0.001)
        errs[method] = np.sqrt(np.mean((sample(tt, xx, t) - X) ** 2))
    assert errs["ridge"] < errs["lwr"]


@pytest.mark.parametrize("method", ["ridge", "lwr"])
def test_reaches_new_start_and_goal(method):
    t, X = demo()
    dmp = DMP(fit_method=method).fit(t, X)
    x0, g = np.array([0.2, -0.1]), np.array([1.4, 0.5])
    tt, xx, xd = dmp.rollout(0.002, x0=x0, goal=g, duration=2.0)
    assert np.allclose(xx[0], x0)
    assert np.abs(xx[-1] - g).max() < 2e-3
    assert np.abs(xd[-1]).max() < 2e-2


def test_goal_near_start_does_not_overshoot():
    t = np.linspace(0, 1, 26)
    dmp = DMP().fit(t, min_jerk(t))
    g = 0.1
    _, xx, _ = dmp.rollout(0.001, goal=[g], duration=2.0)
    assert xx.min() > -0.02 * g and xx.max() < 1.02 * g


def test_goal_on_the_other_side_is_not_a_distorted_mirror():
    t = np.linspace(0, 1, 26)
    dmp = DMP().fit(t, min_jerk(t))
    _, nominal, _ = dmp.rollout(0.001)
    tt, xx, _ = dmp.rollout(0.001, goal=[-1.0])
    # The motion to -1 is the reproduction reflected: same timing, no excursion past either end.
    assert np.abs(xx + nominal).max() < 1e-9
    assert np.all(np.diff(xx[:, 0]) <= 2e-5)
    assert np.abs(sample(tt, xx, t)[:, 0] + min_jerk(t)).max() < 5e-3


def test_paper_verbatim_scaling_is_available():
    t = np.linspace(0, 1, 26)
    dmp = DMP(goal_scaling="none").fit(t, min_jerk(t))
    _, xx, _ = dmp.rollout(0.001, goal=[0.1], duration=3.0)
    assert abs(xx[-1, 0] - 0.1) < 1e-3  # reaches the goal, whatever the path


def test_dimension_whose_start_equals_goal_stays_bounded():
    t, X = demo()
    dmp = DMP().fit(t, X)
    # pydmps swings such a dimension by hundreds of radians when its goal moves a little.
    for g2 in (1e-3, 0.05, -0.05):
        _, xx, _ = dmp.rollout(0.001, goal=[1.0, g2], duration=2.0)
        assert np.abs(xx[:, 1]).max() < 0.5
        assert abs(xx[-1, 1] - g2) < 2e-3


def test_no_drift_after_nominal_duration():
    t, X = demo()
    dmp = DMP().fit(t, X)
    tt, xx, _ = dmp.rollout(0.001, duration=5.0)
    after = tt >= 1.2
    err = np.linalg.norm(xx[after] - X[-1], axis=1)
    assert err.max() < 5e-3
    assert err[-1] < 1e-6


def reference_solution(dmp, T, x0=None, goal=None):
    x0 = dmp.start_ if x0 is None else x0
    g = dmp.goal_ if goal is None else goal
    K, D, tau = dmp.stiffness, dmp.damping_, dmp.tau_
    S = dmp.transform_for(x0, g)
    n = dmp.n_dims_

    def rhs(t, z):
        s = phase(np.array([t]), tau, dmp.alpha)
        f = dmp.forcing(s, S)[0]
        x, v = z[:n], z[n:]
        return np.concatenate([v / tau, (K * (g - x) - D * v - K * (g - x0) * s[0] + K * f) / tau])

    sol = solve_ivp(rhs, (0, T), np.concatenate([x0, np.zeros(n)]), rtol=1e-12, atol=1e-13, method="DOP853")
    return sol.y[:n, -1]


def test_rollout_is_higher_than_second_order():
    t, X = demo()
    dmp = DMP().fit(t, X)
    ref = reference_solution(dmp, 0.6)
    errs = [np.abs(dmp.rollout(dt, duration=0.6)[1][-1] - ref).max() for dt in (0.04, 0.02)]
    assert errs[0] / errs[1] > 6.0  # order >= 2.6: the input is not sampled a step late
    assert errs[1] < 1e-4


def test_stepper_rk4_is_fourth_order_and_matches_rollout():
    t, X = demo()
    dmp = DMP().fit(t, X)
    ref = reference_solution(dmp, 0.6)
    errs = []
    for dt in (0.04, 0.02):
        st_ = dmp.stepper()
        for _ in range(int(round(0.6 / dt))):
            st_.step(dt)
        errs.append(np.abs(st_.x - ref).max())
    assert errs[0] / errs[1] > 12.0
    _, xx, _ = dmp.rollout(0.001)
    st_ = dmp.stepper()
    for _ in range(1000):
        st_.step(0.001)
    assert np.abs(st_.x - xx[-1]).max() < 1e-8


def test_temporal_scaling_keeps_the_path():
    t, X = demo()
    dmp = DMP().fit(t, X)
    _, x1, v1 = dmp.rollout(0.001, tau=1.0)
    _, x2, v2 = dmp.rollout(0.001, tau=2.0)
    assert np.abs(x2[::2] - x1).max() < 1e-6
    assert np.abs(2 * v2[::2] - v1).max() < 1e-4


def test_goal_change_mid_motion_keeps_acceleration_continuous():
    t, X = demo()
    dmp = DMP().fit(t, X)
    dt = 0.001
    runs = {}
    for moved in (False, True):
        st_ = dmp.stepper()
        acc = [st_.xdd]
        for k in range(2000):
            st_.step(dt, goal=[1.3, 0.2] if (moved and k >= 400) else None)
            acc.append(st_.xdd)
        runs[moved] = (np.array(acc), st_.x)
    jump_plain = np.abs(np.diff(runs[False][0], axis=0)).max()
    jump_moved = np.abs(np.diff(runs[True][0], axis=0)).max()
    unfiltered_jump = dmp.stiffness * 0.3 / dmp.tau_**2  # what an instant goal switch would cause
    assert jump_moved < jump_plain + 0.02 * unfiltered_jump
    assert np.abs(runs[True][1] - [1.3, 0.2]).max() < 5e-3


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(-2, 2), min_size=4, max_size=4))
def test_any_start_and_goal_is_reached(vals):
    t, X = demo()
    dmp = DMP().fit(t, X)
    x0, g = np.array(vals[:2]), np.array(vals[2:])
    _, xx, _ = dmp.rollout(0.004, x0=x0, goal=g, duration=4.0)
    assert np.all(np.isfinite(xx))
    assert np.abs(xx[-1] - g).max() < 1e-3 * max(1.0, np.abs(g - x0).max())


def test_any_sampling_rate():
    t = np.sort(np.random.default_rng(0).uniform(0, 1, 80))
    t = np.concatenate([[0.0], t, [1.0]])
    dmp = DMP().fit(t, min_jerk(t))
    tt, xx, _ = dmp.rollout(0.001)
    assert np.abs(sample(tt, xx, t)[:, 0] - min_jerk(t)).max() < 0.01


@pytest.mark.parametrize(
    "t, X, match",
    [
        (np.linspace(0, 1, 3), np.zeros((3, 2)), "at least 4"),
        (np.linspace(0, 1, 10), np.full((10, 2), np.nan), "NaN"),
        (np.linspace(1, 0, 10), np.zeros((10, 2)), "increasing"),
        (np.linspace(0, 1, 10), np.zeros((9, 2)), "shape"),
    ],
)
def test_bad_demo_is_a_clear_error(t, X, match):
    with pytest.raises(ValueError, match=match):
        DMP().fit(t, X)


def test_bad_arguments_are_clear_errors():
    t, X = demo()
    with pytest.raises(RuntimeError, match="not fitted"):
        DMP().rollout(0.01)
    with pytest.raises(ValueError, match="fit_method"):
        DMP(fit_method="magic").fit(t, X)
    dmp = DMP().fit(t, X)
    with pytest.raises(ValueError, match="2 entries"):
        dmp.rollout(0.01, goal=[1.0])
    with pytest.raises(ValueError, match="finite"):
        dmp.rollout(0.01, goal=[np.nan, 0.0])


@pytest.mark.parametrize("n_basis, alpha", [(10, 4.0), (60, 4.0), (125, 8.0), (400, 1.0)])
def test_banded_forcing_equals_full_basis(n_basis, alpha):
    from motion.phase import basis_centers_widths, forcing_features, forcing_values

    c, w = basis_centers_widths(n_basis, alpha)
    W = np.random.default_rng(0).normal(size=(3, n_basis))
    s = np.exp(-alpha * np.linspace(0, 3, 3001))
    full = forcing_features(s, c, w) @ W.T
    assert np.abs(forcing_values(s, c, w, W, alpha) - full).max() <= 1e-11 * np.abs(full).max()


def test_the_stepper_caches_change_nothing_when_the_goal_moves():
    from motion.integrate import rk4_step

    t, X = demo()
    dmp = DMP().fit(t, X)
    st = dmp.stepper()
    state = st._state.copy()
    for k in range(60):
        if k == 20:
            st.goal_target = dmp.goal_ + 0.2  # set between steps, as the agent does
        x = st.step(0.01)[0]
        # The reference recomputes every stage (no reused derivative, no reused transform).
        ref = DMPStepper(dmp, dmp.start_, dmp.goal_, dmp.tau_)
        ref.goal_target = st.goal_target

        def fresh(z):
            ref._S_for = None
            return ref._deriv(z)

        state = rk4_step(fresh, state, 0.01)
        assert np.array_equal(x, state[:dmp.n_dims_])
    unmoved = dmp.stepper()
    for _ in range(60):
        y = unmoved.step(0.01)[0]
    assert np.all(x > y)  # the moved goal did pull


def test_a_very_short_skill_steps_stably_and_reaches_its_goal(monkeypatch):
    # A skill learned from one-sample segments runs its primitive's DMP with tau = 0.04 s; the
    # agent steps it at 20 ms. One RK4 step per call is then outside RK4's stability interval
    # (h * sqrt(K) / tau = 6.1) and the arm was thrown about; the stepper splits such a step.
    import motion.dmp as dmp_module

    t, X = demo()
    dmp = DMP().fit(t, X)

    def run():
        st = DMPStepper(dmp, dmp.start_, dmp.goal_, 0.04)
        return np.array([st.step(0.02)[0] for _ in range(25)])

    xs = run()
    assert np.all(np.isfinite(xs)) and np.abs(xs).max() < 2.0
    assert np.abs(xs[-1] - dmp.goal_).max() < 1e-3
    monkeypatch.setattr(dmp_module, "RK4_STEP_LIMIT", np.inf)  # one RK4 step per call, as before
    assert np.abs(run()).max() > 1e3


def lasa_dmps(step=8):
    """Every LASA demonstration (30 shapes x 7), decimated to 125 samples, with its fitted DMP."""
    for name in lasa_names():
        for t, X in lasa_demos(name):
            t, X = t[::step], X[::step]
            yield name, t, X, DMP().fit(t, X)


def deviation(dmp, t, X, change):
    tt, xx, _ = dmp.rollout(t[-1] / (len(t) - 1), goal=X[-1] + change)
    return goal_offset_deviation(t, X, change, tt, xx)


def test_a_moved_goal_keeps_curved_shapes_where_they_were_shown():
    # Issue floor: goal moved by 20 % of the range, every demonstration within 10 % of the range
    # of the demonstration with the goal offset blended in. The similarity transform alone swings
    # shapes whose start-goal line is short against their extent (Leaf_1, BendedLine) by over half.
    worst, worst_similar = 0.0, 0.0
    directions = [np.array([np.cos(a), np.sin(a)]) for a in np.arange(4) * np.pi / 2 + np.pi / 4]
    for name, t, X, dmp in lasa_dmps():
        extent = np.max(X.max(axis=0) - X.min(axis=0))
        for u in directions:
            worst = max(worst, deviation(dmp, t, X, 0.2 * extent * u))
        if name in ("Leaf_1", "BendedLine"):
            similar = DMP(goal_scaling="similarity").fit(t, X)
            worst_similar = max(worst_similar, deviation(similar, t, X, 0.2 * extent * directions[0]))
    assert worst <= 0.10
    assert worst_similar > 0.25


def test_blend_scales_a_reach_and_keeps_a_loop():
    t = np.linspace(0, 1, 51)
    reach = DMP().fit(t, np.stack([min_jerk(t), 0.1 * np.sin(np.pi * min_jerk(t))], axis=1))
    r = min_jerk(t)
    loop = DMP().fit(t, np.stack([np.sin(2 * np.pi * r) + 0.1 * r, 1 - np.cos(2 * np.pi * r)], axis=1))
    for dmp, goal, expected in ((reach, [0.2, 0.5], 1.0), (loop, [0.1, 0.2], 0.0)):
        S = shape_transform(dmp.start_, dmp.goal_, dmp.start_, np.array(goal), dmp.extent_)
        lam = least_deformation_weight(*dmp.profile(), S, np.array(goal) - dmp.goal_)
        assert abs(lam - expected) < 0.15, (lam, expected)
    # The map follows the goal continuously (the stepper re-maps a moving goal every step).
    maps = [loop.transform_for(loop.start_, np.array([0.1 + e, 0.2])) for e in (0.0, 1e-6)]
    assert np.abs(maps[0] - maps[1]).max() < 1e-4


def test_the_blend_profile_follows_the_weights_of_a_copy():
    # The agent's spring is a copy with its forcing zeroed: it must not reuse the original's path.
    import copy

    t = np.linspace(0, 1, 51)
    dmp = DMP().fit(t, np.stack([np.sin(2 * np.pi * min_jerk(t)), 1 - np.cos(2 * np.pi * min_jerk(t))], axis=1))
    before = dmp.profile()[0].copy()
    spring = copy.copy(dmp)
    spring.weights_ = np.zeros_like(dmp.weights_)
    assert np.abs(spring.profile()[0] - before).max() > 0.1  # its own (forcing-free) reproduction
    assert np.array_equal(dmp.profile()[0], before)


def across_then_down(n=69, T=1.36):
    """A carry as the tea demos show it (metres, z up): across to beside the cup, then down."""
    t = np.linspace(0, T, n)
    across, down = min_jerk(np.clip(2 * t, 0, T)), min_jerk(np.clip(2 * t - T, 0, T))
    start, goal = np.array([0.415, 0.203, 0.249]), np.array([0.490, 0.101, 0.186])
    X = start + np.stack([across * (goal - start)[0], across * (goal - start)[1], down * (goal - start)[2]], axis=1)
    return t, X


def test_upright_sets_a_restarted_carry_down_from_above_where_the_similarity_swings_it_aside():
    # The carry restarted after a yield, from higher up and at a quarter turn to the demonstrated
    # line (the development trace of the cup moved during the kettle's carry): with the similarity
    # the demonstrated descent is tilted into a sideways swing past the goal, towards the cup.
    t, X = across_then_down()
    start, goal = np.array([0.488, 0.240, 0.346]), np.array([0.560, 0.180, 0.186])
    line = (goal - start)[:2] / np.linalg.norm((goal - start)[:2])

    def past_the_goal(scaling):
        _, x, _ = DMP(goal_scaling=scaling).fit(t, X).rollout(0.004, x0=start, goal=goal, duration=2.0)
        beyond = (x[:, :2] - goal[:2]) @ line  # along the line from the start, past the goal
        low = x[:, 2] < goal[2] + 0.5 * (start[2] - goal[2])
        return float(beyond.max()), float(np.linalg.norm(x[low, :2] - goal[:2], axis=1).max())

    overshoot, wide_low = past_the_goal("upright")
    assert overshoot < 0.003 and wide_low < 0.01  # over the goal before it comes down
    overshoot, wide_low = past_the_goal("similarity")
    assert overshoot > 0.02 and wide_low > 0.02


def test_upright_turns_about_the_vertical_and_scales_the_heights_apart():
    s0, g0 = np.array([0.0, 0.0, 0.3]), np.array([0.2, 0.0, 0.1])
    # The demonstrated displacement: the identity.
    assert np.allclose(upright_transform(s0, g0, s0 + 1.0, g0 + 1.0, 0.3, 0.2), np.eye(3))
    # A quarter turn, twice as far across, half the drop.
    S = upright_transform(s0, g0, s0, np.array([0.0, 0.4, 0.2]), 0.3, 0.2)
    assert np.allclose(S, [[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 0.5]])
    # A rise and fall (the vertical range four times the net drop) keeps its vertical as shown;
    # a straight lift keeps its horizontal as shown (no direction to turn).
    assert upright_transform(s0, g0, s0, np.array([0.2, 0.0, 0.0]), 0.3, 0.8)[2, 2] == 1.0
    lift = upright_transform(s0, s0 + [0, 0, 0.1], s0, s0 + [0.05, 0, 0.2], 0.1, 0.1)
    assert np.allclose(lift, np.diag([1.0, 1.0, 2.0]))


def test_upright_is_for_paths_in_three_dimensions():
    t = np.linspace(0, 1, 21)
    with pytest.raises(ValueError, match="x y z"):
        DMP(goal_scaling="upright").fit(t, np.stack([t, t**2], axis=1))
