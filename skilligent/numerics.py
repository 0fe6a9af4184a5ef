"""The same numbers on every x86-64 machine: which CPU kernels numpy and its BLAS may pick.

NumPy's OpenBLAS picks its kernels for the CPU it finds (Haswell, SkylakeX, Zen, ...), and the
kernels sum in different orders: the last bits of a dot product differ from one machine to the
next. The teacher, the learner and the closed loop all multiply small matrices, and a closed loop
amplifies a last-bit difference into another trajectory: the same seed gave other demonstrations
on an AMD machine than on the Intel one the committed models were learned on (docs/design.md,
"Numbers that do not depend on the machine"). So every process the project starts fixes the kernel
before NumPy is first imported: OpenBLAS's Haswell kernels (AVX2 and FMA, on every x86-64 server
since about 2015), and NumPy's own loops at most at the same level (its AVX-512 loops off). A
machine without AVX2 and FMA, or not x86-64, keeps its defaults. A variable already set wins.

No NumPy import here: this runs first, from ``skilligent/__init__.py`` and from the test suite's
conftest, and is inherited by every worker process through the environment.
"""
from __future__ import annotations

import os
import platform
import sys

BLAS_KERNEL = "Haswell"
NUMPY_FEATURES_OFF = "X86_V4 AVX512_ICL AVX512_SPR"  # numpy >= 2.4 names its AVX-512 levels so


def _cpu_flags() -> set[str]:
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as f:
            for line in f:
                if line.startswith("flags"):
                    return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def can_pin() -> bool:
    """Whether this machine runs the pinned kernels: x86-64 with AVX2 and FMA."""
    return platform.machine() in ("x86_64", "AMD64") and {"avx2", "fma"} <= _cpu_flags()


PINS = {"OPENBLAS_CORETYPE": BLAS_KERNEL, "NPY_DISABLE_CPU_FEATURES": NUMPY_FEATURES_OFF}


def pin_kernels() -> bool:
    """Fix the BLAS kernel and NumPy's SIMD level in this process's environment; True if they now
    apply (False where the machine cannot run them, or NumPy was imported before this ran).

    NumPy imported first (a script's ``import numpy`` or ``from sim import ...`` before
    ``import skilligent``) reads its kernels without the pins, and the closed loop then runs other
    episodes than the commands do: a warning says so, unless the variables were already in the
    environment NumPy saw (a worker process inherits them, a user may set them by hand)."""
    if not can_pin():
        return False
    missing = [name for name in PINS if name not in os.environ]
    for name, value in PINS.items():
        os.environ.setdefault(name, value)
    if "numpy" not in sys.modules:
        return True
    if missing:
        import warnings

        warnings.warn(f"NumPy was imported before skilligent, so its CPU kernels are not pinned ({', '.join(missing)} "
                      "unset when it loaded): results can differ from the commands' and from other machines. "
                      "Import skilligent first, or set "
                      + " ".join(f"{k}={v!r}" for k, v in PINS.items()) + " before starting Python "
                      "(skilligent/numerics.py).", RuntimeWarning, stacklevel=3)
    return False
