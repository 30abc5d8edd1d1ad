"""OpenStreetMap indoor import, second conformance file: elevators mapped as points, the level
syntax mappers write, Simple Indoor Tagging doors, and outlines that are not rectangles
(L-shaped corridors, a hall around a room) split into rectangles so that ``relnav drive`` runs.

``tests/data/osm/sit_elevator_l.osm`` is written as JOSM saves a Simple Indoor Tagging map
(API 0.6 attributes, ``<bounds>``, door nodes as vertices or beside an outline): a building on
levels -1, 0 and 1 (``level:ref`` names), an L-shaped ground-floor corridor with two rooms in
its notch, a stair core on ``level=0;1``, a mezzanine on ``level=0.5``, doors tagged
``door=hinged`` + ``indoor=door``, ``indoor=door`` alone, ``door=yes``, an ``entrance=main`` and an
``entrance=emergency``, and four ``highway=elevator`` nodes: one in the corridors on
``level=-1;0;1``, one on ``level=0`` + ``repeat_on=1`` whose level-1 position lies in no outline,
one inside the stair core's outline (that passage itself), one in no outline at all.
"""
import math
import warnings
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from relnav.buildings import BuildingImportWarning, geometry_problems
from relnav.buildings.geometry import rect_partition, rects_connected, touch
from relnav.buildings.osm import import_osm, parse_levels, parse_osm, read_osm

DATA = Path(__file__).parent / "data" / "osm"
F = DATA / "sit_elevator_l.osm"


def _tagged(**want):
    osm = read_osm(F)
    nodes = [n for n, (_a, _o, t, _l) in osm.nodes.items() if all(t.get(k) == v for k, v in want.items())]
    ways = [f"w{w}" for w, (_r, t, _l) in osm.ways.items() if all(t.get(k) == v for k, v in want.items())]
    return nodes, ways


def _way(**want):
    (w,) = _tagged(**want)[1]
    return w


def _node(**want):
    (n,) = _tagged(**want)[0]
    return n


def _import(**kw):
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_osm(F, **kw)
    return w, "\n".join(str(r.message) for r in rec)


def test_elevator_nodes_are_vertical_passages_on_each_of_their_levels():
    w, msgs = _import()
    corridor = {lv: _way(indoor="corridor", level=lv) for lv in ("-1", "0", "1")}
    main = _node(highway="elevator", level="-1;0;1")
    lift = f"n{main}"
    assert w.labels[lift] == "vPass" and w.floors[lift] == (-1, 0, 1)
    assert {e for e in w.edges if lift in e} == {tuple(sorted((lift, c))) for c in corridor.values()}
    # level=0 + repeat_on=1: on level 1 the point lies in no outline, so the lift is on level 0 only
    freight = _node(highway="elevator", name="Lastenaufzug")
    assert w.floors[f"n{freight}"] == (0,)
    assert (f"elevator node opens into no indoor outline on some of its levels (left off them): 1: "
            f"node {freight} (line ") in msgs and "), level 1" in msgs
    # the arm of the L-shaped corridor it stands in is the place it opens into
    assert [e for e in w.edges if f"n{freight}" in e] == [(f"n{freight}", corridor["0"] + "_2")]
    # inside the stair core's outline: that passage, not a second one
    in_core = _node(highway="elevator", level="0;1")
    assert f"n{in_core}" not in w.labels
    lost = _node(highway="elevator", note="outside")
    assert f"elevator node lies in no indoor outline (dropped): 1: node {lost} (line " in msgs
    assert f"n{lost}" not in w.labels


def test_elevator_cabins_are_drawn_outside_a_free_wall():
    w, _ = _import()
    lift = f"n{_node(highway='elevator', level='-1;0;1')}"
    corridor = w.rects[_way(indoor="corridor", level="0")]
    cabin = w.rects[lift]
    assert touch(cabin, corridor)
    # north of the corridor is the lab: the cabin goes to the south wall, where nothing is mapped
    assert cabin[3] == pytest.approx(corridor[1])
    assert geometry_problems(w, overlaps=True) == []


def test_sit_doors_entrances_and_level_values():
    w, msgs = _import()
    corr = _way(indoor="corridor", level="0")
    assert tuple(sorted((corr, _way(ref="0.01")))) in w.edges            # door=hinged + indoor=door
    assert tuple(sorted((corr, _way(ref="0.02")))) in w.edges            # indoor=door alone
    assert w.labels[_way(ref="0.02")] == "eExit"                        # entrance=emergency
    assert w.labels[corr] == w.labels[corr + "_2"] == "main"            # entrance=main: the whole outline
    stairs = _way(name="Treppenhaus")
    assert w.floors[stairs] == (0, 1)
    assert {tuple(sorted((stairs, _way(indoor="corridor", level=lv)))) for lv in "01"} <= set(w.edges)
    # level=0.5 (a mezzanine) is rounded down, with the ids
    mezz = _way(ref="Z.01")
    assert w.floors[mezz] == (0,) and tuple(sorted((corr, mezz))) in w.edges
    assert f"fractional level (rounded down): 2: way {mezz[1:]} level='0.5'; node " in msgs
    # a door's own level (-1) picks the archive's corridor, not the ground floor's
    assert tuple(sorted((_way(indoor="corridor", level="-1"), _way(ref="-1.01")))) in w.edges
    assert "unreadable level" not in msgs                                # level:ref is a name, not read


