"""Integration of the DMP transformation system.

Per dimension the transformation system is linear and time invariant in its state z = (x, v),

    z' = A z + B u(t),   A = [[0, 1/tau], [-K/tau, -D/tau]],   B = [0, 1/tau],

driven by an input u(t) = K g - K (g - x0) s(t) + K f(s(t)) that depends on time only. An open-loop
rollout therefore needs no general ODE solver: the homogeneous part is discretised exactly
(matrix exponential) and the input is held as the quadratic through its values at the start, middle
and end of each step (global error O(dt^3); the input is evaluated where it belongs, never a step
late). The resulting two-state recurrence runs as an IIR filter in C (``scipy.signal.lfilter``),
for all dimensions at once, which is what makes a 10 000-step rollout take about a millisecond.

Closed-loop stepping, where the goal may change between steps, uses classical RK4 on the full
state (x, v, s, g) with the forcing term evaluated at each stage's own phase: fourth order.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.linalg import expm
from scipy.signal import lfilter


@lru_cache(maxsize=256)
def _discretisation(K: float, D: float, tau: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Transition matrix Phi (2, 2) and input gains Gamma (2, 3) for one step of length dt.

    Gamma[:, j] multiplies the input at the step's start, middle and end (j = 0, 1, 2).
    """
    A = np.array([[0.0, 1.0 / tau], [-K / tau, -D / tau]])
    B = np.array([0.0, 1.0 / tau])
    # Van Loan: the input as a chain w0' = w1, w1' = w2, w2' = 0, i.e. u(r) = w0 + w1 r + w2 r^2/2.
    M = np.zeros((5, 5))
    M[:2, :2] = A
    M[:2, 2] = B
    M[2, 3] = 1.0
    M[3, 4] = 1.0
    E = expm(M * dt)
    Phi = E[:2, :2]
    G0, G1, G2 = E[:2, 2], E[:2, 3], E[:2, 4]
    h = dt
    # u(r) = a0 + a1 r + a2 r^2 through (0, u0), (h/2, um), (h, u1); w0 = a0, w1 = a1, w2 = 2 a2.
    gamma = np.stack(
        [
            G0 - 3.0 * G1 / h + 4.0 * G2 / h**2,
            4.0 * G1 / h - 8.0 * G2 / h**2,
            -G1 / h + 4.0 * G2 / h**2,
        ],
        axis=1,
    )
    return Phi, gamma


def linear_rollout(
    u_start: np.ndarray,
    u_mid: np.ndarray,
    u_end: np.ndarray,
    x0: np.ndarray,
    v0: np.ndarray,
    K: float,
    D: float,
    tau: float,
    dt: float,
) -> tuple[np.ndarray, np.ndarray]:
    """States of the transformation system at every step.

    Parameters
    ----------
    u_start, u_mid, u_end : arrays, shape (n_steps, n_dims)
        Input at the start, middle and end of each step.
    x0, v0 : arrays, shape (n_dims,)
        Initial position and scaled velocity ``v = tau x'``.
    K, D, tau, dt : float
        Stiffness, damping, temporal scaling and step length.

    Returns
    -------
    x, v : arrays, shape (n_steps + 1, n_dims)
    """
    Phi, gamma = _discretisation(float(K), float(D), float(tau), float(dt))
    # e[0] = z0 seeds the recurrence z_k = Phi z_(k-1) + e_k from a zero state.
    e = np.empty((2, u_start.shape[0] + 1, u_start.shape[1]))
    e[0, 0], e[1, 0] = x0, v0
    b = gamma[:, 0, None, None] * u_start + gamma[:, 1, None, None] * u_mid + gamma[:, 2, None, None] * u_end
    e[:, 1:] = b
    # z_k = (I - Phi q^-1)^-1 e_k, written per output with the adjugate over the determinant.
    den = np.array([1.0, -np.trace(Phi), np.linalg.det(Phi)])
    x = lfilter([1.0, -Phi[1, 1]], den, e[0], axis=0) + lfilter([0.0, Phi[0, 1]], den, e[1], axis=0)
    v = lfilter([0.0, Phi[1, 0]], den, e[0], axis=0) + lfilter([1.0, -Phi[0, 0]], den, e[1], axis=0)
    return x, v


def rk4_step(deriv, state: np.ndarray, dt: float) -> np.ndarray:
    """One classical Runge-Kutta step of ``state' = deriv(state)`` (autonomous)."""
    k1 = deriv(state)
    k2 = deriv(state + 0.5 * dt * k1)
    k3 = deriv(state + 0.5 * dt * k2)
    k4 = deriv(state + dt * k3)
    return state + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
