"""Botworld: a 2-D bot that must grab a bar (Nilsson 2000, §VII-A and §VIII-D; experiment N1).

Geometry (all lengths in bar units, angles in radians, counter-clockwise from +x)
------------------------------------------------------------------------------
* The bar lies on the x-axis, centred at the origin, ``-bar_half <= x <= bar_half``.
  It can be grabbed from its south side (``y < 0``); its *normal* points north
  (heading ``pi/2``).
* The *midline* is the bar's perpendicular bisector ``x = 0``.
* The *grab point* is ``(0, -grab_dist)``; the *preparatory area* is the midline
  segment ``x = 0, prep_y[0] <= y <= prep_y[1]`` (the "preparatory box" of §VIII-D
  is that segment widened by ``midline_tol``).
* The bot is a point with pose ``(x, y, heading)``.  It cannot enter the bar's
  "body": a move that would end with ``|x| <= bar_half`` and
  ``-body_depth < y < body_depth`` is refused (the bot stays put).  The arena is
  the square ``|x|, |y| <= arena``; moves out of it are refused as well.

Perceptual predicates (booleans, with tolerances)
-------------------------------------------------
``grabbing``        the bot holds the bar.
``at_bar``          ``|x| <= at_bar_halfwidth`` and ``|y + grab_dist| <= at_bar_depth``.
``facing_bar``      heading within ``heading_tol`` of the normal and ``|x| <= at_bar_halfwidth``
                    (the grab zone of the bar is straight ahead).
``on_midline``      ``|x| <= midline_tol`` (south of the bar).
``facing_midline``  the ray along the heading meets the preparatory segment.
``in_prep_box``     ``|x| <= midline_tol`` and ``prep_y[0] <= y <= prep_y[1]``.
``ccwg`` / ``cwg``  the bot should turn counter-clockwise / clockwise to face the
                    preparatory area: it does not face it (``facing_midline`` false)
                    and that way is the shorter one to face the area's centre.
``ccwb`` / ``cwb``  the bot should turn ccw / cw to face along the bar's normal: the
                    heading error is beyond ``heading_tol`` on that side.

Actions
-------
``move``      durative: advance ``speed`` along the heading (one tick).
``turn_ccw``  durative: rotate by ``+turn_rate``.
``turn_cw``   durative: rotate by ``-turn_rate``.
``grab``      ballistic: takes ``grab_ticks`` steps; it succeeds iff ``at_bar`` and
              ``facing_bar`` held when it started.  While it runs the environment
              ignores the action passed to :meth:`Botworld.step` (``info["busy"]``).
``nil``       do nothing.

Nilsson's tree uses one durative ``turn``; here it is the pair ``turn_ccw``/``turn_cw``
chosen with the ``ccw*``/``cw*`` percepts (turn the shorter way), as in §VIII-D.

API (Gymnasium style, no gymnasium dependency)
----------------------------------------------
``reset(*, seed=None, options=None) -> (obs, info)``; ``options={"pose": (x, y, h)}``
places the bot.  ``step(action) -> (obs, reward, terminated, truncated, info)``.
``obs`` is the pose ``float64[3]``; ``info`` has ``percepts`` (dict of bools),
``features`` (the 9 inputs of §VIII-D), ``busy`` and ``action_done``.  Reward is 1 on
the step the bar is grabbed, else 0; ``terminated`` when grabbing; ``truncated``
after ``max_steps`` steps.  Randomness only from ``self.np_random``.
:meth:`features` gives Nilsson's x1..x9 (§VIII-D) as ``float64[9]``:
x1 grabbing, x2 at_bar, x3 facing_bar, x4 on_midline, x5 in_prep_box,
x6 = ¬x4∧ccwg, x7 = ¬x4∧cwg, x8 = x4∧ccwb, x9 = x4∧cwb.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..loading import DOMAINS_DIR

ACTIONS = ("move", "turn_ccw", "turn_cw", "grab")
PERCEPTS = ("grabbing", "at_bar", "facing_bar", "on_midline", "facing_midline",
            "in_prep_box", "ccwg", "cwg", "ccwb", "cwb")
FEATURES = ("x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8", "x9")
NORMAL = math.pi / 2


def wrap(angle: float) -> float:
    """``angle`` wrapped into ``(-pi, pi]``."""
    a = math.fmod(angle + math.pi, 2 * math.pi)
    if a <= 0:
        a += 2 * math.pi
    return a - math.pi


def _ray_hits(x: float, y: float, h: float, lo: float, hi: float) -> bool:
    """Whether the ray from ``(x, y)`` along heading ``h`` meets ``x = 0`` at ``lo <= y <= hi``."""
    if abs(x) <= 1e-12:
        return False
    dx = math.cos(h)
    if abs(dx) < 1e-12 or x * dx >= 0:  # parallel to or heading away from x = 0
        return False
    yy = y + (-x / dx) * math.sin(h)
    return lo <= yy <= hi


def _features(p: dict) -> np.ndarray:
    """x1..x9 of §VIII-D from a percept dict (module docstring), ``float64[9]``."""
    x4 = p["on_midline"]
    return np.array([p["grabbing"], p["at_bar"], p["facing_bar"], x4, p["in_prep_box"],
                     (not x4) and p["ccwg"], (not x4) and p["cwg"],
                     x4 and p["ccwb"], x4 and p["cwb"]], dtype=float)


@dataclass(frozen=True)
class BotworldConfig:
    """Geometry, tolerances and dynamics of a Botworld (see the module docstring)."""

    bar_half: float = 1.0
    body_depth: float = 0.8
    grab_dist: float = 1.0
    at_bar_halfwidth: float = 0.5
    at_bar_depth: float = 0.1
    heading_tol: float = math.radians(3.0)
    midline_tol: float = 0.15
    prep_y: tuple = (-5.0, -3.0)
    speed: float = 0.1
    turn_rate: float = math.radians(2.0)
    grab_ticks: int = 3
    arena: float = 10.0
    max_steps: int = 1000
    start_x: tuple = (-5.0, 5.0)
    start_y: tuple = (-6.0, -2.5)


class Botworld:
    """The bar-grabbing world; see the module docstring for semantics."""

    actions = ACTIONS
    percept_names = PERCEPTS

    def __init__(self, config: BotworldConfig | None = None):
        self.config = config or BotworldConfig()
        self.np_random = np.random.default_rng()
        self.pose = np.zeros(3)
        self.grabbing = False
        self.steps = 0
        self._ballistic: tuple[str, int, bool] | None = None  # (name, ticks left, ok)

    @property
    def acting(self) -> bool:
        """Whether a ballistic action (the grab) is still running: the next steps continue it."""
        return self._ballistic is not None

    # ------------------------------------------------------------------ gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        c = self.config
        options = options or {}
        if "pose" in options:
            x, y, h = (float(v) for v in options["pose"])
        else:
            x = self.np_random.uniform(*c.start_x)
            y = self.np_random.uniform(*c.start_y)
            h = self.np_random.uniform(-math.pi, math.pi)
        self.pose = np.array([x, y, wrap(h)], dtype=float)
        self.grabbing = bool(options.get("grabbing", False))
        self.steps = 0
        self._ballistic = None
        return self.pose.copy(), self._info(action_done=True)

    def step(self, action: str):
        c = self.config
        busy = self._ballistic is not None
        was_grabbing = self.grabbing
        done = True
        if busy:
            done = self._advance_ballistic()
        elif action == "grab":
            p = self.percepts()
            self._ballistic = ("grab", c.grab_ticks, p["at_bar"] and p["facing_bar"])
            done = self._advance_ballistic()
        elif action == "move":
            x, y, h = self.pose.tolist()
            nx, ny = x + c.speed * math.cos(h), y + c.speed * math.sin(h)
            if not self._blocked(nx, ny):
                self.pose[0], self.pose[1] = nx, ny
        elif action == "turn_ccw":
            self.pose[2] = wrap(float(self.pose[2]) + c.turn_rate)
        elif action == "turn_cw":
            self.pose[2] = wrap(float(self.pose[2]) - c.turn_rate)
        elif action in ("nil", None):
            pass
        else:
            raise InputError(f"unknown Botworld action {action!r}; expected one of {ACTIONS}")
        self.steps += 1
        reward = 1.0 if self.grabbing and not was_grabbing else 0.0
        terminated = self.grabbing
        truncated = (not terminated) and self.steps >= c.max_steps
        info = self._info(action_done=done)
        info["busy"] = busy
        return self.pose.copy(), reward, terminated, truncated, info

    def _advance_ballistic(self) -> bool:
        name, left, ok = self._ballistic
        left -= 1
        if left <= 0:
            self._ballistic = None
            if ok:
                self.grabbing = True
            return True
        self._ballistic = (name, left, ok)
        return False

    def _blocked(self, x: float, y: float) -> bool:
        c = self.config
        if abs(x) > c.arena or abs(y) > c.arena:
            return True
        return abs(x) <= c.bar_half and -c.body_depth < y < c.body_depth

    def _info(self, *, action_done: bool) -> dict:
        p = self.percepts()          # once per step: the features are read off the same dict
        return {"percepts": p, "features": _features(p),
                "busy": False, "action_done": action_done}

    # ------------------------------------------------------------ perception
    def percepts(self) -> dict[str, bool]:
        """The perceptual predicates of the current pose (module docstring)."""
        # Python floats and local names: the same IEEE operations as on the numpy
        # scalars, several times faster (this runs once per simulated tick).
        c = self.config
        x, y, h = self.pose.tolist()
        ax = abs(x)
        near_x = ax <= c.at_bar_halfwidth
        at_bar = near_x and abs(y + c.grab_dist) <= c.at_bar_depth
        dh_bar = wrap(NORMAL - h)
        tol = c.heading_tol
        facing_bar = abs(dh_bar) <= tol and near_x and y < 0
        on_midline = ax <= c.midline_tol and y < 0
        lo, hi = c.prep_y
        in_prep = on_midline and lo <= y <= hi
        facing_mid = _ray_hits(x, y, h, lo, hi)
        dh_goal = wrap(math.atan2(0.5 * (lo + hi) - y, -x) - h)
        return {
            "grabbing": bool(self.grabbing),
            "at_bar": at_bar,
            "facing_bar": facing_bar,
            "on_midline": on_midline,
            "facing_midline": facing_mid,
            "in_prep_box": in_prep,
            "ccwg": not facing_mid and dh_goal > 0,
            "cwg": not facing_mid and dh_goal <= 0,
            "ccwb": dh_bar > tol,
            "cwb": dh_bar < -tol,
        }

    def _ray_hits_prep(self, x: float, y: float, h: float) -> bool:
        return _ray_hits(x, y, h, *self.config.prep_y)

    def features(self) -> np.ndarray:
        """Nilsson's nine binary inputs x1..x9 of §VIII-D as ``float64[9]``."""
        return _features(self.percepts())

    def percept_facts(self) -> list[str]:
        """The true percepts as Prolog atoms (for a T-R belief store)."""
        return [k for k, v in self.percepts().items() if v]


