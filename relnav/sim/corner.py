"""Corner finding with 16 range sensors (Nilsson 2000, §VII-B; experiment N2).

Two backends.  Experiment N2 runs on the IR-SIM robot simulator
(:mod:`relnav.sim.corner_irsim`, PyPI ``ir-sim``): its differential-drive robot,
16-beam lidar and collision test, with the sonar model of this module layered on
its ranges.  This module is the same world as exact 2-D ray casting in numpy,
several times faster per step (7-8x in ``bench/bench_tr.py``); it is kept as
the fast secondary backend (unit tests, ``--sim own``) and as the geometric
reference: IR-SIM's noise-free ranges equal
:func:`cast` (``tests/test_sim_corner_irsim.py``).

World
-----
* Enclosure: the rectangle ``[0, width] x [0, height]``; obstacles are
  axis-parallel boxes ``(x0, y0, x1, y1)`` placed at least ``clearance`` from the
  walls and from each other (:func:`random_layout`).
* Robot: a disc of radius ``radius`` with pose ``(x, y, heading)``,
  differential drive reduced to the actions ``forward`` (advance ``speed``),
  ``turn_right``/``turn_left`` (rotate in place by ``turn_rate``) and ``stop``.
  A move that would bring the disc closer than ``radius`` to a wall or an
  obstacle is refused and counted as a **collision**.
* Sensors: 16 range beams evenly around the robot, beam ``k`` at angle
  ``heading + k * 22.5 deg`` (beam 0 ahead, counter-clockwise; beam 4 points
  left, 12 right), exact ray casting up to ``range_max``.  Noise: Gaussian with
  ``sigma + sigma_rel * r``, and sonar-like specular loss: a beam meeting its
  surface more than ``specular_angle`` from the normal reads ``range_max``
  with probability ``specular_p``.  ``average=k`` returns the mean of the last
  ``k`` readings of each beam (``k=1``: raw).
* Goal (ground truth, for scoring): the robot's centre is within ``corner_dist``
  of two perpendicular enclosure walls.

Percepts for T-R programs: ``val(s0, R0) ... val(s15, R15)`` (ranges in metres).
The API follows Gymnasium: ``reset(*, seed=None, options=None)`` (options
``pose``, ``obstacles``), ``step(action) -> (obs, reward, terminated,
truncated, info)``; ``obs`` is the ``float64[16]`` reading; RNG ``np_random``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..loading import DOMAINS_DIR

ACTIONS = ("forward", "turn_right", "turn_left", "stop")
N_BEAMS = 16
BEAM_NAMES = tuple(f"s{k}" for k in range(N_BEAMS))
HAND_PROGRAM = DOMAINS_DIR / "corner_tr.pl"


@dataclass(frozen=True)
class CornerConfig:
    width: float = 6.0
    height: float = 4.0
    radius: float = 0.2
    speed: float = 0.1
    turn_rate: float = math.radians(6.0)
    range_max: float = 2.0
    sigma: float = 0.01
    sigma_rel: float = 0.01
    specular_angle: float = math.radians(60.0)
    specular_p: float = 0.35
    average: int = 1
    corner_dist: float = 1.0
    clearance: float = 1.5
    max_steps: int = 600


def segments(cfg: CornerConfig, obstacles) -> np.ndarray:
    """Wall and obstacle edges as ``float[n, 4]`` rows ``(x0, y0, x1, y1)``."""
    W, H = cfg.width, cfg.height
    segs = [(0, 0, W, 0), (W, 0, W, H), (W, H, 0, H), (0, H, 0, 0)]
    for x0, y0, x1, y1 in obstacles:
        segs += [(x0, y0, x1, y0), (x1, y0, x1, y1), (x1, y1, x0, y1), (x0, y1, x0, y0)]
    return np.array(segs, dtype=float)


class RayCaster:
    """Exact ray casting against fixed segments (a layout's walls and box edges).

    Everything that depends only on the segments -- their start points, edge vectors, unit
    edge vectors and, for the collision test, squared lengths -- is computed once here;
    :meth:`cast` then runs every beam against every segment in one set of ``(beams,
    segments)`` numpy operations.  The arithmetic is element for element the one of the
    plain formulation (the same IEEE operations in the same order), so the ranges and
    incidence angles are bit-identical to it (``tests/test_sim_corner.py`` checks against
    the plain version)."""

    __slots__ = ("segs", "px", "py", "e0", "e1", "ev0", "ev1", "abx", "aby", "ab2")

    def __init__(self, segs: np.ndarray):
        segs = np.asarray(segs, dtype=float)
        self.segs = segs
        e = segs[:, 2:] - segs[:, :2]
        self.px, self.py = segs[:, 0].copy(), segs[:, 1].copy()
        self.e0, self.e1 = e[:, 0].copy(), e[:, 1].copy()
        with np.errstate(divide="ignore", invalid="ignore"):
            ev = e / np.linalg.norm(e, axis=1, keepdims=True)
        self.ev0, self.ev1 = ev[:, 0].copy(), ev[:, 1].copy()
        self.abx, self.aby = self.e0, self.e1
        self.ab2 = (e ** 2).sum(1)

    def cast(self, x: float, y: float, angles: np.ndarray, range_max: float):
        """Distance along each angle to the first segment, and the angle between the ray and
        that segment's normal (``pi/2`` for misses); see :func:`cast`."""
        dx = np.cos(angles)[:, None]
        dy = np.sin(angles)[:, None]
        e0, e1 = self.e0, self.e1
        denom = dx * e1 - dy * e0                                         # (b, s)
        qx, qy = self.px - x, self.py - y
        ok = np.abs(denom) > 1e-12
        den = np.where(ok, denom, 1.0)        # t and u are only read where ok: no 0/0 there
        t = (qx * e1 - qy * e0) / den
        u = (qx * dy - qy * dx) / den
        ok &= t > 1e-9
        ok &= u >= 0
        ok &= u <= 1
        t = np.where(ok, t, np.inf)
        k = t.argmin(axis=1)
        dist = t.min(axis=1)
        cosang = np.abs(dx[:, 0] * self.ev0[k] + dy[:, 0] * self.ev1[k])  # |cos(ray, edge)|
        incidence = np.pi / 2 - np.arccos(np.clip(cosang, 0, 1))          # from the normal
        hit = np.isfinite(dist) & (dist <= range_max)
        return np.where(hit, dist, range_max), np.where(hit, incidence, np.pi / 2)

    def distance(self, x: float, y: float) -> float:
        """Distance from ``(x, y)`` to the nearest segment."""
        px, py = self.px, self.py
        t = np.clip(((x - px) * self.abx + (y - py) * self.aby) / self.ab2, 0, 1)
        qx, qy = px + t * self.abx, py + t * self.aby
        return float(np.min(np.hypot(qx - x, qy - y)))


def cast(segs: np.ndarray, x: float, y: float, angles: np.ndarray, range_max: float):
    """Exact ray casting: distance along each angle to the first segment, and the
    angle between the ray and that segment's normal (``pi/2`` for misses).

    A ray from ``(x, y)`` with direction ``d`` meets segment ``p + u e`` (``0 <= u <= 1``)
    at distance ``t`` solving ``(x, y) + t d = p + u e``; parallel segments
    (``|d x e| <= 1e-12``) and hits at ``t <= 1e-9`` do not count.  Repeated casts against
    the same segments should build a :class:`RayCaster` once."""
    return RayCaster(segs).cast(x, y, angles, range_max)


def random_layout(rng: np.random.Generator, cfg: CornerConfig, n: int | None = None,
                  tries: int = 200) -> list[tuple]:
    """0-2 box obstacles (or ``n``), each ``clearance`` away from walls and others."""
    n = int(rng.integers(0, 3)) if n is None else n
    boxes: list[tuple] = []
    c = cfg.clearance
    for _ in range(tries):
        if len(boxes) >= n:
            break
        w, h = rng.uniform(0.4, 0.9, size=2)
        x0 = rng.uniform(c, cfg.width - c - w) if cfg.width - 2 * c - w > 0 else None
        y0 = rng.uniform(c, cfg.height - c - h) if cfg.height - 2 * c - h > 0 else None
        if x0 is None or y0 is None:
            break
        box = (x0, y0, x0 + w, y0 + h)
        if all(box[0] > b[2] + c or box[2] < b[0] - c or box[1] > b[3] + c or box[3] < b[1] - c
               for b in boxes):
            boxes.append(box)
    return boxes


def random_pose(rng: np.random.Generator, cfg: CornerConfig, segs: np.ndarray) -> tuple:
    """A start pose ``(x, y, heading)``: a point at least 0.6 m from every wall and obstacle
    (1000 tries), heading a multiple of 90 degrees plus up to 5 degrees of jitter."""
    geom = RayCaster(segs)
    for _ in range(1000):
        x, y = rng.uniform(0.6, cfg.width - 0.6), rng.uniform(0.6, cfg.height - 0.6)
        if geom.distance(x, y) >= 0.6:
            break
    h = rng.integers(0, 4) * math.pi / 2 + rng.uniform(-1, 1) * math.radians(5)
    return x, y, h


class SonarSensing:
    """Sensing and ground truth shared by the corner worlds.

    A subclass provides ``config``, ``pose``, ``np_random``, ``collisions``,
    ``_history``, ``_reading`` and :meth:`_ranges_and_incidence`; this class adds the
    sonar model (Gaussian noise, specular loss, averaging of the last
    ``config.average`` readings) and the percepts and ground-truth tests.
    """

    def _ranges_and_incidence(self) -> tuple[np.ndarray, np.ndarray]:
        """Exact ranges of the 16 beams and their angles of incidence (rad)."""
        raise TypeError(f"{type(self).__name__} must define _ranges_and_incidence")

    def _geometry(self) -> RayCaster:
        """The :class:`RayCaster` of ``self.segs`` (rebuilt when ``segs`` is replaced)."""
        g = getattr(self, "_caster", None)
        if g is None or g.segs is not self.segs:
            g = self._caster = RayCaster(self.segs)
        return g

    def _info(self) -> dict:
        return {"collisions": self.collisions, "in_corner": self.in_corner(),
                "action_done": True}

    def _sense(self) -> np.ndarray:
        c = self.config
        r, inc = self._ranges_and_incidence()
        rng = self.np_random
        r = r + rng.normal(0, 1, N_BEAMS) * (c.sigma + c.sigma_rel * r)
        lost = (inc > c.specular_angle) & (rng.random(N_BEAMS) < c.specular_p)
        r = np.clip(np.where(lost, c.range_max, r), 0.0, c.range_max)
        if c.average <= 1:           # the mean of one reading is the reading, bit for bit
            self._history = [r]
            return r.copy()
        self._history.append(r)
        self._history = self._history[-c.average:]
        return np.mean(self._history, axis=0)

    def reading(self) -> np.ndarray:
        """The current (noisy, possibly averaged) 16-beam reading."""
        return self._reading.copy()

    def percepts(self) -> dict:
        return {name: float(v) for name, v in zip(BEAM_NAMES, self._reading)}

    def in_corner(self) -> bool:
        x, y, _ = self.pose
        c = self.config
        return min(x, c.width - x) <= c.corner_dist and min(y, c.height - y) <= c.corner_dist

    def misalignment(self) -> float:
        """Angle (rad) between the heading and the nearest wall direction."""
        h = self.pose[2] % (math.pi / 2)
        return min(h, math.pi / 2 - h)


class CornerWorld(SonarSensing):
    """The corner-finding world; see the module docstring."""

    actions = ACTIONS

    def __init__(self, config: CornerConfig | None = None):
        self.config = config or CornerConfig()
        self.np_random = np.random.default_rng()
        self.obstacles: list[tuple] = []
        self.segs = segments(self.config, [])
        self.pose = np.zeros(3)
        self.collisions = 0
        self.steps = 0
        self._history: list[np.ndarray] = []
        self._reading = np.zeros(N_BEAMS)

    # ------------------------------------------------------------- gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        c, options = self.config, options or {}
        rng = self.np_random
        self.obstacles = list(options["obstacles"]) if "obstacles" in options else \
            random_layout(rng, c)
        self.segs = segments(c, self.obstacles)
        if "pose" in options:
            self.pose = np.array(options["pose"], dtype=float)
        else:
            self.pose = np.array(random_pose(rng, c, self.segs))
        self.collisions = 0
        self.steps = 0
        self._history = []
        self._reading = self._sense()
        return self._reading.copy(), self._info()

    def step(self, action: str):
        c = self.config
        x, y, h = self.pose
        if action == "forward":
            nx, ny = x + c.speed * math.cos(h), y + c.speed * math.sin(h)
            if self._geometry().distance(nx, ny) < c.radius:
                self.collisions += 1
            else:
                self.pose[:2] = nx, ny
        elif action == "turn_right":
            self.pose[2] = h - c.turn_rate
        elif action == "turn_left":
            self.pose[2] = h + c.turn_rate
        elif action in ("stop", "nil", None):
            pass
        else:
            raise InputError(f"unknown corner-world action {action!r}; expected one of {ACTIONS}")
        self.pose[2] = math.atan2(math.sin(self.pose[2]), math.cos(self.pose[2]))
        self.steps += 1
        self._reading = self._sense()
        terminated = self.in_corner() and action == "stop"
        truncated = self.steps >= c.max_steps
        return self._reading.copy(), float(terminated), terminated, truncated, self._info()

    # ---------------------------------------------------------- sensing
    def true_ranges(self) -> np.ndarray:
        return self._cast_at_pose()[0].copy()

    def _ranges_and_incidence(self) -> tuple[np.ndarray, np.ndarray]:
        r, inc = self._cast_at_pose()
        return r.copy(), inc.copy()

    def _cast_at_pose(self) -> tuple[np.ndarray, np.ndarray]:
        # the teacher reads the true ranges at the pose the step has just sensed from: the
        # last cast is kept, keyed by the pose and the segments
        key = self.pose.tobytes()
        geom = self._geometry()
        memo = getattr(self, "_last_cast", None)
        if memo is not None and memo[0] == key and memo[1] is geom:
            return memo[2]
        x, y, h = self.pose
        angles = h + np.arange(N_BEAMS) * (2 * math.pi / N_BEAMS)
        out = geom.cast(x, y, angles, self.config.range_max)
        self._last_cast = (key, geom, out)
        return out


# ----------------------------------------------------------------- teacher
class Teacher:
    """Scripted driver (the joystick of Willeke's runs), using the true geometry:
    forward until the true front distance is below ``block``; then a right turn
    to the next wall direction (90 degrees); stop in a true corner when blocked."""

    def __init__(self, block: float = 0.5):
        self.block = block
        self.target: float | None = None

    def reset(self) -> None:
        self.target = None

    def __call__(self, world: CornerWorld) -> str:
        r = world.true_ranges()
        h = world.pose[2]
        if self.target is not None:
            err = math.atan2(math.sin(self.target - h), math.cos(self.target - h))
            if abs(err) > world.config.turn_rate / 2:
                return "turn_right"
            self.target = None
        front = min(r[15], r[0], r[1])
        if front < self.block:
            if world.in_corner():
                return "stop"
            k = round(h / (math.pi / 2))
            self.target = (k - 1) * math.pi / 2
            return "turn_right"
        return "forward"


class TRAdapter:
    """A :class:`CornerWorld` as a T-R world; the ``nil`` (goal) action is ``stop``."""

    def __init__(self, env: CornerWorld):
        self.env = env

    def percepts(self) -> dict:
        return self.env.percepts()

    def execute(self, action) -> bool:
        a = str(action)
        self.env.step("stop" if a == "nil" else a)
        return True
