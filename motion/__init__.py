"""The motion layer: DMPs, autonomous segmentation and the library of labelled primitives.

It knows nothing of pybullet: arrays in, primitives out, primitives in, arrays out.
"""
from motion.dmp import DMP, DMPStepper
from motion.dmp_file import load_dmp, save_dmp
from motion.rhythmic import RhythmicDMP
from motion.rhythmic_file import load_rhythmic_dmp, save_rhythmic_dmp

__all__ = ["DMP", "DMPStepper", "RhythmicDMP", "load_dmp", "save_dmp", "load_rhythmic_dmp", "save_rhythmic_dmp"]
