"""Navigating unknown buildings: percepts, the policy protocol, the §IV-A executor, baselines,
noise, runs and comparisons of the methods, and learned tree policies.

The names below are imported from their submodules on first use
(:func:`relnav.facade.lazy_facade`).
"""
from ..facade import lazy_facade

__getattr__, __dir__, __all__ = lazy_facade(__name__, {
    "baselines": ("lrta_star", "optimal_path", "optimal_steps", "random_walk"),
    "executor": ("Decision", "NavResult", "default_max_steps", "navigate"),
    "noise": ("LabelSensor",),
    "percept": ("KnownMap", "LocalView", "adjacency", "true_view"),
    "policy_api": ("AllNeighboursPolicy", "LabelPreferencePolicy", "Policy"),
    "runs": ("METHODS", "RUNNERS", "compare", "load_policy_file", "run_method", "select_starts"),
    "treepolicy": ("TreePolicy", "learn_policy"),
})
