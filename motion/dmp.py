"""Discrete dynamic movement primitive in the formulation of Hoffmann et al. (2009).

    tau v' = K (g - x) - D v - K (g - x0) s + K f(s)
    tau x' = v
    tau s' = -alpha s
    f(s)   = sum_i w_i psi_i(s) s / sum_i psi_i(s),   psi_i(s) = exp(-h_i (s - c_i)^2)

This is the paper's eq. (5)-(7). The forcing term is *not* multiplied by (g - x0) per dimension, so
a dimension whose start equals its goal cannot blow up. To reach a new goal without mirrored or
overshooting paths the learned forcing term is mapped by the similarity transform that takes the
demonstrated displacement onto the new one (see :func:`shape_transform`), or by its blend with the
identity that deforms the demonstration least (see :func:`least_deformation_weight`, docs/design.md).
"""
from __future__ import annotations

from typing import Any

import numpy as np

from motion.integrate import input_times, linear_rollout, rk4_step
from motion.validation import check_trajectory
from motion.regression import interp_columns, ridge_solve, smoothed_derivatives
from motion.phase import (BAND, basis_centers_widths, forcing_features, forcing_values, gated_features,
                          gaussian_activations, phase)

FIT_METHODS = ("trajectory", "ridge", "lwr")
GOAL_SCALINGS = ("blend", "similarity", "upright", "none")
PROFILE_SAMPLES = 200  # samples of the reproduction the blend weight is computed on
# The largest |h lambda| a stepper's RK4 step may take: inside RK4's stability interval on the real
# axis (2.785) and on the imaginary one (2.828), with a margin. A longer step is split.
RK4_STEP_LIMIT = 2.5


def shape_transform(demo_start: np.ndarray, demo_goal: np.ndarray, start: np.ndarray, goal: np.ndarray,
                    demo_extent: float) -> np.ndarray:
    """Matrix that maps the learned forcing term onto a motion from ``start`` to ``goal``.

    The similarity transform ``S = (|d_new| / |d_demo|) R`` with ``R`` the minimal rotation taking
    the demonstrated displacement ``d_demo = demo_goal - demo_start`` onto ``d_new = goal - start``
    (a reflection when they are opposite). When the demonstration's displacement is under 1 % of its
    spatial extent it carries no direction (a closed loop, a pure wiggle) and ``S = I``.

    Parameters
    ----------
    demo_start, demo_goal, start, goal : arrays, shape (n_dims,)
    demo_extent : float
        Diagonal of the demonstration's bounding box.

    Returns
    -------
    S : array, shape (n_dims, n_dims)
    """
    n = demo_start.shape[0]
    d_demo = demo_goal - demo_start
    d_new = goal - start
    norm_demo = float(np.linalg.norm(d_demo))
    if norm_demo <= 0.01 * demo_extent or norm_demo == 0.0:
        return np.eye(n)
    norm_new = float(np.linalg.norm(d_new))
    if norm_new == 0.0:
        return np.zeros((n, n))
    a, b = d_demo / norm_demo, d_new / norm_new
    c = float(a @ b)
    if c < -1.0 + 1e-9:
        rot = np.eye(n) - 2.0 * np.outer(a, a)  # opposite: reflect along the displacement only
    else:
        W = np.outer(b, a) - np.outer(a, b)
        rot = np.eye(n) + W + (W @ W) / (1.0 + c)
    return (norm_new / norm_demo) * rot


