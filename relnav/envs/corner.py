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

import numpy as np
from gymnasium import spaces

from ..sim.corner import ACTIONS, N_BEAMS, CornerConfig, CornerWorld
from .simulated import SimulatedEnv


class CornerEnv(SimulatedEnv):
    """The corner world as a Gymnasium environment (module docstring)."""

    actions = ACTIONS

    def __init__(self, config: CornerConfig | None = None, render_mode: str | None = None):
        super().__init__(CornerWorld(config), render_mode)
        self.observation_space = spaces.Box(0.0, self.sim.config.range_max, (N_BEAMS,),
                                            dtype=np.float64)

    def text(self) -> str:
        x, y, h = self.sim.pose
        return f"pose ({x:.2f}, {y:.2f}); front {self.sim.reading()[0]:.2f} m\n"
