"""Benchmark: ``relnav reproduce`` per experiment, wall and CPU time, with baselines run in
the same process; and N3's hot paths against their previous implementations.

``python bench/bench_reproduce.py [EXP ...] [--jobs 2] [--quick] [--no-runs]`` (default
experiment: ``n3``; ``all`` runs E1-E5 and N1-N3 one by one).

The machine these figures come from has 2 cores shared by several engineers, so wall
times swing by a factor of 3 or more with the load: the script prints the load average,
the CPU time of every command (user + system of the command and its worker processes,
``getrusage(RUSAGE_CHILDREN)``), and every figure as a ratio against a baseline measured
in this process just before it:

(a) **baseline**: a bare ``Botworld.step`` loop (``BASE_TICKS`` ticks, CPU seconds);
(b) N3's hot paths, new against the previous implementation (kept below as
    ``_PreviousBotworld`` / ``_PreviousTRNet`` / ``_PreviousCornerWorld``, the code they
    replaced), with a check that both give bit-identical results: one Botworld tick with
    the learner's features, one corner-world tick with the teacher reading the true
    ranges, and one T-R net TD(0) update (sigmoid and product AND layers);
(c) each ``relnav reproduce EXP --jobs J`` as a subprocess: wall, CPU, CPU per job
    (what the wall time would be on ``J`` idle cores with perfectly balanced tasks),
    and CPU in units of (a).

What the profile showed (cProfile of single N3 tasks, ``experiments.n3._task``, and of
``relnav reproduce n3``; ``python -X importtime`` of the CLI; N3's Prolog work is the
interpreter and regression checks of two programs after the runs):

* 13 of N3's 26 tasks are Botworld T-R net runs (1000 Q-learning episodes + 200 replayed
  TD updates after each = 2*10^5 updates, about 4.7*10^5 world ticks, 21 greedy
  evaluations).  In one such run 40% of the time was ``Botworld.step``, and half of that
  was waste: ``percepts()`` ran twice per tick (once for ``info["percepts"]``, once more
  inside ``features()`` for ``info["features"]``), on numpy scalars (``x, y, h =
  self.pose``), and the learner's feature function then built the nine inputs a third
  time.  Now: one percept evaluation per tick on Python floats (the same IEEE operations,
  so the same trajectories), and :func:`relnav.rl.botworld_rl.nilsson_features` takes
  the step's ``info["features"]``.
* 39% was the T-R net's TD update (two forward passes and a backward pass of an 8x9 net:
  ~45 numpy calls of ~0.5 us each on tiny arrays).  The updates are sequential (each
  depends on the last), so they cannot be batched without changing the results; instead
  the forward pass runs in place with the sigmoid's halving folded into the gains (exact:
  scaling by a power of two commutes with rounding), the product AND layer and its
  reverse accumulation run on Python floats in the numpy expressions' order, and
  ``dQ/dV`` (one non-zero row) is added to that row only.  Bit-identical to before.
* The two corner-world tasks spent 65% in the sonar ray casting of
  :mod:`relnav.sim.corner` (cProfile of the task with 100 teacher episodes: 12 s CPU,
  74,271 casts of 16 beams against 4-12 segments, 63 us of numpy overhead each on such
  small arrays, plus 10 us stacking the ray directions and 10 us normalising the edges
  hit).  Now the segments' start points, edge vectors, unit edges and squared lengths are
  computed once per layout (:class:`relnav.sim.corner.RayCaster`), a cast is the same
  element-wise IEEE operations on them in about half the numpy calls, the teacher's
  ``true_ranges()`` reuses the cast the step has just made at the same pose, and a single
  reading is not averaged (``np.mean`` of one row is that row).  Bit-identical; the
  corner tasks went from the two longest of N3 (39 and 65 s wall under load) to 8 and
  14 s, so :func:`relnav.experiments.n3.run` now orders the tasks by their measured run
  times (longest first) rather than putting the corner world first.
* The prototype variants are dominated by Botworld ticks in evaluation and in the
  empirical regression check.
* Start-up is small: ``python -X importtime`` puts N3's imports at about 0.4 s per worker
  (networkx, through ``relnav.loading``); the serial tail after the pool (two interpreter
  runs of 20 episodes, two Prolog regression checks, three plots) is about 3 s of CPU.

Measured (``/usr/bin/time -v relnav reproduce n3 --jobs 2``, load average 7-10 on the 2
shared cores, so the wall times are 3x what an idle machine gives): before, 240.3 s user
CPU (811 s wall); after, 165.5 s user CPU (545 s wall), i.e. about 83 s per core on an
idle 2-core machine.  Every JSON result and every exported program is identical to the
run before the change (timing fields apart).

After the corner world's change, the previous code and the new one run back to back
(load average 4-8): previous 139.8 s user CPU (252 s wall), new 127.9 s (273 s wall, the
load having risen); this script's (c) gave 139.2 s CPU at load 7-8.5.  That is 64-70 s
per core, about 75 s wall on two idle cores with the 3 s serial tail.  CPU time itself
rises by about 10% under heavy load (shared caches), so the two runs are the comparison.
``relnav reproduce all`` (E1-E5, N1-N3, ``--jobs 2``, ``/usr/bin/time``): 251 s CPU, 499 s
wall at load 5.6-6.3 (an earlier run 292 s CPU, 581 s wall at load 4-7); the wall time is
spent in N3 (37%), E3 (30%), N2 on IR-SIM (12%) and E2 (10%).
"""
from __future__ import annotations

