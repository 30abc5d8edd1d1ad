"""OpenStreetMap import under ``strict``: duplicated element ids, elevator nodes outside every
outline and unreadable ``level`` values are errors naming the file, the line (OSM XML) or only
the element (OSM JSON, which has no lines to name) and the element; without ``strict`` they stay
warnings.  Also the level syntax of the OSM wiki's ``Key:level`` (``;`` lists, ``-1-2`` ranges,
decimal levels such as ``0.5``) against spellings it does not document (``0,1``, ``G``).

The files are written the way the tools write them: OSM XML as JOSM saves a downloaded map (one
element per line, API 0.6 attributes, ``<tag>`` and ``<nd>`` on lines of their own), OSM JSON as
Overpass answers ``[out:json]`` (``version``, ``generator``, ``osm3s``, an ``elements`` list).  A
file merged from two downloads by concatenation repeats the elements both share, and Overpass
writes an element once per ``out`` statement selecting it: identical repeats, no defect; copies
that differ (an older version, a copy without its tags) are.
"""
import json
import math
import warnings

import pytest

from relnav.buildings import BuildingImportWarning
from relnav.buildings.osm import parse_levels, parse_osm
from relnav.errors import InputError

MLAT = 111194.93
MLON = MLAT * math.cos(math.radians(48.0))
META = "timestamp='2024-11-02T08:00:00Z' uid='4711' user='indoor_mapper' visible='true' version='1' changeset='81234567'"


def _node(nid, x, y, **tags):
    return {"type": "node", "id": nid, "lat": round(48.0 + y / MLAT, 7), "lon": round(7.8 + x / MLON, 7),
            "tags": tags}


def _rect(nid0, wid, x0, y0, w, h, **tags):
    pts = [(x0, y0), (x0 + w, y0), (x0 + w, y0 + h), (x0, y0 + h)]
    nodes = [_node(nid0 + i, x, y) for i, (x, y) in enumerate(pts)]
    return nodes + [{"type": "way", "id": wid, "nodes": [nid0 + i for i in (0, 1, 2, 3, 0)], "tags": tags}]


def _building(**corridor_tags):
    """A corridor (level 0) with a room behind a door and the main entrance at its end."""
    return (_rect(1, 10, 0, 0, 12, 3, indoor="corridor", level="0", **corridor_tags)
            + _rect(11, 20, 0, 3, 6, 5, indoor="room", level="0", ref="0.01")
            + [_node(30, 3, 3, door="hinged", level="0"), _node(31, 0, 1.5, entrance="main", door="yes",
                                                                 level="0")])


def josm_xml(elements) -> str:
    """OSM XML as JOSM saves it."""
    out = ["<?xml version='1.0' encoding='UTF-8'?>", "<osm version='0.6' generator='JOSM'>",
           "  <bounds minlat='47.9999' minlon='7.7999' maxlat='48.0002' maxlon='7.8003' origin='OpenStreetMap server' />"]
    for e in elements:
        tags = [f"    <tag k='{k}' v='{v}' />" for k, v in e.get("tags", {}).items()]
        if e["type"] == "node":
            head = f"  <node id='{e['id']}' {META} lat='{e['lat']}' lon='{e['lon']}'"
            out += [head + " />"] if not tags else [head + ">", *tags, "  </node>"]
        else:
            out += [f"  <way id='{e['id']}' {META}>", *[f"    <nd ref='{r}' />" for r in e["nodes"]], *tags,
                    "  </way>"]
    return "\n".join(out + ["</osm>", ""])


def overpass_json(elements) -> str:
    """OSM JSON as Overpass writes an ``[out:json]`` answer."""
    doc = {"version": 0.6, "generator": "Overpass API 0.7.62.1 084b4234",
           "osm3s": {"timestamp_osm_base": "2024-11-02T08:00:00Z",
                     "copyright": "The data included in this document is from www.openstreetmap.org."},
           "elements": [{k: v for k, v in e.items() if k != "tags" or v} for e in elements]}
    return json.dumps(doc, indent=2)


def _line(text: str, start: str, nth: int = 1) -> int:
    """The line of the ``nth`` line of ``text`` starting (after blanks) with ``start``."""
    hits = [i for i, ln in enumerate(text.splitlines(), 1) if ln.lstrip().startswith(start)]
    return hits[nth - 1]


def _warnings(text, source, **kw):
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        w = parse_osm(text, source=source, **kw)
    return w, "\n".join(str(r.message) for r in rec if issubclass(r.category, BuildingImportWarning))


def _strict(text, source):
    with pytest.raises(InputError) as ei, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        parse_osm(text, source=source, strict=True)
    return ei.value


def test_the_building_imports_cleanly_under_strict():
    for text, src in ((josm_xml(_building()), "b.osm"), (overpass_json(_building()), "b.json")):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            w = parse_osm(text, source=src, strict=True)
        assert w.labels == {"w10": "main", "w20": "ro"} and w.edges == (("w10", "w20"),)


