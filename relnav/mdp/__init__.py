"""The relational MDP of a world: grounding, value iteration, optimal traces.

* :func:`ground` grounds a world's abstract actions to a :class:`GroundMDP` (arrays);
* :func:`solve_mdp` solves it: discounted values by value iteration, every optimal action decided
  exactly at any distance from the goal (:mod:`relnav.mdp.exact`); :func:`solve_world` does both
  and returns a :class:`Solution` (values and optimal actions per place);
  :func:`solution_data` is what ``relnav solve`` reports;
* :func:`optimal_traces` samples the optimal example paths the tree learner learns from
  (:class:`Trace` of :class:`TraceStep`), :func:`write_traces`/:func:`read_traces` store them.

The names are imported from their submodules on first use (:func:`relnav.facade.lazy_facade`):

>>> from relnav.mdp import solve_world
>>> solve_world.__module__
'relnav.mdp.solve'
"""
from ..facade import lazy_facade

__getattr__, __dir__, __all__ = lazy_facade(__name__, {
    "grounding": ("GroundMDP", "ground", "parse_ground_file"),
    "solve": ("Solution", "solve_mdp", "solve_world"),
    "exact": ("exact_values", "goal_structure"),
    "report": ("solution_data",),
    "traces": ("Trace", "TraceStep", "iter_trace_terms", "local_interpretation", "optimal_traces",
               "read_traces",
               "traces_from_paths", "write_traces"),
    "value_iteration": ("VIResult", "optimal_pairs"),
})