import argparse
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

BASE_TICKS = 100_000
ALL = ("e1", "e2", "e3", "e4", "e5", "n1", "n2", "n3")


# ------------------------------------------------------ previous implementations
def _product_backward_reference(c, g_and):
    m = len(c)
    P = np.concatenate(([1.0], np.cumprod(1.0 - c[:-1])))
    H = np.zeros(m + 1)
    for i in range(m - 1, -1, -1):
        H[i] = g_and[i] * c[i] + H[i + 1] * (1.0 - c[i])
    return P * (g_and - H[1:])


def _previous_classes():
    from relnav.rl.trnet import TRNet, _sigmoid, and_product
    from relnav.sim.botworld import NORMAL, Botworld, wrap

    class _PreviousBotworld(Botworld):
        """Botworld as it was: percepts on numpy scalars, computed twice per step."""

        def step(self, action):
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
                x, y, h = self.pose
                nx, ny = x + c.speed * math.cos(h), y + c.speed * math.sin(h)
                if not self._blocked(nx, ny):
                    self.pose[0], self.pose[1] = nx, ny
            elif action == "turn_ccw":
                self.pose[2] = wrap(self.pose[2] + c.turn_rate)
            elif action == "turn_cw":
                self.pose[2] = wrap(self.pose[2] - c.turn_rate)
            self.steps += 1
            reward = 1.0 if self.grabbing and not was_grabbing else 0.0
            terminated = self.grabbing
            truncated = (not terminated) and self.steps >= c.max_steps
            info = self._info(action_done=done)
            info["busy"] = busy
            return self.pose.copy(), reward, terminated, truncated, info

        def _info(self, *, action_done):
            return {"percepts": self.percepts(), "features": self.features(),
                    "busy": False, "action_done": action_done}

        def percepts(self):
            c = self.config
            x, y, h = self.pose
            at_bar = abs(x) <= c.at_bar_halfwidth and abs(y + c.grab_dist) <= c.at_bar_depth
            dh_bar = wrap(NORMAL - h)
            facing_bar = abs(dh_bar) <= c.heading_tol and abs(x) <= c.at_bar_halfwidth and y < 0
            on_midline = abs(x) <= c.midline_tol and y < 0
            in_prep = on_midline and c.prep_y[0] <= y <= c.prep_y[1]
            dx, dy = math.cos(h), math.sin(h)
            facing_mid = (abs(x) > 1e-12 and not (abs(dx) < 1e-12 or x * dx >= 0)
                          and c.prep_y[0] <= y + (-x / dx) * dy <= c.prep_y[1])
            py = 0.5 * (c.prep_y[0] + c.prep_y[1])
            dh_goal = wrap(math.atan2(py - y, -x) - h)
            return {"grabbing": bool(self.grabbing), "at_bar": bool(at_bar),
                    "facing_bar": bool(facing_bar), "on_midline": bool(on_midline),
                    "facing_midline": bool(facing_mid), "in_prep_box": bool(in_prep),
                    "ccwg": bool(not facing_mid and dh_goal > 0),
                    "cwg": bool(not facing_mid and dh_goal <= 0),
                    "ccwb": bool(dh_bar > c.heading_tol), "cwb": bool(dh_bar < -c.heading_tol)}

        def features(self):
            p = self.percepts()
            x4 = p["on_midline"]
            return np.array([p["grabbing"], p["at_bar"], p["facing_bar"], x4, p["in_prep_box"],
                             (not x4) and p["ccwg"], (not x4) and p["cwg"],
                             x4 and p["ccwb"], x4 and p["cwb"]], dtype=float)

    def previous_features(world, info=None):
        from relnav.rl.botworld_rl import features_from_percepts
        p = info.get("percepts") if info is not None else None
        return features_from_percepts(p if p is not None else world.percepts())
    previous_features.uses_info = True

    class _PreviousTRNet(TRNet):
        """The T-R net's forward pass and TD update as they were (plain numpy expressions)."""

        def forward(self, x):
            self._ensure()
            x = np.asarray(x, dtype=float)
            c = _sigmoid(self.cond_gain * (self.W_ @ x + self.b_))
            if self.last_true:
                c[-1] = 1.0
            if self.and_mode == "sigmoid":
                g = _sigmoid(self.and_weights_ @ c + self.and_bias_)
            else:
                g = and_product(c)
            return c, g, self.V_ @ g

        _forward = forward

        def gradients(self, x, a, fwd=None):
            x = np.asarray(x, dtype=float)
            c, g, _ = self.forward(x) if fwd is None else fwd
            gV = np.zeros_like(self.V_)
            gV[a] = g
            g_and = self.V_[a]
            if self.and_mode == "sigmoid":
                g_c = self.and_weights_.T @ (g_and * g * (1 - g))
            else:
                g_c = _product_backward_reference(c, g_and)
            g_z = g_c * c * (1 - c) * self.cond_gain
            if self.last_true:
                g_z[-1] = 0.0
            return np.outer(g_z, x), g_z, gV

        def td_update(self, x, a, reward, y=None, terminal=False, discount=None):
            self._ensure()
            a = self.actions.index(a) if isinstance(a, str) else int(a)
            g = self.gamma if discount is None else discount
            target = reward if terminal else reward + g * float(np.max(self.q(y)))
            x = np.asarray(x, dtype=float)
            fwd = self.forward(x)
            delta = target - float(fwd[2][a])
            gW, gb, gV = self.gradients(x, a, fwd)
            self.W_ += self.lr * delta * gW
            self.b_ += self.lr * delta * gb
            self.V_ += self.lr * delta * gV
            return delta

    return _PreviousBotworld, previous_features, _PreviousTRNet


