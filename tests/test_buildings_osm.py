"""OpenStreetMap indoor import: conformance suite (IndoorOSM, Simple Indoor Tagging), broken input,
pbf through pyosmium, random tag soups (hypothesis), and import -> navigate/compare end to end.

The files in tests/data/osm/ are written the way the OSM wiki documents the two schemes and the
way OSM editors and extracts write XML (API 0.6 attributes, <bounds>, real-looking ids, a building
in Freiburg).
"""
import math
import re
import sys
import warnings
from pathlib import Path
from xml.sax.saxutils import quoteattr

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from relnav.buildings import BuildingImportWarning, geometry_problems
from relnav.buildings.osm import import_osm, parse_levels, parse_osm, read_osm
from relnav.errors import InputError
from relnav.navigation import LabelPreferencePolicy, navigate, optimal_steps
from relnav.world import World

DATA = Path(__file__).parent / "data" / "osm"
SIT = DATA / "sit_office.osm"
HOTEL = DATA / "indoorosm_hotel.osm"


def places_by(path, key):
    """tag value -> place name, for the outlines of an OSM file that carry ``key``."""
    osm = read_osm(path)
    out = {}
    for wid, (_refs, tags, _line) in osm.ways.items():
        if key in tags and ("indoor" in tags or "buildingpart" in tags):
            out[(tags[key], tags.get("level"))] = f"w{wid}"
    for rid, (_m, tags, _line) in osm.relations.items():
        if key in tags and tags.get("type") == "multipolygon":
            out[(tags[key], tags.get("level"))] = f"r{rid}"
    return out


def node_with(path, **tags):
    osm = read_osm(path)
    return [nid for nid, (_la, _lo, t, _l) in osm.nodes.items() if all(t.get(k) == v for k, v in tags.items())]


def _quiet(fn, *a, **k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)
        return fn(*a, **k)


# -- Simple Indoor Tagging ----------------------------------------------------------------------

def test_sit_office_places_labels_levels_and_doors():
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_osm(SIT)
    msgs = [str(r.message) for r in rec]
    balcony = node_with(SIT, description="balcony")[0]
    # the balcony door (outside wall of room 1.01, level 1) is the one report
    assert len(msgs) == 1 and msgs[0].startswith(f"{SIT}: door touches one outline only: 1: node {balcony} (")
    assert w.name == "Institutsgebäude 101"
    ref = places_by(SIT, "ref")
    name = places_by(SIT, "name")
    foyer, corr0, corr1 = name[("Foyer", "0")], name[("Flur EG", "0")], name[("Flur OG", "1")]
    stairs, lift, toilets = ref[("T1", "0")], ref[("A1", "0;1")], ref[("0.03", "0")]
    lecture = ref[("0.04", "0")]
    assert lecture.startswith("r")                      # the multipolygon relation
    assert len(w.labels) == 13
    assert w.labels[foyer] == "main"                    # indoor=area touched by entrance=main
    assert w.labels[corr0] == w.labels[corr1] == "hPass"
    assert w.labels[stairs] == "vPass" and w.labels[lift] == "vPass"        # stairs=yes, highway=elevator
    assert w.labels[toilets] == "ro" and w.labels[lecture] == "ro"
    assert sorted(w.labels.values()).count("ro") == 8
    assert w.floors[stairs] == (0, 1)                    # level=0 + repeat_on=1
    assert w.floors[lift] == (0, 1)                      # level=0;1
    assert w.floors[corr1] == (1,) and w.floors[foyer] == (0,)
    e = set(w.edges)

    def con(a, b):
        return (min(a, b), max(a, b)) in e
    assert con(foyer, corr0)                             # open area and corridor share a wall: no door needed
    assert con(toilets, corr0)                           # the door lies on the toilets' outline only
    assert con(stairs, corr0) and con(stairs, corr1)     # one door node with level=0;1
    assert con(lift, corr0) and con(lift, corr1)
    assert con(lecture, corr0)
    assert not con(corr0, corr1) and not any(foyer in x and toilets in x for x in e)
    assert len(e) == 13
    # geometry: centroids and bounding boxes in metres, rectangles that touch at every door
    cx, cy = w.coords[lecture]                           # the column (an inner ring) moves the centroid
    assert cx == pytest.approx(16.064, abs=0.02) and cy == pytest.approx(11.526, abs=0.02)
    x0, y0, x1, y1 = w.rects[ref[("0.01", "0")]]
    assert (x0, y0, x1, y1) == pytest.approx((8, 0, 14, 6), abs=0.2)
    assert geometry_problems(w) == []
    # from the kitchen on level 1 to the foyer: kitchen, corridor, stairs or lift, corridor, foyer
    kitchen = ref[("1.04", "1")]
    assert optimal_steps(w)[kitchen] == 4
    res = navigate(w, LabelPreferencePolicy(), kitchen, seed=1)
    assert res.reached and res.path[-1] == foyer


def test_sit_goal_option_replaces_the_entrances():
    ref = places_by(SIT, "ref")
    name = places_by(SIT, "name")
    w = _quiet(import_osm, SIT, goal=ref[("1.03", "1")].replace("w", "way/"))
    assert w.goals() == [ref[("1.03", "1")]]
    assert w.labels[name[("Foyer", "0")]] == "hPass"     # an area is a horizontal passage
    w2 = _quiet(import_osm, SIT, goal=f"{ref[('0.04', '0')][1:]},{ref[('1.01', '1')]}")
    assert w2.goals() == sorted([ref[("0.04", "0")], ref[("1.01", "1")]])
    with pytest.raises(InputError, match="'w1' names no indoor outline"):
        _quiet(import_osm, SIT, goal="w1")


