"""Motivation graphs over affordances and motivation value propagation (paper stages 5-6)."""
