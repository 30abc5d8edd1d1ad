"""A simulated robot that finds the exit of an unknown building (``relnav drive``).

The paper drove a real robot with the CARMEN toolkit; here the same policy
drives a robot in **pyrobosim** (headless, no ROS).  The topological decisions
are exactly those of :func:`relnav.navigation.navigate` (or of the LRTA* and
optimal baselines): the executor calls back before every place it enters, and
the robot then drives there in the simulator.  What the simulation adds is
metric: distance driven and time taken.

The simulated building (:func:`build_sim_world`) comes from the world's
geometry, which must give a ``rect/5`` for every place:

* every place becomes a pyrobosim *room* whose footprint is its rectangle
  shrunk by :data:`INSET` on every side (pyrobosim rooms may not touch; the
  strip between two touching rectangles is the wall);
* every door ``con(a, b)`` becomes a pyrobosim *hallway* (a door passage) of
  width up to :data:`DOOR_WIDTH` across the middle of the boundary segment
  that the two rectangles share -- the world file's rectangles must touch
  there (:func:`relnav.buildings.geometry.touch`), else the world is rejected;
* pyrobosim is 2-D, so floors are laid out side by side along x (floor
  ``k``-th lowest shifted by ``k`` building widths plus a gap).  A vertical
  passage on several floors becomes one room per floor (``stairs@1``,
  ``stairs@2``); going up or down inside it moves the robot to the same spot
  of the copy on the other floor and counts :data:`FLOOR_HEIGHT` metres and
  ``FLOOR_HEIGHT / VERTICAL_SPEED`` seconds per floor.

Each move from place ``a`` to its neighbour ``b`` is planned by the chosen
pyrobosim planner (``astar`` on an occupancy grid, ``rrt`` or ``prm``) in two
legs, ``a``'s centre to the door's centre and the door's centre to ``b``'s
centre, so the robot passes exactly the door the executor chose; the joined
path is followed by pyrobosim's ``ConstantVelocityExecutor`` as fast as
possible (simulated time, not wall time).  After each move the simulator's
own idea of where the robot is (``robot.location``) must be ``b``; anything
else raises :class:`~relnav.errors.ModelError`.  A planner failure raises
:class:`~relnav.errors.ModelError` too.  Distance is the length of the
driven paths plus vertical metres; time is the duration of pyrobosim's
trajectories plus vertical travel time.

Randomness: the executor's choices come from ``seed`` as in ``relnav
navigate``; RRT and PRM sample with numpy's global generator, which is seeded
from ``seed`` for the run and restored afterwards, so a run is reproducible.

``backend="kinematic"`` is a secondary fallback for machines without
pyrobosim: straight segments centre -> door -> centre at the same speed, no
planner, no collision model.  ``backend="auto"`` uses pyrobosim when it is
installed.
"""
from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError, ModelError
from ..world import World

INSET = 0.25          #: metres each rectangle is shrunk by (half the wall strip)
DOOR_WIDTH = 1.0      #: metres, the widest door passage
DOOR_DEPTH = 1.0      #: metres a door passage reaches into each room (at most)
WALL_WIDTH = 0.2      #: pyrobosim wall width
ROBOT_RADIUS = 0.2    #: metres
SPEED = 1.0           #: m/s, linear velocity of the path executor
FLOOR_HEIGHT = 3.5    #: metres between floors
VERTICAL_SPEED = 0.5  #: m/s up or down a vertical passage
FLOOR_GAP = 8.0       #: metres between floors laid out side by side
PLANNERS = ("astar", "rrt", "prm")
BACKENDS = ("auto", "pyrobosim", "kinematic")
METHODS = ("policy", "lrta", "optimal")


# -- geometry of the simulated building ------------------------------------------------------

@dataclass(frozen=True)
class Door:
    """A door between places ``a`` and ``b`` on ``floor``: its centre and the unit normal
    pointing from ``a`` into ``b``; ``width`` is the passage width."""

    a: str
    b: str
    floor: int
    centre: tuple[float, float]
    normal: tuple[float, float]
    width: float
    depth_a: float
    depth_b: float


