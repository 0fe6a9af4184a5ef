"""The paper's Fig. 3 in motion: motivation values over an episode, and which skill ran when."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from skilligent.agent import Trace


def plot_trace(trace: Trace, path: str | Path, top: int = 12) -> Path:
    """Motivation of the ``top`` affordances that ran longest, the running skill shaded, events marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.asarray(trace.t)
    m = np.asarray(trace.m)
    ran = [a for a in dict.fromkeys(trace.running) if a]
    time_running = {a: sum(r == a for r in trace.running) for a in ran}
    shown = sorted(ran, key=lambda a: -time_running[a])[:top]
    fig, (ax, bar) = plt.subplots(2, 1, figsize=(11, 5.5), sharex=True, gridspec_kw={"height_ratios": [4, 1]})
    for a in shown:
        ax.plot(t, m[:, trace.names.index(a)], lw=1.2, label=a)
    for k, e in enumerate(trace.events):
        if "preempt" in e or any(w in e for w in ("snatch", "move_cup", "insert", "hand")):
            ax.axvline(t[k], color="k", lw=0.6, ls="--")
            ax.text(t[k], ax.get_ylim()[1] if ax.get_ylim()[1] > 0 else 1, e[:28], rotation=90, fontsize=6, va="top")
    ax.set_ylabel("motivation m_i")
    ax.legend(fontsize=6, ncol=4, loc="upper right")
    colours = {a: plt.cm.tab20(k % 20) for k, a in enumerate(ran)}
    start = 0
    for k in range(1, len(t) + 1):
        if k == len(t) or trace.running[k] != trace.running[start]:
            a = trace.running[start]
            if a:
                bar.axvspan(t[start], t[min(k, len(t) - 1)], color=colours[a])
                if k - start > 10:
                    bar.text((t[start] + t[min(k, len(t) - 1)]) / 2, 0.5, trace.primitive[start], ha="center",
                             va="center", fontsize=6, rotation=90)
            start = k
    bar.set_yticks([])
    bar.set_ylabel("skill")
    bar.set_xlabel("time [s]")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
