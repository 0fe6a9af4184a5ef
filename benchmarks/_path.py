"""Imported first by every benchmark script: this folder holds scripts named like the packages
they measure (affordance.py, sim.py), so it must not stay first on the import path."""
import os
import sys

_here = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _here]
