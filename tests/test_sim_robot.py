"""The simulated robot of ``relnav drive``: pyrobosim rooms and doors from world geometry,
the executor's decisions driven by pyrobosim's planners."""
import json
import math

import pytest

from relnav.errors import InputError
from relnav.loading import read_world
from relnav.navigation import LabelPreferencePolicy, lrta_star, navigate, optimal_path
from relnav.sim import drivers, robot
from relnav.sim.layout import DOOR_WIDTH, FLOOR_GAP, layout
from relnav.world import World

pytest.importorskip("pyrobosim")


@pytest.fixture(scope="module")
def office():
    return read_world("office_fig3")


@pytest.fixture(scope="module")
def tall():
    return read_world("hotel_tall")


def test_layout_rooms_doors_and_floors(office, tall):
    lay = layout(office)
    assert sorted(lay.rooms) == office.places
    assert sum(len(d) for d in lay.doors.values()) == len(office.edges)
    d = lay.door("s", "f", 0)
    assert d.centre == (5.0, 23.0) and d.width == DOOR_WIDTH
    assert d.normal == (0.0, 1.0)  # from f (a, sorted first) into s
    lt = layout(tall)
    # three floors side by side; the lift and the stairs get one room per floor
    assert lt.floor_order == [0, 1, 2]
    assert lt.copies["stairs"] == {0: "stairs@0", 1: "stairs@1", 2: "stairs@2"}
    assert lt.copies["hall1"] == {1: "hall1"}
    x0 = lt.rooms["hall0"][2][0]
    assert lt.rooms["hall1"][2][0] - x0 == pytest.approx(lt.rooms["hall2"][2][0] - lt.rooms["hall1"][2][0])
    assert lt.rooms["hall1"][2][0] - x0 == pytest.approx(32.0 + FLOOR_GAP)
    # stairs touch hall0, hall1, hall2: one door on each floor
    assert [x.floor for x in lt.doors[("hall1", "stairs")]] == [1]


def test_layout_rejects_bad_geometry():
    labels = {"a": "ro", "b": "hPass", "c": "main"}
    no_rects = World(name="t", labels=labels, edges=(("a", "b"), ("b", "c")),
                     rects={"a": (0, 0, 4, 4), "b": (4, 0, 8, 4)}, source="t.pl")
    with pytest.raises(InputError, match=r"t\.pl: .*rect/5.*\bc\b"):
        layout(no_rects)
    apart = World(name="t", labels=labels, edges=(("a", "b"), ("b", "c")),
                  rects={"a": (0, 0, 4, 4), "b": (4, 0, 8, 4), "c": (9, 0, 12, 4)})
    with pytest.raises(InputError, match=r"con\(b, c\).*do not share a wall"):
        layout(apart)
    corner = World(name="t", labels=labels, edges=(("a", "b"), ("b", "c")),
                   rects={"a": (0, 0, 4, 4), "b": (4, 0, 8, 4), "c": (8, 4, 12, 8)})
    with pytest.raises(InputError, match=r"con\(b, c\)"):
        layout(corner)
    narrow = World(name="t", labels=labels, edges=(("a", "b"), ("b", "c")),
                   rects={"a": (0, 0, 4, 4), "b": (4, 0, 8, 4), "c": (8, 3.5, 12, 8)})
    with pytest.raises(InputError, match=r"con\(b, c\).*too short"):
        layout(narrow)
    floors = World(name="t", labels=labels, edges=(("a", "b"), ("b", "c")),
                   rects={"a": (0, 0, 4, 4), "b": (4, 0, 8, 4), "c": (8, 0, 12, 4)},
                   floors={"a": (0,), "b": (0,), "c": (1,)})
    with pytest.raises(InputError, match=r"con\(b, c\).*share no floor"):
        layout(floors)


def test_drive_validation(office):
    with pytest.raises(InputError, match="unknown planner"):
        robot.drive(office, LabelPreferencePolicy(), planner="dijkstra")
    with pytest.raises(InputError, match="unknown backend"):
        robot.drive(office, LabelPreferencePolicy(), backend="gazebo")
    with pytest.raises(InputError, match="needs a policy"):
        robot.drive(office, None)
    with pytest.raises(InputError, match="not a place"):
        robot.drive(office, LabelPreferencePolicy(), "nowhere")


def test_kinematic_fallback_follows_the_executor(office):
    pol = LabelPreferencePolicy()
    for seed in range(4):
        res = robot.drive(office, pol, "kitchen", seed=seed, backend="kinematic")
        ref = navigate(office, pol, "kitchen", seed=seed)
        assert res.backend == "kinematic" and res.planner is None
        assert res.path == ref.path and res.steps == ref.steps and res.reached
        assert [(h.frm, h.to) for h in res.hops] == list(zip(ref.path, ref.path[1:]))
        assert res.distance_m == pytest.approx(res.time_s)  # 1 m/s, one floor


