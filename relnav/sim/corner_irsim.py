"""Corner finding (experiment N2) on the IR-SIM robot simulator (PyPI ``ir-sim``).

:class:`IrsimCornerWorld` has the API of :class:`relnav.sim.corner.CornerWorld`
(Gymnasium style ``reset``/``step``, ``reading``, ``percepts``, ``true_ranges``,
``in_corner``, ``misalignment``, ``pose``, ``collisions``), but the robot, its
motion, the collision test and the range sensor are IR-SIM's:

* World: an IR-SIM 2-D world ``width x height`` (built once from a YAML file
  written to a temporary directory), run headless (no figure, no window).  The
  enclosure is one closed ``linestring`` obstacle along the border; each layout's
  boxes (:func:`relnav.sim.corner.random_layout`, drawn from the episode seed)
  are ``rectangle`` obstacles created with ``env.create_obstacle`` and replaced
  on every reset.
* Robot: IR-SIM's differential-drive kinematics (``diff``), a disc of radius
  ``radius``.  ``forward`` is the command ``[speed / dt, 0]``, ``turn_right`` /
  ``turn_left`` ``[0, -/+ turn_rate / dt]`` for one IR-SIM step of ``dt``
  seconds.  When IR-SIM reports a collision after a move, the move is refused
  (the previous pose is restored) and counted as a collision, as in the own
  simulator.
* Sensor: IR-SIM's ``lidar2d`` with 16 beams over the full circle, rotated so
  that beam 0 points straight ahead (beam ``k`` at ``k * 22.5`` degrees,
  counter-clockwise, like :mod:`relnav.sim.corner`).  IR-SIM's own lidar noise is
  Gaussian with a fixed standard deviation and nothing else; the effect N2 must
  show (Willeke's mid-turn mis-switches) comes from *sonar* readings lost at
  steep incidence.  So IR-SIM's lidar runs noise-free (its ranges are the
  ground truth, :meth:`true_ranges`) and the sonar model of the own simulator is
  layered on top: Gaussian noise ``sigma + sigma_rel * r`` and, for a beam meeting
  its surface more than ``specular_angle`` from the normal, a reading of
  ``range_max`` with probability ``specular_p``.  The incidence angle is computed
  from the layout's segments at IR-SIM's pose.  ``average=k`` returns the mean of
  the last ``k`` readings.  All of this noise comes from ``self.np_random``
  (seeded by ``reset(seed=...)``); IR-SIM itself is run without randomness, so
  the same seed gives the same run.

The goal (for scoring) is the one of the own simulator: the robot's centre is
within ``corner_dist`` of two perpendicular enclosure walls.
"""
from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import numpy as np

from relnav.errors import InputError
from relnav.sim.corner import (ACTIONS, N_BEAMS, CornerConfig, SonarSensing, random_layout,
                               random_pose, segments)

STEP_TIME = 0.1


def available() -> bool:
    """Whether IR-SIM (``import irsim``) is installed."""
    try:
        import importlib.util
        return importlib.util.find_spec("irsim") is not None
    except (ImportError, ValueError):
        return False


def _import_irsim():
    # IR-SIM picks a matplotlib backend at import time and prints one line per
    # GUI backend it cannot load; headless runs need none of them.
    os.environ.setdefault("MPLBACKEND", "Agg")
    import matplotlib
    matplotlib.use("Agg")
    import contextlib
    import io
    with contextlib.redirect_stdout(io.StringIO()):
        import irsim
    return irsim


def world_yaml(cfg: CornerConfig) -> dict:
    """The IR-SIM world description (YAML content) of an empty enclosure with the robot."""
    W, H = cfg.width, cfg.height
    inc = 2 * math.pi / N_BEAMS
    return {
        "world": {"height": H, "width": W, "step_time": STEP_TIME, "sample_time": STEP_TIME,
                  "offset": [0, 0], "collision_mode": "unobstructed", "control_mode": "auto"},
        "robot": [{
            "name": "robot",
            "kinematics": {"name": "diff"},
            "shape": {"name": "circle", "radius": cfg.radius},
            "state": [W / 2, H / 2, 0.0],
            "vel_max": [2 * cfg.speed / STEP_TIME, 2 * cfg.turn_rate / STEP_TIME],
            "vel_min": [-2 * cfg.speed / STEP_TIME, -2 * cfg.turn_rate / STEP_TIME],
            "acce": [1e6, 1e6],
            "sensors": [{
                "name": "lidar2d", "range_min": 0.0, "range_max": cfg.range_max,
                # 16 beams from -15/16 pi to +15/16 pi in steps of pi/8 (linspace), rotated
                # by pi/16: beam i points at (i - 7) * pi/8, so IR-SIM beam 7 is straight ahead.
                "angle_range": 2 * math.pi - inc, "number": N_BEAMS,
                "offset": [0.0, 0.0, inc / 2], "noise": False,
            }],
        }],
        "obstacle": [{
            "name": "enclosure",
            "shape": {"name": "linestring", "vertices": [[0, 0], [W, 0], [W, H], [0, H], [0, 0]]},
            "state": [0, 0, 0],
        }],
    }


#: relnav beam k (k * 22.5 deg ccw from ahead) is IR-SIM beam (k + 7) mod 16.
BEAM_ORDER = np.array([(k + 7) % N_BEAMS for k in range(N_BEAMS)])


