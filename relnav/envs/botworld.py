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

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from ..errors import InputError
from ..sim.botworld import ACTIONS, Botworld, BotworldConfig


class BotworldEnv(gym.Env):
    """Botworld as a Gymnasium environment (module docstring)."""

    metadata = {"render_modes": ["ansi"], "render_fps": 4}
    actions = ACTIONS

    def __init__(self, config: BotworldConfig | None = None, render_mode: str | None = None):
        self.sim = Botworld(config)
        c = self.sim.config
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError(f"render_mode must be one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        self.observation_space = spaces.Box(low=np.array([-c.arena, -c.arena, -math.pi]),
                                            high=np.array([c.arena, c.arena, math.pi]),
                                            dtype=np.float64)
        self.action_space = spaces.Discrete(len(ACTIONS))

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.sim.np_random = self.np_random
        return self.sim.reset(options=options)

    def step(self, action):
        k = int(action)
        if not 0 <= k < len(ACTIONS):
            raise InputError(f"action {action!r} is outside Discrete({len(ACTIONS)})")
        return self.sim.step(ACTIONS[k])

    def render(self):
        if self.render_mode != "ansi":
            return None
        x, y, h = self.sim.pose
        true = [k for k, v in self.sim.percepts().items() if v]
        return f"pose ({x:.2f}, {y:.2f}, {math.degrees(h):.0f} deg); {' '.join(true)}\n"