@dataclass
class Layout:
    """Where every place copy is in the 2-D simulation.

    ``rooms`` maps a room name to ``(place, floor, (x0, y0, x1, y1))`` (shifted
    rectangle, before the inset); ``copies[place]`` maps each floor of the place
    to its room name; ``doors[(a, b)]`` lists the doors between ``a`` and ``b``
    (one per common floor, ``a < b``).
    """

    rooms: dict[str, tuple[str, int, tuple[float, float, float, float]]]
    copies: dict[str, dict[int, str]]
    doors: dict[tuple[str, str], list[Door]]
    floor_order: list[int]

    def centre(self, room: str) -> tuple[float, float]:
        x0, y0, x1, y1 = self.rooms[room][2]
        return ((x0 + x1) / 2, (y0 + y1) / 2)

    def door(self, a: str, b: str, floor: int) -> Door:
        key = (a, b) if a <= b else (b, a)
        for d in self.doors[key]:
            if d.floor == floor:
                return d
        raise ModelError(f"no door between {a!r} and {b!r} on floor {floor}")


def _floors_of(world: World, p: str) -> tuple[int, ...]:
    return tuple(world.floors.get(p, ())) or (0,)


def layout(world: World) -> Layout:
    """The 2-D layout of ``world`` (see the module docstring); raises :class:`InputError`
    when a place has no rectangle or a door joins rectangles that do not touch."""
    missing = [p for p in world.places if p not in world.rects]
    if missing:
        raise InputError(f"the simulated robot needs rect/5 geometry for every place; world "
                         f"{world.name!r} has none for {', '.join(missing[:8])}"
                         + (" ..." if len(missing) > 8 else ""), path=world.source)
    rects = world.rects
    xmin = min(r[0] for r in rects.values())
    xmax = max(r[2] for r in rects.values())
    shift_w = (xmax - xmin) + FLOOR_GAP
    order = sorted({f for p in world.places for f in _floors_of(world, p)})
    rank = {f: i for i, f in enumerate(order)}
    rooms: dict[str, tuple[str, int, tuple[float, float, float, float]]] = {}
    copies: dict[str, dict[int, str]] = {}
    for p in world.places:
        fl = _floors_of(world, p)
        x0, y0, x1, y1 = rects[p]
        copies[p] = {}
        for f in fl:
            name = p if len(fl) == 1 else f"{p}@{f}"
            dx = rank[f] * shift_w
            rooms[name] = (p, f, (x0 + dx, y0, x1 + dx, y1))
            copies[p][f] = name
    doors: dict[tuple[str, str], list[Door]] = {}
    for a, b in world.edges:
        common = sorted(set(_floors_of(world, a)) & set(_floors_of(world, b)))
        if not common:
            raise InputError(f"con({a}, {b}): the two places share no floor "
                             f"({_floors_of(world, a)} / {_floors_of(world, b)})", path=world.source)
        for f in common:
            doors.setdefault((a, b), []).append(
                _door(world, a, b, f, rooms[copies[a][f]][2], rooms[copies[b][f]][2]))
    return Layout(rooms, copies, doors, order)


def _door(world: World, a: str, b: str, floor: int, ra, rb) -> Door:
    ax0, ay0, ax1, ay1 = ra
    bx0, by0, bx1, by1 = rb
    tol = 1e-6
    ox0, ox1 = max(ax0, bx0), min(ax1, bx1)
    oy0, oy1 = max(ay0, by0), min(ay1, by1)
    if ox1 - ox0 > tol and abs(oy1 - oy0) <= tol:       # a horizontal shared wall at y = oy0
        length = ox1 - ox0
        centre = ((ox0 + ox1) / 2, oy0)
        normal = (0.0, 1.0) if abs(ay1 - oy0) <= tol else (0.0, -1.0)
        depth_a, depth_b = (ay1 - ay0) / 2, (by1 - by0) / 2
    elif oy1 - oy0 > tol and abs(ox1 - ox0) <= tol:     # a vertical shared wall at x = ox0
        length = oy1 - oy0
        centre = (ox0, (oy0 + oy1) / 2)
        normal = (1.0, 0.0) if abs(ax1 - ox0) <= tol else (-1.0, 0.0)
        depth_a, depth_b = (ax1 - ax0) / 2, (bx1 - bx0) / 2
    else:
        raise InputError(f"con({a}, {b}): rectangles {world.rects[a]} and {world.rects[b]} do not "
                         f"share a wall segment, so the door has no place in the simulation",
                         path=world.source)
    width = min(DOOR_WIDTH, length - 2 * (INSET + 0.1))
    if width < 2 * ROBOT_RADIUS + 0.3:
        raise InputError(f"con({a}, {b}): the shared wall is {length:.2f} m long, too short for a "
                         f"door the robot fits through", path=world.source)
    depth_a, depth_b = min(DOOR_DEPTH, depth_a), min(DOOR_DEPTH, depth_b)
    return Door(a, b, floor, centre, normal, width, depth_a, depth_b)