def upright_transform(demo_start: np.ndarray, demo_goal: np.ndarray, start: np.ndarray, goal: np.ndarray,
                      demo_extent: float, demo_rise: float) -> np.ndarray:
    """Matrix that maps the learned forcing term of a path in x y z (z up) onto a motion from
    ``start`` to ``goal``, keeping the vertical upright.

    The horizontal part is the similarity of the horizontal displacements (the turn about the
    vertical and the ratio of their lengths); the vertical part is scaled by the ratio of the
    vertical displacements, as the original DMP scales each dimension by its own ``g - x0``
    (Ijspeert et al. 2013). Gravity breaks the rotational symmetry :func:`shape_transform`
    assumes: it tilts a demonstrated "across, then down onto the goal" into "down, then across",
    so a carried kettle restarted from above swings sideways into the cup beside its goal.
    A part whose demonstrated displacement carries no direction stays as shown: the horizontal
    when under 1 % of the extent, the vertical when under 1 % of it or under half the path's
    vertical range (a rise and fall whose net height change is not its shape).

    Parameters
    ----------
    demo_start, demo_goal, start, goal : arrays, shape (3,)
    demo_extent : float
        Diagonal of the demonstration's bounding box.
    demo_rise : float
        The demonstration's vertical range (highest minus lowest z).

    Returns
    -------
    S : array, shape (3, 3)
    """
    d_demo, d_new = demo_goal - demo_start, goal - start
    S = np.eye(3)
    across = float(np.linalg.norm(d_demo[:2]))
    if across > 0.01 * demo_extent:
        across_new = float(np.linalg.norm(d_new[:2]))
        if across_new == 0.0:
            S[:2, :2] = 0.0
        else:
            a, b = d_demo[:2] / across, d_new[:2] / across_new
            cos, sin = float(a @ b), float(a[0] * b[1] - a[1] * b[0])
            S[:2, :2] = (across_new / across) * np.array([[cos, -sin], [sin, cos]])
    drop = float(d_demo[2])
    if abs(drop) > 0.01 * demo_extent and abs(drop) >= 0.5 * demo_rise:
        S[2, 2] = float(d_new[2]) / drop
    return S


def min_jerk_blend(u: np.ndarray) -> np.ndarray:
    """The minimum-jerk ramp 10 u^3 - 15 u^4 + 6 u^5 from 0 to 1 on u in [0, 1]."""
    u = np.clip(u, 0.0, 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u**2)


def least_deformation_weight(path: np.ndarray, goal_response: np.ndarray, ramp: np.ndarray,
                             S: np.ndarray, change: np.ndarray) -> float:
    """Weight lambda in [0, 1] of the forcing map ``(1 - lambda) I + lambda S`` that keeps a moved
    motion closest to the demonstration with the offsets blended in.

    The DMP is linear in its forcing term and equivariant under affine maps of its state, so both
    candidate motions are known without a rollout: with the identity (the paper's equation) the
    spring adds ``r(t) (d_new - d_demo)`` to the reproduction, ``r`` its response to a unit goal
    shift; with ``S`` the motion is the reproduction mapped by ``x0' + S (x - x0)``. The reference is
    the reproduction plus the start and goal offsets blended in by the minimum-jerk ramp ``b(t)``:
    the demonstrated shape kept where it was shown, moved as smoothly as the goal asks. Deviations
    from it are ``e_I = (r - b) delta`` and ``e_S = (S - I)(x - x0) - b delta`` (delta the change of
    displacement), and the motion with weight lambda deviates by ``(1 - lambda) e_I + lambda e_S``:
    the least-squares lambda is closed form.

    Parameters
    ----------
    path : array, shape (n_samples, n_dims)
        The reproduction minus its start, on [0, tau].
    goal_response, ramp : arrays, shape (n_samples,)
        ``r(t)`` and ``b(t)`` on the same samples.
    S : array, shape (n_dims, n_dims)
        The similarity map (:func:`shape_transform`).
    change : array, shape (n_dims,)
        ``delta = (goal - start) - (demo_goal - demo_start)``.

    Returns
    -------
    float
    """
    e_identity = (goal_response - ramp)[:, None] * change
    e_similar = path @ (S - np.eye(len(change))).T - ramp[:, None] * change
    diff = e_similar - e_identity
    den = float(np.sum(diff * diff))
    if den <= 1e-300:
        return 1.0  # the two motions coincide (no change of displacement)
    return float(np.clip(-np.sum(e_identity * diff) / den, 0.0, 1.0))