@pytest.mark.parametrize("value,levels", [
    ("-1;0", {-1, 0}), ("0-3", {0, 1, 2, 3}), ("0;1;2", {0, 1, 2}), (" 0 ; 1 ", {0, 1}),
    ("-3--1", {-3, -2, -1}), ("-1-1", {-1, 0, 1}), ("1;3-4", {1, 3, 4})])
def test_level_values_as_mappers_write_them(value, levels):
    assert parse_levels(value) == (levels, False)


def test_l_shaped_corridor_is_split_into_touching_rectangles():
    w, msgs = _import()
    corr = _way(indoor="corridor", level="0")
    assert f"outline split into rectangles (places joined without doors): 1: {corr} -> {corr}, " \
           f"{corr}_2" in msgs
    body, arm = w.rects[corr], w.rects[corr + "_2"]
    assert (body[2] - body[0], body[3] - body[1]) == pytest.approx((20, 3), abs=0.02)
    assert (arm[2] - arm[0], arm[3] - arm[1]) == pytest.approx((3, 9), abs=0.02)
    assert tuple(sorted((corr, corr + "_2"))) in w.edges
    # the rooms in the notch touch the corridor where their doors are; nothing overlaps
    assert geometry_problems(w, overlaps=True) == []
    # --goal and --start name the outline: --goal marks every piece, --start is the first
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)
        g = import_osm(F, goal=corr.replace("w", "way/"), start=corr)
    assert g.labels[corr] == g.labels[corr + "_2"] == "main" and g.start == corr


def test_import_then_navigate_and_drive_on_the_l_shaped_building(tmp_path, capsys):
    from relnav.cli import main

    out = tmp_path / "lab.pl"
    assert main(["import", "osm", str(F), "--out", str(out)]) == 0
    assert "wrote world sit_elevator_l: 13 places, 13 doors, floors -1..1" in capsys.readouterr().out
    archive = _way(ref="-1.01")
    assert main(["navigate", str(out), "--policy", "builtin:label-preference", "--start", archive]) == 0
    text = capsys.readouterr().out
    lift = f"n{_node(highway='elevator', level='-1;0;1')}"
    assert "reached the goal (optimal 3)" in text and f"-> {lift} ->" in text
    for start in (archive, _way(ref="0.01"), _way(ref="1.01")):
        assert main(["drive", str(out), "--policy", "builtin:label-preference", "--start", start,
                     "--backend", "kinematic"]) == 0
        assert "reached the goal" in capsys.readouterr().out


# -- rect_partition ------------------------------------------------------------------------------

def _ring(pts):
    return [*pts, pts[0]]


def _area(rects):
    return sum((r[2] - r[0]) * (r[3] - r[1]) for r in rects)


def test_rect_partition_shapes():
    L = _ring([(0, 0), (12, 0), (12, 3), (3, 3), (3, 10), (0, 10)])
    assert rect_partition([L]) == [(0, 0, 12, 3), (0, 3, 3, 10)]
    U = _ring([(0, 0), (9, 0), (9, 6), (6, 6), (6, 2), (3, 2), (3, 6), (0, 6)])
    parts = rect_partition([U])
    assert len(parts) == 3 and _area(parts) == 9 * 6 - 3 * 4 and rects_connected(parts)
    hall = _ring([(0, 0), (12, 0), (12, 12), (0, 12)])
    room = _ring([(4, 4), (7, 4), (7, 7), (4, 7)])
    parts = rect_partition([hall], [room])
    assert len(parts) == 4 and _area(parts) == 144 - 9 and rects_connected(parts)
    # a 0.6 m niche is no place of its own; a rectangle stays one piece
    niche = _ring([(0, 0), (10, 0), (10, 4), (4, 4), (4, 4.6), (3, 4.6), (3, 4), (0, 4)])
    assert rect_partition([niche], min_side=1.0) == [(0, 0, 10, 4)]
    assert rect_partition([_ring([(0, 0), (5, 0), (5, 2), (0, 2)])]) == [(0, 0, 5, 2)]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(1, 5), st.integers(1, 6)), min_size=1, max_size=7))
