"""The application floor: pipeline, agent, evaluation and CLI on top of the four stage packages."""
from skilligent.numerics import pin_kernels

__version__ = "0.1.0"
pin_kernels()  # before anything imports NumPy: the same numbers on every machine (skilligent.numerics)