class DMP:
    """A discrete DMP for any number of dimensions.

    Parameters
    ----------
    n_basis : int or None
        Gaussian basis functions per dimension. ``None`` chooses 20 per second of demonstration
        (GCV-chosen ridge keeps the surplus from fitting noise), at least 5, at most half the samples.
    stiffness : float
        K. The default 150 with critical damping is the common choice (alpha_z = 25, beta_z = 6.25).
    damping : float or None
        D; ``None`` gives critical damping ``2 sqrt(K)``.
    alpha : float
        Decay of the canonical system; the phase is ``exp(-alpha)`` (1.8 %) at the nominal end.
    fit_method : {"trajectory", "ridge", "lwr"}
        ``"lwr"`` is the paper's locally weighted regression of forcing-term targets; ``"ridge"``
        solves the same targets by ridge least squares over all basis functions at once;
        ``"trajectory"`` (default, the most accurate: benchmarks/dmp.py) fits the weights by ridge
        least squares on the reproduced *positions*, needing no numerical derivatives.
    regularization : float or None
        Ridge penalty relative to the mean squared singular value of the design matrix; ``None``
        chooses it by generalised cross-validation.
    goal_scaling : {"blend", "similarity", "upright", "none"}
        How the forcing term adapts to a new start or goal. ``"similarity"`` maps it by the
        similarity transform of the displacement (:func:`shape_transform`); ``"upright"``, for a
        path in x y z with z up, turns it about the vertical only and scales the horizontal and
        the vertical apart (:func:`upright_transform`); ``"none"`` is the
        paper verbatim (the spring alone moves the shape); ``"blend"`` (default) mixes the two by
        the weight that keeps the motion closest to the demonstration with the offsets blended in
        (:func:`least_deformation_weight`): a reach is scaled and turned towards its new goal, a
        curved shape whose goal moves a little stays where it was demonstrated.
    alpha_goal : float or None
        Rate of the goal filter used while stepping, ``tau g' = alpha_goal (g_target - g)``;
        ``None`` uses ``alpha``. It keeps the commanded acceleration continuous when the goal moves.

    Attributes
    ----------
    weights_ : array, shape (n_dims, n_basis)
    centers_, widths_ : arrays, shape (n_basis,)
    start_, goal_ : arrays, shape (n_dims,)
        Start and goal of the demonstration.
    tau_ : float
        Duration of the demonstration, seconds.
    extent_ : float
        Diagonal of the demonstration's bounding box.
    damping_ : float
    n_dims_, n_basis_ : int
    """

    def __init__(self, n_basis: int | None = None, stiffness: float = 150.0, damping: float | None = None,
                 alpha: float = 4.0, fit_method: str = "trajectory", regularization: float | None = None,
                 goal_scaling: str = "blend", alpha_goal: float | None = None):
        self.n_basis = n_basis
        self.stiffness = stiffness
        self.damping = damping
        self.alpha = alpha
        self.fit_method = fit_method
        self.regularization = regularization
        self.goal_scaling = goal_scaling
        self.alpha_goal = alpha_goal

    def get_params(self) -> dict:
        """The constructor's parameters (scikit-learn style), e.g. to build an unfitted copy."""
        return {k: getattr(self, k) for k in ("n_basis", "stiffness", "damping", "alpha", "fit_method",
                                              "regularization", "goal_scaling", "alpha_goal")}

    # ------------------------------------------------------------------ learning
    def fit(self, t: np.ndarray, X: np.ndarray) -> "DMP":
        """Learn the weights from one demonstration.

        Parameters
        ----------
        t : array, shape (n_samples,)
            Strictly increasing sample times, any rate.
        X : array, shape (n_samples, n_dims) or (n_samples,)

        Returns
        -------
        self
        """
        t, X = check_trajectory(t, X, 4, "a demonstration")
        self._check_params()
        if self.goal_scaling == "upright" and X.shape[1] != 3:
            raise ValueError(f"goal_scaling='upright' is for paths in x y z, got {X.shape[1]} dimensions")
        tau = float(t[-1] - t[0])
        K, D = float(self.stiffness), self._damping()
        n_basis = self.n_basis or int(np.clip(np.ceil(20.0 * tau), 5, max(5, len(t) // 2)))
        centers, widths = basis_centers_widths(n_basis, self.alpha)
        x0, g = X[0].copy(), X[-1].copy()
        if self.fit_method == "trajectory":
            weights = self._fit_trajectory(t, X, centers, widths, tau, K, D)
        else:
            weights = self._fit_forcing(t, X, centers, widths, tau, K, D)
        self.weights_ = weights
        self.centers_, self.widths_ = centers, widths
        self.start_, self.goal_ = x0, g
        self.tau_ = tau
        self.extent_ = float(np.linalg.norm(X.max(axis=0) - X.min(axis=0)))
        self.damping_ = D
        self.n_dims_, self.n_basis_ = X.shape[1], n_basis
        return self

    # ------------------------------------------------------------------ reproduction
    def forcing(self, s: np.ndarray, S: np.ndarray | None = None) -> np.ndarray:
        """Forcing term at phases ``s``, shape (n_samples, n_dims), optionally mapped by ``S``."""
        f = forcing_values(s, self.centers_, self.widths_, self.weights_, self.alpha)
        return f if S is None else f @ S.T

    def transform_for(self, start: np.ndarray, goal: np.ndarray) -> np.ndarray | None:
        """The forcing-term map for a motion from ``start`` to ``goal`` (``None`` means identity)."""
        if self.goal_scaling == "none":
            return None
        if self.goal_scaling == "upright":
            if not np.any(self.weights_) or np.array_equal(goal - start, self.goal_ - self.start_):
                return None  # no forcing to map (a spring), or the demonstrated displacement
            path = self.profile()[0]  # (its reproduction maps by the identity: no recursion)
            return upright_transform(self.start_, self.goal_, start, goal, self.extent_,
                                     float(path[:, 2].max() - path[:, 2].min()))
        S = shape_transform(self.start_, self.goal_, start, goal, self.extent_)
        if self.goal_scaling == "similarity":
            return S
        change = (goal - start) - (self.goal_ - self.start_)
        if not np.any(change):
            return S  # the demonstrated displacement: S is the identity
        lam = least_deformation_weight(*self.profile(), S, change)
        return lam * S + (1.0 - lam) * np.eye(self.n_dims_)

    def profile(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """What :func:`least_deformation_weight` needs, on ``PROFILE_SAMPLES`` samples of [0, tau]:
        the reproduction minus its start, shape (n, n_dims), the response to a unit goal shift and
        the minimum-jerk ramp, shape (n,). Computed once per set of weights (two rollouts): a refit
        or a copy given other weights (the agent's spring) computes its own."""
        self._check_fitted()
        cached = getattr(self, "_profile", None)
        if cached is None or cached[0] is not self.weights_:
            n_steps = PROFILE_SAMPLES - 1
            dt = self.tau_ / n_steps
            _, x, _ = self.rollout(dt)
            s = phase(input_times(n_steps, dt), self.tau_, self.alpha)
            K = float(self.stiffness)
            r, _ = linear_rollout(K * (1.0 - s)[:, None], np.zeros(1), np.zeros(1), K, self.damping_, self.tau_, dt)
            cached = self._profile = (self.weights_, (x - self.start_, r[:, 0],
                                                      min_jerk_blend(np.linspace(0.0, 1.0, PROFILE_SAMPLES))))
        return cached[1]

    def _fit_forcing(self, t, X, centers, widths, tau, K, D) -> np.ndarray:
        """Weights from forcing-term targets (paper eq. 8-9): LWR per basis, or ridge over all."""
        xd, xdd = smoothed_derivatives(t, X)
        x0, g = X[0], X[-1]
        s = phase(t - t[0], tau, self.alpha)
        # Invert the transformation system: the forcing that makes the demo one of its solutions.
        f_target = (tau**2 * xdd + D * tau * xd) / K - (g - X) + (g - x0) * s[:, None]
        if self.fit_method == "lwr":
            psi = gaussian_activations(s, centers, widths)
            num = (psi * s[:, None]).T @ f_target
            den = (psi * s[:, None] ** 2).sum(axis=0)
            return (num / den[:, None]).T
        return ridge_solve(forcing_features(s, centers, widths), f_target, self.regularization)

    def _fit_trajectory(self, t, X, centers, widths, tau, K, D) -> np.ndarray:
        """Weights that make the *rollout* closest to the demonstrated positions.

        The rollout is affine in the weights, x(t) = x_free(t) + R(t) w, with R the response of the
        transformation system to each basis function alone; ridge least squares on positions needs
        no numerical derivatives, which is why it is both the most accurate on clean data and robust
        to sensor noise.
        """
        n = len(t)
        rel = t - t[0]
        # A DMP ends at rest at its goal; fitting half a duration of that rest after the demo makes
        # the reproduction settle there instead of drifting on the forcing term's tail.
        spacing = tau / (n - 1)
        tail = tau + spacing * np.arange(1, int(np.ceil(0.5 * (n - 1))) + 1)
        fit_t = np.concatenate([rel, tail])
        target = np.vstack([X, np.repeat(X[-1:], len(tail), axis=0)])
        substeps = max(1, int(np.ceil(1000.0 / (n - 1))))
        n_steps = (len(fit_t) - 1) * substeps
        dt = fit_t[-1] / n_steps
        grid = np.arange(n_steps + 1) * dt
        s = phase(input_times(n_steps, dt), tau, self.alpha)
        nb = len(centers)
        responses, _ = linear_rollout(K * forcing_features(s, centers, widths), np.zeros(nb), np.zeros(nb), K, D, tau, dt)
        x0, g = X[0], X[-1]
        free, _ = linear_rollout(K * g - K * (g - x0) * s[:, None], x0, np.zeros_like(x0), K, D, tau, dt)
        R = interp_columns(fit_t, grid, responses)
        return ridge_solve(R, target - interp_columns(fit_t, grid, free), self.regularization)

    def _input(self, s: np.ndarray, start: np.ndarray, goal: np.ndarray, S: np.ndarray | None) -> np.ndarray:
        K = float(self.stiffness)
        return K * goal - K * (goal - start) * s[:, None] + K * self.forcing(s, S)

    def rollout(self, dt: float, tau: float | None = None, x0: np.ndarray | None = None,
                goal: np.ndarray | None = None, duration: float | None = None,
                xd0: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Open-loop reproduction.

        Parameters
        ----------
        dt : float
            Step, seconds.
        tau : float, optional
            Temporal scaling; the demonstration's duration by default. ``2 * tau_`` is half speed.
        x0, goal : arrays, shape (n_dims,), optional
            New start and goal; the demonstration's by default.
        duration : float, optional
            How long to run, seconds; ``tau`` by default.
        xd0 : array, shape (n_dims,), optional
            Initial velocity (rest by default).

        Returns
        -------
        t : array, shape (n_steps + 1,)
        x, xd : arrays, shape (n_steps + 1, n_dims)
            Positions and velocities.
        """
        self._check_fitted()
        tau = self.tau_ if tau is None else float(tau)
        if not (dt > 0 and tau > 0):
            raise ValueError(f"dt and tau must be positive, got dt={dt}, tau={tau}")
        x0 = self.start_ if x0 is None else self._vector(x0, "x0")
        goal = self.goal_ if goal is None else self._vector(goal, "goal")
        duration = tau if duration is None else float(duration)
        n_steps = max(1, int(round(duration / dt)))
        t = np.arange(n_steps + 1) * dt
        S = self.transform_for(x0, goal)
        u = self._input(phase(input_times(n_steps, dt), tau, self.alpha), x0, goal, S)
        v0 = np.zeros(self.n_dims_) if xd0 is None else tau * self._vector(xd0, "xd0")
        x, v = linear_rollout(u, x0, v0, float(self.stiffness), self.damping_, tau, dt)
        return t, x, v / tau

    def stepper(self, x0: np.ndarray | None = None, goal: np.ndarray | None = None,
                tau: float | None = None, xd0: np.ndarray | None = None) -> "DMPStepper":
        """A closed-loop executor starting at ``x0`` (see :class:`DMPStepper`)."""
        self._check_fitted()
        return DMPStepper(self, self.start_ if x0 is None else self._vector(x0, "x0"),
                          self.goal_ if goal is None else self._vector(goal, "goal"),
                          self.tau_ if tau is None else float(tau),
                          None if xd0 is None else self._vector(xd0, "xd0"))

    # ------------------------------------------------------------------ helpers
    def _damping(self) -> float:
        return 2.0 * np.sqrt(self.stiffness) if self.damping is None else float(self.damping)

    def _check_params(self) -> None:
        if self.fit_method not in FIT_METHODS:
            raise ValueError(f"fit_method must be one of {FIT_METHODS}, got {self.fit_method!r}")
        if self.goal_scaling not in GOAL_SCALINGS:
            raise ValueError(f"goal_scaling must be one of {GOAL_SCALINGS}, got {self.goal_scaling!r}")
        if not (self.stiffness > 0 and self.alpha > 0 and self._damping() > 0):
            raise ValueError("stiffness, damping and alpha must be positive")
        if self.n_basis is not None and self.n_basis < 2:
            raise ValueError(f"n_basis must be at least 2, got {self.n_basis}")

    def _check_fitted(self) -> None:
        if not hasattr(self, "weights_"):
            raise RuntimeError("this DMP is not fitted yet: call fit(t, X) or load it from a file")

    def _vector(self, value: Any, name: str) -> np.ndarray:
        arr = np.asarray(value, dtype=float).reshape(-1)
        if arr.shape != (self.n_dims_,):
            raise ValueError(f"{name} must have {self.n_dims_} entries, got shape {np.shape(value)}")
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} must be finite, got {arr}")
        return arr

    def __repr__(self) -> str:
        fitted = f", n_dims={self.n_dims_}, tau={self.tau_:.3g}" if hasattr(self, "weights_") else ""
        return f"DMP(n_basis={self.n_basis}, fit_method={self.fit_method!r}{fitted})"


def stiffest_rate(stiffness: float, damping: float, alpha_goal: float, alpha: float) -> float:
    """The largest decay or oscillation rate of a DMP's linear part, times tau (1/s at tau = 1).

    The transformation system ``tau (x', v') = ((0, 1), (-K, -D)) (x, v)`` has eigenvalues
    ``(-D +- sqrt(D^2 - 4K)) / 2``; the goal filter and the phase decay at ``alpha_goal`` and
    ``alpha``. An explicit step of ``h`` is stable when ``h * rate / tau`` stays inside the method's
    stability region.
    """
    disc = damping * damping - 4.0 * stiffness
    spring = (damping + np.sqrt(disc)) / 2.0 if disc >= 0.0 else float(np.sqrt(stiffness))
    return float(max(spring, alpha_goal, alpha))


class DMPStepper:
    """Closed-loop execution of a fitted DMP, one step at a time.

    The goal may change between steps (a cup that moves). The DMP then follows a filtered goal
    ``tau g' = alpha_goal (g_target - g)``, so the commanded acceleration stays continuous instead of
    jumping by ``K dg / tau^2``. Integration is RK4 over (x, v, g, s) with the forcing term evaluated
    at every stage's own phase, so it is fourth-order accurate.

    Attributes
    ----------
    t : float
        Time since the start, seconds.
    x, xd, xdd : arrays, shape (n_dims,)
        Position, velocity and acceleration after the last step.
    s : float
        Phase.
    goal : array, shape (n_dims,)
        The filtered goal the DMP is heading for now; ``goal_target`` is where it settles.
    """

    def __init__(self, dmp: DMP, x0: np.ndarray, goal: np.ndarray, tau: float, xd0: np.ndarray | None = None):
        self.dmp = dmp
        self.start = x0.copy()
        self.tau = tau
        self._n, self._K = dmp.n_dims_, float(dmp.stiffness)
        self._alpha_g = dmp.alpha if dmp.alpha_goal is None else dmp.alpha_goal
        self._rate = stiffest_rate(self._K, dmp.damping_, self._alpha_g, dmp.alpha) / tau
        self._small_basis = len(dmp.centers_) <= 4 * BAND + 1  # forcing_values' full-matrix case
        self._centers, self._widths = dmp.centers_[None, :], dmp.widths_[None, :]
        self._weights_t = dmp.weights_.T
        self._S_for: tuple[bytes, np.ndarray | None] | None = None  # (filtered goal, its transform)
        self.goal_target = goal.copy()
        n = dmp.n_dims_
        v0 = np.zeros(n) if xd0 is None else tau * xd0
        self._state = np.concatenate([x0, v0, goal, [1.0]])
        self.t = 0.0
        self._k1 = self._deriv(self._state)
        self.xdd = self._k1[n:2 * n] / tau

    @property
    def goal_target(self) -> np.ndarray:
        """Where the DMP settles; setting it moves the goal (through the filter)."""
        return self._goal_target

    @goal_target.setter
    def goal_target(self, value: np.ndarray) -> None:
        self._goal_target = value
        self._k1 = None  # the state's derivative depends on it

    def _transform(self, g: np.ndarray) -> np.ndarray | None:
        # The filtered goal stays put unless the target moves: the transform is then reused (the
        # same numbers, a third of a step's cost saved).
        key = g.tobytes()
        if self._S_for is None or self._S_for[0] != key:
            self._S_for = (key, self.dmp.transform_for(self.start, g))
        return self._S_for[1]

    def _deriv(self, z: np.ndarray) -> np.ndarray:
        # Called four times per RK4 step on the control loop's path: the arithmetic is written out
        # on preallocated slices (the same operations as the formulas, so the same numbers).
        d, n, tau = self.dmp, self._n, self.tau
        x, v, g, s = z[:n], z[n:2 * n], z[2 * n:3 * n], z[3 * n]
        f = self._forcing_at(s, self._transform(g))
        K = self._K
        out = np.empty_like(z)
        out[:n] = v / tau
        out[n:2 * n] = (K * (g - x) - d.damping_ * v - K * (g - self.start) * s + K * f) / tau
        out[2 * n:3 * n] = self._alpha_g * (self.goal_target - g) / tau
        out[3 * n] = -d.alpha * s / tau
        return out

    def _forcing_at(self, s: float, S: np.ndarray | None) -> np.ndarray:
        """The forcing term at one phase, shape (n_dims,): :meth:`DMP.forcing` for one sample."""
        d = self.dmp
        if not self._small_basis:
            return d.forcing(np.array([s]), S)[0]
        f = gated_features(s, self._centers, self._widths) @ self._weights_t
        return (f if S is None else f @ S.T)[0]

    def step(self, dt: float, goal: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Advance by ``dt`` seconds, optionally towards a new goal.

        Returns
        -------
        x, xd, xdd : arrays, shape (n_dims,)
        """
        if goal is not None:
            self.goal_target = self.dmp._vector(goal, "goal")
        # A skill learned from very short segments has a small tau and a stiff system: one RK4 step
        # of dt would diverge (a 0.04 s skill at 20 ms steps threw the arm about), so the step is
        # split into RK4 steps inside the stability interval. Longer skills take one, as before.
        pieces = max(1, int(np.ceil(float(dt) * self._rate / RK4_STEP_LIMIT)))
        h = float(dt) / pieces
        n = self.dmp.n_dims_
        for _ in range(pieces):
            # The derivative at the state, computed for the acceleration after the last step, is
            # this step's first stage (unless the goal moved since).
            self._state = rk4_step(self._deriv, self._state, h, self._k1)
            self._k1 = self._deriv(self._state)
        self.t += float(dt)
        self.xdd = self._k1[n:2 * n] / self.tau
        return self.x, self.xd, self.xdd

    @property
    def x(self) -> np.ndarray:
        return self._state[: self.dmp.n_dims_].copy()

    @property
    def xd(self) -> np.ndarray:
        n = self.dmp.n_dims_
        return self._state[n:2 * n] / self.tau

    @property
    def goal(self) -> np.ndarray:
        n = self.dmp.n_dims_
        return self._state[2 * n:3 * n].copy()

    @property
    def s(self) -> float:
        return float(self._state[-1])
