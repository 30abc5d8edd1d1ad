"""Navigating unknown buildings: percepts, the policy protocol, the §IV-A executor, baselines, noise."""
from .baselines import lrta_star, optimal_path, optimal_steps, random_walk
from .executor import Decision, NavResult, default_max_steps, navigate
from .noise import LabelSensor
from .percept import KnownMap, LocalView, adjacency, true_view
from .policy_api import AllNeighboursPolicy, LabelPreferencePolicy, Policy

__all__ = [
    "AllNeighboursPolicy", "Decision", "KnownMap", "LabelPreferencePolicy", "LabelSensor", "LocalView",
    "NavResult", "Policy", "adjacency", "default_max_steps", "lrta_star", "navigate",
    "optimal_path", "optimal_steps", "random_walk", "true_view",
]
