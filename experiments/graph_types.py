"""Write the paper's four motivation-graph types (Fig. 9b) over a model's options.

    python experiments/graph_types.py --models models/tea_service --demos DEMOS

See :mod:`skilligent.graph_types` for the letters, the sequences and how the mapping is made.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from skilligent.graph_types import write_graph_types  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", default="models/tea_service")
    parser.add_argument("--demos", required=True, help="the demos the models were learned from (with truth/)")
    args = parser.parse_args()
    for path in write_graph_types(args.models, args.demos):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
