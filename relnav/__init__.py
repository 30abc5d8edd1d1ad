"""relnav: learn robot navigation and control policies as readable logic programs, and run them.

Layout: ``relnav.bridge`` (the only pyswip user), ``relnav.prolog`` (the
relational core in SWI-Prolog), ``relnav.mdp`` (grounding, value iteration,
optimal traces), ``relnav.tilde`` (relational decision trees),
``relnav.navigation`` (executor and baselines), ``relnav.buildings``
(generator, importers), ``relnav.tr`` (teleo-reactive programs, Squish),
``relnav.sim`` (simulated robots), ``relnav.rl`` (reinforcement learning of
T-R programs), ``relnav.experiments`` (drivers for the published figures).
"""
__version__ = "0.1.0"

from .errors import RelnavError  # noqa: F401
