"""The paper's four motivation-graph types (Fig. 9b) as letter graphs over a model's options.

The letter sequences are the paper's, written here by hand; the mapping of each letter onto the
model's options is made from data and written into each file with how it was made: every option
of the model's nominal sequence takes the teacher's label that its primitive's segments carry most
often (the teacher's segment holding each segment's middle sample, from the demos' ``truth/``:
ground truth, read to build an experiment's input, never by learning), and a letter stands for
the run of nominal options with its label. :mod:`graphs.letters` reads the files.
"""
from __future__ import annotations

from collections import Counter
from pathlib import Path

from modelio import read_mapping, write_mapping

LETTERS = {"a": "initial configuration", "b": "approach teabag", "c": "grasp teabag", "d": "deliver teabag",
           "e": "release teabag", "f": "approach kettle", "g": "grasp kettle", "h": "deliver kettle",
           "i": "tilt kettle", "j": "place kettle", "k": "release kettle", "l": "approach cup", "m": "grasp cup",
           "n": "deliver cup", "o": "release cup (goal configuration)"}
TYPES = {
    "type1": ("type 1: the nominal order", list("bcdefghijklmno")),
    "type2": ("type 2: the steps reordered (b-e, j-m, f-i, o)", list("bcdejklmfghio")),
    "type3": ("type 3: interleaved (n, b, m, c, l, d, k, e, j, f, i, g, h, o)", list("nbmcldkejfigho")),
    "type4": ("type 4: the paper's a) alone, a graph without transitions", []),
}


def letter_of(label: str) -> str:
    """The paper's letter of a teacher label (``approach_teabag`` -> ``b``)."""
    words = label.replace("_", " ")
    return next(k for k, v in LETTERS.items() if v.split(" (")[0] == words)


def mapping(models: Path, demos: Path) -> dict[str, list[str]]:
    library = read_mapping(models / "library" / "library.yaml")
    votes: dict[str, Counter] = {}
    for demo in library["demos"]:
        truth = read_mapping(demos / "truth" / f"{demo['id']}.yaml")["segments"]
        for (a, b), prim in zip(demo["segments"], demo["labels"]):
            mid = (a + b) // 2
            label = next((s["label"] for s in truth if s["start"] <= mid < s["end"]), truth[-1]["label"])
            votes.setdefault(prim, Counter())[label] += 1
    nominal = read_mapping(models / "graph.yaml")["nominal"]
    out: dict[str, list[str]] = {}
    for option in nominal:
        label = votes[option.split("/")[1]].most_common(1)[0][0]
        out.setdefault(letter_of(label), []).append(option)
    return out


METHOD = ("each option of the model's nominal sequence takes the teacher label its primitive's segments carry "
          "most often (the truth segment holding each segment's middle sample); a letter stands for the options "
          "with its label, in nominal order (skilligent/graph_types.py)")


def write_graph_types(models: str | Path, demos: str | Path) -> list[Path]:
    """Write ``models/graphs/type1.yaml`` ... ``type4.yaml``; returns their paths."""
    models = Path(models)
    m = mapping(models, Path(demos))
    (models / "graphs").mkdir(exist_ok=True)
    paths = []
    for name, (title, sequence) in TYPES.items():
        paths.append(models / "graphs" / f"{name}.yaml")
        # A letter no nominal option carries (models from a few demos) drops out of the sequence, said in the file.
        unmapped = [x for x in sequence if x not in m]
        write_mapping(paths[-1], {"format": "skilligent.letter-graph/1", "name": title, "letters": LETTERS,
                                  "mapping": m, "mapping_method": METHOD, "goal": "o",
                                  "sequence": [x for x in sequence if x in m],
                                  **({"unmapped": unmapped} if unmapped else {})})
    return paths