def _cast_reference(segs, x, y, angles, range_max):
    """The corner world's ray casting as it was: every array built from ``segs`` per call."""
    d = np.stack([np.cos(angles), np.sin(angles)], axis=1)[:, None, :]   # (b,1,2)
    p = segs[None, :, :2]
    e = (segs[:, 2:] - segs[:, :2])[None, :, :]                         # (1,s,2)
    denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]                # (b,s)
    qx, qy = p[..., 0] - x, p[..., 1] - y
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qx * e[..., 1] - qy * e[..., 0]) / denom
        u = (qx * d[..., 1] - qy * d[..., 0]) / denom
    ok = (np.abs(denom) > 1e-12) & (t > 1e-9) & (u >= 0) & (u <= 1)
    t = np.where(ok, t, np.inf)
    k = np.argmin(t, axis=1)
    dist = t[np.arange(len(angles)), k]
    ev = e[0, k]
    ev = ev / np.linalg.norm(ev, axis=1, keepdims=True)
    cosang = np.abs(d[:, 0, 0] * ev[:, 0] + d[:, 0, 1] * ev[:, 1])       # |cos(ray, edge)|
    incidence = np.pi / 2 - np.arccos(np.clip(cosang, 0, 1))             # from the normal
    hit = np.isfinite(dist) & (dist <= range_max)
    return np.where(hit, dist, range_max), np.where(hit, incidence, np.pi / 2)


def _seg_dist_reference(segs, x, y):
    a, b = segs[:, :2], segs[:, 2:]
    ab = b - a
    t = np.clip(((x - a[:, 0]) * ab[:, 0] + (y - a[:, 1]) * ab[:, 1]) / (ab ** 2).sum(1), 0, 1)
    px, py = a[:, 0] + t * ab[:, 0], a[:, 1] + t * ab[:, 1]
    return float(np.min(np.hypot(px - x, py - y)))