# ----------------------------------------------------------------- teacher
class Teacher:
    """A scripted teacher that drives the bot like a careful human (N1 demos).

    Plan: turn (the shorter way, by the true geometry) until aiming within
    ``aim_tol`` of the centre of the preparatory area, then move, without
    correcting, until on the midline (or until the area is no longer ahead); on
    the midline turn to the bar's normal, move to the bar, grab.  It is
    stateful (it remembers that it committed to a move), so call :meth:`reset`
    at the start of each run.  It sees the true pose, so its demos are not a
    copy of the hand-written program.
    """

    def __init__(self, aim_tol: float = math.radians(8.0)):
        self.aim_tol = aim_tol
        self.committed = False

    def reset(self) -> None:
        self.committed = False

    def __call__(self, world: Botworld) -> str:
        c = world.config
        p = world.percepts()
        x, y, h = world.pose
        if p["grabbing"]:
            return "nil"
        if p["at_bar"] and p["facing_bar"]:
            return "grab"
        if p["on_midline"] or p["facing_bar"]:
            self.committed = False
            d = wrap(NORMAL - h)
            if abs(d) <= c.heading_tol:
                return "move"
            return "turn_ccw" if d > 0 else "turn_cw"
        if self.committed and p["facing_midline"]:
            return "move"
        py = 0.5 * (c.prep_y[0] + c.prep_y[1])
        d = wrap(math.atan2(py - y, -x) - h)
        if p["facing_midline"] and abs(d) <= self.aim_tol:
            self.committed = True
            return "move"
        self.committed = False
        return "turn_ccw" if d > 0 else "turn_cw"


# ------------------------------------------------------------- T-R adapter
HAND_PROGRAM = DOMAINS_DIR / "botworld_tr.pl"
MODEL = HAND_PROGRAM.with_name("botworld_model.pl")


class TRAdapter:
    """A :class:`Botworld` seen as a T-R world (:class:`relnav.tr.interpreter.TRWorld`)."""

    def __init__(self, env: Botworld):
        self.env = env

    def percepts(self) -> dict:
        return self.env.percepts()

    def execute(self, action) -> bool:
        _, _, _, _, info = self.env.step(str(action))
        return info["action_done"]