def test_pyrobosim_drive_follows_the_executor_and_measures(office):
    pol = LabelPreferencePolicy()
    for method, ref in (("policy", navigate(office, pol, "kitchen", seed=3)),
                        ("lrta", lrta_star(office, "kitchen", seed=3))):
        sim = robot.drive(office, pol, "kitchen", method=method, seed=3, backend="pyrobosim")
        kin = robot.drive(office, pol, "kitchen", method=method, seed=3, backend="kinematic")
        assert sim.backend == "pyrobosim" and sim.planner == "astar"
        assert sim.path == ref.path and sim.reached
        assert [(h.frm, h.to) for h in sim.hops] == list(zip(ref.path, ref.path[1:]))
        # the planned paths go centre -> door -> centre: never shorter than the straight segments,
        # and A* on a 0.2 m grid is at most a few per cent longer
        assert kin.distance_m - 1e-6 <= sim.distance_m <= 1.1 * kin.distance_m
        for h, k in zip(sim.hops, kin.hops):
            assert h.distance_m >= k.distance_m - 1e-6
        assert sim.time_s == pytest.approx(sim.distance_m, rel=0.02)
    assert sim.steps > 3  # LRTA* explores the office


def test_pyrobosim_robot_location_is_the_place(office):
    lay = layout(office)
    drv = drivers.PyrobosimDriver(office, lay, "s", "astar", 0)
    try:
        assert drv.robot.location.name == "s"
        for a, b in (("s", "f"), ("f", "c"), ("c", "o"), ("o", "c")):
            drv.enter(a, b)
            assert drv.robot.location.name == b
            x, y = drv.robot.get_pose().x, drv.robot.get_pose().y
            assert (x, y) == pytest.approx(lay.centre(b))
        with pytest.raises(Exception, match="robot is in 'c'"):
            drv.enter("f", "h")
    finally:
        drv.close()


def test_pyrobosim_multi_floor_rides_the_stairs(tall):
    res = robot.drive(tall, None, "r204", method="optimal", backend="pyrobosim")
    ref = optimal_path(tall, "r204")
    assert res.path == ref.path and res.reached
    vp = [p for p in res.path if tall.labels[p] == "vPass"]
    assert len(vp) == 1
    assert res.vertical_m == pytest.approx(2 * drivers.FLOOR_HEIGHT)
    assert res.time_s == pytest.approx(res.distance_m - res.vertical_m
                                       + res.vertical_m / drivers.VERTICAL_SPEED, rel=0.02)
    ride = [h for h in res.hops if h.floors[0] != h.floors[1]]
    assert len(ride) == 1 and ride[0].frm == vp[0] and ride[0].floors == (2, 0)


def test_drive_is_deterministic_and_json(office):
    pol = LabelPreferencePolicy()
    drivers._SIM_CACHE.clear()
    a = robot.drive(office, pol, "library", seed=11).to_json()      # builds the building
    robot.drive(office, pol, "o", seed=2)                            # reuses it
    b = robot.drive(office, pol, "library", seed=11).to_json()      # reuses it again
    drivers._SIM_CACHE.clear()
    c = robot.drive(office, pol, "library", seed=11).to_json()      # builds it afresh
    for x in (a, b, c):
        x.pop("timing")
    assert a == b == c
    assert {"steps", "path", "reached", "distance_m", "time_s", "hops"} <= set(a)
    json.dumps(a)


def test_cli_drive(capsys):
    from relnav.cli import main

    rc = main(["drive", "office_fig3", "--policy", "builtin:label-preference", "--start", "s", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["reached"] and out["backend"] == "pyrobosim"
    assert out["path"][0] == "s" and out["path"][-1] == "e"
    assert math.isclose(out["distance_m"], sum(h["distance_m"] for h in out["hops"]), rel_tol=1e-3)
    rc = main(["drive", "office_fig3", "--method", "lrta", "--start", "s"])
    text = capsys.readouterr().out
    assert rc == 0 and "m driven" in text and "pyrobosim, planner astar" in text


@pytest.mark.slow
@pytest.mark.parametrize("planner", ["rrt", "prm"])
def test_sampling_planners(planner):
    w = read_world("hotel_h")
    a = robot.drive(w, None, "r5", method="lrta", planner=planner, seed=2)
    b = robot.drive(w, None, "r5", method="lrta", planner=planner, seed=2)
    kin = robot.drive(w, None, "r5", method="lrta", seed=2, backend="kinematic")
    assert a.reached and a.planner == planner and a.path == kin.path
    assert a.distance_m >= kin.distance_m - 1e-6
    assert a.distance_m == b.distance_m and a.to_json()["hops"] == b.to_json()["hops"]  # seeded sampling


@pytest.mark.slow
def test_learned_policy_drives_every_start_of_the_unseen_building():
    from relnav.navigation.treepolicy import learn_policy

    pol = learn_policy(["e2_train_1", "e2_train_2"])
    w = read_world("e2_test")
    total_sim = total_lrta = 0.0
    for s in ("r6", "i2"):
        res = robot.drive(w, pol, s, seed=1)
        ref = navigate(w, pol, s, seed=1)
        assert res.reached and res.path == ref.path
        total_sim += res.distance_m
        total_lrta += robot.drive(w, None, s, method="lrta", seed=1, backend="kinematic").distance_m
    assert total_sim < total_lrta