def _path_length(points: list[tuple[float, float]]) -> float:
    return float(sum(math.dist(p, q) for p, q in zip(points, points[1:])))


# -- results -----------------------------------------------------------------------------------

@dataclass
class Hop:
    """One move between neighbouring places."""

    frm: str
    to: str
    distance_m: float
    time_s: float
    floors: tuple[int, int]
    planning_s: float = 0.0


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


# -- drivers -------------------------------------------------------------------------------------

class _KinematicDriver:
    """Straight segments centre -> door centre -> centre (the secondary fallback)."""

    backend = "kinematic"
    planner = None

    def __init__(self, world: World, lay: Layout, start: str):
        self.world, self.lay = world, lay
        self.place = start
        self.floor = min(lay.copies[start])
        self.pos = lay.centre(lay.copies[start][self.floor])
        self.hops: list[Hop] = []
        self.vertical_m = 0.0
        self.planning_s = 0.0

    def _target_floor(self, a: str, b: str) -> int:
        key = (a, b) if a <= b else (b, a)
        floors = [d.floor for d in self.lay.doors[key]]
        return min(floors, key=lambda f: (abs(f - self.floor), f))

    def _set_off(self, a: str, b: str) -> tuple[int, float, float]:
        """Check the robot is in ``a``; ride to the floor of the door to ``b`` if needed.
        Returns (that floor, metres ridden, seconds ridden)."""
        if a != self.place:
            raise ModelError(f"the executor moves from {a!r} but the robot is in {self.place!r}")
        f = self._target_floor(a, b)
        dist = t = 0.0
        if f != self.floor:
            dist, t = self._ride(a, f)
        return f, dist, t

    def enter(self, a: str, b: str) -> None:
        f, dist, t = self._set_off(a, b)
        d = self.lay.door(a, b, f)
        pts = [self.pos, d.centre, self.lay.centre(self.lay.copies[b][f])]
        length = _path_length(pts)
        self.pos = pts[-1]
        self.hops.append(Hop(a, b, dist + length, t + length / SPEED, (self.floor, f)))
        self.place, self.floor = b, f

    def _ride(self, place: str, f: int) -> tuple[float, float]:
        dz = abs(self.lay.floor_order.index(f) - self.lay.floor_order.index(self.floor)) * FLOOR_HEIGHT
        self.vertical_m += dz
        self.pos = self.lay.centre(self.lay.copies[place][f])
        return dz, dz / VERTICAL_SPEED

    def close(self) -> None:
        pass


