"""DMP benchmark: fit and rollout time, reconstruction RMSE and goal-change error.

7-D, 10 s demonstrations: "tea_like" (10 joint motions at 25 Hz, 0.005 rad noise; RMSE against the
noise-free signal) and "smooth" (clean, 100 Hz). skilligent's three fits, and movement_primitives
(DFKI) in the same run when the bench extra is installed: with its default 10 weights per dimension
and with as many weights as ours. Prints one JSON object as its last line.

Goal changes on curved shapes (the LASA handwriting data, 30 shapes x 7 demonstrations, when the
test or bench extra has installed it): the goal moved by 20 % of the shape's range in 8 directions;
the worst deviation of the motion from the demonstration with the goal offset blended in, as a
fraction of the range (``motion.metrics.goal_offset_deviation``), per goal scaling.

    python benchmarks/dmp.py [--repeats 7] [--no-lasa]
"""
from __future__ import annotations

import argparse
import copy
import json
import platform
import time

import _path  # noqa: F401  (keeps this folder off the import path)
import numpy as np

from motion.dmp import DMP, GOAL_SCALINGS
from motion.metrics import goal_offset_deviation
from motion.synthetic import motion_sequence


def datasets():
    T = 10.0
    t, X, _ = motion_sequence(n_motions=10, noise=0.005, durations=np.ones(10), seed=11)
    _, clean, _ = motion_sequence(n_motions=10, noise=0.0, durations=np.ones(10), seed=11)
    yield "tea_like", t, X, clean
    t = np.linspace(0, T, 1001)
    r = t / T
    env = 10 * r**3 - 15 * r**4 + 6 * r**5
    rng = np.random.default_rng(3)
    a, b, f = rng.uniform(-1, 1, 7), rng.uniform(0.1, 0.4, 7), rng.uniform(0.2, 0.8, 7)
    Y = a * env[:, None] + b * np.sin(np.pi * r)[:, None] ** 2 * np.sin(2 * np.pi * f * t[:, None])
    yield "smooth", t, Y, Y


def timed(fn, repeats):
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best * 1e3, out


def at(t_query, tt, xx):
    return np.stack([np.interp(t_query, tt, xx[:, j]) for j in range(xx.shape[1])], axis=1)


def bench_ours(t, X, clean, goal, method, repeats):
    fit_ms, dmp = timed(lambda: DMP(fit_method=method).fit(t, X), repeats)
    roll_ms, (tt, xx, _) = timed(lambda: dmp.rollout(0.001), repeats)
    roll40_ms, _ = timed(lambda: dmp.rollout(0.04), repeats)
    _, xg, _ = dmp.rollout(0.001, goal=goal)
    return {"fit_ms": fit_ms, "rollout_1ms_ms": roll_ms, "rollout_40ms_ms": roll40_ms,
            "rmse": float(np.sqrt(np.mean((at(t, tt, xx) - clean) ** 2))),
            "goal_error_at_T": float(np.abs(xg[-1] - goal).max()), "n_basis": dmp.n_basis_}


