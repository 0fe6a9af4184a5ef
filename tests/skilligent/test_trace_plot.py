"""The motivation plot: titled, one distinct colour per skill, a legend that hides nothing."""
import numpy as np
import pytest

pytest.importorskip("matplotlib")

from skilligent.trace import Trace  # noqa: E402
from skilligent.trace_plot import plot_trace, trace_figure  # noqa: E402


def _trace(n_options=14, ticks=400):
    names = [f"aff{k:02d}/p{k}" for k in range(n_options)]
    tr = Trace(names)
    rng = np.random.default_rng(0)
    for k in range(ticks):
        running = names[(k // 25) % n_options]
        tr.t.append(k * 0.04)
        tr.running.append(running)
        tr.primitive.append(running.split("/")[1])
        tr.events.append("snatch_teabag" if k == 100 else "")
        m = rng.uniform(0, 0.2, n_options)
        m[names.index(running)] = 1.0  # the running skill peaks, up to the top right corner
        tr.mhat.append(m)
        tr.m.append(m)
    return tr


def test_the_plot_is_titled_and_its_colours_and_legend_are_clear(tmp_path):
    import matplotlib.pyplot as plt

    fig = trace_figure(_trace(), top=12, title="snatch_teabag, trial 3: served in 26.5 s")
    ax, bar = fig.axes
    assert ax.get_title() == "snatch_teabag, trial 3: served in 26.5 s"
    colours = [tuple(line.get_color()) for line in ax.get_lines() if line.get_label().startswith("aff")]
    assert len(colours) == 12 and len(set(colours)) == 12  # no colour repeats among the shown skills
    fig.canvas.draw()
    legend = ax.get_legend().get_window_extent()
    axes = ax.get_window_extent()
    assert legend.x0 >= axes.x1  # beside the plot, not over a curve
    # The top of the curves stays below the top of the axes (room for the event labels).
    assert max(max(line.get_ydata()) for line in ax.get_lines() if line.get_label().startswith("aff")) < ax.get_ylim()[1]
    plt.close(fig)
    assert plot_trace(_trace(), tmp_path / "p.png", title="x").stat().st_size > 10_000
