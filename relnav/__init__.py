"""relnav: learn robot navigation and control policies as readable logic programs, and run them.

Layers.  Imports run one way, from the top of this list to the bottom; a module
imports only modules of layers above its own (and of its own subpackage), never a
peer on the same line and never a command-line module.  ``tests/test_import_layers.py``
checks every import, including those inside functions.

1. ``relnav.errors`` (the exception hierarchy every module raises), then, importing only it,
   ``relnav.facade``, ``relnav.files``, ``relnav.prolog_text``, ``relnav.stats``,
   ``relnav.progress``, ``relnav.prolog`` (the Prolog sources, data), ``relnav.cliargs``
   (argument types of the command lines) -- what everything shares.
2. ``relnav.world``, ``relnav.seeding`` -- worlds as Python values; seeded generators.
3. ``relnav.bridge`` -- the only user of pyswip; ``relnav.world_lines`` -- plain world files
   read and checked without Prolog.
4. ``relnav.loading`` -- the safe reader of world, domain and policy files.
5. ``relnav.catalog`` (what a world contains, cached for the built-in worlds so that
   listing and showing them starts no Prolog), ``relnav.mdp`` (grounding, value
   iteration, optimal traces), ``relnav.tilde`` (relational decision trees),
   ``relnav.tr`` (teleo-reactive programs, Squish) -- the generic planners and
   learners, independent of each other.
6. ``relnav.navigation`` -- the §IV-A executor, baselines, runs, and the learned
   navigation policy (a ``tilde`` tree over ``mdp`` traces, convertible to a ``tr``
   program).
7. ``relnav.buildings`` (generator, importers, hand-drawn paths), ``relnav.rl``
   (reinforcement learning of T-R programs).  ``buildings`` sits above
   ``navigation`` because the generator and the sketches measure door distances
   with the navigation graph (``navigation.percept``), and nothing below needs
   buildings; ``rl`` learns T-R programs (``tr``) in any Gymnasium-style world
   it is handed.
8. ``relnav.policies`` -- the shipped default navigation policy (learned from the
   building families, so it comes after ``buildings``).
9. ``relnav.sim`` -- simulated robots: Botworld, the corner world, and the
   metric robot that drives a navigation run (``navigation``); ``relnav.viz`` --
   pictures of buildings and of the paths of navigation runs.
10. ``relnav.envs`` (Gymnasium environments), ``relnav.api`` (the Python façade below),
    ``relnav.experiments`` (the drivers of the published tables and figures).
11. Command lines: ``relnav.cli``, ``relnav.demo`` and every ``cli`` module.  They
    may import any library module, parse arguments and print; only ``relnav.cli``
    imports the other command-line modules.

Python façade (imported on first use, :mod:`relnav.api`): :func:`load_world`,
:func:`learn_policy`, :func:`navigate`, :func:`compare`.
"""
__version__ = "0.1.0"

from .errors import RelnavError  # noqa: F401
from .facade import lazy_facade

__getattr__, __dir__, _api = lazy_facade(__name__, {"api": ("compare", "learn_policy", "load_world",
                                                            "navigate")})
__all__ = ["RelnavError", *_api]