def bench_mp(t, X, clean, goal, n_weights, repeats):
    from movement_primitives.dmp import DMP as MPDMP

    T = float(t[-1] - t[0])

    def make(dt):
        dmp = MPDMP(n_dims=X.shape[1], execution_time=T, dt=dt, n_weights_per_dim=n_weights)
        dmp.imitate(t - t[0], X)
        return dmp

    fit_ms, dmp = timed(lambda: make(0.001), repeats)

    def run(d):
        d.configure(start_y=X[0], goal_y=X[-1])
        return d.open_loop()

    roll_ms, (tt, xx) = timed(lambda: run(dmp), max(1, repeats // 2))
    d40 = make(0.04)
    roll40_ms, _ = timed(lambda: run(d40), max(1, repeats // 2))
    dmp.configure(start_y=X[0], goal_y=goal)
    _, xg = dmp.open_loop()
    return {"fit_ms": fit_ms, "rollout_1ms_ms": roll_ms, "rollout_40ms_ms": roll40_ms,
            "rmse": float(np.sqrt(np.mean((at(t - t[0], tt, xx) - clean) ** 2))),
            "goal_error_at_T": float(np.abs(xg[-1] - goal).max()), "n_basis": n_weights}


def mp_rollout(t, X, goal, n_weights):
    """movement_primitives' motion from the demonstration's start to ``goal``, at its sampling."""
    from movement_primitives.dmp import DMP as MPDMP

    T = float(t[-1] - t[0])
    dmp = MPDMP(n_dims=X.shape[1], execution_time=T, dt=T / (len(t) - 1), n_weights_per_dim=n_weights)
    dmp.imitate(t - t[0], X)
    dmp.configure(start_y=X[0], goal_y=goal)
    return dmp.open_loop()


def lasa_goal_changes(have_mp: bool, share: float = 0.2, n_directions: int = 8) -> dict:
    """Worst goal-offset deviation per demonstration, summarised per goal scaling."""
    from motion.datasets import lasa_demos, lasa_names

    directions = [np.array([np.cos(a), np.sin(a)]) for a in 2 * np.pi * np.arange(n_directions) / n_directions]
    worst: dict[str, list[float]] = {}
    shapes: dict[str, dict[str, float]] = {}
    for name in lasa_names():
        for t, X in lasa_demos(name):
            extent = float(np.max(X.max(axis=0) - X.min(axis=0)))
            # The goal scaling is used only when the goal moves: one fit serves every scaling.
            fitted = DMP().fit(t, X)
            # "upright" keeps a vertical axis: it is for paths in x y z, and these shapes are planar.
            dmps = {mode: copy.copy(fitted) for mode in GOAL_SCALINGS if mode != "upright" or X.shape[1] == 3}
            for mode, dmp in dmps.items():
                dmp.goal_scaling = mode
            for mode, dmp in dmps.items():
                devs = []
                for u in directions:
                    change = share * extent * u
                    tt, xx, _ = dmp.rollout(t[-1] / (len(t) - 1), goal=X[-1] + change)
                    devs.append(goal_offset_deviation(t, X, change, tt, xx))
                worst.setdefault(mode, []).append(max(devs))
                shapes.setdefault(mode, {})[name] = max(shapes.get(mode, {}).get(name, 0.0), max(devs))
            if have_mp:
                n = dmps["blend"].n_basis_
                devs = []
                for u in directions:
                    change = share * extent * u
                    tt, xx = mp_rollout(t, X, X[-1] + change, n)
                    devs.append(goal_offset_deviation(t, X, change, tt, xx))
                worst.setdefault("movement_primitives_same_basis", []).append(max(devs))
    out = {}
    for mode, values in worst.items():
        v = np.array(values)
        out[mode] = {"demos": len(v), "worst": float(v.max()), "median": float(np.median(v)),
                     "above_10_percent": int((v > 0.10).sum()), "above_25_percent": int((v > 0.25).sum())}
        if mode in shapes:
            out[mode]["worst_shape"] = max(shapes[mode], key=shapes[mode].get)
    return {"goal_moved_by": share, "directions": n_directions, "results": out}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--no-lasa", action="store_true", help="skip the goal changes on the LASA shapes")
    args = parser.parse_args()
    try:
        import movement_primitives  # noqa: F401

        have_mp = True
    except ImportError:
        have_mp = False
    results = {}
    for name, t, X, clean in datasets():
        goal = X[-1] + np.where(np.arange(X.shape[1]) % 2 == 0, 0.2, -0.2)
        row = {f"skilligent_{m}": bench_ours(t, X, clean, goal, m, args.repeats) for m in ("trajectory", "ridge", "lwr")}
        if have_mp:
            row["movement_primitives_default"] = bench_mp(t, X, clean, goal, 10, args.repeats)
            same = row["skilligent_trajectory"]["n_basis"]
            row["movement_primitives_same_basis"] = bench_mp(t, X, clean, goal, same, args.repeats)
        results[name] = row
        print(f"{name}:")
        for impl, r in row.items():
            print(f"  {impl:32s} fit {r['fit_ms']:8.2f} ms  rollout 1 ms {r['rollout_1ms_ms']:8.2f} ms  "
                  f"40 ms {r['rollout_40ms_ms']:7.2f} ms  rmse {r['rmse']:.5f}  goal err {r['goal_error_at_T']:.5f}")
    summary = {"benchmark": "dmp", "machine": platform.machine(), "python": platform.python_version(),
               "movement_primitives": have_mp, "results": results}
    if have_mp:
        ours = results["tea_like"]["skilligent_trajectory"]
        theirs = results["tea_like"]["movement_primitives_default"]
        summary["rollout_speedup_vs_mp_default_1ms"] = theirs["rollout_1ms_ms"] / ours["rollout_1ms_ms"]
        summary["rmse_ratio_vs_mp_default"] = ours["rmse"] / theirs["rmse"]
    if not args.no_lasa:
        try:
            summary["lasa_goal_changes"] = lasa = lasa_goal_changes(have_mp)
        except FileNotFoundError as exc:
            summary["lasa_goal_changes"] = {"skipped": str(exc)}
        else:
            for mode, r in lasa["results"].items():
                print(f"LASA, goal moved 20 %: {mode:32s} worst {r['worst']:.3f}  median {r['median']:.3f}  "
                      f"above 10 %: {r['above_10_percent']}  above 25 %: {r['above_25_percent']}")
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
