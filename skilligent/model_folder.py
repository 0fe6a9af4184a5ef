"""The model folder the pipeline writes and the agent will read.

```
MODELS/
  manifest.yaml            # versions, seed, hash of the demos, variables, weight levels, agents, files
  library/                 # motion library: library.yaml + primitives/*.yaml (DMPs)
  affordances/affNN.yaml   # one hybrid BN per effect cluster
  calibration.yaml         # the action probability's monotone calibration map (affordance.calibration)
  graph.graphml, graph.yaml, graph.dot   # motivation graph over options "affNN/mKK"
  table.txt                # the clusters, like the paper's Table I
  skills.yaml              # per primitive: goal frame and offset, orientation, gripper, duration,
                           # the entity relations it keeps (skilligent.clearance)
```
"""
from __future__ import annotations

import platform
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

import skilligent
from affordance.calibration_file import save_calibration
from affordance.files import save_affordance, variable_to_dict
from graphs import learn_motivation_graph
from graphs.files import to_dot, write_graphml, write_yaml
from modelio import atomic_write_text, replace_folder, write_mapping
from motion.library_file import save_library
from skilligent.decision import option_id
from skilligent.skills import EE, load_skills, save_skills
from skilligent.pipeline import JOINTS, LearnedModels, demos_hash, demos_physics, demos_sensors, gripper_scale

FORMAT = "skilligent.models/1"


def motivation_graph(models: LearnedModels) -> nx.DiGraph:
    attrs = {option_id(a.name, act): {"affordance": a.name, "primitive": act, "model": f"affordances/{a.name}.yaml",
                                 "pattern": a.cluster["pattern"]}
             for a in models.learner.affordances_ for act in a.actions}
    return learn_motivation_graph(models.sequences, attrs)


def table_text(learner) -> str:
    """Table I, and which clusters became affordances (the others have too few tuples)."""
    kept = ", ".join(a.name for a in learner.affordances_)
    return (learner.clustering_.table() + f"\n{len(learner.affordances_)} affordances (clusters with at least "
            f"{learner.min_support} tuples of one primitive): {kept}\n")


def write_model_folder(out: str | Path, models: LearnedModels, demos, seed: int) -> Path:
    """Write every learned model as files; returns the manifest's path.

    The folder is written whole or not at all: into a sibling temporary folder, which then takes
    the place of ``out`` (an earlier folder there is replaced, none of its files left behind; an
    interruption leaves the earlier folder as it was)."""
    return replace_folder(out, lambda tmp: _write_files(tmp, models, demos, seed)) / "manifest.yaml"


def _write_files(out: Path, models: LearnedModels, demos, seed: int) -> None:
    save_library(out / "library", models.library, dimensions=JOINTS + ["gripper_command_scaled"],
                 demo_ids=[d.id for d in demos], path_dimensions=EE)
    for aff in models.learner.affordances_:
        save_affordance(out / "affordances" / f"{aff.name}.yaml", aff)
    if models.calibration is not None:
        save_calibration(out / "calibration.yaml", models.calibration)
    graph = motivation_graph(models)
    write_graphml(out / "graph.graphml", graph)
    write_yaml(out / "graph.yaml", graph)
    atomic_write_text(out / "graph.dot", to_dot(graph))
    atomic_write_text(out / "table.txt", table_text(models.learner))
    save_skills(out / "skills.yaml", models.skills)
    import numpy, pgmpy, pybullet, scipy, sklearn  # noqa: E401 - versions for the manifest

    sensors = demos_sensors(demos)
    manifest = {
        "format": FORMAT,
        "seed": int(seed),
        "demos": {"count": len(demos), "sha256": demos_hash(demos), "ids": [d.id for d in demos]},
        # The physics the demos were recorded in: evaluation runs the models in the same world.
        "world": demos_physics(demos),
        "versions": {"skilligent": skilligent.__version__, "python": platform.python_version(),
                     "numpy": numpy.__version__, "scipy": scipy.__version__, "scikit-learn": sklearn.__version__,
                     "networkx": nx.__version__, "pgmpy": pgmpy.__version__,
                     "pybullet": str(getattr(pybullet, "__version__", "unknown"))},
        "variables": [variable_to_dict(v) for v in models.variables],
        "weight_levels_kg": {k: [float(x) for x in lv.thresholds] for k, lv in models.levels.items()},
        # Entities no demonstration moved: one that moves is someone else (skilligent.clearance).
        "agents": list(models.agents),
        # The sensors the demos were recorded with (sim.noise): evaluation reads through the same.
        **({"sensors": sensors} if sensors else {}),
        # The primitives' last dimension is the gripper command times this (the representative demo's).
        "gripper_scale": gripper_scale(demos[models.library.representative_]),
        "files": {"library": "library/library.yaml",
                  "affordances": sorted(f"affordances/{a.name}.yaml" for a in models.learner.affordances_),
                  "graph": "graph.graphml", "table": "table.txt",
                  "skills": "skills.yaml",
                  **({"calibration": "calibration.yaml"} if models.calibration is not None else {})},
        "summary": {"primitives": len(models.library.primitives_), "tuples": len(models.tuples),
                    "affordances": len(models.learner.affordances_),
                    "label_purity": round(float(models.learner.clustering_.purity_), 4),
                    "nominal_sequence": graph.graph["nominal"]},
    }
    write_mapping(out / "manifest.yaml", manifest)