class _PyrobosimDriver(_KinematicDriver):
    """The robot in pyrobosim: rooms, door passages, a planner and a path executor."""

    backend = "pyrobosim"

    def __init__(self, world: World, lay: Layout, start: str, planner: str, seed: int,
                 grid_resolution: float = 0.2):
        from pyrobosim.utils.pose import Pose

        super().__init__(world, lay, start)
        self.planner = planner
        self._cached = planner == "astar"
        self.sim, self.robot = _sim_for(world, lay, planner, grid_resolution,
                                        lay.copies[start][self.floor], self._cached)
        x, y = self.pos
        self.robot.set_pose(Pose(x=x, y=y))

    def enter(self, a: str, b: str) -> None:
        from pyrobosim.utils.path import Path as PPath
        from pyrobosim.utils.pose import Pose

        ridden_from = self.floor
        f, dist, t = self._set_off(a, b)
        if f != ridden_from:
            x, y = self.pos
            self.robot.set_pose(Pose(x=x, y=y))
        d = self.lay.door(a, b, f)
        door_pose = Pose(x=d.centre[0], y=d.centre[1])
        goal_room = self.lay.copies[b][f]
        gx, gy = self.lay.centre(goal_room)
        legs = []
        t0 = time.perf_counter()
        for s, g in ((self.robot.get_pose(), door_pose), (door_pose, Pose(x=gx, y=gy))):
            legs.append(self._plan(s, g, a, b))
        plan_s = time.perf_counter() - t0
        self.planning_s += plan_s
        path = PPath(poses=legs[0].poses + legs[1].poses[1:])
        path.fill_yaws()
        result = self.robot.follow_path(path, realtime_factor=-1.0)
        if not result.is_success():
            raise ModelError(f"pyrobosim could not drive from {a!r} to {b!r}: {result.message}")
        loc = self.robot.location
        name = getattr(loc, "name", None)
        if name != goal_room:
            raise ModelError(f"after driving from {a!r} to {b!r} pyrobosim puts the robot in "
                             f"{name!r}, not in {goal_room!r}")
        traj = getattr(self.robot.path_executor, "traj", None)
        t_traj = float(traj.t_pts[-1]) if traj is not None and len(traj.t_pts) else path.length / SPEED
        self.pos = (gx, gy)
        self.hops.append(Hop(a, b, dist + float(path.length), t + t_traj, (self.floor, f), plan_s))
        self.place, self.floor = b, f

    def _plan(self, s, g, a: str, b: str):
        last = None
        for _ in range(3):  # RRT/PRM are randomised; A* is deterministic and succeeds at once
            try:
                path = self.robot.path_planner.plan(s, g)
            except (IndexError, ValueError):  # pyrobosim's PRM path compression on "no path"
                path = None
            if path is not None and path.num_poses >= 2:
                return path
            last = path
        raise ModelError(f"pyrobosim's {self.planner} planner found no path on the way from {a!r} to "
                         f"{b!r} (from ({s.x:.2f}, {s.y:.2f}) to ({g.x:.2f}, {g.y:.2f}); "
                         f"{0 if last is None else last.num_poses} poses)")

    def close(self) -> None:
        if self._cached:
            return
        try:
            self.robot.stop_sensor_threads()
        except Exception:  # pragma: no cover - best effort
            pass


#: The last simulated building with the A* planner, reused by the next drive in the same world
#: (A* and the grid are deterministic and the building static, so a run does not depend on
#: earlier runs; RRT and PRM are rebuilt for every run so their seeded sampling starts afresh).
_SIM_CACHE: dict = {}


def _sim_for(world: World, lay: Layout, planner: str, grid_resolution: float, start_room: str,
             cached: bool):
    if not cached:
        return build_sim_world(world, lay, planner=planner, grid_resolution=grid_resolution,
                               start_room=start_room)
    key = (id(world), planner, float(grid_resolution))
    hit = _SIM_CACHE.get(key)
    if hit is not None and hit[0] is world:
        return hit[1], hit[2]
    sim, rob = build_sim_world(world, lay, planner=planner, grid_resolution=grid_resolution,
                               start_room=start_room)
    _SIM_CACHE.clear()
    _SIM_CACHE[key] = (world, sim, rob)
    return sim, rob


def _quiet_pyrobosim(names=()) -> None:
    """pyrobosim logs every entity it creates at INFO level; keep warnings only."""
    for name in list(logging.root.manager.loggerDict):
        if name.startswith("pyrobosim") or name in names:
            logging.getLogger(name).setLevel(logging.WARNING)