def test_labels_mapping_over_the_osm_defaults():
    ref = places_by(SIT, "ref")
    w = _quiet(import_osm, SIT, {"toilets": "eExit", "kitchen": "ignore"})
    assert w.labels[ref[("0.03", "0")]] == "eExit"
    assert ref[("1.04", "1")] not in w.labels


# -- IndoorOSM ------------------------------------------------------------------------------------

def test_indoorosm_hotel_levels_floorrange_and_one_sided_doors():
    with warnings.catch_warnings():
        warnings.simplefilter("error")                 # a clean file: nothing to report
        w = import_osm(HOTEL)
    assert w.name == "Hotel am Seepark"
    name = {k[0]: v for k, v in places_by(HOTEL, "name").items()}
    stairs, lift, hall = name["Treppenhaus"], name["Aufzug"], name["Empfangshalle"]
    assert w.labels[stairs] == w.labels[lift] == "vPass"
    assert w.floors[stairs] == (-1, 0, 1, 2)           # buildingpart:verticalpassage:floorrange=-1 to 2
    assert w.floors[lift] == (0, 1, 2)                 # floorrange=0;2
    assert w.labels[hall] == "main"                    # buildingpart=hall with the entrance
    for level in (-1, 0, 1, 2):                        # levels from the type=level relations
        assert w.floors[name[f"Flur {level}"]] == (level,)
        assert w.labels[name[f"Flur {level}"]] == "hPass"
        # the stairwell is one way; on levels -1, 1, 2 its doors lie on the corridor's outline only
        assert tuple(sorted((stairs, name[f"Flur {level}"]))) in w.edges
    assert tuple(sorted((lift, name["Flur 2"]))) in w.edges
    assert not any(lift in e and name["Flur -1"] in e for e in w.edges)
    assert tuple(sorted((hall, name["Flur 0"]))) in w.edges        # hall and corridor: open
    assert len(w.edges) == 16
    assert geometry_problems(w) == []
    assert optimal_steps(w)[name["Zimmer 201"]] == 4
    assert navigate(w, LabelPreferencePolicy(), name["Zimmer 201"], seed=0).reached


def test_hall_without_entrance_is_a_corridor_unless_mapped():
    text = HOTEL.read_text().replace("<tag k=\"entrance\" v=\"main\" />", "")
    name = {k[0]: v for k, v in places_by(HOTEL, "name").items()}
    with pytest.warns(BuildingImportWarning) as rec:
        w = parse_osm(text)
    assert any("--goal ID" in str(r.message) for r in rec)
    assert w.goals() == [] and w.labels[name["Empfangshalle"]] == "hPass"
    with pytest.warns(BuildingImportWarning, match="door touches one outline only"):   # the door stays
        w2 = parse_osm(text, {"hall": "main"})
    assert w2.goals() == [name["Empfangshalle"]]


def test_pbf_through_pyosmium(tmp_path):
    osmium = pytest.importorskip("osmium")
    pbf = tmp_path / "hotel.osm.pbf"
    writer = osmium.SimpleWriter(str(pbf))

    class Copy(osmium.SimpleHandler):
        def node(self, n):
            writer.add_node(n)

        def way(self, w):
            writer.add_way(w)

        def relation(self, r):
            writer.add_relation(r)

    Copy().apply_file(str(HOTEL))
    writer.close()
    a, b = import_osm(HOTEL), import_osm(pbf)
    assert a.labels == b.labels and a.edges == b.edges and a.floors == b.floors and a.name == b.name
    for p in a.rects:
        assert b.rects[p] == pytest.approx(a.rects[p], abs=1e-3)


def test_compressed_xml(tmp_path):
    import bz2
    import gzip

    a = import_osm(HOTEL)
    for suffix, pack in ((".osm.gz", gzip.compress), (".osm.bz2", bz2.compress)):
        f = tmp_path / ("hotel" + suffix)
        f.write_bytes(pack(HOTEL.read_bytes()))
        b = import_osm(f)
        assert (b.labels, b.edges, b.floors, b.rects) == (a.labels, a.edges, a.floors, a.rects)
    with pytest.raises(InputError, match="cannot read OSM file"):
        import_osm(tmp_path / "missing.osm")


def test_pbf_without_pyosmium_names_the_extra(tmp_path, monkeypatch):
    f = tmp_path / "x.osm.pbf"
    f.write_bytes(b"\x00\x00\x00\x0d")
    monkeypatch.setitem(sys.modules, "osmium", None)
    with pytest.raises(InputError, match=r"pyosmium.*relnav\[osm\]"):
        import_osm(f)


# -- broken input -----------------------------------------------------------------------------

def test_missing_node():
    f = DATA / "broken_missing_node.osm"
    with pytest.raises(InputError) as ei:
        import_osm(f)
    line = ei.value.line
    assert str(ei.value).startswith(f"{f}:{line}: missing node: 6100009999 (in way ")
    assert "<way id=" in f.read_text().splitlines()[line - 1]


def test_unclosed_way():
    f = DATA / "broken_unclosed_way.osm"
    with pytest.raises(InputError) as ei:
        import_osm(f)
    wid = f.read_text().splitlines()[ei.value.line - 1].split("'")[1]
    assert str(ei.value).startswith(f"{f}:{ei.value.line}: unclosed way: {wid} (")


