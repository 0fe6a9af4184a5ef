"""The benchmark scripts compute what the commands they measure compute: the CPU kernels are fixed
before NumPy is imported (skilligent/numerics.py), as in every process the project starts."""
from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

from skilligent.numerics import BLAS_KERNEL, can_pin

BENCHMARKS = Path(__file__).resolve().parent.parent / "benchmarks"
SCRIPTS = sorted(p for p in BENCHMARKS.glob("*.py") if not p.name.startswith("_"))


def _first_imports(path: Path) -> list[str]:
    """The top-level packages a script imports, in the order of its lines (inside functions too)."""
    names = []
    nodes = [n for n in ast.walk(ast.parse(path.read_text())) if isinstance(n, (ast.Import, ast.ImportFrom))]
    for node in sorted(nodes, key=lambda n: n.lineno):
        if isinstance(node, ast.Import):
            names += [a.name.split(".")[0] for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.append(node.module.split(".")[0])
    return [n for n in names if n != "__future__"]


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_every_benchmark_imports_the_pin_before_numpy(script):
    names = _first_imports(script)
    first_project = next(k for k, n in enumerate(names) if n in ("_path", "skilligent", "numpy", "sim", "motion",
                                                                  "affordance", "graphs", "pybullet"))
    assert names[first_project] in ("_path", "skilligent"), f"{script.name} imports {names[first_project]} first"


def test_the_path_module_pins_the_kernels_in_a_fresh_process():
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")}
    code = "import sys; sys.path.insert(0, sys.argv[1]); import _path, numpy, os; print(os.environ.get('OPENBLAS_CORETYPE'))"
    out = subprocess.run([sys.executable, "-c", code, str(BENCHMARKS)], env=env, capture_output=True, text=True,
                         check=True).stdout.strip()
    # Where the machine cannot run the pinned kernels, nothing is set (skilligent.numerics).
    assert out == (BLAS_KERNEL if can_pin() else "None")
