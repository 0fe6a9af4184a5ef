"""Figures of the motion layer (matplotlib, imported lazily: only drawing needs it).

``plot_segmentation`` draws the paper's Fig. 1(b): the trajectory, the Gaussians of the GMM in time,
their responsibilities h_i(t) and the boundaries. ``plot_dmp`` draws a DMP against its demonstration
and under new goals.
"""
from __future__ import annotations

import os
from typing import Sequence

import numpy as np


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")  # headless: files only, never a window
    import matplotlib.pyplot as plt

    return plt


def plot_segmentation(path: str | os.PathLike, t: np.ndarray, X: np.ndarray, gmm_segmenter,
                      boundaries: np.ndarray | None = None, truth: np.ndarray | None = None,
                      title: str = "Segmentation") -> None:
    """Save a PNG like the paper's Fig. 1(b).

    Parameters
    ----------
    t : array, shape (n_samples,)
    X : array, shape (n_samples, n_dims)
    gmm_segmenter : Segmenter
        Fitted with ``method="gmm"``: its Gaussians, h_i(t) and boundaries are drawn.
    boundaries : array of int, optional
        Another method's boundaries (e.g. the default's), drawn as solid lines.
    truth : array of int, optional
        Ground-truth boundaries (evaluation only), drawn as ticks.
    """
    plt = _pyplot()
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(10, 8), sharex=True,
                                        gridspec_kw={"height_ratios": [3, 2, 2]})
    ax1.plot(t, X, lw=1)
    ax1.set_ylabel("position")
    ax1.set_title(title)
    w, m, v = gmm_segmenter.time_weights_, gmm_segmenter.time_means_, gmm_segmenter.time_vars_
    grid = np.linspace(t[0], t[-1], 1000)
    dens = w * np.exp(-0.5 * (grid[:, None] - m) ** 2 / v) / np.sqrt(2 * np.pi * v)
    ax2.plot(grid, dens, lw=1)
    ax2.set_ylabel("pi_i N(t)")
    ax3.plot(grid, gmm_segmenter.responsibilities(grid), lw=1)
    ax3.set_ylabel("h_i(t)")
    ax3.set_xlabel("time [s]")
    for b in gmm_segmenter.boundaries_:
        for ax in (ax1, ax2, ax3):
            ax.axvline(t[b], color="grey", ls="--", lw=0.8)
    if boundaries is not None:
        for b in boundaries:
            ax1.axvline(t[b], color="black", lw=1.0)
    if truth is not None:
        ax1.plot(t[np.asarray(truth)], np.full(len(truth), np.min(X)), "k^", ms=6, label="truth")
        ax1.legend(loc="upper right")
    fig.text(0.01, 0.01, "dashed: paper's GMM boundaries; solid: default piecewise boundaries", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_dmp(path: str | os.PathLike, t: np.ndarray, X: np.ndarray, dmp, new_goals: Sequence[np.ndarray] = (),
             dims: Sequence[int] | None = None, title: str = "DMP") -> None:
    """Save a PNG of a DMP's reproduction against its demo, and its rollouts to ``new_goals``."""
    plt = _pyplot()
    dims = list(range(min(X.shape[1], 3))) if dims is None else list(dims)
    fig, axes = plt.subplots(len(dims), 1, figsize=(7, 2.2 * len(dims)), sharex=True, squeeze=False)
    tt, xx, _ = dmp.rollout(0.005, duration=1.3 * dmp.tau_)
    rollouts = [dmp.rollout(0.005, goal=g, duration=1.3 * dmp.tau_) for g in new_goals]
    for ax, d in zip(axes[:, 0], dims):
        ax.plot(t - t[0], X[:, d], "k.", ms=3, label="demonstration")
        ax.plot(tt, xx[:, d], "C0", label="reproduction")
        for k, (tg, xg, _) in enumerate(rollouts):
            ax.plot(tg, xg[:, d], f"C{k + 1}", ls="--", label=f"new goal {k + 1}")
        ax.set_ylabel(f"x{d}")
    axes[0, 0].set_title(title)
    axes[0, 0].legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
