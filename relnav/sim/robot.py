"""A simulated robot that finds the exit of an unknown building (``relnav drive``).

The paper drove a real robot with the CARMEN toolkit; here the same policy
drives a robot in **pyrobosim** (headless, no ROS).  The topological decisions
are exactly those of :func:`relnav.navigation.navigate` (or of the LRTA* and
optimal baselines): the executor calls back before every place it enters, and
the robot then drives there in the simulator.  What the simulation adds is
metric: distance driven and time taken.

The simulated building is laid out from the world's ``rect/5`` geometry
(:mod:`relnav.sim.layout`); a driver (:mod:`relnav.sim.drivers`: pyrobosim with
its planners, or a kinematic fallback) moves the robot through the door the
executor chose and measures the distance and time.  :func:`drive` runs the method
through the navigation method registry (:data:`relnav.navigation.runs.RUNNERS`)
with the driver as ``on_enter``.

Randomness: the executor's choices come from ``seed`` as in ``relnav
navigate``; RRT and PRM sample with numpy's global generator, which is seeded
from ``seed`` for the run and restored afterwards, and RRT stops at a node budget (never
at a wall-clock limit), so a run depends on ``seed`` only, not on earlier work in the
process or on the machine's load.

``backend="kinematic"`` is the secondary fallback without pyrobosim;
``backend="auto"`` uses pyrobosim when it is installed.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError, ModelError
from ..world import World
from .drivers import PLANNERS, Hop, KinematicDriver, PyrobosimDriver, pyrobosim_available
from .layout import layout

BACKENDS = ("auto", "pyrobosim", "kinematic")
METHODS = ("policy", "lrta", "optimal")


@dataclass
class DriveResult:
    """The outcome of a simulated run: the executor's result plus metric figures."""

    world: str
    start: str
    method: str
    backend: str
    planner: str | None
    seed: int
    steps: int
    path: list[str]
    reached: bool
    distance_m: float
    time_s: float
    vertical_m: float
    planning_s: float
    wall_s: float
    optimal_steps: int | None
    hops: list[Hop] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        """The ``relnav drive --json`` object."""
        return {"world": self.world, "start": self.start, "method": self.method,
                "backend": self.backend, "planner": self.planner, "seed": self.seed,
                "steps": self.steps, "path": list(self.path), "reached": bool(self.reached),
                "optimal_steps": self.optimal_steps,
                "distance_m": round(self.distance_m, 3), "time_s": round(self.time_s, 3),
                "vertical_m": round(self.vertical_m, 3),
                "timing": {"planning_s": round(self.planning_s, 3), "wall_s": round(self.wall_s, 3)},
                "hops": [{"from": h.frm, "to": h.to, "distance_m": round(h.distance_m, 3),
                          "time_s": round(h.time_s, 3), "floors": list(h.floors)} for h in self.hops]}


def summary(res: DriveResult) -> str:
    """A few lines for the terminal."""
    status = "reached the goal" if res.reached else "did NOT reach the goal"
    planner = f", planner {res.planner}" if res.planner else ""
    lines = [f"{res.method} on a simulated robot ({res.backend}{planner}) from {res.start} in "
             f"{res.world}: {status}",
             f"  {res.steps} places entered (optimal {res.optimal_steps}), {res.distance_m:.1f} m driven"
             + (f" (incl. {res.vertical_m:.1f} m up/down)" if res.vertical_m else "")
             + f", {res.time_s:.1f} s simulated time; {res.wall_s:.1f} s wall time "
             f"({res.planning_s:.2f} s planning)",
             "  path: " + " -> ".join(res.path)]
    return "\n".join(lines)


def drive(world: World, policy=None, start: str | None = None, *, method: str = "policy",
          seed: int = 0, max_steps: int | None = None, planner: str = "astar",
          backend: str = "auto", noise: float = 0.0, strategy: int = 1,
          grid_resolution: float = 0.2, executor: str = "bounded") -> DriveResult:
    """Run ``method`` (``policy``, ``lrta`` or ``optimal``; ``executor`` runs ``policy``) from
    ``start`` and drive a simulated robot along every place it enters (see the module docstring)."""
    from ..navigation.baselines import optimal_steps
    from ..navigation.executor import check_run_args
    from ..navigation.runs import check_method, run_method

    start, max_steps = check_run_args(world, start, max_steps)
    check_method(method, policy, METHODS, executor=executor)
    if planner not in PLANNERS:
        raise InputError(f"unknown planner {planner!r} (use {', '.join(PLANNERS)})")
    if backend not in BACKENDS:
        raise InputError(f"unknown backend {backend!r} (use {', '.join(BACKENDS)})")
    if backend == "auto":
        backend = "pyrobosim" if pyrobosim_available() else "kinematic"
    lay = layout(world)
    t_wall = time.perf_counter()
    state = np.random.get_state()
    np.random.seed(int(np.random.SeedSequence([int(seed) & 0xFFFFFFFF, 7]).generate_state(1)[0]))
    try:
        if backend == "pyrobosim":
            drv: KinematicDriver = PyrobosimDriver(world, lay, start, planner, seed, grid_resolution)
        else:
            drv = KinematicDriver(world, lay, start)
        try:
            res = run_method(world, method, start, policy=policy, seed=seed, max_steps=max_steps,
                             noise=noise, strategy=strategy, on_enter=drv.enter, executor=executor)
        finally:
            drv.close()
    finally:
        np.random.set_state(state)
    wall = time.perf_counter() - t_wall
    if drv.place != res.path[-1]:
        raise ModelError(f"the robot ended in {drv.place!r} but the executor in {res.path[-1]!r}")
    return DriveResult(world=world.name, start=start, method=method, backend=drv.backend,
                       planner=drv.planner, seed=seed, steps=res.steps, path=list(res.path),
                       reached=bool(res.reached),
                       distance_m=float(sum(h.distance_m for h in drv.hops)),
                       time_s=float(sum(h.time_s for h in drv.hops)), vertical_m=drv.vertical_m,
                       planning_s=drv.planning_s, wall_s=wall,
                       optimal_steps=optimal_steps(world).get(start), hops=drv.hops)
