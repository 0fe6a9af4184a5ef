"""The paper's report from the campaign's JSON alone (``skilligent paper --plot-only DIR``).

``DIR/report.md`` holds every table, with the figures (PNG) beside it; every number in it comes
from ``DIR/results.json``, so the report can be rebuilt, and checked, from that file.
"""
from __future__ import annotations

import json
from pathlib import Path

from modelio import atomic_write_text


def write_report(out: str | Path) -> Path:
    """Write ``out/report.md`` and its figures from ``out/results.json``; returns the report's path."""
    out = Path(out)
    results = json.loads((out / "results.json").read_text())
    figures = {"perturbations": _plot_bars(results["perturbations_pooled"], out / "perturbations.png"),
               "decay": _plot_lines([float(d) for d in results["decay"]],
                                    {name: [results["decay"][d][name] for d in results["decay"]]
                                     for name in next(iter(results["decay"].values()), {})}, "decay d",
                                    out / "decay.png"),
               "training": _plot_lines([int(n) for n in results.get("training", {})],
                                       {label: [p[key] for p in results.get("training", {}).values()]
                                        for key, label in TRAINING}, "demonstrations learned from",
                                       out / "training.png"),
               "graphs": _plot_bars({f"{t}, {n}": s for t, per in results.get("graphs", {}).items()
                                     for n, s in per.items()}, out / "graphs.png"),
               "quality": _plot_reliability(results.get("quality", {}), out / "reliability.png")}
    lines = [f"# {results['campaign']['name']}", ""]
    if results["campaign"].get("quick"):
        lines += ["**Quick campaign** (`--quick`): a smoke run of every step, too small to be a result.", ""]
    lines += _table_one(results) + _perturbations(results, figures["perturbations"]) + _decay(results, figures["decay"])
    lines += _graphs(results, figures["graphs"]) + _training(results, figures["training"])
    lines += _quality(results, figures["quality"])
    path = out / "report.md"
    atomic_write_text(path, "\n".join(lines))
    return path


def _rate(s: dict) -> str:
    lo, hi = s["interval_95"]
    return f"{s['successes']} of {s['trials']} ({s['rate']:.0%}, {lo:.0%}-{hi:.0%})"