def test_doors_between_three_outlines_and_one_sided_doors():
    f = DATA / "broken_three_outlines.osm"
    ref = places_by(f, "ref")
    corr = next(p for p in _quiet(import_osm, f).labels if _quiet(import_osm, f).labels[p] == "hPass")
    r1, r2, r3 = ref[("R1", "0")], ref[("R2", "0")], ref[("R3", "0")]
    t_node = node_with(f, door="yes")[0]
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_osm(f)
    msgs = "\n".join(str(r.message) for r in rec)
    assert (f"{f}: door touches three or more outlines (dropped: cannot tell which two): 1: node {t_node} "
            in msgs)
    assert "door touches three or more outlines (joined the two nearest): 1: node" in msgs
    assert f"joined {corr}, {r2}" in msgs
    assert "door touches one outline only: 1: node" in msgs and f"({r3}, level 0)" in msgs
    assert set(w.edges) == {tuple(sorted((corr, r2)))}
    assert w.labels[r1] == "main"                        # entrance=yes on R1's outside wall
    with pytest.raises(InputError) as ei:
        _quiet(import_osm, f, strict=True)
    msg = str(ei.value)
    assert msg.startswith(f"{f}:{ei.value.line}: door node {t_node} touches 3 outlines on level 0 (")
    assert msg.endswith(") at the same distance, and a door joins two (without --strict it is dropped)")
    assert f"id='{t_node}'" in f.read_text().splitlines()[ei.value.line - 1]


def _osm(body: str) -> str:
    return f"<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='test'>\n{body}\n</osm>\n"


def _square(nid0, wid, x0, y0, size, tags, lat0=48.0, lon0=7.8, extra_nodes=""):
    """Nodes and a closed way of a square (metres -> degrees near lat0)."""
    mlat, mlon = 111194.93, 111194.93 * math.cos(math.radians(lat0))
    pts = [(x0, y0), (x0 + size, y0), (x0 + size, y0 + size), (x0, y0 + size)]
    nodes = "".join(f"<node id='{nid0 + i}' lat='{lat0 + y / mlat:.8f}' lon='{lon0 + x / mlon:.8f}'/>\n"
                    for i, (x, y) in enumerate(pts))
    refs = "".join(f"<nd ref='{nid0 + i}'/>" for i in range(4)) + f"<nd ref='{nid0}'/>"
    tg = "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags.items())
    return nodes + extra_nodes + f"<way id='{wid}'>{refs}{tg}</way>\n"


def test_xml_safety_and_structure_errors():
    good = _osm(_square(1, 10, 0, 0, 4, {"indoor": "room"}))
    with pytest.raises(InputError, match="DTD"):
        parse_osm(good.replace("<osm ", "<!DOCTYPE osm [<!ENTITY x 'y'>]>\n<osm ", 1))
    with pytest.raises(InputError, match="not well-formed") as ei:
        parse_osm("<osm>\n<way id='1'>\n</osm>", source="x.osm")
    assert ei.value.line == 3
    with pytest.raises(InputError, match="root element <gpx>"):
        parse_osm("<gpx/>")
    with pytest.raises(InputError, match="no indoor outline"):
        parse_osm(_osm("<node id='1' lat='1' lon='2'/>"))
    with pytest.raises(InputError, match="bad coordinates: node 1"):
        parse_osm(_osm("<node id='1' lat='91' lon='2'/>"))
    with pytest.raises(InputError, match="bad way id: 'x'"):
        parse_osm(_osm("<way id='x'/>"))
    # a multipolygon whose outer ways do not close, one naming a way not in the file
    ways = _square(1, 10, 0, 0, 4, {})
    with pytest.raises(InputError, match="unclosed multipolygon ring: relation 7"):
        parse_osm(_osm(ways + "<way id='11'><nd ref='1'/><nd ref='2'/><nd ref='3'/></way>"
                       "<relation id='7'><member type='way' ref='11' role='outer'/>"
                       "<tag k='type' v='multipolygon'/><tag k='indoor' v='room'/></relation>"))
    with pytest.raises(InputError, match="missing way: 99 \\(member of relation 7\\)"):
        parse_osm(_osm(ways + "<relation id='7'><member type='way' ref='99' role='outer'/>"
                       "<tag k='type' v='multipolygon'/><tag k='indoor' v='room'/></relation>"))
    # deleted objects (JOSM) are skipped, negative ids get names Prolog can read
    w = _quiet(parse_osm, _osm(_square(-5, -3, 0, 0, 4, {"indoor": "room"})
                       + _square(20, 30, 9, 9, 3, {"indoor": "room"}).replace("<way id='30'>",
                                                                             "<way id='30' action='delete'>")))
    assert list(w.labels) == ["wm3"]


@pytest.mark.parametrize("value,levels,frac", [
    ("0", {0}, False), ("-1", {-1}, False), ("0;1", {0, 1}, False), ("-1-2", {-1, 0, 1, 2}, False),
    ("-2--1", {-2, -1}, False), ("1 to 3", {1, 2, 3}, False), ("3-1", {1, 2, 3}, False),
    ("0;2-3", {0, 2, 3}, False), ("0.5", {0}, True), ("-0.5", {-1}, True)])
def test_parse_levels(value, levels, frac):
    assert parse_levels(value) == (levels, frac)


def test_parse_levels_floorrange_and_rejects():
    assert parse_levels("-1;2", as_range=True) == ({-1, 0, 1, 2}, False)
    assert parse_levels("-1 to 2", as_range=True) == ({-1, 0, 1, 2}, False)
    for bad in ("", "ground", "1-", "0;;x", "1-100000", "nan", "1e3", "9" * 400, "0-" + "9" * 400):
        with pytest.raises(ValueError):
            parse_levels(bad)


