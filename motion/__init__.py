"""The motion layer: DMPs, autonomous segmentation and the library of labelled primitives.

It knows nothing of pybullet: arrays in, primitives out, primitives in, arrays out.
"""
from motion.dmp import DMP, DMPStepper
from motion.dmp_file import load_dmp, save_dmp

__all__ = ["DMP", "DMPStepper", "load_dmp", "save_dmp"]
