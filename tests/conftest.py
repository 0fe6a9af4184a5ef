"""Loaded before any test module: fixes the CPU kernels before NumPy is imported
(skilligent.numerics), so the suite computes the same numbers on every machine."""
import skilligent  # noqa: F401  (its import pins the kernels)
