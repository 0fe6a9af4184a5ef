"""Probabilistic affordances: effect clustering and hybrid Bayesian networks (paper stage 4).

Knows variables by name and kind, never which sensor made them.
"""