def _previous_corner_world():
    from relnav.errors import InputError
    from relnav.sim.corner import ACTIONS, N_BEAMS, CornerWorld

    class _PreviousCornerWorld(CornerWorld):
        """The corner world as it was: the segments' arrays rebuilt for every cast and every
        collision test, the mean of the history taken even for one reading."""

        def step(self, action):
            c = self.config
            x, y, h = self.pose
            if action == "forward":
                nx, ny = x + c.speed * math.cos(h), y + c.speed * math.sin(h)
                if _seg_dist_reference(self.segs, nx, ny) < c.radius:
                    self.collisions += 1
                else:
                    self.pose[:2] = nx, ny
            elif action == "turn_right":
                self.pose[2] = h - c.turn_rate
            elif action == "turn_left":
                self.pose[2] = h + c.turn_rate
            elif action not in ("stop", "nil", None):
                raise InputError(f"unknown corner-world action {action!r}; expected one of {ACTIONS}")
            self.pose[2] = math.atan2(math.sin(self.pose[2]), math.cos(self.pose[2]))
            self.steps += 1
            self._reading = self._sense()
            terminated = self.in_corner() and action == "stop"
            truncated = self.steps >= c.max_steps
            return self._reading.copy(), float(terminated), terminated, truncated, self._info()

        def _sense(self):
            c = self.config
            r, inc = self._ranges_and_incidence()
            rng = self.np_random
            r = r + rng.normal(0, 1, N_BEAMS) * (c.sigma + c.sigma_rel * r)
            lost = (inc > c.specular_angle) & (rng.random(N_BEAMS) < c.specular_p)
            r = np.clip(np.where(lost, c.range_max, r), 0.0, c.range_max)
            self._history.append(r)
            self._history = self._history[-max(1, c.average):]
            return np.mean(self._history, axis=0)

        def _angles(self):
            x, y, h = self.pose
            return x, y, h + np.arange(N_BEAMS) * (2 * math.pi / N_BEAMS)

        def true_ranges(self):
            x, y, a = self._angles()
            return _cast_reference(self.segs, x, y, a, self.config.range_max)[0]

        def _ranges_and_incidence(self):
            x, y, a = self._angles()
            return _cast_reference(self.segs, x, y, a, self.config.range_max)

    return _PreviousCornerWorld


def _corner_ticks(world, ticks: int):
    """``ticks`` corner-world ticks, the teacher driving with a turn mixed in every 7th tick,
    a new seeded layout at every episode end; the trace of poses, readings and true ranges."""
    from relnav.sim.corner import Teacher
    teacher = Teacher()
    world.reset(seed=3)
    trace = []
    for k in range(ticks):
        a = "turn_left" if k % 7 == 6 else teacher(world)
        obs, _, term, trunc, _ = world.step(a)
        trace.append(obs.tobytes() + world.pose.tobytes() + world.true_ranges().tobytes())
        if term or trunc or k % 300 == 299:
            teacher.reset()
            world.reset(seed=k)
    return trace


# ------------------------------------------------------------------ measurements
def _cpu() -> float:
    return time.process_time()


def bare_botworld(ticks: int = BASE_TICKS) -> float:
    """(a): CPU seconds of ``ticks`` bare ``Botworld.step`` calls (turning on the spot)."""
    from relnav.sim.botworld import Botworld
    w = Botworld()
    w.reset(seed=0)
    t = _cpu()
    for _ in range(ticks):
        w.step("turn_ccw")
    return _cpu() - t


def _botworld_ticks(world, features, ticks: int):
    """``ticks`` ticks of a fixed action pattern with the learner's features; the trace."""
    world.reset(seed=1)
    acts = ("move", "move", "turn_ccw", "move", "turn_cw", "move", "move", "turn_ccw")
    trace = []
    for k in range(ticks):
        obs, _, term, trunc, info = world.step(acts[k % len(acts)])
        x = features(world, info)
        trace.append(obs.tobytes() + x.tobytes())
        if term or trunc:
            world.reset(seed=k)
    return trace


