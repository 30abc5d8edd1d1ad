"""relnav policies as Gymnasium agents: ``action = agent(observation, info)``.

* :class:`RelationalAgent` -- any navigation policy with ``alternatives(view)`` (a learned
  relational tree, :class:`~relnav.navigation.policy_api.LabelPreferencePolicy`, ...) on
  ``relnav/Navigate-v0``.  Each step it asks the policy for the doors it proposes at
  ``info["view"]`` and draws one uniformly (seeded); with no proposal it draws among all
  doors.  It has no memory: loops, backtracking and AltS are the business of relnav's
  executors (:func:`relnav.navigation.navigate`), which this agent deliberately is not --
  it is the bare policy, as an RL agent would face it.
* :class:`TRAgent` -- a teleo-reactive program run by relnav's interpreter
  (:class:`~relnav.tr.interpreter.Interpreter`) on ``relnav/Botworld-v0`` or
  ``relnav/Corner-v0``: each step the program is evaluated on ``info["percepts"]`` (or the
  environment's percepts) and the active rule's primitive action is returned as the
  action index.  Use it as a context manager (it holds Prolog modules).
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..errors import InputError, ModelError


class RelationalAgent:
    """A navigation policy (``alternatives(view) -> places``) acting in ``relnav/Navigate-v0``."""

    def __init__(self, policy, *, seed: int | None = None):
        if not callable(getattr(policy, "alternatives", None)):
            raise InputError(f"policy must have an alternatives(view) method, got {type(policy).__name__}")
        self.policy = policy
        self.rng = np.random.default_rng(seed)

    def __call__(self, observation: Any, info: dict) -> int:
        nbrs = list(info["neighbours"])
        if not nbrs:
            raise ModelError(f"place {info['place']!r} has no door to go through")
        proposed = [p for p in self.policy.alternatives(info["view"]) if p in nbrs]
        pool = proposed or nbrs
        return nbrs.index(pool[int(self.rng.integers(len(pool)))])


class TRAgent:
    """A T-R program as an agent: ``root`` of ``programs`` (a
    :class:`~relnav.tr.program.ProgramSet`), actions named by ``actions`` (the
    environment's action names, index = Gymnasium action)."""

    def __init__(self, programs, root: Any, actions: Sequence[str], *, engine=None):
        from ..tr.interpreter import Interpreter

        self.actions = tuple(actions)
        self.root = root
        self.interpreter = Interpreter(programs, engine=engine)
        self.last_rule: tuple | None = None

    def __enter__(self) -> "TRAgent":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Release the interpreter's Prolog modules."""
        self.interpreter.close()

    def __call__(self, observation: Any, info: dict) -> int:
        percepts = info.get("percepts")
        if percepts is None:
            raise InputError("TRAgent needs info['percepts'] (the T-R percepts of the step)")
        path = self.interpreter.evaluate(percepts, self.root)
        steps = [item.args for item in path if getattr(item, "name", None) == "step"]
        if len(steps) != len(path):
            raise ModelError(f"T-R program {self.root!r} has no active rule for these percepts")
        call, index, action = steps[-1]
        self.last_rule = (call, index)
        name = "nil" if action == "nil" else str(action.args[0])
        if name == "nil":
            return self.actions.index("stop") if "stop" in self.actions else 0
        if name not in self.actions:
            raise ModelError(f"T-R action {name!r} is not an action of this environment "
                             f"({', '.join(self.actions)})")
        return self.actions.index(name)
