"""``relnav/Corner-v0``: corner finding with 16 noisy range sensors (:mod:`relnav.sim.corner`).

* **Observation**: the 16-beam reading (metres, beam 0 ahead, counter-clockwise) as
  ``Box(0, range_max, (16,), float64)``.
* **Action**: ``Discrete(4)`` over :data:`ACTIONS` = ``forward``, ``turn_right``,
  ``turn_left``, ``stop``.
* **Reward** 1 when the robot stops in a corner (``terminated``), else 0; ``truncated``
  after ``max_steps`` (default 600) steps.
* ``info``: ``collisions``, ``in_corner``, ``action_done``; ``options`` of ``reset`` may
  give ``pose`` and ``obstacles`` (else both are drawn from ``np_random``).

This is the fast numpy backend; N2 itself runs on IR-SIM (:mod:`relnav.sim.corner_irsim`).
"""
from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from ..errors import InputError
from ..sim.corner import ACTIONS, N_BEAMS, CornerConfig, CornerWorld


class CornerEnv(gym.Env):
    """The corner world as a Gymnasium environment (module docstring)."""

    metadata = {"render_modes": ["ansi"], "render_fps": 4}
    actions = ACTIONS

    def __init__(self, config: CornerConfig | None = None, render_mode: str | None = None):
        self.sim = CornerWorld(config)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError(f"render_mode must be one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        self.observation_space = spaces.Box(0.0, self.sim.config.range_max, (N_BEAMS,),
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
        return f"pose ({x:.2f}, {y:.2f}); front {self.sim.reading()[0]:.2f} m\n"
