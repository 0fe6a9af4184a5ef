"""The motion demo: segment synthetic multi-motion demonstrations, learn DMPs, write files and plots.

Ground-truth boundaries exist here for the printed evaluation only; the library never sees them.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from motion.library import MotionLibrary
from motion.library_file import save_library
from motion.metrics import boundary_f1
from motion.segmentation import Segmenter
from motion.synthetic import task_demonstrations, true_labels


def run_motion_demo(out: str | Path, seed: int = 0, n_demos: int = 5, noise: float = 0.005) -> dict:
    """Run the demo; returns the numbers it prints."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    demos, truths = task_demonstrations(n_demos=n_demos, noise=noise, seed=seed)
    start = time.perf_counter()
    library = MotionLibrary().fit(demos)
    fit_s = time.perf_counter() - start
    dims = [f"joint{k + 1}" for k in range(demos[0][1].shape[1])]
    save_library(out / "library", library, dimensions=dims)

    rows = []
    r = library.representative_
    rep_truth = true_labels(library.segments_[r], truths[r], len(demos[r][0]))
    correct = total = 0
    for k, ((t, X), truth) in enumerate(zip(demos, truths)):
        f1_default, err = boundary_f1(library.segments_[k][1:, 0], truth)
        paper = Segmenter("gmm", random_state=seed).fit(t, X)
        f1_paper, _ = boundary_f1(paper.boundaries_, truth)
        labels = true_labels(library.segments_[k], truth, len(t))
        correct += int(np.sum(rep_truth[library.labels_[k]] == labels))
        total += len(labels)
        rows.append((k, len(truth) + 1, len(library.segments_[k]), f1_default, err, paper.n_components_, f1_paper))
        if k == r:
            from motion.plots import plot_dmp, plot_segmentation

            plot_segmentation(out / "segmentation.png", t, X, paper, library.segments_[k][1:, 0], truth,
                              title=f"demo {k}: GMM (paper) and piecewise (default) segmentation")
            prim = library.primitives_[2]
            a, b = prim.source["start"], prim.source["end"]
            shift = np.zeros(X.shape[1])
            shift[:3] = [0.15, -0.1, 0.05]
            plot_dmp(out / "dmp.png", t[a:b + 1], X[a:b + 1], prim.dmp,
                     new_goals=[prim.dmp.goal_ + shift, prim.dmp.goal_ - shift],
                     title=f"primitive {prim.name}: demo, reproduction and two new goals")
    summary = {
        "demos": n_demos,
        "primitives": len(library.primitives_),
        "library_fit_s": round(fit_s, 3),
        "mean_f1_default": round(float(np.mean([r_[3] for r_ in rows])), 3),
        "mean_f1_paper": round(float(np.mean([r_[6] for r_ in rows])), 3),
        "label_accuracy": round(correct / total, 3),
        "out": str(out),
    }
    print(f"{'demo':>4} {'motions':>7} {'segments':>8} {'F1':>5} {'err':>5} {'GMM K':>5} {'GMM F1':>6}")
    for k, n_true, n_seg, f1, err, kg, f1p in rows:
        print(f"{k:>4} {n_true:>7} {n_seg:>8} {f1:>5.2f} {err:>5.2f} {kg:>5} {f1p:>6.2f}")
    print(f"primitives: {summary['primitives']} (from demo {r}), label accuracy {summary['label_accuracy']:.3f}, "
          f"library fitted in {fit_s:.2f} s")
    print(f"wrote {out / 'library'}, {out / 'segmentation.png'}, {out / 'dmp.png'}")
    return summary