# -- duplicated ids ------------------------------------------------------------------------------

def _no_warnings_under_strict(text, source):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return parse_osm(text, source=source, strict=True)


def test_an_identical_repeat_of_an_element_is_accepted_under_strict():
    """Overpass writes an element once per ``out`` statement that selects it; a merge of two
    downloads repeats what they share.  The same id, version, tags and geometry twice is one
    element: no defect, no warning."""
    b = _building()
    again = b + [b[0], b[4]]                    # node 1 and way 10 a second time
    for text, src in ((josm_xml(again), "d.osm"), (overpass_json(again), "d.json")):
        w = _no_warnings_under_strict(text, src)
        assert w.labels == {"w10": "main", "w20": "ro"} and w.edges == (("w10", "w20"),)


def _versioned_xml(elements, versions):
    text = josm_xml(elements)
    for n, v in versions:                        # the n-th element line gets version v
        lines = text.splitlines()
        idx = [i for i, ln in enumerate(lines) if ln.startswith(("  <node ", "  <way "))][n]
        lines[idx] = lines[idx].replace("version='1'", f"version='{v}'")
        text = "\n".join(lines) + "\n"
    return text


def test_differing_copies_are_errors_under_strict_naming_line_and_element():
    b = _building()
    older = dict(b[4], tags={"indoor": "corridor"})      # way 10 without its level tag
    text = josm_xml(b + [older])
    first, again = _line(text, "<way id='10'", 1), _line(text, "<way id='10'", 2)
    err = _strict(text, "m.osm")
    assert err.line == again
    assert str(err) == (f"m.osm:{again}: way 10 appears twice (the first at line {first}) with a different "
                        f"version, tags or geometry: an OSM id names one way (without --strict the copy of "
                        f"the highest version, then of the most tags, is kept)")
    # a node and a way may share a number: ids are per element type
    _no_warnings_under_strict(josm_xml(b + [_node(10, 20, 20)]), "t.osm")


def test_without_strict_the_highest_version_then_the_most_tags_is_kept():
    b = _building()
    room = b[9]
    assert room["id"] == 20
    renamed = dict(room, tags=dict(room["tags"], indoor="corridor"))    # the room drawn as a corridor
    # versions equal: the copy with more tags is kept, wherever it comes
    fewer = dict(room, tags={"indoor": "room", "level": "0"})
    for order in ([fewer, room], [room, fewer]):
        elements = b[:9] + [order[0]] + b[10:] + [order[1]]
        text = josm_xml(elements)
        w, msgs = _warnings(text, "m.osm")
        kept = _line(text, "<way id='20'", 1 if order[0] is room else 2)
        again = _line(text, "<way id='20'", 2)
        assert (f"m.osm: duplicated id, the copies differ (the highest version, then the most tags, kept): "
                f"1: way 20 (line {again}): kept line {kept} (version 1, 3 tags)") in msgs
        assert w.labels["w20"] == "ro"
    # a higher version wins over more tags, in either order
    elements = b + [renamed]
    for versions, label, kept_nth in (([(9, 3)], "ro", 1), ([(12, 3)], "hPass", 2)):
        text = _versioned_xml(elements, versions)
        w, msgs = _warnings(text, "v.osm")
        assert w.labels["w20"] == label
        assert f"kept line {_line(text, '<way id=' + chr(39) + '20', kept_nth)} (version 3, 3 tags)" in msgs
    # OSM JSON: no lines, the copies are numbered
    older = dict(room, version=1, tags={"indoor": "corridor", "level": "0"})
    newer = dict(room, version=2)
    text = overpass_json(b[:9] + [older] + b[10:] + [newer])
    w, msgs = _warnings(text, "m.json")
    assert w.labels["w20"] == "ro"
    assert "1: way 20: kept copy 2 (version 2, 3 tags)" in msgs and "(line" not in msgs
    err = _strict(text, "m.json")
    assert err.line is None
    assert str(err).startswith("m.json: way 20 appears twice in the elements list with a different version")


# -- elevator nodes outside every outline ----------------------------------------------------------

#: Elevator nodes as relnav reads them: Tag:highway=elevator on a node, alone, or on the node that
#: is also the elevator's door (door=*, or Simple Indoor Tagging's indoor=door), on its levels.
ELEVATORS = [
    {"highway": "elevator", "level": "0"},
    {"highway": "elevator", "door": "sliding", "level": "0;1"},
    {"highway": "elevator", "indoor": "door", "repeat_on": "0;1"},
]


