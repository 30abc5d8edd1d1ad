"""Navigating unknown buildings: percepts, the policy protocol, the §IV-A executor, the bounded
executor, baselines, noise, runs and comparisons of the methods, and learned tree policies.

``EXECUTORS`` maps an executor name to its run function (same signature and result):
``"paper"`` is the §IV-A procedure (:func:`navigate`), ``"bounded"`` the executor that is never
much worse than uninformed LRTA* (:func:`navigate_bounded`).

The names below are imported from their submodules on first use
(:func:`relnav.facade.lazy_facade`).
"""
from ..facade import lazy_facade

_facade_getattr, __dir__, _names = lazy_facade(__name__, {
    "baselines": ("lrta_star", "optimal_path", "optimal_steps", "random_walk"),
    "bounded": ("navigate_bounded",),
    "executor": ("Decision", "NavResult", "default_max_steps", "navigate"),
    "noise": ("LabelSensor",),
    "percept": ("KnownMap", "LocalView", "adjacency", "true_view"),
    "policy_api": ("AdversarialPolicy", "AllNeighboursPolicy", "LabelPreferencePolicy", "Policy",
                   "RandomAdvicePolicy"),
    "runs": ("METHODS", "RUNNERS", "compare", "load_policy_file", "run_method", "select_starts"),
    "treepolicy": ("TreePolicy", "learn_policy"),
})
__all__ = sorted([*_names, "EXECUTORS"])


def __getattr__(name: str) -> object:
    #: Executor name -> run function ``(world, policy, start=None, *, seed, max_steps, noise,
    #: strategy, on_enter) -> NavResult`` (built on first access, like the other names).
    if name == "EXECUTORS":
        import sys

        from .bounded import navigate_bounded
        from .executor import navigate

        value = {"paper": navigate, "bounded": navigate_bounded}
        setattr(sys.modules[__name__], name, value)
        return value
    return _facade_getattr(name)
