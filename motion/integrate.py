"""Integration of the DMP transformation system.

Per dimension the transformation system is linear and time invariant in its state z = (x, v),

    z' = A z + B u(t),   A = [[0, 1/tau], [-K/tau, -D/tau]],   B = [0, 1/tau],

driven by an input u(t) = K g - K (g - x0) s(t) + K f(s(t)) that depends on time only. An open-loop
rollout therefore needs no general ODE solver: the homogeneous part is discretised exactly
(matrix exponential) and the input is held as the cubic through its samples at t_k - dt, t_k,
t_k + dt and t_k + 2 dt (global error O(dt^4); the input is evaluated where it belongs, never a step
late, and each sample serves four steps). The resulting two-state recurrence runs as an IIR filter in
C (``scipy.signal.lfilter``),
for all dimensions at once, which is what makes a 10 000-step rollout take about a millisecond.

Closed-loop stepping, where the goal may change between steps, uses classical RK4 on the full
state (x, v, s, g) with the forcing term evaluated at each stage's own phase: fourth order.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.linalg import expm
from scipy.signal import lfilter


# Input samples each step uses, relative to the step's start: u(t_k - dt), u(t_k), u(t_k + dt),
# u(t_k + 2 dt). The cubic through them is held over the step.
NODES = (-1.0, 0.0, 1.0, 2.0)


@lru_cache(maxsize=256)
def _discretisation(K: float, D: float, tau: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Transition matrix Phi (2, 2) and input gains Gamma (2, 4) for one step of length dt.

    Gamma[:, j] multiplies the input at ``t_k + NODES[j] dt``.
    """
    A = np.array([[0.0, 1.0 / tau], [-K / tau, -D / tau]])
    B = np.array([0.0, 1.0 / tau])
    # Van Loan: the input as a chain w0' = w1, ..., w3' = 0, i.e. u(r) = sum_q w_q r^q / q!.
    q = len(NODES)
    M = np.zeros((2 + q, 2 + q))
    M[:2, :2] = A
    M[:2, 2] = B
    for k in range(q - 1):
        M[2 + k, 3 + k] = 1.0
    E = expm(M * dt)
    Phi = E[:2, :2]
    G = E[:2, 2:]  # G[:, k] = int_0^h exp(A (h - r)) B r^k / k! dr
    # Monomial coefficients a of the cubic through the nodes: a = V^-1 u; w_k = k! a_k.
    nodes = np.array(NODES) * dt
    V_inv = np.linalg.inv(np.vander(nodes, q, increasing=True))
    fact = np.array([float(np.prod(np.arange(1, k + 1))) for k in range(q)])
    gamma = (G * fact) @ V_inv
    return Phi, gamma


def linear_rollout(u: np.ndarray, x0: np.ndarray, v0: np.ndarray, K: float, D: float, tau: float,
                   dt: float) -> tuple[np.ndarray, np.ndarray]:
    """States of the transformation system at every step.

    Parameters
    ----------
    u : array, shape (n_steps + 3, n_dims)
        Input at times ``-dt, 0, dt, ..., (n_steps + 1) dt``: one sample beyond each end, because
        the cubic held over a step uses its neighbours.
    x0, v0 : arrays, shape (n_dims,)
        Initial position and scaled velocity ``v = tau x'``.
    K, D, tau, dt : float
        Stiffness, damping, temporal scaling and step length.

    Returns
    -------
    x, v : arrays, shape (n_steps + 1, n_dims)
    """
    Phi, gamma = _discretisation(float(K), float(D), float(tau), float(dt))
    n_steps = u.shape[0] - 3
    # e[0] = z0 seeds the recurrence z_k = Phi z_(k-1) + e_k from a zero state.
    e = np.empty((2, n_steps + 1, u.shape[1]))
    e[0, 0], e[1, 0] = x0, v0
    e[:, 1:] = sum(gamma[:, j, None, None] * u[j:j + n_steps] for j in range(len(NODES)))
    # z_k = (I - Phi q^-1)^-1 e_k, written per output with the adjugate over the determinant.
    den = np.array([1.0, -np.trace(Phi), np.linalg.det(Phi)])
    x = lfilter([1.0, -Phi[1, 1]], den, e[0], axis=0) + lfilter([0.0, Phi[0, 1]], den, e[1], axis=0)
    v = lfilter([0.0, Phi[1, 0]], den, e[0], axis=0) + lfilter([1.0, -Phi[0, 0]], den, e[1], axis=0)
    return x, v


def input_times(n_steps: int, dt: float) -> np.ndarray:
    """The times :func:`linear_rollout` needs the input at, shape (n_steps + 3,)."""
    return (np.arange(n_steps + 3) - 1.0) * dt


def rk4_step(deriv, state: np.ndarray, dt: float, k1: np.ndarray | None = None) -> np.ndarray:
    """One classical Runge-Kutta step of ``state' = deriv(state)`` (autonomous); ``k1``, if given,
    is ``deriv(state)`` already computed."""
    k1 = deriv(state) if k1 is None else k1
    k2 = deriv(state + 0.5 * dt * k1)
    k3 = deriv(state + 0.5 * dt * k2)
    k4 = deriv(state + dt * k3)
    return state + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
