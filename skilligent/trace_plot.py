"""The paper's Fig. 3 in motion: motivation values over an episode, and which skill ran when."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from skilligent.trace import Trace

# Events worth a marker: the person's interventions, the robot's yields and pre-emptions.
MARKED = ("preempt", "yield", "snatch", "move_cup", "insert", "hand", "knock")


def option_colours(options) -> dict:
    """One colour per option, distinct for up to 20 (matplotlib's tab20, the dark shades first),
    the same in the motivation lines and the skill bar."""
    import matplotlib.pyplot as plt

    order = list(range(0, 20, 2)) + list(range(1, 20, 2))  # tab20's pairs: dark shades, then light
    return {a: plt.cm.tab20(order[k % 20]) for k, a in enumerate(options)}


def plot_trace(trace: Trace, path: str | Path, top: int = 12, title: str | None = None) -> Path:
    """Write :func:`trace_figure` to ``path`` (PNG)."""
    import matplotlib.pyplot as plt

    fig = trace_figure(trace, top, title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")  # the legend beside the axes included
    plt.close(fig)
    return path


def trace_figure(trace: Trace, top: int = 12, title: str | None = None):
    """Motivation of the ``top`` affordances that ran longest, the running skill shaded, events marked.

    ``title`` (e.g. the scenario and the outcome) heads the figure. The legend stands beside the
    plot, so that it never hides a curve. Returns the matplotlib figure.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.asarray(trace.t)
    m = np.asarray(trace.m)
    ran = [a for a in dict.fromkeys(trace.running) if a]
    time_running = {a: sum(r == a for r in trace.running) for a in ran}
    shown = sorted(ran, key=lambda a: -time_running[a])[:top]
    colours = option_colours(shown + [a for a in ran if a not in shown])
    fig, (ax, bar) = plt.subplots(2, 1, figsize=(12, 5.5), sharex=True, gridspec_kw={"height_ratios": [4, 1]})
    for a in shown:
        ax.plot(t, m[:, trace.names.index(a)], lw=1.2, label=a, color=colours[a])
    top_y = float(np.nanmax(m[:, [trace.names.index(a) for a in shown]])) if shown and len(t) else 1.0
    ax.set_ylim(0.0, 1.15 * top_y if top_y > 0 else 1.0)
    for k, e in enumerate(trace.events):
        if any(w in e for w in MARKED):
            ax.axvline(t[k], color="k", lw=0.6, ls="--")
            ax.text(t[k], ax.get_ylim()[1], e[:28], rotation=90, fontsize=6, va="top")
    ax.set_ylabel("motivation m_i")
    if shown:
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    if title:
        ax.set_title(title, fontsize=9)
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
    return fig
