"""``relnav/Botworld-v0``: Nilsson's bar-grabbing bot (:mod:`relnav.sim.botworld`) in Gymnasium.

* **Observation**: the pose ``(x, y, heading)`` as ``Box(float64, (3,))`` within the arena
  (heading in ``[-pi, pi]``).
* **Action**: ``Discrete(4)`` over :data:`ACTIONS` = ``move``, ``turn_ccw``, ``turn_cw``,
  ``grab`` (``grab`` is ballistic: while it runs the world ignores the action given).
* **Reward** 1 on the step the bar is grabbed, else 0; ``terminated`` when grabbing,
  ``truncated`` after ``max_steps`` (default 1000) steps.
* ``info``: ``percepts`` (the T-R percepts, a dict of booleans), ``features`` (Nilsson's
  x1..x9), ``busy``, ``action_done``.
"""
from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces

from ..sim.botworld import ACTIONS, Botworld, BotworldConfig
from .simulated import SimulatedEnv


class BotworldEnv(SimulatedEnv):
    """Botworld as a Gymnasium environment (module docstring)."""

    actions = ACTIONS

    def __init__(self, config: BotworldConfig | None = None, render_mode: str | None = None):
        super().__init__(Botworld(config), render_mode)
        c = self.sim.config
        self.observation_space = spaces.Box(low=np.array([-c.arena, -c.arena, -math.pi]),
                                            high=np.array([c.arena, c.arena, math.pi]),
                                            dtype=np.float64)

    def text(self) -> str:
        x, y, h = self.sim.pose
        true = [k for k, v in self.sim.percepts().items() if v]
        return f"pose ({x:.2f}, {y:.2f}, {math.degrees(h):.0f} deg); {' '.join(true)}\n"
