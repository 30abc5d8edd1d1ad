"""The shared part of the Gymnasium wrappers of relnav's simulated robots.

A subclass sets ``actions`` (the simulator's action names: Gymnasium action ``k`` is
``actions[k]``) and builds ``self.sim`` (an object with ``reset(*, options)``,
``step(name)`` and an ``np_random`` attribute) and its observation space; the simulator
draws from the environment's ``np_random``, so ``reset(seed=...)`` seeds it.
"""
from __future__ import annotations

import gymnasium as gym
from gymnasium import spaces

from ..errors import InputError


class SimulatedEnv(gym.Env):
    """Gymnasium's API over a relnav simulator (module docstring)."""

    metadata = {"render_modes": ["ansi"], "render_fps": 4}
    actions: tuple[str, ...] = ()

    def __init__(self, sim, render_mode: str | None = None):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError(f"render_mode must be one of {self.metadata['render_modes']}")
        self.sim = sim
        self.render_mode = render_mode
        self.action_space = spaces.Discrete(len(self.actions))

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.sim.np_random = self.np_random
        return self.sim.reset(options=options)

    def step(self, action):
        k = int(action)
        if not 0 <= k < len(self.actions):
            raise InputError(f"action {action!r} is outside Discrete({len(self.actions)})")
        return self.sim.step(self.actions[k])

    def render(self):
        return self.text() if self.render_mode == "ansi" else None

    def text(self) -> str:
        """The ``ansi`` rendering: one line about the simulator's state (subclasses say more)."""
        return f"{type(self).__name__}: {self.sim.steps} steps\n"