def test_unreadable_and_missing_levels_are_reported():
    body = (_square(1, 10, 0, 0, 4, {"indoor": "room", "level": "ground"})
            + _square(11, 20, 0, 4, 4, {"indoor": "corridor", "level": "1"}))
    with pytest.warns(BuildingImportWarning) as rec:
        w = parse_osm(_osm(body), source="l.osm")
    msgs = "\n".join(str(r.message) for r in rec)
    assert "l.osm: unreadable level (ignored): 1: way 10 level='ground'" in msgs
    assert "l.osm: outline without a level (put on level 0): 1: w10" in msgs
    assert w.floors == {"w10": (0,), "w20": (1,)}


def test_areas_inside_corridors_and_stairs_mapped_per_level():
    lat0, lon0 = 48.0, 7.8
    mlat, mlon = 111194.93, 111194.93 * math.cos(math.radians(lat0))
    body = (_square(1, 10, 0, 0, 10, {"indoor": "corridor", "level": "0"})
            + _square(11, 20, 2, 2, 3, {"indoor": "area", "level": "0", "name": "Wartebereich"})
            + _square(21, 30, 10, 0, 4, {"indoor": "room", "stairs": "yes", "level": "0"})
            + _square(31, 40, 10.05, 0.05, 3.9, {"indoor": "room", "room": "stairs", "level": "1"})
            + _square(41, 50, 0, 0, 10, {"indoor": "corridor", "level": "1"})
            + f"<node id='99' lat='{lat0 + 2 / mlat:.8f}' lon='{lon0 + 10 / mlon:.8f}'>"
              "<tag k='door' v='yes'/><tag k='level' v='0;1'/></node>")
    w = _quiet(parse_osm, _osm(body), goal="w10", start="w40", source="s.osm")
    # the area lies inside the corridor: cut out of it (the corridor is four rectangles around it)
    # and joined, without a door, to the piece sharing the longest wall with it
    assert [p for p in w.labels if p.startswith("w10")] == ["w10", "w10_2", "w10_3", "w10_4"]
    assert [e for e in w.edges if "w20" in e] == [("w10", "w20")]
    # stairs of level 0 under stairs of level 1: one place on both levels, as drive needs
    assert "w40" not in w.labels and w.floors["w30"] == (0, 1) and w.start == "w30"
    assert ("w10_2", "w30") in w.edges and ("w30", "w50") in w.edges   # the door with level=0;1
    assert geometry_problems(w, overlaps=True) == []


def test_rotated_building_is_aligned_for_the_simulator():
    """A building whose walls run at 30 degrees from east gets axis-aligned touching rectangles."""
    lat0, lon0 = 47.99, 7.84
    mlat, mlon = 111194.93, 111194.93 * math.cos(math.radians(lat0))
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    pts = {1: (0, 0), 2: (6, 0), 3: (6, 4), 4: (0, 4), 5: (12, 0), 6: (12, 4), 7: (3, 0), 8: (6, 2)}
    tags = {7: "<tag k='entrance' v='main'/>", 8: "<tag k='door' v='yes'/>"}

    def node(i):
        x, y = pts[i]
        rx, ry = c * x - s * y, s * x + c * y
        return f"<node id='{i}' lat='{lat0 + ry / mlat:.9f}' lon='{lon0 + rx / mlon:.9f}'>{tags.get(i, '')}</node>"

    def way(wid, refs, kind):
        return (f"<way id='{wid}'>" + "".join(f"<nd ref='{r}'/>" for r in refs)
                + f"<tag k='indoor' v='{kind}'/></way>")
    body = "\n".join([node(i) for i in pts] + [way(1, [1, 7, 2, 8, 3, 4, 1], "corridor"),
                                               way(2, [2, 5, 6, 3, 8, 2], "room")])
    w = parse_osm(_osm(body))
    assert w.edges == (("w1", "w2"),) and w.goals() == ["w1"]
    assert w.rects["w1"] == pytest.approx((0, 0, 6, 4), abs=0.01)
    assert w.rects["w2"] == pytest.approx((6, 0, 12, 4), abs=0.01)
    assert geometry_problems(w) == []
    north_up = parse_osm(_osm(body), align=False)
    assert north_up.rects["w1"][2] - north_up.rects["w1"][0] > 6.5     # a rotated box is larger


# -- random input never gives a traceback -------------------------------------------------------

_KEYS = ["indoor", "buildingpart", "level", "repeat_on", "door", "entrance", "stairs", "highway", "room",
         "buildingpart:verticalpassage", "buildingpart:verticalpassage:floorrange", "type", "name"]
_VALUES = ["room", "corridor", "area", "level", "hall", "verticalpassage", "yes", "no", "main", "emergency",
           "stairway", "elevator", "toilets", "multipolygon", "level", "0", "1", "-1", "0;1", "-1-2", "1 to 3",
           "0.5", "x", "", "-1;2", "99999-0", "stairs"]
_text = st.text(alphabet="abc019-;. _", max_size=8)
_tags = st.dictionaries(st.sampled_from(_KEYS), st.one_of(st.sampled_from(_VALUES), _text), max_size=5)


@st.composite
def tag_soups(draw):
    n = draw(st.integers(1, 10))
    ids = draw(st.lists(st.integers(-3, 30), min_size=n, max_size=n, unique=True))
    parts = []
    for i in ids:
        lat = 48.0 + draw(st.floats(-2e-4, 2e-4, allow_nan=False))
        lon = 7.8 + draw(st.floats(-2e-4, 2e-4, allow_nan=False))
        tg = "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in draw(_tags).items())
        parts.append(f"<node id='{i}' lat='{lat!r}' lon='{lon!r}'>{tg}</node>")
    way_ids = draw(st.lists(st.integers(1, 8), max_size=6, unique=True))
    for wid in way_ids:
        refs = draw(st.lists(st.sampled_from(ids + [77]), min_size=0, max_size=7))
        if refs and draw(st.booleans()):
            refs.append(refs[0])
        tg = "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in draw(_tags).items())
        parts.append(f"<way id='{wid}'>" + "".join(f"<nd ref='{r}'/>" for r in refs) + tg + "</way>")
    for rid in draw(st.lists(st.integers(1, 3), max_size=2, unique=True)):
        members = draw(st.lists(st.tuples(st.sampled_from(["way", "node", "relation"]),
                                          st.sampled_from(way_ids + [55]),
                                          st.sampled_from(["outer", "inner", "", "level_0"])), max_size=4))
        tg = "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in draw(_tags).items())
        parts.append(f"<relation id='{rid}'>" + "".join(f"<member type='{t}' ref='{r}' role='{ro}'/>"
                                                         for t, r, ro in members) + tg + "</relation>")
    return _osm("\n".join(parts))


