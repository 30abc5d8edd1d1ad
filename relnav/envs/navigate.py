"""``relnav/Navigate-v0``: find the goal of an unknown building, one door at a time.

The task of the paper's robot (§IV-A) as a Gymnasium environment.

* **World**: any relnav world (a built-in name, a world file or a
  :class:`~relnav.world.World`).  The goal is every place with the world's goal label.
* **Observation** (``Dict``): ``label`` -- the index in :data:`relnav.world.LABELS` of the
  robot's place's label; ``doors`` -- for each of ``max_doors`` door slots, the label index
  of the place behind that door, or ``len(LABELS)`` when the slot has no door; ``visited``
  -- for each slot, 1 when the agent has already been behind that door in this episode.
  Doors are ordered by the neighbours' names, as :meth:`LocalView.neighbours` orders them.
  Labels are true labels unless ``noise > 0`` (then each observation is replaced by a
  different label with probability ``noise``, as in E4; a place's own label is observed
  once, on its first visit).
* **Action** (``Discrete(max_doors)``): go through door slot ``k``.  A slot without a door
  leaves the robot where it is (the step still counts) and sets ``info["invalid_action"]``;
  ``info["action_mask"]`` marks the valid slots.
* **Reward**: -1 per step; ``terminated`` on entering a goal place; ``truncated`` after
  ``max_steps`` steps (default :func:`relnav.navigation.default_max_steps`).  So the return
  is minus the number of places entered, the paper's step count.
* **Start**: ``start`` if given, else ``options={"start": P}`` at reset, else a non-goal
  place drawn from ``np_random``.
* ``info``: ``place``, ``neighbours`` (the place behind each slot, in slot order),
  ``action_mask``, ``view`` (the :class:`~relnav.navigation.percept.LocalView`, what a
  relnav policy takes), ``steps``, ``invalid_action``.
"""
from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from ..errors import InputError
from ..world import LABELS, World


class NavigateEnv(gym.Env):
    """The unknown-building search as a Gymnasium environment (module docstring)."""

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(self, world: str | Path | World = "e2_test", start: str | None = None, *,
                 max_doors: int | None = None, max_steps: int | None = None, noise: float = 0.0,
                 render_mode: str | None = None):
        from ..loading import read_world
        from ..navigation import adjacency, default_max_steps
        from ..navigation.noise import validate_noise

        self.world = world if isinstance(world, World) else read_world(world)
        self.adj = adjacency(self.world)
        self.goals = frozenset(self.world.goals())
        if not self.goals:
            raise InputError(f"world {self.world.name!r} has no place labelled "
                             f"{self.world.goal_label!r} (the goal)", path=self.world.source)
        if start is not None and start not in self.world.labels:
            raise InputError(f"start {start!r} is not a place of world {self.world.name!r}",
                             path=self.world.source)
        self.start = start
        self._starts = [p for p in self.world.places if p not in self.goals]
        if not self._starts and start is None:
            raise InputError(f"world {self.world.name!r} has no non-goal place to start from",
                             path=self.world.source)
        degree = max((len(v) for v in self.adj.values()), default=0)
        self.max_doors = degree if max_doors is None else int(max_doors)
        if self.max_doors < max(degree, 1):
            raise InputError(f"max_doors={self.max_doors} is below the largest number of doors "
                             f"of a place ({degree})")
        self.max_steps = default_max_steps(self.world) if max_steps is None else int(max_steps)
        self.noise, _ = validate_noise(noise, 1)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError(f"render_mode must be one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        n = len(LABELS)
        self._label_index = {lab: i for i, lab in enumerate(LABELS)}
        self.observation_space = spaces.Dict({
            "label": spaces.Discrete(n),
            "doors": spaces.MultiDiscrete(np.full(self.max_doors, n + 1, dtype=np.int64)),
            "visited": spaces.MultiBinary(self.max_doors),
        })
        self.action_space = spaces.Discrete(self.max_doors)
        self._place: str | None = None

    # -- Gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        from ..navigation.noise import LabelSensor

        super().reset(seed=seed)
        options = options or {}
        start = options.get("start", self.start)
        if start is None:
            start = self._starts[int(self.np_random.integers(len(self._starts)))]
        elif start not in self.world.labels:
            raise InputError(f"start {start!r} is not a place of world {self.world.name!r}",
                             path=self.world.source)
        self._sensor = (LabelSensor(self.world.labels, self.noise, self.np_random)
                        if self.noise > 0 else None)
        self._own: dict[str, str] = {}
        self._visited = {start}
        self._place = start
        self._steps = 0
        return self._observe(invalid=False)

    def step(self, action):
        if self._place is None:
            raise InputError("call reset() before step()")
        k = int(action)
        if not 0 <= k < self.max_doors:
            raise InputError(f"action {action!r} is outside Discrete({self.max_doors})")
        nbrs = self.adj[self._place]
        invalid = k >= len(nbrs)
        if not invalid:
            self._place = nbrs[k]
            self._visited.add(self._place)
        self._steps += 1
        terminated = self._place in self.goals
        truncated = (not terminated) and self._steps >= self.max_steps
        obs, info = self._observe(invalid=invalid)
        return obs, -1.0, terminated, truncated, info

    def render(self):
        if self.render_mode != "ansi":
            return None
        view = self._view()
        doors = ", ".join(f"{n}:{lab}" for n, lab in sorted(view.doors.items()))
        return f"step {self._steps} at {view.place} ({view.label}); doors {doors}\n"

    # -- observations ----------------------------------------------------------------------
    def _label(self, p: str, own: bool) -> str:
        if self._sensor is None:
            return self.world.labels[p]
        if own:
            if p not in self._own:
                self._own[p] = self._sensor.observe(p)
            return self._own[p]
        return self._own[p] if p in self._own else self._sensor.observe(p)

    def _view(self):
        from ..navigation.percept import LocalView

        p = self._place
        doors = {n: self._label(n, own=False) for n in self.adj[p]}
        floors = {}
        if self.world.floors:
            floors = {q: tuple(self.world.floors[q]) for q in (p, *doors) if q in self.world.floors}
        return LocalView(place=p, label=self._label(p, own=True), doors=doors, floors=floors)

    def _observe(self, *, invalid: bool):
        view = self._view()
        nbrs = self.adj[self._place]
        n = len(LABELS)
        doors = np.full(self.max_doors, n, dtype=np.int64)
        visited = np.zeros(self.max_doors, dtype=np.int8)
        mask = np.zeros(self.max_doors, dtype=np.int8)
        for i, q in enumerate(nbrs):
            doors[i] = self._label_index[view.doors[q]]
            visited[i] = q in self._visited
            mask[i] = 1
        obs = {"label": int(self._label_index[view.label]), "doors": doors, "visited": visited}
        info = {"place": self._place, "neighbours": list(nbrs), "action_mask": mask, "view": view,
                "steps": self._steps, "invalid_action": invalid}
        return obs, info
