"""Navigating unknown buildings: percepts, the policy protocol, the §IV-A executor, the bounded
executor, baselines, noise, runs and comparisons of the methods, and learned tree policies.

``EXECUTORS`` maps an executor name to its run function (same signature and result):
``"paper"`` is the §IV-A procedure (:func:`navigate`), ``"bounded"`` the executor that is never
much worse than uninformed LRTA* (:func:`navigate_bounded`).

The names below are imported from their submodules on first use
(:func:`relnav.facade.lazy_facade`).
"""
from ..facade import lazy_facade

__getattr__, __dir__, __all__ = lazy_facade(__name__, {
    "baselines": ("lrta_star", "optimal_path", "optimal_steps", "random_walk"),
    "bounded": ("EXECUTORS", "navigate_bounded"),
    "executor": ("Decision", "NavResult", "default_max_steps", "navigate"),
    "noise": ("LabelSensor",),
    "percept": ("KnownMap", "LocalView", "adjacency", "true_view"),
    "policy_api": ("AdversarialPolicy", "AllNeighboursPolicy", "LabelPreferencePolicy", "Policy",
                   "RandomAdvicePolicy"),
    "runs": ("METHODS", "RUNNERS", "compare", "load_policy_file", "run_method", "select_starts"),
    "treepolicy": ("TreePolicy", "learn_policy"),
})