def hot_paths(ticks: int = 20_000, updates: int = 10_000, corner_ticks: int = 10_000
              ) -> list[tuple[str, float, float]]:
    """(b): ``(name, previous CPU s, new CPU s)``; raises if results differ by one bit."""
    from relnav.rl.botworld_rl import nilsson_features
    from relnav.rl.trnet import TRNet
    from relnav.rl.trnet_protocol import BOT_ACTIONS, TRNET_BOT
    from relnav.sim.botworld import Botworld
    PrevBot, prev_features, PrevNet = _previous_classes()
    rows = []
    out = {}
    for tag, world, feats in (("previous", PrevBot(), prev_features),
                              ("new", Botworld(), nilsson_features)):
        t = _cpu()
        out[tag] = (_botworld_ticks(world, feats, ticks), _cpu() - t)
    if out["previous"][0] != out["new"][0]:
        raise AssertionError("Botworld: the new step differs from the previous one")
    rows.append((f"Botworld tick + features ({ticks} ticks)", out["previous"][1], out["new"][1]))
    from relnav.sim.corner import CornerWorld
    for tag, world in (("previous", _previous_corner_world()()), ("new", CornerWorld())):
        t = _cpu()
        out[tag] = (_corner_ticks(world, corner_ticks), _cpu() - t)
    if out["previous"][0] != out["new"][0]:
        raise AssertionError("corner world: the new ray casting differs from the previous one")
    rows.append((f"corner world tick + teacher ({corner_ticks} ticks)", out["previous"][1],
                 out["new"][1]))
    rng = np.random.default_rng(0)
    X = rng.integers(0, 2, (512, 9)).astype(float)
    idx = rng.integers(512, size=(updates, 2))
    for mode in ("sigmoid", "product"):
        res = {}
        for tag, cls in (("previous", PrevNet), ("new", TRNet)):
            net = cls(9, BOT_ACTIONS, and_mode=mode, seed=5, **TRNET_BOT).reset_learning()
            t = _cpu()
            deltas = [net.td_update(X[i], k % 4, 0.0, X[j], False, 0.99)
                      for k, (i, j) in enumerate(idx)]
            res[tag] = (deltas, net.W_.tobytes() + net.b_.tobytes() + net.V_.tobytes(),
                        _cpu() - t)
        if res["previous"][:2] != res["new"][:2]:
            raise AssertionError(f"T-R net ({mode}): the new TD update differs from the previous")
        rows.append((f"T-R net TD update, {mode} AND ({updates} updates)",
                     res["previous"][2], res["new"][2]))
    return rows


def reproduce(exp: str, jobs: int, quick: bool) -> tuple[float, float, int]:
    """(c): ``(wall s, CPU s, exit code)`` of ``relnav reproduce EXP`` in a subprocess."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with tempfile.TemporaryDirectory() as out:
        cmd = [sys.executable, "-m", "relnav.cli", "reproduce", exp, "--jobs", str(jobs),
               "--out", out] + (["--quick"] if quick else [])
        t = time.perf_counter()
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
        wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, rc


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("experiments", nargs="*", default=["n3"])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="tiny protocols (smoke test)")
    ap.add_argument("--no-runs", action="store_true", help="only (a) and (b)")
    args = ap.parse_args(argv)
    exps = list(ALL) if args.experiments == ["all"] else args.experiments
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores "
          "(shared machine: read the ratios, not the absolute times)")
    base = bare_botworld()
    print(f"(a) baseline: {BASE_TICKS} bare Botworld steps {base:.3f} s CPU "
          f"({base / BASE_TICKS * 1e6:.2f} us/step)")
    print("(b) N3 hot paths, previous implementation vs now (bit-identical results):")
    for name, old, new in hot_paths():
        print(f"    {name:<48} {old:7.3f} s -> {new:7.3f} s CPU   x{old / new:.2f} faster")
    if args.no_runs:
        return 0
    print(f"(c) relnav reproduce, --jobs {args.jobs}{' --quick' if args.quick else ''}:")
    total_w = total_c = 0.0
    for exp in exps:
        base = bare_botworld()
        wall, cpu, rc = reproduce(exp, args.jobs, args.quick)
        total_w, total_c = total_w + wall, total_c + cpu
        print(f"    {exp:<4} wall {wall:7.1f} s  CPU {cpu:7.1f} s  CPU/job {cpu / args.jobs:6.1f} s"
              f"  = {cpu / base:6.0f}x baseline (a){'' if rc == 0 else f'  EXIT {rc}'}",
              flush=True)
    if len(exps) > 1:
        print(f"    all  wall {total_w:7.1f} s  CPU {total_c:7.1f} s  "
              f"CPU/job {total_c / args.jobs:6.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