_PLACE = st.sampled_from([("indoor", "room"), ("indoor", "corridor"), ("indoor", "area"),
                          ("buildingpart", "room"), ("buildingpart", "hall"), ("buildingpart", "verticalpassage"),
                          ("buildingpart", "corridor"), ("indoor", "level")])


@st.composite
def indoor_soups(draw):
    """Closed outlines over random lattice nodes (overlapping, self-intersecting, degenerate), random
    doors and levels, now and then a missing node, an open way or a multipolygon."""
    n = draw(st.integers(3, 12))
    ids = list(range(100, 100 + n))
    coords = draw(st.lists(st.tuples(st.integers(0, 4), st.integers(0, 4)), min_size=n, max_size=n))
    parts = []
    for i, (gx, gy) in zip(ids, coords):
        tg = draw(st.one_of(st.just({}), _tags, st.just({"door": "yes"}), st.just({"entrance": "main"})))
        tg = "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tg.items())
        lat, lon = 48.0 + gy * 3 / 111195, 7.8 + gx * 3 / 74400
        parts.append(f"<node id='{i}' lat='{lat!r}' lon='{lon!r}'>{tg}</node>")
    way_ids = []
    for wid in range(1, draw(st.integers(1, 7))):
        ring = draw(st.lists(st.sampled_from(ids), min_size=3, max_size=5, unique=True))
        shape = draw(st.sampled_from(["closed"] * 8 + ["open", "missing"]))
        refs = ring + ([ring[0]] if shape != "open" else []) + ([999] if shape == "missing" else [])
        if shape == "missing":
            refs = [999] + refs[1:-1] + [999]
        k, v = draw(_PLACE)
        tags = {k: v, **draw(_tags)} if draw(st.booleans()) else {k: v}
        if draw(st.integers(0, 5)) == 0:
            tags = {}
            way_ids.append(wid)
        tg = "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags.items())
        parts.append(f"<way id='{wid}'>" + "".join(f"<nd ref='{r}'/>" for r in refs) + tg + "</way>")
    if way_ids and draw(st.booleans()):
        members = "".join(f"<member type='way' ref='{w}' role='{draw(st.sampled_from(['outer', 'inner', '']))}'/>"
                          for w in way_ids)
        parts.append(f"<relation id='1'>{members}<tag k='type' v='multipolygon'/><tag k='indoor' v='room'/>"
                     "</relation>")
    return _osm("\n".join(parts))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(tag_soups(), indoor_soups()), st.sampled_from([0.0, 0.5, 3.0]), st.booleans())
def test_random_tag_soups_give_a_world_or_an_input_error(text, tol, strict):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)
        try:
            w = parse_osm(text, source="soup.osm", tolerance=tol, strict=strict)
        except InputError as exc:
            assert str(exc)
            return
    assert isinstance(w, World) and w.labels
    assert set(w.rects) <= set(w.labels) and all(r[0] < r[2] and r[1] < r[3] for r in w.rects.values())


# -- end to end ---------------------------------------------------------------------------------

