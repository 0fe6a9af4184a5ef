"""Campaign files: what the paper's experiments run (``experiments/paper.yaml``).

``format: skilligent.campaign/1``::

    name: the paper's experiments
    demos: {seeds: [0, 1, 2, 3, 4], configs: 10, per_config: 5}
    perturbations: {scenarios: sim/scenarios, trials: 50, placement_seeds: [1000]}
    decay: {values: [0.1, 0.5, 0.9], scenarios: [sim/scenarios/nominal.yaml], trials: 30, placement_seeds: [1000]}
    graphs: {types: [type1, type2, type3, type4], scenarios: [...], trials: 30, placement_seeds: [1000]}
    training: {sizes: [5, 10, 20, 30, 40, 50], subsets: 3, scenarios: [...], trials: 30, placement_seeds: [1000]}
    quick: {demos: {...}, perturbations: {...}, decay: {...}}   # --quick: replaces those keys

``scenarios`` is a folder (every ``*.yaml`` in it) or a list of files, relative to the campaign
file's repository (the folder holding ``experiments/``) unless absolute. Placement seeds are
report seeds (1000 and above: docs/results.md, "Protocol"); nothing here tunes anything.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from modelio import Fields, read_mapping

FORMAT = "skilligent.campaign/1"
SECTIONS = ("demos", "perturbations", "decay", "graphs", "training")
GRAPH_TYPES = ("type1", "type2", "type3", "type4")  # the paper's Fig. 9(b) (skilligent.graph_types)


@dataclass(frozen=True)
class Campaign:
    name: str
    demo_seeds: tuple[int, ...]
    configs: int
    per_config: int
    scenarios: tuple[str, ...]  # the perturbation table's scenario files
    trials: int
    placement_seeds: tuple[int, ...]
    decays: tuple[float, ...]
    decay_scenarios: tuple[str, ...]
    decay_trials: int
    decay_placement_seeds: tuple[int, ...]
    graph_types: tuple[str, ...]
    graph_scenarios: tuple[str, ...]
    graph_trials: int
    graph_placement_seeds: tuple[int, ...]
    training_sizes: tuple[int, ...] = ()  # Fig. 9(a): models from this many of the first seed's demos
    training_subsets: int = 0  # random subsets per size
    training_scenarios: tuple[str, ...] = ()  # the whole task's scenarios
    training_trials: int = 0
    training_placement_seeds: tuple[int, ...] = ()
    quick: bool = False

    def as_dict(self) -> dict:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


def load_campaign(path: str | os.PathLike, quick: bool = False) -> Campaign:
    """Read and validate a campaign file; ``quick`` applies its ``quick`` block. Errors name the
    file and the field."""
    path = Path(path)
    data = read_mapping(path)
    top = Fields(data, str(path)).require_format(FORMAT).only(("format", "name", "quick", *SECTIONS))
    sections = {s: dict(top.sub(s).data) for s in SECTIONS}
    if quick:
        q = top.sub("quick")
        for s in SECTIONS:
            if q.has(s):
                sections[s].update(q.sub(s).data)
    root = path.resolve().parent.parent  # the repository holding experiments/
    demos = Fields(sections["demos"], str(path), "demos")
    pert = Fields(sections["perturbations"], str(path), "perturbations")
    decay = Fields(sections["decay"], str(path), "decay")
    graphs = Fields(sections["graphs"], str(path), "graphs")
    training = Fields(sections["training"], str(path), "training")
    types = graphs.raw("types")
    if not (isinstance(types, list) and types and all(t in GRAPH_TYPES for t in types)):
        raise graphs.error(f"expected a list of graph types among {list(GRAPH_TYPES)}", "types")
    configs, per_config = demos.integer("configs", minimum=1), demos.integer("per_config", minimum=1)
    return Campaign(
        name=top.string("name"),
        demo_seeds=_integers(demos, "seeds"),
        configs=configs,
        per_config=per_config,
        scenarios=_scenarios(pert, root),
        trials=pert.integer("trials", minimum=1),
        placement_seeds=_integers(pert, "placement_seeds", (1000,)),
        decays=tuple(_decays(decay)),
        decay_scenarios=_scenarios(decay, root),
        decay_trials=decay.integer("trials", minimum=1),
        decay_placement_seeds=_integers(decay, "placement_seeds", (1000,)),
        graph_types=tuple(types),
        graph_scenarios=_scenarios(graphs, root),
        graph_trials=graphs.integer("trials", minimum=1),
        graph_placement_seeds=_integers(graphs, "placement_seeds", (1000,)),
        training_sizes=_sizes(training, configs * per_config),
        training_subsets=training.integer("subsets", minimum=1),
        training_scenarios=_scenarios(training, root),
        training_trials=training.integer("trials", minimum=1),
        training_placement_seeds=_integers(training, "placement_seeds", (1000,)),
        quick=quick,
    )


def _sizes(f: Fields, demos: int) -> tuple[int, ...]:
    sizes = _integers(f, "sizes")
    if any(not 1 <= n <= demos for n in sizes):
        raise f.error(f"expected sizes between 1 and the {demos} demonstrations of a demo seed", "sizes")
    return tuple(sorted(set(sizes)))


def _integers(f: Fields, key: str, default=...) -> tuple[int, ...]:
    raw = f.raw(key, list(default) if default is not ... else ...)
    if not (isinstance(raw, list) and raw and all(isinstance(x, int) and not isinstance(x, bool) for x in raw)):
        raise f.error("expected a non-empty list of integers", key)
    return tuple(raw)


def _decays(f: Fields) -> list[float]:
    raw = f.raw("values")
    if not (isinstance(raw, list) and raw and all(isinstance(x, (int, float)) and 0 < x < 1 for x in raw)):
        raise f.error("expected a non-empty list of decays in (0, 1)", "values")
    return [float(x) for x in raw]


def _scenarios(f: Fields, root: Path) -> tuple[str, ...]:
    raw = f.raw("scenarios")
    items = [raw] if isinstance(raw, str) else raw
    if not (isinstance(items, list) and items and all(isinstance(x, str) for x in items)):
        raise f.error("expected a folder or a list of scenario files", "scenarios")
    out = []
    for item in items:
        p = Path(item) if Path(item).is_absolute() else root / item
        found = sorted(p.glob("*.yaml")) if p.is_dir() else [p]
        missing = [q for q in found if not q.is_file()]
        if missing or not found:
            raise f.error(f"no scenario file at {missing[0] if missing else p}", "scenarios")
        out += [str(q) for q in found]
    return tuple(out)