@dataclass
class ModelFolder:
    """Everything a model folder holds, loaded and cross-checked."""

    manifest: dict
    library: object
    affordances: list
    graph: nx.DiGraph
    skills: dict
    calibration: object = None  # affordance.calibration.ProbabilityCalibration; None in older folders

    @property
    def gripper_scale(self) -> float:
        return float(self.manifest["gripper_scale"])

    @property
    def physics(self) -> dict:
        """The world's physics settings the models were learned in (sim.physics)."""
        from sim.physics import physics_settings

        return physics_settings(self.manifest.get("world"))

    def with_graph(self, path: str | Path) -> "ModelFolder":
        """These models with another motivation graph (a file written by hand: one of the paper's
        graph types, :mod:`graphs.letters`); every node must be one of the models' options."""
        from dataclasses import replace

        from graphs.files import read_graph
        from modelio import ModelFileError

        G = read_graph(path)
        options = {option_id(a.name, act) for a in self.affordances for act in a.actions}
        unknown = sorted(n for n in G.nodes if n not in options)
        if unknown:
            raise ModelFileError(f"names options the models do not have: {unknown[:3]}", str(path), "mapping")
        return replace(self, graph=G)

    @property
    def weight_levels(self) -> dict[str, list[float]]:
        return self.manifest.get("weight_levels_kg", {})

    @property
    def sensors(self):
        """The sensor model the demos were recorded with (sim.noise; perfect for demos recorded
        before noise existed): evaluation reads the world through the same sensors."""
        from sim.noise import SensorModel

        return SensorModel.from_dict(self.manifest.get("sensors"))

    @property
    def agents(self) -> list[str]:
        """Entities that move of their own accord (none in a folder written before they were learned)."""
        return list(self.manifest.get("agents", []))


def load_model_folder(folder: str | Path) -> ModelFolder:
    """Read a model folder; every file is validated, and the graph must name only affordances that
    exist and the affordances must share the manifest's variables. Errors name the file and field."""
    from affordance.files import load_affordance
    from graphs.files import read_graphml
    from modelio import ModelFileError, read_fields
    from motion.library_file import load_library

    folder = Path(folder)
    path = folder / "manifest.yaml"
    top = read_fields(path, FORMAT)
    from sim.physics import read_physics

    read_physics(top)  # validated here, so that a bad setting names the manifest
    files = top.sub("files")
    library = load_library(folder / Path(files.string("library")).parent)
    rels = files.raw("affordances")
    if not isinstance(rels, list) or not rels or not all(isinstance(r, str) and r for r in rels):
        raise files.error("expected a non-empty list of affordance file names", "affordances")
    affordances = [load_affordance(folder / rel) for rel in rels]
    variables = top.raw("variables")
    if not isinstance(variables, list) or not all(isinstance(v, dict) and isinstance(v.get("name"), str)
                                                  for v in variables):
        raise top.error("expected a list of variables, each with a name", "variables")
    names = [v["name"] for v in variables]
    for rel, aff in zip(rels, affordances):
        if [v.name for v in aff.variables] != names:
            raise ModelFileError("its variables differ from the manifest's", str(folder / rel), "variables")
    graph = read_graphml(folder / files.string("graph"))
    entities = sorted({n.rsplit("_", 1)[0] for n in names})
    # Nodes are options ("aff05/m12") or affordances ("aff05", its own primitive).
    known = {a.name for a in affordances} | {option_id(a.name, act) for a in affordances for act in a.actions}
    unknown = sorted(set(graph.nodes) - known)
    if unknown:
        raise ModelFileError(f"nodes that are no affordance or option of one: {unknown[:5]}",
                             str(folder / files.string("graph")))
    # Entity-pair distances (skilligent.relations) are the distance variables of no single entity.
    single = {n.rsplit("_", 1)[0] for n in names if not n.endswith("_distance")}
    pairs = [n for n in names if n.endswith("_distance") and n.rsplit("_", 1)[0] not in single]
    skills = load_skills(folder / files.string("skills"), frames=["world", "start", *entities], pairs=pairs)
    agents = top.raw("agents", [])
    tracked = sorted(single)
    if not isinstance(agents, list) or any(a not in tracked for a in agents):
        raise top.error(f"expected a list of entities among {', '.join(tracked)}", "agents")
    unknown = sorted({s.primitive for s in skills.values()} - {p.name for p in library.primitives_})
    if unknown:
        raise ModelFileError(f"skills of unknown primitives {unknown[:5]}", str(folder / files.string("skills")),
                             "skills")
    missing = sorted({p.name for p in library.primitives_} - set(skills))
    if missing:
        raise ModelFileError(f"no skill for primitives {missing[:5]}", str(folder / files.string("skills")), "skills")
    calibration = None
    if files.has("calibration"):
        from affordance.calibration_file import load_calibration

        calibration = load_calibration(folder / files.string("calibration"))
    return ModelFolder(top.data, library, affordances, graph, skills, calibration)