class IrsimCornerWorld(SonarSensing):
    """The corner-finding world on IR-SIM; see the module docstring."""

    actions = ACTIONS
    backend = "irsim"

    def __init__(self, config: CornerConfig | None = None):
        import yaml
        self.config = config or CornerConfig()
        self.np_random = np.random.default_rng()
        irsim = _import_irsim()
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "corner_world.yaml"
            path.write_text(yaml.safe_dump(world_yaml(self.config)))
            self.env = irsim.make(str(path), display=False, headless=True, log_level="ERROR",
                                  seed=0)
        self.robot = self.env.robot_list[0]
        self.obstacles: list[tuple] = []
        self._boxes: list[int] = []
        self._layout_n = 0
        self.segs = segments(self.config, [])
        self.collisions = 0
        self.steps = 0
        self._history: list[np.ndarray] = []
        self._reading = np.zeros(N_BEAMS)

    def close(self) -> None:
        self.env.end(0)

    # ------------------------------------------------------------- gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        c, options = self.config, options or {}
        rng = self.np_random
        obstacles = list(options["obstacles"]) if "obstacles" in options else random_layout(rng, c)
        self._set_layout(obstacles)
        if "pose" in options:
            pose = [float(v) for v in options["pose"]]
        else:
            x, y, h = random_pose(rng, c, self.segs)
            pose = [x, y, math.atan2(math.sin(h), math.cos(h))]
        self.robot.set_state(pose)
        self.env.step([0.0, 0.0])          # refresh the scan and the collision flags
        self.collisions = 0
        self.steps = 0
        self._history = []
        self._reading = self._sense()
        return self._reading.copy(), self._info()

    def _set_layout(self, obstacles: list[tuple]) -> None:
        if [tuple(b) for b in obstacles] == [tuple(b) for b in self.obstacles] and \
                len(self._boxes) == len(obstacles):
            return
        if self._boxes:
            self.env.delete_objects(self._boxes)
        objs = []
        for j, (x0, y0, x1, y1) in enumerate(obstacles):
            self._layout_n += 1
            objs.append(self.env.create_obstacle(
                name=f"box_{self._layout_n}_{j}",
                shape={"name": "rectangle", "length": float(x1 - x0), "width": float(y1 - y0)},
                state=[float(x0 + x1) / 2, float(y0 + y1) / 2, 0.0]))
        if objs:
            self.env.add_objects(objs)
        self._boxes = [o.id for o in objs]
        self.obstacles = [tuple(float(v) for v in b) for b in obstacles]
        self.segs = segments(self.config, self.obstacles)

    def step(self, action: str):
        c = self.config
        if action == "forward":
            prev = self.robot.state[:3, 0].copy()
            self.env.step([c.speed / STEP_TIME, 0.0])
            if self.robot.collision_flag:   # refused: back to the previous pose, re-scan there
                self.collisions += 1
                self.robot.set_state(prev.tolist())
                self.robot.sensor_step()
        elif action == "turn_right":
            self.env.step([0.0, -c.turn_rate / STEP_TIME])
        elif action == "turn_left":
            self.env.step([0.0, c.turn_rate / STEP_TIME])
        elif action in ("stop", "nil", None):
            self.env.step([0.0, 0.0])
        else:
            raise InputError(f"unknown corner-world action {action!r}; expected one of {ACTIONS}")
        self.steps += 1
        self._reading = self._sense()
        terminated = self.in_corner() and action == "stop"
        truncated = self.steps >= c.max_steps
        return self._reading.copy(), float(terminated), terminated, truncated, self._info()

    # ---------------------------------------------------------- sensing
    @property
    def pose(self) -> np.ndarray:
        """``(x, y, heading)`` of IR-SIM's robot (a copy)."""
        return np.array(self.robot.state[:3, 0], dtype=float)

    def true_ranges(self) -> np.ndarray:
        """IR-SIM's noise-free lidar ranges, beam 0 ahead, counter-clockwise."""
        return np.asarray(self.env.get_lidar_scan()["ranges"], dtype=float)[BEAM_ORDER]

    def _ranges_and_incidence(self) -> tuple[np.ndarray, np.ndarray]:
        """IR-SIM's lidar ranges; the incidence angles (for the sonar model) by ray casting."""
        x, y, h = self.pose
        angles = h + np.arange(N_BEAMS) * (2 * math.pi / N_BEAMS)
        _, inc = self._geometry().cast(x, y, angles, self.config.range_max)
        return self.true_ranges(), inc


BACKENDS = ("irsim", "own")


def default_backend() -> str:
    """``irsim`` when IR-SIM is installed (the ``sim`` extra), else ``own``."""
    return "irsim" if available() else "own"


def make_world(backend: str | None = "irsim", config: CornerConfig | None = None):
    """A corner world on ``backend``: ``irsim`` (:class:`IrsimCornerWorld`), ``own``
    (the fast ray-casting simulator :class:`relnav.sim.corner.CornerWorld`) or ``None``
    (:func:`default_backend`)."""
    backend = backend or default_backend()
    if backend == "irsim":
        return IrsimCornerWorld(config)
    if backend == "own":
        from relnav.sim.corner import CornerWorld
        return CornerWorld(config)
    raise InputError(f"unknown corner-world backend {backend!r}; expected one of "
                     + ", ".join(BACKENDS))
