"""Imported first by every benchmark script: this folder holds scripts named like the packages
they measure (affordance.py, sim.py), so it must not stay first on the import path."""
import os
import sys

_here = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _here]

# The CPU kernels are fixed before NumPy is first imported (skilligent/numerics.py), so a benchmark
# computes the same numbers as the command it measures: learning unpinned wrote other bytes than
# `skilligent learn` on the same demos.
import skilligent  # noqa: E402,F401
