"""The CPU kernels are fixed before NumPy is imported, in the tests and in what the CLI starts."""
import os
import subprocess
import sys

import pytest

from skilligent.numerics import BLAS_KERNEL, can_pin


pinned = pytest.mark.skipif(not can_pin(), reason="this CPU keeps its own kernels")


@pinned
def test_this_process_runs_the_kernel_its_environment_names():
    """The conftest pinned it before NumPy's first import (a variable set by hand wins)."""
    import numpy as np  # noqa: F401  (loads the BLAS)
    from threadpoolctl import threadpool_info

    kernels = {d.get("architecture") for d in threadpool_info() if d.get("internal_api") == "openblas"}
    assert kernels == {os.environ["OPENBLAS_CORETYPE"]}


@pinned
def test_importing_the_package_first_pins_the_kernels_of_a_fresh_process():
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")}
    code = ("import skilligent, numpy, os; from threadpoolctl import threadpool_info; "
            "print(os.environ['OPENBLAS_CORETYPE'], [d.get('architecture') for d in threadpool_info()])")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    assert out.split()[0] == BLAS_KERNEL and BLAS_KERNEL in out.split(" ", 1)[1]


@pinned
def test_numpy_imported_first_is_warned_of_unless_the_pins_were_already_set():
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")}
    code = "import warnings; warnings.simplefilter('always'); import numpy, skilligent"
    late = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert "not pinned" in late.stderr and "OPENBLAS_CORETYPE" in late.stderr
    inherited = subprocess.run([sys.executable, "-c", code], env={**env, "OPENBLAS_CORETYPE": BLAS_KERNEL,
                                                                   "NPY_DISABLE_CPU_FEATURES": "X86_V4"},
                               capture_output=True, text=True, check=True)
    assert "not pinned" not in inherited.stderr
    first = subprocess.run([sys.executable, "-c", "import warnings; warnings.simplefilter('always'); "
                            "import skilligent, numpy"], env=env, capture_output=True, text=True, check=True)
    assert "not pinned" not in first.stderr