def _astar_class():
    from pyrobosim.navigation.a_star import AStarPlanner
    from pyrobosim.navigation.occupancy_grid import OccupancyGrid
    from pyrobosim.navigation.types import PathPlanner

    global _FastAStar
    if _FastAStar is not None:
        return _FastAStar

    class GridAStarPlanner(AStarPlanner):
        """pyrobosim's A* with the occupancy grid computed by one vectorised shapely call
        (pyrobosim's own ``OccupancyGrid.from_world`` tests every cell in a Python loop;
        the cells and the occupancy test are the same)."""

        plugin_name = "relnav_astar"

        def reset(self) -> None:
            import shapely

            PathPlanner.reset(self)
            if self.world is None or self.robot is None:
                return
            self._set_actions()
            self._set_heuristic()
            w, res = self.world, self.grid_resolution
            xp = (w.x_bounds[1] - w.x_bounds[0]) * 0.05
            yp = (w.y_bounds[1] - w.y_bounds[0]) * 0.05
            xl = (w.x_bounds[0] - xp, w.x_bounds[1] + xp)
            yl = (w.y_bounds[0] - yp, w.y_bounds[1] + yp)
            orig = w.inflation_radius
            w.set_inflation_radius(self.grid_inflation_radius)
            try:
                xs = np.arange(xl[0], xl[1] + res, res)
                ys = np.arange(yl[0], yl[1] + res, res)
                gx, gy = np.meshgrid(xs, ys, indexing="ij")
                poly = (w.total_internal_polygon if self.robot.total_internal_polygon.is_empty
                        else self.robot.total_internal_polygon)
                data = (~shapely.intersects_xy(poly, gx, gy)).astype(float)
            finally:
                w.set_inflation_radius(orig)
            self.grid = OccupancyGrid(data, res, (xl[0], yl[0]))

    _FastAStar = GridAStarPlanner
    return _FastAStar


_FastAStar = None


def build_sim_world(world: World, lay: Layout | None = None, *, planner: str = "astar",
                    grid_resolution: float = 0.2, start_room: str | None = None):
    """The pyrobosim ``(World, Robot)`` of ``world`` (see the module docstring).

    Raises :class:`ModelError` when pyrobosim rejects a room or a door passage
    (it refuses entities that collide with others).
    """
    try:
        from pyrobosim.core.robot import Robot
        from pyrobosim.core.world import World as SimWorld
        from pyrobosim.navigation.execution import ConstantVelocityExecutor
        from pyrobosim.utils.pose import Pose
    except ImportError as exc:  # pragma: no cover - depends on the installation
        raise InputError("the pyrobosim backend needs pyrobosim (pip install 'relnav[sim]'); "
                         "use --backend kinematic otherwise") from exc
    if planner not in PLANNERS:
        raise InputError(f"unknown planner {planner!r} (use {', '.join(PLANNERS)})")
    lay = lay or layout(world)
    previous = logging.root.manager.disable
    logging.disable(logging.INFO)  # pyrobosim's loggers announce every entity at INFO level
    try:
        return _build(world, lay, planner, grid_resolution, start_room)
    finally:
        logging.disable(previous)


