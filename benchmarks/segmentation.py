"""Segmentation benchmark: boundary F1 (+-2 samples), mean boundary error and ms per trajectory.

7-D synthetic trajectories of 14 motions at 25 Hz (about 350 samples), noise 0.005 and 0.02 rad,
20 seeds each, in four kinds: motions of equal (1 s) or varied (0.6-1.4 s) durations, resting
between motions or blending through the via points without stopping. Methods: the default
(piecewise BIC), the paper's GMM with one EM start and with 5, and the zero-velocity baseline.
Also: the default's time against the length (synthetic, 14 to 120 motions: 350 to 3000 samples),
and F1 on simulator recordings of a rhythmic phase (``sim.stirring``: reach, 12-20 back-and-forth
strokes, withdraw, 125 Hz; the two marked phase boundaries, tolerance 5 % of the recording), on the
measured joints, on the measured grasp-point pose, and on that pose with the default motion-capture
noise (1 mm per axis, ``pose_mocap``). Prints one JSON object as its last line.

    python benchmarks/segmentation.py [--seeds 20] [--methods default_piecewise ...] [--stirring 5]
        [--stirring-seed 1000]

The stirring recordings' seeds start at ``--stirring-seed``: 1000 and above for figures (seeds
0-9 are for development, and the segmenter's choices were made on them).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import time

import _path  # noqa: F401  (keeps this folder off the import path)
import numpy as np

from motion.baselines import zero_velocity_boundaries
from motion.metrics import boundary_f1
from motion.segmentation import Segmenter
from motion.synthetic import motion_sequence

METHODS = {
    "default_piecewise": lambda t, X, seed: Segmenter().fit(t, X).boundaries_,
    "piecewise_per_coordinate_noise": lambda t, X, seed: Segmenter(speed_noise="per_coordinate").fit(t, X).boundaries_,
    "paper_gmm_1_start": lambda t, X, seed: Segmenter("gmm", n_init=1, random_state=seed).fit(t, X).boundaries_,
    "paper_gmm_5_starts": lambda t, X, seed: Segmenter("gmm", n_init=5, random_state=seed).fit(t, X).boundaries_,
    "zero_velocity": lambda t, X, seed: zero_velocity_boundaries(t, X),
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--methods", nargs="+", choices=list(METHODS), default=list(METHODS),
                        help="the methods to run (default: all)")
    parser.add_argument("--stirring", type=int, default=5, help="stirring recordings (0: none)")
    parser.add_argument("--stirring-seed", type=int, default=1000,
                        help="seed of the first stirring recording (0-9: development; 1000 and above: report)")
    args = parser.parse_args()
    methods = {name: METHODS[name] for name in args.methods}
    results = {}
    # A digest of every boundary each method found: two versions of a method that cut the same
    # samples on every trajectory print the same digest.
    digests = {name: hashlib.sha256() for name in methods}
    for blend in (False, True):
        for equal in (True, False):
            for noise in (0.005, 0.02):
                key = f"{'blended' if blend else 'resting'}_{'equal' if equal else 'varied'}_noise{noise}"
                rows = {m: {"f1": [], "err": [], "ms": []} for m in methods}
                for seed in range(args.seeds):
                    t, X, truth = motion_sequence(noise=noise, blend=blend, seed=seed,
                                                  durations=np.ones(14) if equal else None)
                    for name, fn in methods.items():
                        start = time.perf_counter()
                        found = fn(t, X, seed)
                        rows[name]["ms"].append((time.perf_counter() - start) * 1e3)
                        digests[name].update(np.asarray(found, dtype=np.int64).tobytes() + b"|")
                        f1, err = boundary_f1(found, truth)
                        rows[name]["f1"].append(f1)
                        rows[name]["err"].append(err)
                results[key] = {
                    name: {"f1": float(np.mean(r["f1"])), "mean_boundary_error": float(np.nanmean(r["err"])),
                           "ms_per_trajectory": float(np.median(r["ms"]))}
                    for name, r in rows.items()
                }
                line = "  ".join(f"{n} {v['f1']:.3f}" for n, v in results[key].items())
                print(f"{key:32s} {line}", flush=True)
    summary = {"benchmark": "segmentation", "seeds": args.seeds, "tolerance_samples": 2, "results": results,
               "boundaries_sha256": {name: d.hexdigest()[:16] for name, d in digests.items()}}
    if "default_piecewise" in methods:
        summary["default_time_by_length"] = time_by_length()
    if args.stirring:
        summary["stirring"] = stirring(methods, args.stirring, args.stirring_seed)
    print(json.dumps(summary))


def time_by_length(repeats: int = 3) -> dict:
    """Median seconds of the default method against the length (synthetic, noise 0.005)."""
    out = {}
    for n_motions in (14, 28, 56, 120):
        t, X, _ = motion_sequence(n_motions=n_motions, noise=0.005, seed=1)
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            Segmenter().fit(t, X)
            times.append(time.perf_counter() - start)
        out[str(len(t))] = float(np.median(times))
        print(f"default, {len(t):5d} samples: {out[str(len(t))]:.3f} s", flush=True)
    return out


def stirring(methods: dict, n: int, first: int = 1000) -> dict:
    """F1 (tolerance 5 % of the recording) on ``n`` stirring recordings from seed ``first`` on,
    joints and pose."""
    from sim.noise import SensorModel
    from sim.stirring import record_stirring

    seeds = range(first, first + n)
    perfect = [record_stirring(seed) for seed in seeds]
    mocap = [record_stirring(seed, position_std=SensorModel().position_std) for seed in seeds]
    out = {}
    for channel, recordings, field in (("q", perfect, "q"), ("pose", perfect, "pose"), ("pose_mocap", mocap, "pose")):
        for name, fn in methods.items():
            f1s, counts, times = [], [], []
            for seed, r in zip(seeds, recordings):
                start = time.perf_counter()
                found = fn(r.t, getattr(r, field), seed)
                times.append(time.perf_counter() - start)
                f1s.append(boundary_f1(found, r.boundaries, int(0.05 * len(r.t)))[0])
                counts.append(len(found))
            out[f"{channel}_{name}"] = {"f1": float(np.mean(f1s)), "f1_per_recording": [round(f, 3) for f in f1s],
                                        "seeds": [seeds[0], seeds[-1]],
                                        "boundaries_found_median": float(np.median(counts)),
                                        "samples_median": float(np.median([len(r.t) for r in recordings])),
                                        "seconds_median": float(np.median(times))}
            print(f"stirring, {channel:10s} {name:20s} F1 {np.mean(f1s):.2f} ({np.median(counts):.0f} boundaries "
                  f"for 2, {np.median(times):.2f} s)", flush=True)
    return out


if __name__ == "__main__":
    main()
