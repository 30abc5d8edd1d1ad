"""The paths that :mod:`relnav.viz.cli` draws: one run of each named navigation method.

Methods: ``optimal`` (:func:`~relnav.navigation.optimal_path`), ``policy``
(the learned or built-in policy with an executor: ``bounded`` when the
installed navigation package registers it in ``EXECUTORS``, else the
paper's :func:`~relnav.navigation.navigate`), ``lrta``
(:func:`~relnav.navigation.lrta_star`) and ``random``
(:func:`~relnav.navigation.random_walk`).  Every run gets the same ``seed``,
as ``relnav navigate --seed`` does, so a plotted path is the path
``navigate`` prints.
"""
from __future__ import annotations

from ..errors import InputError

METHODS = ("optimal", "policy", "lrta", "random")


def executors() -> dict:
    """The navigation executors installed: ``{name: function}`` (at least ``paper``)."""
    import relnav.navigation as nav

    reg = dict(getattr(nav, "EXECUTORS", None) or {})
    reg.setdefault("paper", nav.navigate)
    return reg


def run_methods(world, methods, start: str, *, policy=None, seed: int = 0, executor: str | None = None,
                max_steps: int | None = None) -> dict:
    """``{method: NavResult}`` for every method of ``methods``, in order (see the module docstring)."""
    from relnav.navigation import lrta_star, optimal_path, random_walk

    out = {}
    for m in methods:
        if m not in METHODS:
            raise InputError(f"unknown method {m!r} (use {', '.join(METHODS)})")
        if m in out:
            continue
        if m == "policy":
            if policy is None:
                raise InputError("method 'policy' needs a policy (--policy)")
            reg = executors()
            name = executor or ("bounded" if "bounded" in reg else "paper")
            if name not in reg:
                raise InputError(f"unknown executor {name!r} (installed: {', '.join(sorted(reg))})")
            out[m] = reg[name](world, policy, start, seed=seed, max_steps=max_steps)
        elif m == "optimal":
            out[m] = optimal_path(world, start)
        elif m == "lrta":
            out[m] = lrta_star(world, start, seed=seed, max_steps=max_steps)
        else:
            out[m] = random_walk(world, start, seed=seed, max_steps=max_steps)
    return out
