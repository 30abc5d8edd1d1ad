"""Navigating unknown buildings: percepts, the policy protocol, the §IV-A executor, the bounded
executor, baselines, noise.

``EXECUTORS`` maps an executor name to its run function (same signature and result):
``"paper"`` is the §IV-A procedure (:func:`navigate`), ``"bounded"`` the executor that is never
much worse than uninformed LRTA* (:func:`navigate_bounded`).
"""
from .baselines import lrta_star, optimal_path, optimal_steps, random_walk
from .bounded import navigate_bounded
from .executor import Decision, NavResult, default_max_steps, navigate
from .noise import LabelSensor
from .percept import KnownMap, LocalView, adjacency, true_view
from .policy_api import (AdversarialPolicy, AllNeighboursPolicy, LabelPreferencePolicy, Policy,
                         RandomAdvicePolicy)

#: Executor name -> run function ``(world, policy, start=None, *, seed, max_steps, noise,
#: strategy, on_enter) -> NavResult``.
EXECUTORS = {"paper": navigate, "bounded": navigate_bounded}

__all__ = [
    "EXECUTORS", "AdversarialPolicy", "AllNeighboursPolicy", "Decision", "KnownMap",
    "LabelPreferencePolicy", "LabelSensor", "LocalView", "NavResult", "Policy", "RandomAdvicePolicy",
    "adjacency", "default_max_steps", "lrta_star", "navigate", "navigate_bounded", "optimal_path",
    "optimal_steps", "random_walk", "true_view",
]
