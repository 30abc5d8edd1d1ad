"""The two drivers of the simulated robot (:mod:`relnav.sim.robot`), and the pyrobosim world.

A driver follows the executor: ``enter(a, b)`` moves the robot from place ``a`` to its
neighbour ``b`` through the door the :class:`~relnav.sim.layout.Layout` gives, and
records a :class:`Hop`.  Going up or down a vertical passage moves the robot to the
same spot of the copy on the other floor and counts :data:`FLOOR_HEIGHT` metres and
``FLOOR_HEIGHT / VERTICAL_SPEED`` seconds per floor.

* :class:`PyrobosimDriver` plans each move with the chosen pyrobosim planner
  (``astar`` on an occupancy grid, ``rrt`` or ``prm``) in two legs, ``a``'s centre to
  the door's centre and the door's centre to ``b``'s centre, so the robot passes
  exactly the door the executor chose; the joined path is followed by pyrobosim's
  ``ConstantVelocityExecutor`` as fast as possible (simulated time, not wall time).
  After each move the simulator's own idea of where the robot is
  (``robot.location``) must be ``b``; anything else raises
  :class:`~relnav.errors.ModelError`.  A planner failure raises
  :class:`~relnav.errors.ModelError` too.  Distance is the length of the driven
  paths plus vertical metres; time is the duration of pyrobosim's trajectories plus
  vertical travel time.  The pyrobosim world is :func:`build_sim_world`'s.
* :class:`KinematicDriver` is a secondary fallback for machines without pyrobosim:
  straight segments centre -> door -> centre at the same speed, no planner, no
  collision model.
"""
from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np

from ..errors import InputError, ModelError
from ..world import World
from .layout import INSET, ROBOT_RADIUS, Layout, layout

WALL_WIDTH = 0.2      #: pyrobosim wall width
SPEED = 1.0           #: m/s, linear velocity of the path executor
FLOOR_HEIGHT = 3.5    #: metres between floors
VERTICAL_SPEED = 0.5  #: m/s up or down a vertical passage
PLANNERS = ("astar", "rrt", "prm")


@dataclass
class Hop:
    """One move between neighbouring places."""

    frm: str
    to: str
    distance_m: float
    time_s: float
    floors: tuple[int, int]
    planning_s: float = 0.0


def path_length(points: list[tuple[float, float]]) -> float:
    return float(sum(math.dist(p, q) for p, q in zip(points, points[1:])))


class KinematicDriver:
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
        length = path_length(pts)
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


class PyrobosimDriver(KinematicDriver):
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

        # The node budget bounds the search; no wall-clock limit, which would make the path
        # depend on the machine's load rather than only on the seed.
        pl = RRTPlanner(bidirectional=True, rrt_connect=True, max_connection_dist=0.5,
                        max_nodes_sampled=5000, max_time=math.inf, compress_path=True)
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


def pyrobosim_available() -> bool:
    """Whether pyrobosim can be imported."""
    try:
        import pyrobosim.core.world  # noqa: F401
    except ImportError:
        return False
    return True