@pytest.mark.parametrize("tags", ELEVATORS, ids=lambda t: ",".join(t))
def test_an_elevator_node_outside_every_outline_is_an_error_under_strict(tags):
    text = josm_xml(_building() + [_node(40, 30, 30, **tags)])
    line = _line(text, "<node id='40'")
    w, msgs = _warnings(text, "e.osm")
    assert f"e.osm: elevator node lies in no indoor outline (dropped): 1: node 40 (line {line})" in msgs
    assert "n40" not in w.labels
    err = _strict(text, "e.osm")
    assert err.line == line
    msg = str(err)
    assert msg.startswith(f"e.osm:{line}: elevator node 40 (")
    assert "lies in no indoor outline" in msg and "(without --strict it is dropped)" in msg
    assert "(line" not in msg                                 # one file:line, not "(line N)" again
    # OSM JSON: the element, no line
    err = _strict(overpass_json(_building() + [_node(40, 30, 30, **tags)]), "e.json")
    assert err.line is None and str(err).startswith("e.json: elevator node 40 (")


def test_an_elevator_node_outside_the_outlines_of_one_of_its_levels_is_an_error_under_strict():
    text = josm_xml(_building() + [_node(40, 9, 1.5, highway="elevator", level="0;1")])
    line = _line(text, "<node id='40'")
    w, msgs = _warnings(text, "e.osm")
    assert ("elevator node opens into no indoor outline on some of its levels (left off them): 1: "
            f"node 40 (line {line}), level 1") in msgs
    assert w.floors["n40"] == (0,)
    err = _strict(text, "e.osm")
    assert str(err) == (f"e.osm:{line}: elevator node 40 (highway=elevator, level=0;1) lies in no indoor "
                        f"outline on level 1 of its levels 0 and 1 (without --strict it is left off that level)")


# -- level values ----------------------------------------------------------------------------------

@pytest.mark.parametrize("value, levels, frac", [
    ("0", {0}, False), ("-1", {-1}, False), ("0;1", {0, 1}, False), ("-1;0;1;2", {-1, 0, 1, 2}, False),
    ("-1-2", {-1, 0, 1, 2}, False), ("0-3", {0, 1, 2, 3}, False), ("-3--1", {-3, -2, -1}, False),
    ("0.5", {0}, True), ("-0.5", {-1}, True), ("0;0.5;1", {0, 1}, True), (" 0 ; 1 ", {0, 1}, False)])
def test_the_documented_level_values_are_read(value, levels, frac):
    """Key:level: numbers, ``;`` lists, ``-`` ranges and decimal levels (mezzanines, rounded down:
    a world's floors are integers)."""
    assert parse_levels(value) == (levels, frac)


@pytest.mark.parametrize("value, expected", [
    ("0,1", "'0,1' uses ',', which a level value does not: a list is written 0;1 (a decimal level is "
            "written 0.1)"),
    ("-1,0,1", "'-1,0,1' uses ',', which a level value does not: a list is written -1;0;1"),
    ("G", "'G' is not a number: a level is a number (0, -1, 0.5), several are separated by ';' (0;1), "
          "a range is -1-2; a level's name (such as G or UG) belongs in level:ref"),
    ("EG;1", "'EG' is not a number"),
    ("\u0663", "'\u0663': a level is a number"),               # an Arabic-Indic digit: not an OSM level
])
def test_undocumented_level_spellings_say_what_was_expected(value, expected):
    with pytest.raises(ValueError) as ei:
        parse_levels(value)
    assert str(ei.value).startswith(expected)


@pytest.mark.parametrize("value", ["0,1", "G"])
def test_an_unreadable_level_is_a_warning_or_under_strict_an_error(value):
    text = josm_xml(_building() + _rect(50, 60, 6, 3, 6, 5, indoor="room", level=value))
    line = _line(text, "<way id='60'")
    why = str(pytest.raises(ValueError, parse_levels, value).value)
    w, msgs = _warnings(text, "l.osm")
    assert f"l.osm: unreadable level (ignored): 1: way 60 level='{value}': {why}" in msgs
    assert "l.osm: outline without a level (put on level 0): 1: w60 (way 60, line" in msgs
    assert w.floors["w60"] == (0,)
    err = _strict(text, "l.osm")
    assert str(err) == f"l.osm:{line}: way 60: level='{value}' is not a level value: {why}"
    # on a door node, and in OSM JSON (no line: the element names it)
    door = [_node(32, 9, 3, door="yes", level=value)]
    err = _strict(josm_xml(_building() + _rect(50, 60, 6, 3, 6, 5, indoor="room", level="0") + door), "d.osm")
    assert str(err).startswith(f"d.osm:{err.line}: node 32: level='{value}' is not a level value: ")
    err = _strict(overpass_json(_building() + _rect(50, 60, 6, 3, 6, 5, indoor="room", level=value)), "l.json")
    assert err.line is None and str(err) == f"l.json: way 60: level='{value}' is not a level value: {why}"
