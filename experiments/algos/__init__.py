"""Algorithms SB3 lacks, each SB3-style (``learn`` / ``predict`` / ``save`` / ``load``)."""

from experiments.algos.scripted import FrontierGreedy, PotentialField

ALGO_CLASSES = {"potential_field": PotentialField, "frontier_greedy": FrontierGreedy}
"""Registered by :mod:`experiments.registry` under these names."""