def _build(world: World, lay: Layout, planner: str, grid_resolution: float, start_room: str | None):
    from pyrobosim.core.robot import Robot
    from pyrobosim.core.world import World as SimWorld
    from pyrobosim.navigation.execution import ConstantVelocityExecutor
    from pyrobosim.utils.pose import Pose

    sim = SimWorld(name=f"relnav_{world.name}", inflation_radius=0.0)
    for name, (_, _, (x0, y0, x1, y1)) in sorted(lay.rooms.items()):
        fp = [(x0 + INSET, y0 + INSET), (x1 - INSET, y0 + INSET), (x1 - INSET, y1 - INSET),
              (x0 + INSET, y1 - INSET)]
        if sim.add_room(name=name, footprint=fp, wall_width=WALL_WIDTH) is None:
            raise ModelError(f"pyrobosim rejected the room of {name!r} (rectangle {x0, y0, x1, y1}); "
                             f"do two places on one floor overlap?", path=world.source)
    for (a, b), doors in sorted(lay.doors.items()):
        for d in doors:
            nx_, ny_ = d.normal
            cx, cy = d.centre
            p0 = (cx - nx_ * d.depth_a, cy - ny_ * d.depth_a)
            p1 = (cx + nx_ * d.depth_b, cy + ny_ * d.depth_b)
            h = sim.add_hallway(room_start=lay.copies[a][d.floor], room_end=lay.copies[b][d.floor],
                                conn_method="points", conn_points=[p0, p1], width=d.width,
                                wall_width=WALL_WIDTH, name=f"door_{a}_{b}_{d.floor}")
            if h is None:
                raise ModelError(f"pyrobosim rejected the door con({a}, {b}) at {d.centre} "
                                 f"(it collides with another room or door)", path=world.source)
    infl = ROBOT_RADIUS + 0.05
    if planner == "astar":
        pl = _astar_class()(grid_resolution=grid_resolution, grid_inflation_radius=infl)
    elif planner == "rrt":
        from pyrobosim.navigation.rrt import RRTPlanner

        pl = RRTPlanner(bidirectional=True, rrt_connect=True, max_connection_dist=0.5,
                        max_nodes_sampled=5000, max_time=10.0, compress_path=True)
    else:
        pl = _prm(lay)
    start_room = start_room or sorted(lay.rooms)[0]
    x, y = lay.centre(start_room)
    sim.set_inflation_radius(infl)
    robot = Robot(name="relnav_robot", radius=ROBOT_RADIUS, start_sensor_threads=False,
                  path_executor=ConstantVelocityExecutor(linear_velocity=SPEED, dt=0.5))
    sim.add_robot(robot, pose=Pose(x=x, y=y), show=False)
    if robot.world is not sim:
        raise ModelError(f"pyrobosim refused to place the robot in {start_room!r}")
    robot.set_path_planner(pl)
    if planner == "prm":
        _seed_prm(pl, lay)
    _quiet_pyrobosim((sim.name, robot.name))
    return sim, robot


def _prm(lay: Layout):
    from pyrobosim.navigation.prm import PRMPlanner

    area = sum((r[2] - r[0]) * (r[3] - r[1]) for _, _, r in lay.rooms.values())
    return PRMPlanner(max_nodes=int(min(3000, max(100, area))), max_connection_dist=4.0,
                      compress_path=True)


def _seed_prm(pl, lay: Layout) -> None:
    """Add every room centre and door centre to the PRM roadmap: random samples alone
    rarely fall into 1 m wide door passages."""
    from pyrobosim.utils.pose import Pose
    from pyrobosim.utils.search_graph import Node

    pts = [lay.centre(r) for r in sorted(lay.rooms)]
    for doors in lay.doors.values():
        for d in doors:
            (cx, cy), (nx_, ny_) = d.centre, d.normal
            pts += [d.centre, (cx - nx_ * d.depth_a * 0.8, cy - ny_ * d.depth_a * 0.8),
                    (cx + nx_ * d.depth_b * 0.8, cy + ny_ * d.depth_b * 0.8)]
    for x, y in pts:
        node = Node(pose=Pose(x=x, y=y))
        pl.graph.add_node(node)
        pl.connect_neighbors(node)


def drive(world: World, policy=None, start: str | None = None, *, method: str = "policy",
          seed: int = 0, max_steps: int | None = None, planner: str = "astar",
          backend: str = "auto", noise: float = 0.0, strategy: int = 1,
          grid_resolution: float = 0.2) -> DriveResult:
    """Run ``method`` (``policy``, ``lrta`` or ``optimal``) from ``start`` and drive a simulated
    robot along every place it enters (see the module docstring)."""
    from ..navigation.baselines import optimal_steps
    from ..navigation.executor import check_run_args
    from ..navigation.runs import check_method, run_method

    start, max_steps = check_run_args(world, start, max_steps)
    check_method(method, policy, METHODS)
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
            drv: _KinematicDriver = _PyrobosimDriver(world, lay, start, planner, seed, grid_resolution)
        else:
            drv = _KinematicDriver(world, lay, start)
        try:
            res = run_method(world, method, start, policy=policy, seed=seed, max_steps=max_steps,
                             noise=noise, strategy=strategy, on_enter=drv.enter)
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


def pyrobosim_available() -> bool:
    """Whether pyrobosim can be imported."""
    try:
        import pyrobosim.core.world  # noqa: F401
    except ImportError:
        return False
    return True
