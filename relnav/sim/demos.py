"""Scripted teacher runs in the simulated worlds, recorded as Squish demos (``relnav tr demos``).

Run ``i`` starts from ``reset(seed=seed * 1000 + i)``; a demo holds the input vector
before each teacher action, the actions, and the final input vector.  In Botworld
the inputs are :data:`BOT_INPUTS` (percepts as 0/1) and a run ends at the grab (which
runs to completion); in the corner world they are the sixteen ranges and a run ends
when the teacher stops.  A run also ends at the world's ``max_steps``.
"""
from __future__ import annotations

import numpy as np

from .. import progress
from ..errors import InputError
from ..tr.squish import Demo

BOT_INPUTS = ("grabbing", "at_bar", "facing_bar", "on_midline", "facing_midline", "ccwb", "ccwg")


def record_teacher_runs(world: str, n: int, *, seed: int = 0,
                        sim: str | None = None) -> tuple[list[Demo], tuple[str, ...]]:
    """``n`` teacher runs in ``world`` (``botworld`` or ``corner``; ``sim`` picks the corner
    world's simulator) -> ``(demos, input names)``."""
    if world == "botworld":
        from .botworld import Botworld, Teacher
        env, teacher, names = Botworld(), Teacher(), BOT_INPUTS

        def vec():
            return np.array([float(env.percepts()[k]) for k in names])
    elif world == "corner":
        from .corner import BEAM_NAMES, Teacher
        from .corner_irsim import make_world
        env, teacher, names = make_world(sim), Teacher(), BEAM_NAMES
        vec = env.reading
    else:
        raise InputError(f"unknown world {world!r}; expected botworld or corner")
    demos = []
    for i in progress.track(range(n), desc="teacher runs", unit="run"):
        env.reset(seed=seed * 1000 + i)
        teacher.reset()
        X, A = [], []
        for _ in range(env.config.max_steps):
            a = teacher(env)
            if a in ("stop", "nil"):
                break
            X.append(vec())
            A.append(a)
            env.step(a)
            if world == "botworld":
                while env.acting:
                    env.step(a)
                if env.grabbing:
                    break
        demos.append(Demo(np.array(X), A, vec()))
    return demos, tuple(names)
