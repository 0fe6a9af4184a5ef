"""Learning benchmark: seconds to learn a model folder from a demo folder, by stage, and whether
the files equal a reference folder's.

Runs ``skilligent learn``'s pipeline (``learn_models`` and ``write_model_folder``) in this process,
so one core; the stages' times come from its progress messages. With ``--compare`` the written
files are compared byte for byte with that folder (the committed models were learned from
``skilligent demos --seed 0``; hand-written subfolders such as ``graphs/`` are not learned and
are skipped). Prints one JSON object as its last line.

    python benchmarks/learning.py --demos DEMOS [--compare models/tea_service]
"""
from __future__ import annotations

import argparse
import filecmp
import json
import tempfile
import time
from pathlib import Path

import _path  # noqa: F401  (keeps this folder off the import path)

from sim.demo_format import load_demo_folder
from skilligent.model_folder import write_model_folder
from skilligent.pipeline import learn_models


def differing_files(a: Path, b: Path) -> list[str]:
    """Files of ``a`` missing from ``b`` or different in it (relative paths)."""
    out = []
    for path in sorted(a.rglob("*")):
        if path.is_file():
            rel = path.relative_to(a)
            other = b / rel
            if not other.is_file() or not filecmp.cmp(path, other, shallow=False):
                out.append(str(rel))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--demos", required=True)
    parser.add_argument("--compare", default=None, help="a model folder the result should equal")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    start = time.perf_counter()
    marks = [("loading the demos", start)]  # (stage, when it began)
    demos = load_demo_folder(args.demos)
    models = learn_models(demos, seed=args.seed, progress=lambda stage: marks.append((stage, time.perf_counter())))
    marks.append(("writing the model folder", time.perf_counter()))
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "models"
        write_model_folder(out, models, demos, args.seed)
        total = time.perf_counter() - start
        differing = differing_files(out, Path(args.compare)) if args.compare else None
    ends = [at for _, at in marks[1:]] + [start + total]
    stages = {name: round(end - at, 2) for (name, at), end in zip(marks, ends)}
    result = {"benchmark": "learning", "demos": len(demos), "seconds": round(total, 2), "stages": stages,
              "primitives": len(models.library.primitives_), "affordances": len(models.learner.affordances_)}
    if differing is not None:
        result["compared_with"] = args.compare
        result["identical"] = not differing
        result["differing_files"] = differing[:20]
    print(f"learned {result['primitives']} primitives, {result['affordances']} affordances from {len(demos)} demos "
          f"in {total:.1f} s" + ("" if differing is None else f"; identical to {args.compare}: {not differing}"))
    print(json.dumps(result))


if __name__ == "__main__":
    main()