def test_rect_partition_tiles_histogram_polygons(bars):
    """A histogram polygon (bars of width w and height h side by side on the x axis) is tiled exactly:
    the rectangles do not overlap, their areas add up to the polygon's, and they form one piece."""
    pts, x = [(0, 0)], 0
    for w, h in bars:
        pts += [(x, h), (x + w, h)]
        x += w
    pts.append((x, 0))
    ring = []
    for p in pts:                                   # drop repeated and collinear points
        if not ring or ring[-1] != p:
            ring.append(p)
    parts = rect_partition([_ring(ring)])
    assert _area(parts) == sum(w * h for w, h in bars)
    for i, a in enumerate(parts):
        for b in parts[i + 1:]:
            assert not (min(a[2], b[2]) > max(a[0], b[0]) and min(a[3], b[3]) > max(a[1], b[1]))
    assert rects_connected(parts)


def test_multipolygon_room_of_two_outer_ways_is_an_l():
    mlat, mlon = 111194.93, 111194.93 * math.cos(math.radians(48.0))

    def nd(i, x, y):
        return f"<node id='{i}' lat='{48.0 + y / mlat:.9f}' lon='{7.8 + x / mlon:.9f}'/>"
    pts = {1: (0, 0), 2: (8, 0), 3: (8, 3), 4: (3, 3), 5: (3, 8), 6: (0, 8)}
    body = "".join(nd(i, *p) for i, p in pts.items())
    body += ("<way id='10'><nd ref='1'/><nd ref='2'/><nd ref='3'/><nd ref='4'/></way>"
             "<way id='11'><nd ref='4'/><nd ref='5'/><nd ref='6'/><nd ref='1'/></way>"
             "<relation id='900'><member type='way' ref='10' role='outer'/><member type='way' ref='11' "
             "role='outer'/><tag k='type' v='multipolygon'/><tag k='indoor' v='room'/></relation>")
    with pytest.warns(BuildingImportWarning, match="r900 -> r900, r900_2"):
        w = parse_osm(f"<osm version='0.6'>{body}</osm>", goal="relation/900")
    assert sorted(w.labels) == ["r900", "r900_2"] and w.edges == (("r900", "r900_2"),)


def test_elevator_node_beside_a_wall_opens_into_the_outline_it_stands_in():
    """A lift mapped 0.2 m from the corridor's wall (within the door tolerance of the room behind it)
    opens into the corridor only; a lift on no level of the building's outlines is dropped."""
    mlat, mlon = 111194.93, 111194.93 * math.cos(math.radians(48.0))

    def square(nid0, wid, x0, y0, w, h, tags):
        pts = [(x0, y0), (x0 + w, y0), (x0 + w, y0 + h), (x0, y0 + h)]
        nodes = "".join(f"<node id='{nid0 + i}' lat='{48.0 + y / mlat:.9f}' lon='{7.8 + x / mlon:.9f}'/>"
                        for i, (x, y) in enumerate(pts))
        tg = "".join(f"<tag k='{k}' v='{v}'/>" for k, v in tags.items())
        return nodes + f"<way id='{wid}'>" + "".join(f"<nd ref='{nid0 + i}'/>" for i in (0, 1, 2, 3, 0)) + tg + "</way>"

    def node(nid, x, y, tags):
        tg = "".join(f"<tag k='{k}' v='{v}'/>" for k, v in tags.items())
        return f"<node id='{nid}' lat='{48.0 + y / mlat:.9f}' lon='{7.8 + x / mlon:.9f}'>{tg}</node>"
    body = (square(1, 10, 0, 0, 12, 3, {"indoor": "corridor", "level": "0"})
            + square(11, 20, 0, 3, 6, 5, {"indoor": "room", "level": "0"})
            + node(30, 3, 3, {"door": "yes"}) + node(31, 0, 1.5, {"entrance": "main"})
            + node(32, 4, 2.8, {"highway": "elevator", "level": "0;1"})
            + node(33, 9, 1.5, {"highway": "elevator", "level": "5"}))
    with pytest.warns(BuildingImportWarning) as rec:
        w = parse_osm(f"<osm version='0.6'>{body}</osm>", source="lift.osm")
    msgs = "\n".join(str(r.message) for r in rec)
    assert [e for e in w.edges if "n32" in e] == [("n32", "w10")] and w.floors["n32"] == (0,)
    assert "lift.osm: elevator node opens into no indoor outline on some of its levels (left off them): 1: node 32 (line 1), level 1" in msgs
    assert "lift.osm: elevator node lies in no indoor outline (dropped): 1: node 33 (line 1)" in msgs and "n33" not in w.labels
    assert touch(w.rects["n32"], w.rects["w10"]) and geometry_problems(w, overlaps=True) == []
