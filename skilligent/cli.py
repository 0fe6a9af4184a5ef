"""Command line: thin verbs over the pipeline."""
from __future__ import annotations

import argparse
import sys


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="skilligent", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="segment synthetic demonstrations, learn DMPs, write files and plots")
    demo.add_argument("--out", default="out", help="output folder")
    demo.add_argument("--seed", type=int, default=0)
    demo.add_argument("--demos", type=int, default=5, help="number of demonstrations")
    demo.add_argument("--noise", type=float, default=0.005, help="sensor noise, rad")
    args = parser.parse_args(argv)
    if args.command == "demo":
        from skilligent.motion_demo import run_motion_demo

        run_motion_demo(args.out, seed=args.seed, n_demos=args.demos, noise=args.noise)
    return 0


if __name__ == "__main__":
    sys.exit(main())