def test_import_osm_then_navigate_and_compare(tmp_path, capsys):
    from relnav.cli import main
    from relnav.loading import read_world

    out = tmp_path / "office.pl"
    assert main(["import", "osm", str(SIT), "--out", str(out)]) == 0
    io = capsys.readouterr()
    assert "wrote world Institutsgebäude 101: 13 places, 13 doors, floors 0..1" in io.out
    assert "door touches one outline only" in io.err
    world = read_world(str(out))
    assert len(world.labels) == 13 and world.goals() == [places_by(SIT, "name")[("Foyer", "0")]]
    assert world.coords[places_by(SIT, "ref")[("0.04", "0")]][0] == pytest.approx(16.064, abs=0.02)
    kitchen = places_by(SIT, "ref")[("1.04", "1")]
    assert main(["navigate", str(out), "--policy", "builtin:label-preference",
                 "--start", kitchen, "--json"]) == 0
    import json
    run = json.loads(capsys.readouterr().out)
    assert run["reached"] and run["optimal_steps"] == 4
    assert main(["compare", str(out), "--policy", "builtin:label-preference", "--runs", "2",
                 "--json"]) == 0
    cmp = json.loads(capsys.readouterr().out)
    assert cmp["policy"]["reached"] == cmp["policy"]["runs"] == 24
    assert cmp["optimal"]["mean"] <= cmp["policy"]["mean"] <= cmp["lrta"]["mean"]
    # --goal, --tolerance 0 (the toilets' one-sided door is then not matched), --strict
    assert main(["import", "osm", str(SIT), "--goal", kitchen, "--tolerance", "0", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    toilets_door = node_with(SIT, wheelchair="yes")[0]
    assert "door touches one outline only: 3:" in err and f"node {toilets_door} (" in err
    assert read_world(str(out)).goals() == [kitchen]
    assert main(["import", "osm", str(SIT), "--strict", "--out", str(tmp_path / "s.pl")]) == 2
    err = capsys.readouterr().err
    assert re.search(r"sit_office.osm:\d+: door node \d+ opens from w\d+ into no other outline on level -?\d: "
                     r"a door joins two places", err) and "(line" not in err, err
    assert not (tmp_path / "s.pl").exists()
    assert main(["import", "osm", str(DATA / "broken_missing_node.osm"), "--out", str(tmp_path / "b.pl")]) == 2
    assert "missing node: 6100009999" in capsys.readouterr().err


@pytest.mark.slow
def test_drive_on_an_osm_import(tmp_path, capsys):
    from relnav.cli import main

    out = tmp_path / "hotel.pl"
    assert main(["import", "osm", str(HOTEL), "--out", str(out)]) == 0
    room = {k[0]: v for k, v in places_by(HOTEL, "name").items()}["Zimmer 201"]
    assert main(["drive", str(out), "--policy", "builtin:label-preference", "--start", room,
                 "--backend", "kinematic"]) == 0
    assert "reached the goal" in capsys.readouterr().out


def test_indoorosm_level_from_the_building_relation_role():
    """IndoorOSM level relations may lack level=*: the building relation's level_N role gives it."""
    text = HOTEL.read_text()
    name = {k[0]: v for k, v in places_by(HOTEL, "name").items()}
    stripped = text.replace('<tag k="level" v="1" />', "")
    assert stripped != text
    w = parse_osm(stripped)
    assert w.floors[name["Zimmer 101"]] == (1,) and w.floors[name["Flur 1"]] == (1,)


def test_multipolygon_with_tagged_outer_way_and_a_room_as_inner_ring():
    hall = _square(1, 10, 0, 0, 12, {"indoor": "area", "level": "0"})      # old style: tags on the outer way
    room = _square(11, 20, 4, 4, 3, {"indoor": "room", "level": "0"},
                   extra_nodes="")
    door_lat = 48.0 + 4 / 111194.93
    door_lon = 7.8 + 5.5 / (111194.93 * math.cos(math.radians(48.0)))
    body = (hall + room + f"<node id='50' lat='{door_lat:.8f}' lon='{door_lon:.8f}'><tag k='door' v='yes'/>"
            "<tag k='entrance' v='no'/></node>"
            "<relation id='3'><member type='way' ref='10' role='outer'/><member type='way' ref='20' role='inner'/>"
            "<tag k='type' v='multipolygon'/><tag k='indoor' v='area'/><tag k='level' v='0'/></relation>")
    with pytest.warns(BuildingImportWarning, match="outline split into rectangles .*: r3 -> r3, r3_2, r3_3, r3_4"):
        w = parse_osm(_osm(body), goal="r3")
    # w10 is the relation's outer ring, not a place; the hall around the room is four rectangles
    assert sorted(w.labels) == ["r3", "r3_2", "r3_3", "r3_4", "w20"]
    assert all(w.labels[p] == "main" for p in ("r3", "r3_2", "r3_3", "r3_4"))   # --goal names the outline
    door = [e for e in w.edges if "w20" in e]
    assert len(door) == 1                                 # the door on the room, the hall's inner ring
    hall_piece = next(p for p in door[0] if p != "w20")
    assert w.rects[hall_piece][3] == pytest.approx(4.0, abs=0.01)   # the piece below the room's door wall
    assert geometry_problems(w, overlaps=True) == []


def test_overpass_out_geom_coordinates_on_nd():
    """Overpass's ``out geom`` puts the coordinates on each ``nd``; tagged nodes (doors) come as nodes."""
    osm = read_osm(SIT)
    doors = "".join(f"<node id='{n}' lat='{la:.7f}' lon='{lo:.7f}'>"
                    + "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in t.items()) + "</node>\n"
                    for n, (la, lo, t, _l) in osm.nodes.items() if t)
    ways = ""
    for wid, (refs, tags, _l) in osm.ways.items():
        ways += (f"<way id='{wid}'>" + "".join(f"<nd ref='{r}' lat='{osm.nodes[r][0]:.7f}' "
                                                f"lon='{osm.nodes[r][1]:.7f}'/>" for r in refs)
                 + "".join(f"<tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags.items()) + "</way>\n")
    rels = SIT.read_text().split("<relation", 1)[1].rsplit("</osm>", 1)[0]
    a = _quiet(import_osm, SIT)
    b = _quiet(parse_osm, _osm(doors + ways + "<relation" + rels))
    assert (a.labels, a.edges, a.floors) == (b.labels, b.edges, b.floors)


def test_door_no_is_an_opening_and_still_a_passage():
    """OSM's ``door=no`` tags a doorway without a door leaf: the two rooms are joined."""
    a = _square(1, 10, 0, 0, 4, {"indoor": "room", "level": "0"})
    b = _square(11, 20, 4, 0, 4, {"indoor": "corridor", "level": "0"})
    lat = 48.0 + 2 / 111194.93
    lon = 7.8 + 4 / (111194.93 * math.cos(math.radians(48.0)))
    opening = f"<node id='50' lat='{lat:.8f}' lon='{lon:.8f}'><tag k='door' v='no'/></node>"
    w = parse_osm(_osm(a + b + opening), goal="w20")
    assert [tuple(sorted(e)) for e in w.edges] == [("w10", "w20")]


# -- OSM JSON and Overpass remarks --------------------------------------------------------------

def _osm_json(osm, geom: bool = False) -> dict:
    """The objects of ``osm`` in OSM JSON, as the OSM wiki documents it (the API's ``.json`` and
    Overpass's ``[out:json]``); ``geom`` writes Overpass's ``out geom`` form: untagged nodes left
    out, each way's node coordinates in its ``geometry``."""
    els = []
    for nid, (la, lo, t, _l) in osm.nodes.items():
        if t or not geom:
            els.append({"type": "node", "id": nid, "lat": la, "lon": lo, **({"tags": t} if t else {})})
    for wid, (refs, t, _l) in osm.ways.items():
        e = {"type": "way", "id": wid, "nodes": refs, "tags": t}
        if geom:
            e["geometry"] = [{"lat": osm.nodes[r][0], "lon": osm.nodes[r][1]} for r in refs]
        els.append(e)
    for rid, (members, t, _l) in osm.relations.items():
        kinds = {"n": "node", "w": "way", "r": "relation"}
        els.append({"type": "relation", "id": rid, "tags": t,
                    "members": [{"type": kinds[k], "ref": r, "role": role} for k, r, role in members]})
    return {"version": 0.6, "generator": "Overpass API 0.7.62", "osm3s": {"copyright": "ODbL"},
            "elements": els}


@pytest.mark.parametrize("path", [SIT, HOTEL], ids=["sit", "indoorosm"])
@pytest.mark.parametrize("geom", [False, True], ids=["plain", "out-geom"])
def test_osm_json_gives_the_world_of_the_xml(tmp_path, path, geom):
    import gzip
    import json

    a = _quiet(import_osm, path)
    text = json.dumps(_osm_json(read_osm(path), geom), indent=1)
    for name, data in (("b.json", text.encode()), ("b.osm", text.encode()),     # told apart by content
                       ("b.osm.json.gz", gzip.compress(text.encode()))):
        f = tmp_path / name
        f.write_bytes(data)
        b = _quiet(import_osm, f)
        assert (b.labels, b.edges, b.floors) == (a.labels, a.edges, a.floors)
        for p in a.rects:
            assert b.rects[p] == pytest.approx(a.rects[p], abs=1e-6)
    assert _quiet(parse_osm, text).labels == a.labels


def test_osm_json_errors_name_the_element(tmp_path):
    import json

    doc = _osm_json(read_osm(SIT))
    way = next(e for e in doc["elements"] if e["type"] == "way" and e["tags"].get("indoor") == "room")
    way["nodes"][1] = 6100009999
    with pytest.raises(InputError, match=r"missing node: 6100009999 \(in way"):
        parse_osm(json.dumps(doc))
    node = next(e for e in doc["elements"] if e["type"] == "node")
    node["lat"] = "north"
    with pytest.raises(InputError, match=rf"bad coordinates: node {node['id']}"):
        parse_osm(json.dumps(doc))
    f = tmp_path / "cut.json"
    f.write_text('{"version": 0.6,\n "elements": [\n {"type": "node", "id": 1, ')
    with pytest.raises(InputError, match=r"cut\.json:3: not valid JSON"):
        import_osm(f)
    with pytest.raises(InputError, match="not an OSM JSON file: GeoJSON"):
        parse_osm('{"type": "FeatureCollection", "features": []}')
    with pytest.raises(InputError, match='no "elements" list'):
        parse_osm('{"version": 0.6}')
    with pytest.raises(InputError, match="not an OSM JSON file"):
        parse_osm("[" * 100000)


def test_osm_json_warnings_leave_out_the_missing_line():
    """OSM JSON has no lines: warnings name the element only, never ``line None``."""
    import json

    doc = _osm_json(read_osm(SIT))
    room = next(e for e in doc["elements"] if e["type"] == "way" and e["tags"].get("indoor") == "room")
    room["tags"] = {"indoor": "room"}                          # no level, no name: three reports
    for e in doc["elements"]:
        if e["type"] == "node":
            e.pop("tags", None)                                # no doors, no entrances
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        parse_osm(json.dumps(doc), source="b.json")
    text = " ".join(str(r.message) for r in rec)
    assert "outline without any door: " in text and f"w{room['id']} (way {room['id']})" in text
    assert "line None" not in text and "(line" not in text


@pytest.mark.parametrize("lat, lon", [(True, 7.8), ("48.0", 7.8), (10 ** 400, 7.8), (48.0, 181)])
def test_osm_json_coordinates_must_be_numbers_on_the_globe(lat, lon):
    import json

    doc = {"elements": [{"type": "node", "id": 1, "lat": lat, "lon": lon}]}
    with pytest.raises(InputError, match=r"bad coordinates: node 1"):
        parse_osm(json.dumps(doc))


def test_overpass_runtime_error_is_refused_other_remarks_reported():
    """Overpass ends an answer with ``remark`` when a query failed: its data is incomplete."""
    with pytest.raises(InputError, match=r"overpass_timeout\.osm:9: Overpass stopped with an error.*"
                                         r"Query timed out"):
        import_osm(DATA / "overpass_timeout.osm")
    doc = _osm_json(read_osm(SIT))
    doc["remark"] = 'runtime error: Query ran out of memory in "query" at line 1.'
    with pytest.raises(InputError, match="Overpass stopped with an error.*out of memory"):
        parse_osm(__import__("json").dumps(doc))
    body = SIT.read_text().split("?>", 1)[1].replace("</osm>", "<remark> runtime remark: Test </remark></osm>")
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always", BuildingImportWarning)
        parse_osm(body)
    assert any(re.search(r"Overpass remark: 1: runtime remark: Test \(line \d+\)", str(r.message))
               for r in rec), [str(r.message) for r in rec]


def _member_geometry_only(osm):
    """The relations' member ways that carry no tags and belong to no other way's use, left out
    of the file; their coordinates given inside each relation's member, as Overpass's
    ``out geom`` writes a relation."""
    members = {r for m, _t, _l in osm.relations.values() for k, r, _role in m if k == "w"}
    drop = {w for w in members if not osm.ways[w][1]}
    assert drop, "the file needs a multipolygon with untagged member ways"
    return drop


def test_overpass_out_geom_relation_members_without_their_ways():
    osm = read_osm(SIT)
    drop = _member_geometry_only(osm)
    q = lambda k, v: f"<tag k={quoteattr(k)} v={quoteattr(v)}/>"
    body = "".join(f"<node id='{n}' lat='{la:.7f}' lon='{lo:.7f}'>" + "".join(q(k, v) for k, v in t.items())
                   + "</node>\n" for n, (la, lo, t, _l) in osm.nodes.items() if t)
    for wid, (refs, tags, _l) in osm.ways.items():
        if wid not in drop:
            body += (f"<way id='{wid}'>" + "".join(f"<nd ref='{r}' lat='{osm.nodes[r][0]:.7f}' "
                                                   f"lon='{osm.nodes[r][1]:.7f}'/>" for r in refs)
                     + "".join(q(k, v) for k, v in tags.items()) + "</way>\n")
    for rid, (members, tags, _l) in osm.relations.items():
        body += f"<relation id='{rid}'>"
        for k, r, role in members:
            kind = {"n": "node", "w": "way", "r": "relation"}[k]
            geom = "".join(f"<nd lat='{osm.nodes[n][0]:.7f}' lon='{osm.nodes[n][1]:.7f}'/>"
                           for n in osm.ways[r][0]) if k == "w" else ""
            body += f"<member type='{kind}' ref='{r}' role={quoteattr(role)}>{geom}</member>"
        body += "".join(q(k, v) for k, v in tags.items()) + "</relation>\n"
    a = _quiet(import_osm, SIT)
    b = _quiet(parse_osm, _osm(body))
    assert (a.labels, a.edges, a.floors) == (b.labels, b.edges, b.floors)
    for p in a.rects:
        assert b.rects[p] == pytest.approx(a.rects[p], abs=0.01)
    # the same in OSM JSON
    import json
    doc = _osm_json(osm, geom=True)
    doc["elements"] = [e for e in doc["elements"] if not (e["type"] == "way" and e["id"] in drop)]
    for e in doc["elements"]:
        if e["type"] == "relation":
            for m in e["members"]:
                if m["type"] == "way":
                    m["geometry"] = [{"lat": osm.nodes[n][0], "lon": osm.nodes[n][1]}
                                     for n in osm.ways[m["ref"]][0]]
    c = _quiet(parse_osm, json.dumps(doc))
    assert (a.labels, a.edges, a.floors) == (c.labels, c.edges, c.floors)
    # without the member coordinates, the missing way is named
    doc["elements"] = [e for e in doc["elements"] if e["type"] != "relation"] + [
        {**e, "members": [{k: v for k, v in m.items() if k != "geometry"} for m in e["members"]]}
        for e in doc["elements"] if e["type"] == "relation"]
    with pytest.raises(InputError, match=r"missing way: \d+ \(member of relation"):
        _quiet(parse_osm, json.dumps(doc))


def test_a_door_of_a_stairway_on_several_levels_is_on_the_levels_it_joins():
    # one stairway way on levels 0-2 beside a corridor of level 1; the door between them
    # carries no level, so it is looked for on every level the two outlines have
    lat0, lon0 = 48.0, 7.8
    mlat, mlon = 111194.93, 111194.93 * math.cos(math.radians(lat0))

    def door(nid, x, y):
        return (f"<node id='{nid}' lat='{lat0 + y / mlat:.8f}' lon='{lon0 + x / mlon:.8f}'>"
                "<tag k='door' v='yes'/></node>")

    body = (_square(1, 10, 0, 0, 10, {"indoor": "corridor", "level": "1"})
            + _square(21, 30, 10, 0, 4, {"indoor": "room", "stairs": "yes", "level": "0-2"})
            + door(99, 10, 2))
    with warnings.catch_warnings():
        warnings.simplefilter("error", BuildingImportWarning)
        w = parse_osm(_osm(body), goal="w10", source="s.osm")
    assert ("w10", "w30") in w.edges and w.floors["w30"] == (0, 1, 2)
    # a door on the stairway's outside wall, meeting nothing: warned once, all its levels
    with pytest.warns(BuildingImportWarning) as rec:
        parse_osm(_osm(body + door(98, 14, 2)), goal="w10", source="s.osm")
    msgs = [str(r.message) for r in rec]
    assert len(msgs) == 1 and "door touches one outline only: 1: node 98 (w30, levels 0, 1, 2)" in msgs[0]
    # the same for a corridor mapped on two levels with a room beside it on one of them
    body2 = (_square(1, 10, 0, 0, 10, {"indoor": "corridor", "level": "0;1"})
             + _square(21, 30, 10, 0, 4, {"indoor": "room", "level": "1"}) + door(99, 10, 2))
    with warnings.catch_warnings():
        warnings.simplefilter("error", BuildingImportWarning)
        w = parse_osm(_osm(body2), goal="w10", source="s.osm")
    assert ("w10", "w30") in w.edges
    # a door that names its levels itself is alone on a level it names
    tagged = door(99, 10, 2).replace("<tag k='door' v='yes'/>", "<tag k='door' v='yes'/><tag k='level' v='1;2'/>")
    body3 = (_square(1, 10, 0, 0, 10, {"indoor": "corridor", "level": "1"})
             + _square(21, 30, 10, 0, 4, {"indoor": "room", "stairs": "yes", "level": "0-2"}) + tagged)
    with pytest.warns(BuildingImportWarning, match=r"door touches one outline only: 1: node 99 \(w30, level 2\)"):
        parse_osm(_osm(body3), goal="w10", source="s.osm")
