"""Run exported RL policies with the T-R interpreter (:mod:`relnav.tr.interpreter`).

:class:`FeatureWorld` adapts a Gymnasium-style world to the interpreter's
``TRWorld`` protocol: its percepts are the learner's input components by name
(binary components as booleans, i.e. atom facts when true, plus ``val/2``), and
``execute`` steps the world one tick, reporting ``info["action_done"]``.
"""
from __future__ import annotations

from typing import Callable, Sequence

import numpy as np


class FeatureWorld:
    """A ``TRWorld`` over ``features(world)`` with component names ``names``."""

    def __init__(self, world, features: Callable, names: Sequence[str], *,
                 binary: bool = True, log: list | None = None):
        self.world = world
        self.features = features
        self.names = tuple(names)
        self.binary = binary
        self.log = log if log is not None else []

    def percepts(self) -> dict:
        x = np.asarray(self.features(self.world), dtype=float)
        if self.binary:
            return {n: bool(v >= 0.5) for n, v in zip(self.names, x)}
        return {n: float(v) for n, v in zip(self.names, x)}

    def execute(self, action) -> bool:
        name = action if isinstance(action, str) else getattr(action, "name", str(action))
        self.log.append((np.asarray(self.features(self.world), dtype=float), name))
        _, _, _, _, info = self.world.step(name)
        return bool(info.get("action_done", True))


def run_program(text: str, root: str, world, features: Callable, names: Sequence[str],
                seeds, *, policy: Callable | None = None, max_ticks: int = 1000,
                binary: bool = True, engine=None) -> dict:
    """Run program ``root`` of ``text`` from each seeded start; success rate and agreement.

    If ``policy`` (``x -> action``) is given, every evaluated tick's action is
    compared with it (``agree``: all equal).
    """
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs_text

    progs = load_programs_text(text, name=f"<{root}>", engine=engine)
    ok, steps, agree, compared = 0, [], True, 0
    with Interpreter(progs, engine=engine) as it:
        for s in seeds:
            world.reset(seed=int(s))
            fw = FeatureWorld(world, features, names, binary=binary)
            run = it.run(fw, root, max_ticks=max_ticks, raise_on_error=False)
            if run.status == "goal":
                ok += 1
                steps.append(len(run.ticks))
            if policy is not None:
                for tick, (x, act) in zip(run.ticks, fw.log):
                    if tick.evaluated:
                        compared += 1
                        agree = agree and policy(x) == act
    seeds = list(seeds)
    return {"available": True, "runs": len(seeds), "success": ok / max(len(seeds), 1),
            "mean_steps": float(np.mean(steps)) if steps else float("nan"),
            "agree": agree if policy is not None else None, "ticks_compared": compared}