def _table_one(results: dict) -> list[str]:
    paper = results["paper"]
    lines = ["## Table I: tuples and effect clusters", "",
             "| demo seed | demos | tuples | clusters | affordances | purity vs teacher labels "
             "| purity vs learned primitives |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for seed, t in results["table1"].items():
        lines.append(f"| {seed} | {t['demos']} | {t['tuples']} | {t['clusters']} | {t['affordances']} | "
                     f"{t['purity_teacher']:.3f} | {t['purity_primitives']:.3f} |")
    lines += ["", f"The paper: {paper['tuples']} tuples, {paper['clusters']} clusters.", ""]
    seed, t = next(iter(results["table1"].items()))
    lines += [f"Clusters of demo seed {seed} (pattern order: {', '.join(t['variables'])}):", "",
              "| cluster | count | effect pattern | primitives | teacher labels | affordance |",
              "| --- | --- | --- | --- | --- | --- |"]
    for r in t["rows"]:
        prims = ", ".join(f"{k} x{v}" for k, v in r["primitives"].items())
        teach = ", ".join(f"{k} x{v}" for k, v in r["teacher_labels"].items())
        lines.append(f"| {r['cluster']} | {r['count']} | `{r['pattern']}` | {prims} | {teach} | "
                     f"{'yes' if r['affordance'] else 'no (fewer than 3 tuples of one primitive)'} |")
    return lines + [""]


def _perturbations(results: dict, figure: str | None) -> list[str]:
    seeds = list(results["perturbations"])
    pooled = results["perturbations_pooled"]
    lines = ["## Perturbations: every scenario, models of every demo seed", "",
             "| scenario | " + " | ".join(f"seed {s}" for s in seeds) + " | pooled (95 % interval) |",
             "| --- |" + " --- |" * (len(seeds) + 1)]
    for name, s in pooled.items():
        per = [results["perturbations"][k].get(name) for k in seeds]
        cells = [f"{p['successes']}/{p['trials']}" if p else "-" for p in per]
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {_rate(s)} |")
    return lines + ([""] + ([f"![success per scenario]({figure})", ""] if figure else []))


def _decay(results: dict, figure: str | None) -> list[str]:
    decays = list(results["decay"])
    names = list(next(iter(results["decay"].values()), {}))
    lines = ["## Sensitivity of MVP's decay d (first demo seed's models)", "",
             "| d | " + " | ".join(names) + " |", "| --- |" + " --- |" * len(names)]
    for d in decays:
        lines.append(f"| {d} | " + " | ".join(_rate(results["decay"][d][n]) for n in names) + " |")
    return lines + ([""] + ([f"![success against the decay d]({figure})", ""] if figure else []))


def _graphs(results: dict, figure: str | None) -> list[str]:
    graphs = results.get("graphs", {})
    if not graphs:
        return []
    names = list(next(iter(graphs.values())))
    lines = ["## Fig. 9(b): the paper's motivation-graph types (first demo seed's models)", "",
             "Letter graphs over the learned options (`graphs/` of the models; the mapping and how it was made are in "
             "each file).", "", "| graph type | " + " | ".join(names) + " | mean rate |",
             "| --- |" + " --- |" * (len(names) + 1)]
    for t, per in graphs.items():
        mean = sum(per[n]["rate"] for n in names) / len(names)
        lines.append(f"| {t} | " + " | ".join(_rate(per[n]) for n in names) + f" | {mean:.0%} |")
    lines += ["", f"The paper: above {results['paper']['graphs_average']:.0%} on average, abnormal graphs included.", ""]
    return lines + ([f"![success per graph type and scenario]({figure})", ""] if figure else [])


TRAINING = (("task", "the whole task"), ("approach", "the approach to the teabag, alone"))


def _training(results: dict, figure: str | None) -> list[str]:
    curve = results.get("training", {})
    if not curve:
        return []
    lines = ["## Fig. 9(a): success against the number of demonstrations (first demo seed's demos)", "",
             "Models learned from random subsets of the demonstrations; the approach runs the options of the "
             "paper's b) alone, with no inference, and succeeds if the teacher's grasp begun where it ended takes "
             "hold of the teabag.", "", "| demonstrations | subsets | " + " | ".join(t for _, t in TRAINING) + " |",
             "| --- | --- |" + " --- |" * len(TRAINING)]
    for n, point in curve.items():
        lines.append(f"| {n} | {len(point['subsets'])} | " + " | ".join(_rate(point[k]) for k, _ in TRAINING) + " |")
    return lines + ([""] + ([f"![success against the number of demonstrations]({figure})", ""] if figure else []))


def _quality(results: dict, figure: str | None) -> list[str]:
    quality = results.get("quality", {})
    if not quality:
        return []
    lines = ["## Affordance quality on held-out placements (every demo seed)", "",
             "Learned from the first 70 % of a seed's placements, judged on the demonstrations of the others. "
             "Calibration: expected calibration error of the action probability P(effect | Z, a), raw and through "
             "the map learning writes (`calibration.yaml`). Hidden nodes: contact and weight removed from the "
             "evidence, the most probable state of each one's hidden node against the sensor's reading (the lowest "
             "variable's accuracy). Effect prediction: the most probable option's effect pattern against the "
             "observed one, beside each primitive's most common pattern.", "",
             "| demo seed | held-out tuples | ECE, raw | ECE, calibrated | hidden nodes, lowest | effect prediction "
             "| majority baseline |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for seed, q in quality.items():
        if "error" in q:
            lines.append(f"| {seed} | not measured: {q['error']} | | | | | |")
            continue
        low = min(q["hidden_nodes"].items(), key=lambda kv: kv[1]["accuracy"])
        e = q["effect_prediction"]
        lines.append(f"| {seed} | {q['held_out_tuples']} | {q['calibration']['ece']:.3f} | "
                     f"{q['calibration_isotonic']['ece']:.3f} | {low[1]['accuracy']:.3f} ({low[0]}) | "
                     f"{e['accuracy']:.3f} | {e['majority_baseline']:.3f} |")
    floors = next((q["floor_values"] for q in quality.values() if "floor_values" in q), None)
    if floors:
        lines += ["", f"Floors: ECE at most {floors['ece']}, hidden nodes at least {floors['hidden_nodes']} "
                  "per variable.", ""]
    return lines + ([f"![reliability diagrams]({figure})", ""] if figure else [])


def _plot_reliability(quality: dict, path: Path) -> str | None:
    """Reliability diagrams of every demo seed: observed frequency against predicted probability,
    raw and calibrated."""
    plt = _pyplot()
    measured = {s: q for s, q in quality.items() if "error" not in q}
    if plt is None or not measured:
        return None
    fig, axes = plt.subplots(1, 2, figsize=(9, 4), sharey=True)
    for ax, key, title in zip(axes, ("calibration", "calibration_isotonic"), ("raw", "calibrated")):
        ax.plot([0, 1], [0, 1], color="0.6", lw=1, ls="--")
        for seed, q in measured.items():
            d = q[key]["diagram"]
            ax.plot([b["predicted"] for b in d], [b["observed"] for b in d], marker="o", label=f"seed {seed}")
        ax.set_title(f"P(effect | Z, a), {title}")
        ax.set_xlabel("predicted")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1.02)
    axes[0].set_ylabel("observed frequency")
    axes[1].legend(fontsize=8)
    return _save(plt, fig, path)


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # the figures are optional: pip install -e '.[plot]'
        return None
    return plt


def _plot_bars(pooled: dict, path: Path) -> str | None:
    """Success rates as horizontal bars with their 95 % intervals."""
    plt = _pyplot()
    if plt is None or not pooled:
        return None
    names = list(pooled)
    rates, err = _rates_and_errors([pooled[n] for n in names])
    fig, ax = plt.subplots(figsize=(8, 0.4 * len(names) + 1.5))
    ax.barh(names, rates, xerr=err, color="#4c72b0", capsize=3)
    ax.set_xlim(0, 1.02)
    ax.set_xlabel("success (95 % Wilson interval)")
    ax.invert_yaxis()
    return _save(plt, fig, path)


def _plot_lines(xs: list[float], series: dict[str, list[dict]], xlabel: str, path: Path) -> str | None:
    """Success rates against ``xs``, one line with 95 % intervals per series."""
    plt = _pyplot()
    if plt is None or not xs or not series:
        return None
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, summaries in series.items():
        rates, err = _rates_and_errors(summaries)
        ax.errorbar(xs, rates, yerr=err, marker="o", capsize=3, label=name)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("success (95 % Wilson interval)")
    ax.legend()
    return _save(plt, fig, path)


def _rates_and_errors(summaries: list[dict]) -> tuple[list[float], list[list[float]]]:
    """Rates and their interval's distances below and above, as matplotlib's error bars take them."""
    rates = [s["rate"] for s in summaries]
    return rates, [[r - s["interval_95"][0] for r, s in zip(rates, summaries)],
                   [s["interval_95"][1] - r for r, s in zip(rates, summaries)]]


def _save(plt, fig, path: Path) -> str:
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path.name
