"""Import OpenStreetMap indoor maps (IndoorOSM and Simple Indoor Tagging) as relnav worlds.

Input: OSM XML (``.osm``, also ``.osm.gz``/``.osm.bz2``; coordinates on the ``nd``
elements, as Overpass's ``out geom`` writes them, stand for missing nodes, and those on a
relation's ``member`` for a member way that is not in the file), read with the standard
library (DTDs and entity declarations are refused, as in the IndoorGML
reader), OSM JSON (the API's and Overpass's ``[out:json]``: an object with an
``elements`` list; recognised by its content, whatever the file is called; a way's
``geometry`` stands for missing nodes, as ``out geom`` on ``nd`` does in XML), or
``.osm.pbf`` through pyosmium (the optional extra ``relnav[osm]``).  Objects with
``action="delete"`` (JOSM) or ``visible="false"`` are skipped.  Overpass writes a
``remark`` when a query failed (``runtime error: Query timed out ...``): the data is then
incomplete, and the file is refused with the remark; other remarks are reported.

**Outlines** (each becomes a place named ``w<id>`` for a way, ``r<id>`` for a
multipolygon relation; a negative JOSM id ``-5`` gives ``wm5``):

* Simple Indoor Tagging: closed ways with ``indoor=room|corridor|area``;
* IndoorOSM: closed ways with ``buildingpart=room|corridor|hall|verticalpassage``;
* ``type=multipolygon`` relations carrying those tags, from their ``outer``
  (and ``inner``) member ways joined end to end into rings (an outer way that
  carries the tags too is not a second place; an inner way that does, a room
  in a hall, is).

``indoor=level``/``wall`` and ``buildingpart=shell`` outlines are not places.
An outline naming a node that is not in the file, a way that is not closed
and a multipolygon ring that does not close are errors (``file:line: what:
id``).

**Labels** come from the tags, in this order of priority:
``buildingpart:verticalpassage=*`` (stairway, elevator, escalator: always a
vertical passage), ``stairs=yes``, ``highway=elevator|steps``,
``room=*`` (``stairs``, ``toilets``, ``office``, ...), ``buildingpart=*``,
``indoor=*``; the texts are looked up as in the IndoorGML reader
(:class:`~relnav.buildings.indoorgml.LabelMatcher`, :data:`OSM_LABELS` over
:data:`~relnav.buildings.indoorgml.DEFAULT_LABELS`, ``labels=`` over both).
``indoor=area`` and ``buildingpart=hall`` are horizontal passages (map
``{"hall": "main"}`` for a hall that is the goal).  An outline matching
nothing is a room, with a warning.

**Levels** (``floor/2``): ``level=*`` (``0``, ``-1``, ``0;1``, ranges ``-1-2``
or ``1 to 3``; spellings the wiki does not document, ``0,1`` or ``G``, are ignored and
reported with what was expected), plus ``repeat_on=*``, plus IndoorOSM's
``buildingpart:verticalpassage:floorrange`` (``-1 to 2``, ``-1;2``: a range)
and membership in an IndoorOSM ``type=level`` relation with ``level=N`` (or
a building relation's ``level_N`` role).  A vertical passage is on every
level of its range.  Fractional levels (mezzanines) are rounded down with a
warning.  When no outline has a level, the world has no ``floor/2``; else an
outline without one is put on level 0, with a warning.

**Elevators mapped as points**: a ``highway=elevator`` node that lies in no
vertical-passage outline is a vertical passage ``n<id>`` on each of its levels
(``level=0;1;2``, ``repeat_on``, else the levels of the outlines around it),
joined on each level to the smallest outline it lies in, else to those whose
boundary passes within ``tolerance``; a level where it lies in no outline is
left off (reported), a node in no outline at all is dropped (reported).  Its
``rect/5`` is a cabin of :data:`CABIN` metres outside the nearest wall of that
outline whose cabin overlaps no other place.  A ``highway=elevator`` node in a
vertical-passage outline is that passage (it may still be one of its doors).

**Doors** are nodes tagged ``door=*`` (``door=no`` too: an opening without a
door leaf is a passage all the same), ``indoor=door`` or ``entrance=*`` (not
``no``).  A door is on the levels of its own
``level``/``repeat_on`` tags, else on those of the outlines it is a vertex of,
else on those of the outlines near it.
On each of its levels, the outlines of that level whose boundary passes
within ``tolerance`` metres of the door are its sides (a door node often lies
on the room's outline only; the corridor's wall passes by).  Two sides: a
door ``con/2`` between them.  One side: reported with the node id (an
entrance needs only one).  Three or more: reported; the two nearest are
joined when the third is farther, else the door is dropped.

``strict=True`` turns every repair and drop into an
:class:`~relnav.errors.InputError` (``file:line: message``, the line of the element; OSM
JSON has none, and the message names the element): these door reports, an element id
that appears twice with a different version, tags or geometry (else the copy of the
highest version, then of the most tags, is kept; an identical repeat, as Overpass writes
for a query with several ``out`` statements, is no defect), an elevator node outside every outline or
outside the outlines of one of its levels, an unreadable level value.

**Open spaces.**  Corridors, areas and halls that share at least
``open_wall`` metres of boundary, or where one's centroid lies inside the
other, on a common level, are joined without a door (no wall between them).
A vertical passage mapped once per level (a stair outline on each level,
overlapping the one on the level above) is one place on all those levels,
named after its lowest outline (``goal=``/``start=`` may name any of them).

**Goal.**  ``goal=`` names goal places (``w123``, ``way/123``, ``123``,
``r5``, ``relation/5``); without it the outlines that ``entrance=*`` nodes
touch become goal places (``entrance=emergency`` ones become emergency exits,
``eExit``, instead).  Goal places are labelled ``goal_label``.

**Geometry** (``pos/3``, ``rect/5``): latitude and longitude are turned into
metres by a local equirectangular projection around the outlines' mean
position, then (``align=True``) rotated so that the building's dominant wall
direction (the length-weighted mean edge angle modulo 90 degrees) is the x
axis, and shifted so that the smallest coordinates are 0.  ``pos/3`` is an
outline's area centroid, ``rect/5`` its bounding box; vertex coordinates closer
than ``tolerance`` (at least 5 cm, at most 0.5 m: a wall's thickness) are
snapped together, so that rooms on both sides of a wall have touching
rectangles and ``relnav drive`` can run on the import.

**Outlines that are not rectangles.**  A world has one ``rect/5`` per place, and
an L-shaped corridor's bounding box would cover the rooms in its notch.  So a
rectilinear outline (at least :data:`AXIS_SHARE` of its boundary along x or y
after the alignment) is tiled by rectangles
(:func:`~relnav.buildings.geometry.rect_partition`, largest first; pieces
thinner than :data:`MIN_PART` -- niches -- left out) and each tile is a place:
``w12`` (the largest), ``w12_2``, ``w12_3``, ... with the outline's label and
levels, joined to each other without doors where they touch (reported once
per outline).  Inner rings are cut out when another outline of a common level
lies in them (a room in a hall), not when nothing does (a pillar, a shaft);
so are outlines mapped inside another one without an inner ring (an
``indoor=area`` inside a corridor).  A
door joins the pieces of its two outlines that touch next to it; ``goal=``,
``start=`` and entrances name the outline (every piece is a goal; the start
is the first piece).  An outline with slanted or curved walls keeps its
bounding box.
"""
from __future__ import annotations

import bz2
import gzip
import json
import math
import re
import warnings
import xml.parsers.expat
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping

import networkx as nx

from ..errors import InputError
from ..world import LABELS, World
from .diagnostics import NO_GOAL_HINT, BuildingImportWarning, WarningCollector
from . import xmlsafe
from .geometry import (AXIS_SHARE, MIN_PART, SNAP_MAX, SNAP_MIN, axis_share, inside_ring,
                       joining_pieces, overlap, rect_distance, rect_partition, rects_connected,
                       snap_map, touch)
from .graphio import goal_ids, merge_places, stacked_groups, world_from_nx
from .indoorgml import LabelMatcher, label_mapping

__all__ = ["OSM_LABELS", "OsmData", "import_osm", "parse_osm", "parse_levels", "read_osm",
           "read_osm_data", "read_osm_json", "read_osm_xml", "world_from_osm"]

EARTH_RADIUS = 6371008.8          #: metres (IUGG mean radius)
MAX_LEVELS = 200                  #: a level range spanning more levels is rejected
CABIN = 2.0                       #: metres: the side of the cabin drawn for an elevator mapped as a node

#: Labels of OSM tag values, over :data:`relnav.buildings.indoorgml.DEFAULT_LABELS`.
OSM_LABELS: dict[str, str] = {
    "room": "ro", "corridor": "hPass", "area": "hPass", "hall": "hPass",
    "verticalpassage": "vPass", "stairway": "vPass", "stairs": "vPass", "steps": "vPass",
    "elevator": "vPass", "escalator": "vPass", "toilets": "ro", "toilet": "ro",
}

_PLACE_INDOOR = {"room", "corridor", "area"}
_PLACE_BUILDINGPART = {"room", "corridor", "hall", "verticalpassage"}
_OPEN = {("indoor", "corridor"), ("indoor", "area"), ("buildingpart", "corridor"), ("buildingpart", "hall")}
_KIND = {"node": "n", "way": "w", "relation": "r", "n": "n", "w": "w", "r": "r"}


# -- reading ----------------------------------------------------------------------------------

@dataclass
class OsmData:
    """The objects of an OSM file: ``nodes[id] = (lat, lon, tags, line)``,
    ``ways[id] = (node refs, tags, line)``, ``relations[id] = (members, tags, line)``
    with members ``(kind, ref, role)``, kind one of ``"n"``, ``"w"``, ``"r"``.
    ``line`` is None for PBF input."""

    nodes: dict[int, tuple[float, float, dict[str, str], int | None]] = field(default_factory=dict)
    ways: dict[int, tuple[list[int], dict[str, str], int | None]] = field(default_factory=dict)
    relations: dict[int, tuple[list[tuple[str, int, str]], dict[str, str], int | None]] = \
        field(default_factory=dict)
    source: str | None = None
    #: ``(kind, id, line, line of the first, the copy kept)`` of each element whose type and
    #: id an earlier element has and whose version, tags or geometry differ from it (an
    #: identical repeat, as Overpass writes for a query with several ``out`` statements, is
    #: no defect and dropped); the copy kept is the one of the highest version, then of the
    #: most tags, the first on a tie.  The lines are None in OSM JSON
    duplicates: list[tuple[str, int, int | None, int | None, str]] = field(default_factory=list)
    remarks: list[str] = field(default_factory=list)


def _latlon(lat, lon, *, text: bool = True) -> tuple[float, float] | None:
    """``(lat, lon)`` as floats when they are a point on the globe, else None.  ``text``: XML
    attribute strings (converted); else OSM JSON, where only numbers are coordinates."""
    if not text and not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (lat, lon)):
        return None
    try:
        lat, lon = float(lat), float(lon)
    except (TypeError, ValueError, OverflowError):
        return None
    if math.isfinite(lat) and math.isfinite(lon) and abs(lat) <= 90 and abs(lon) <= 180:
        return lat, lon
    return None


def _int(v, what, source, line) -> int:
    try:
        return int(str(v).strip())
    except (TypeError, ValueError):
        raise InputError(f"bad {what}: {v!r}", path=source, line=line) from None


def _version(v) -> int | None:
    try:
        return int(str(v).strip()) if v is not None and not isinstance(v, bool) else None
    except ValueError:
        return None


def _add_element(out: OsmData, versions: dict, kind: str, oid: int, entry: tuple, version,
                 copy: int) -> None:
    """Put ``entry`` (``(..., tags, line)``) in its table of ``out``.  A repeat of the id that is
    identical (version, tags, geometry) is dropped; one that differs is recorded in
    ``out.duplicates`` and the copy of the highest version, then of the most tags, is kept
    (the earlier on a tie).  ``copy`` numbers the element's copies (1 for the first)."""
    table = {"node": out.nodes, "way": out.ways, "relation": out.relations}[kind]
    old = table.get(oid)
    if old is None:
        table[oid] = entry
        versions[(kind, oid)] = (version, copy)
        return
    old_version, old_copy = versions[(kind, oid)]
    if old[:-1] == entry[:-1] and old_version == version:
        return

    def rank(v, e):
        return (-1 if v is None else v, len(e[-2]))
    new = rank(version, entry) > rank(old_version, old)
    v, line, n = (version, entry[-1], copy) if new else (old_version, old[-1], old_copy)
    kept = (f"line {line}" if line is not None else f"copy {n}") + \
        (f" (version {v}, " if v is not None else " (no version, ") + f"{len((entry if new else old)[-2])} tags)"
    out.duplicates.append((kind, oid, entry[-1], old[-1], kept))
    if new:
        table[oid] = entry
        versions[(kind, oid)] = (version, copy)


def read_osm_xml(data: bytes | str, source: str | None = None) -> OsmData:
    """Parse OSM XML (API 0.6 / JOSM / Overpass) with expat; DTDs and entities are refused."""
    raw = data.encode("utf-8") if isinstance(data, str) else data
    out = OsmData(source=source)
    p = xml.parsers.expat.ParserCreate()
    state: dict = {"cur": None, "root": None, "remark": None}
    inline: dict[int, tuple[str, str, int]] = {}
    member_geoms: dict[int, tuple[list, str]] = {}
    versions: dict = {}
    copies: dict[tuple[str, int], int] = {}

    def start(name, a):
        line = p.CurrentLineNumber
        if name == "remark" and state["cur"] is None and state["root"] is not None:
            state["remark"] = ([], line)
            return
        if state["root"] is None:
            state["root"] = name
            if name != "osm":
                raise InputError(f"not an OSM XML file: root element <{name}>", path=source, line=line)
            return
        cur = state["cur"]
        if name in ("node", "way", "relation"):
            oid = _int(a.get("id"), f"{name} id", source, line)
            skip = a.get("action") == "delete" or a.get("visible") == "false"
            obj = {"kind": name, "id": oid, "tags": {}, "refs": [], "members": [], "line": line, "skip": skip,
                   "version": _version(a.get("version"))}
            if name == "node" and not skip:
                pt = _latlon(a.get("lat"), a.get("lon"))
                if pt is None:
                    raise InputError(f"bad coordinates: node {oid} ({a.get('lat')}, {a.get('lon')})",
                                     path=source, line=line)
                obj["lat"], obj["lon"] = pt
            state["cur"] = obj
        elif cur is None:
            return                          # <bounds>, <note>, <meta>, ...
        elif name == "tag":
            k = a.get("k")
            if k is not None:
                cur["tags"].setdefault(k, a.get("v", ""))
        elif name == "nd" and cur["kind"] == "way":
            ref = _int(a.get("ref"), "node reference", source, line)
            cur["refs"].append(ref)
            if "lat" in a and "lon" in a:            # Overpass "out geom": coordinates on the nd
                inline[ref] = (a["lat"], a["lon"], line)
        elif name == "nd" and cur["kind"] == "relation" and cur.get("geom") is not None:
            if "lat" in a and "lon" in a:            # "out geom": a member way's coordinates
                cur["geom"][1].append((a["lat"], a["lon"], line))
        elif name == "member" and cur["kind"] == "relation":
            kind = _KIND.get(a.get("type", ""))
            if kind is None:
                raise InputError(f"bad member type: {a.get('type')!r} (relation {cur['id']})",
                                 path=source, line=line)
            ref = _int(a.get("ref"), "member reference", source, line)
            cur["members"].append((kind, ref, a.get("role", "")))
            cur["geom"] = (ref, []) if kind == "w" else None

    def text(data):
        if state["remark"] is not None:
            state["remark"][0].append(data)

    def end(name):
        cur = state["cur"]
        if name == "member" and cur is not None and cur.get("geom") is not None:
            ref, pts = cur.pop("geom")
            if pts and not cur["skip"]:
                member_geoms.setdefault(ref, (pts, f"relation {cur['id']}"))
            return
        if name == "remark" and state["remark"] is not None:
            parts, line = state["remark"]
            state["remark"] = None
            _remark("".join(parts), out, line)
            return
        if cur is None or name != cur["kind"]:
            return
        state["cur"] = None
        if cur["skip"]:
            return
        oid, line = cur["id"], cur["line"]
        if name == "node":
            entry = (cur["lat"], cur["lon"], cur["tags"], line)
        elif name == "way":
            entry = (cur["refs"], cur["tags"], line)
        else:
            entry = (cur["members"], cur["tags"], line)
        n = copies[(name, oid)] = copies.get((name, oid), 0) + 1
        _add_element(out, versions, name, oid, entry, cur["version"], n)

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.CharacterDataHandler = text
    xmlsafe.parse(p, raw, source=source, what="OSM")
    if state["root"] is None:
        raise InputError("not an OSM XML file: empty", path=source)
    for ref, (la, lo, line) in inline.items():
        if ref not in out.nodes:
            pt = _latlon(la, lo)
            if pt is None:
                raise InputError(f"bad coordinates: node {ref} ({la}, {lo})", path=source, line=line)
            out.nodes[ref] = (*pt, {}, line)
    _member_ways(out, member_geoms)
    return out


def _member_ways(out: OsmData, geoms: Mapping[int, tuple[list, str]]) -> None:
    """The member ways that Overpass's ``out geom`` gives only as coordinates inside their
    relation (the way itself not in the file): each becomes a way through nodes of those
    coordinates, the same coordinates one node, so that rings join end to end."""
    ids: dict[tuple[float, float], int] = {}
    next_id = min([0, *out.nodes]) - 1_000_000_000
    for ref, (pts, what) in geoms.items():
        if ref in out.ways:
            continue
        refs = []
        for la, lo, line in pts:
            pt = _latlon(la, lo)
            if pt is None:
                raise InputError(f"bad coordinates in member way {ref} of {what}", path=out.source,
                                 line=line)
            lat, lon = pt
            if (lat, lon) not in ids:
                ids[(lat, lon)] = next_id
                out.nodes[next_id] = (lat, lon, {}, line)
                next_id -= 1
            refs.append(ids[(lat, lon)])
        out.ways[ref] = (refs, {}, pts[0][2])


def _remark(msg: str, out: OsmData, line: int | None) -> None:
    """An Overpass ``remark``: a runtime error means the answer is incomplete (refused)."""
    msg = " ".join(str(msg).split())
    if msg.lower().startswith("runtime error"):
        raise InputError(f"Overpass stopped with an error, so the data is incomplete (run the query "
                         f"again, e.g. with a larger [timeout:...] or [maxsize:...]): {msg}",
                         path=out.source, line=line)
    if msg:
        out.remarks.append(msg if line is None else f"{msg} (line {line})")


def _is_json(raw: bytes) -> bool:
    head = raw[:64].lstrip(b"\xef\xbb\xbf \t\r\n")
    return head[:1] in (b"{", b"[")


def read_osm_json(data: bytes | str, source: str | None = None) -> OsmData:
    """Parse OSM JSON (the OSM API's ``.json`` and Overpass's ``[out:json]``).

    The documented shape: ``{"version": 0.6, "elements": [...]}`` with elements
    ``{"type": "node", "id", "lat", "lon", "tags"}``, ``{"type": "way", "id", "nodes",
    "tags"}`` (Overpass ``out geom`` adds ``geometry``, a ``{"lat", "lon"}`` per node) and
    ``{"type": "relation", "id", "members": [{"type", "ref", "role"}], "tags"}``.  JSON has
    no lines to name, so errors name the element (``way 12``).  Other keys (``osm3s``,
    ``bounds``, ``center``, metadata) are ignored; a ``remark`` is handled as in XML.
    """
    try:
        doc = json.loads(data.decode("utf-8-sig") if isinstance(data, bytes) else data)
    except UnicodeDecodeError as exc:
        raise InputError(f"not UTF-8 text: byte {exc.start}", path=source) from None
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON: {exc.msg} (column {exc.colno})", path=source,
                         line=exc.lineno) from None
    except RecursionError:
        raise InputError("not an OSM JSON file: nested too deeply", path=source) from None
    out = OsmData(source=source)
    if not isinstance(doc, dict) or not isinstance(doc.get("elements"), list):
        what = ("GeoJSON (convert the OSM data itself: OSM XML, OSM JSON or .osm.pbf)"
                if isinstance(doc, dict) and doc.get("type") in ("FeatureCollection", "Feature")
                else "no \"elements\" list")
        raise InputError(f"not an OSM JSON file: {what}", path=source)
    if "remark" in doc:
        _remark(doc["remark"], out, None)

    def tags_of(e, what):
        t = e.get("tags", {})
        if not isinstance(t, dict):
            raise InputError(f"bad tags: {what}", path=source)
        return {str(k): v if isinstance(v, str) else json.dumps(v) for k, v in t.items()}

    inline: dict[int, tuple[object, object, str]] = {}
    member_geoms: dict[int, tuple[list, str]] = {}
    versions: dict = {}
    copies: dict[tuple[str, int], int] = {}
    for e in doc["elements"]:
        if not isinstance(e, dict):
            raise InputError(f"bad element: {json.dumps(e)[:60]}", path=source)
        kind = e.get("type")
        if kind not in ("node", "way", "relation"):
            continue                                   # "area", "count", ... of Overpass queries
        oid = _int(e.get("id"), f"{kind} id", source, None)
        what = f"{kind} {oid}"
        if e.get("visible") is False or e.get("action") == "delete":
            continue
        tags = tags_of(e, what)
        version = e.get("version") if isinstance(e.get("version"), int) else None
        n = copies[(kind, oid)] = copies.get((kind, oid), 0) + 1
        if kind == "node":
            pt = _latlon(e.get("lat"), e.get("lon"), text=False)
            if pt is None:
                raise InputError(f"bad coordinates: node {oid} ({e.get('lat')!r}, {e.get('lon')!r})",
                                 path=source)
            _add_element(out, versions, kind, oid, (*pt, tags, None), version, n)
        elif kind == "way":
            nodes = e.get("nodes", [])
            if not isinstance(nodes, list):
                raise InputError(f"bad node list: {what}", path=source)
            refs = [_int(r, f"node reference in {what}", source, None) for r in nodes]
            geom = e.get("geometry")
            if isinstance(geom, list) and len(geom) == len(refs):
                for r, g in zip(refs, geom):
                    if isinstance(g, dict):              # Overpass writes null for a node outside the bbox
                        inline.setdefault(r, (g.get("lat"), g.get("lon"), what))
            _add_element(out, versions, kind, oid, (refs, tags, None), version, n)
        else:
            members = []
            for m in e.get("members", []) if isinstance(e.get("members"), list) else []:
                mk = _KIND.get(m.get("type", "") if isinstance(m, dict) else "")
                if mk is None:
                    raise InputError(f"bad member type: {m!r} ({what})", path=source)
                mref = _int(m.get("ref"), f"member reference in {what}", source, None)
                members.append((mk, mref, str(m.get("role", ""))))
                geom = m.get("geometry")
                if mk == "w" and isinstance(geom, list):      # out geom: the member way's coordinates
                    pts = [(g.get("lat"), g.get("lon"), None) for g in geom if isinstance(g, dict)]
                    if pts:
                        member_geoms.setdefault(mref, (pts, what))
            _add_element(out, versions, kind, oid, (members, tags, None), version, n)
    for ref, (la, lo, what) in inline.items():
        if ref not in out.nodes:
            pt = _latlon(la, lo, text=False)
            if pt is None:
                raise InputError(f"bad coordinates: node {ref} (geometry of {what})", path=source)
            out.nodes[ref] = (*pt, {}, None)
    _member_ways(out, member_geoms)
    return out


def read_osm_data(data: bytes | str, source: str | None = None) -> OsmData:
    """OSM XML or OSM JSON text or bytes, told apart by the content."""
    raw = data.encode("utf-8") if isinstance(data, str) else data
    return read_osm_json(raw, source) if _is_json(raw) else read_osm_xml(raw, source)


def read_osm_pbf(path: str | Path) -> OsmData:
    """Read an ``.osm.pbf`` file through pyosmium (``pip install 'relnav[osm]'``)."""
    try:
        import osmium
    except ImportError:
        raise InputError("reading .osm.pbf files needs pyosmium, the optional extra 'osm': "
                         "pip install 'relnav[osm]' (plain .osm XML needs nothing extra)",
                         path=str(path)) from None
    out = OsmData(source=str(path))

    class _Handler(osmium.SimpleHandler):
        def node(self, n):
            if n.location.valid():
                out.nodes[n.id] = (n.location.lat, n.location.lon, {t.k: t.v for t in n.tags}, None)

        def way(self, w):
            out.ways[w.id] = ([nd.ref for nd in w.nodes], {t.k: t.v for t in w.tags}, None)

        def relation(self, r):
            out.relations[r.id] = ([(_KIND.get(m.type, m.type), m.ref, m.role) for m in r.members],
                                   {t.k: t.v for t in r.tags}, None)

    try:
        _Handler().apply_file(str(path), locations=False)
    except (RuntimeError, ValueError, OSError) as exc:
        raise InputError(f"not a readable OSM PBF file: {exc}", path=str(path)) from None
    return out


def read_osm(path: str | Path) -> OsmData:
    """Read an OSM file: ``.pbf`` (by its extension) via pyosmium, else XML or JSON by the
    content (``.gz``/``.bz2`` decompressed first)."""
    p = Path(path)
    name = p.name.lower()
    if name.endswith(".pbf"):
        if not p.exists():
            raise InputError("OSM file does not exist", path=str(p))
        return read_osm_pbf(p)
    try:
        if name.endswith(".gz"):
            data = gzip.decompress(p.read_bytes())
        elif name.endswith(".bz2"):
            data = bz2.decompress(p.read_bytes())
        else:
            data = p.read_bytes()
    except (OSError, EOFError, ValueError) as exc:      # missing, unreadable, truncated or bad archives
        raise InputError(f"cannot read OSM file: {getattr(exc, 'strerror', None) or exc}", path=str(p)) from None
    return read_osm_data(data, source=str(p))


# -- levels ------------------------------------------------------------------------------------

_NUM = r"-?[0-9]+(?:\.[0-9]+)?"
_RANGE = re.compile(rf"^\s*({_NUM})\s*(?:-|to|\.\.)\s*({_NUM})\s*$")
_SINGLE = re.compile(rf"^\s*({_NUM})\s*$")


#: What a level value may be (the OSM wiki's ``level=*``), for the messages.
_LEVEL_FORMS = "a level is a number (0, -1, 0.5), several are separated by ';' (0;1), a range is -1-2"


def _level_hint(part: str) -> str:
    """Why ``part`` of a level value is unreadable, and what was expected."""
    p = part.strip()
    items = [x.strip() for x in p.split(",")]
    if len(items) > 1 and all(_SINGLE.match(x) or _RANGE.match(x) for x in items):
        decimal = (f" (a decimal level is written {items[0]}.{items[1]})"
                   if len(items) == 2 and all(re.fullmatch("-?[0-9]+", x) for x in items[:1])
                   and re.fullmatch("[0-9]+", items[1]) else "")
        return f"{p!r} uses ',', which a level value does not: a list is written {';'.join(items)}{decimal}"
    if re.search(r"[^\W\d_]", p) and not _is_float(p):
        return (f"{p!r} is not a number: {_LEVEL_FORMS}; a level's name (such as G or UG) "
                f"belongs in level:ref")
    return f"{p!r}: {_LEVEL_FORMS}"


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def parse_levels(value: str, *, as_range: bool = False) -> tuple[set[int], bool]:
    """The levels of a ``level``/``repeat_on`` value and whether one was fractional.

    The OSM wiki's forms: ``"0"``, ``"-1"``, ``"0.5"`` (a mezzanine: rounded down, and
    reported), lists ``"0;1"``, ranges ``"-1-2"`` (-1 to 2), ``"-2--1"``; also IndoorOSM's
    ``"1 to 3"``; with ``as_range`` (``floorrange``) ``"-1;2"`` is a range too.  Raises
    ``ValueError`` saying what was expected (``"0,1"``: the list is written ``0;1``; ``"G"``:
    a level is a number, its name belongs in ``level:ref``).
    """
    parts = [x for x in str(value).split(";") if x.strip()]
    if not parts:
        raise ValueError(f"empty: {_LEVEL_FORMS}")
    if as_range and len(parts) == 2 and all(_SINGLE.match(x) for x in parts):
        parts = [f"{parts[0].strip()} to {parts[1].strip()}"]
    out: set[int] = set()
    frac = False
    for part in parts:
        m = _SINGLE.match(part)
        if m:
            v = float(m.group(1))
            if not math.isfinite(v):
                raise ValueError(f"{part.strip()[:20]}... is too large for a level")
            frac |= v != int(v)
            out.add(math.floor(v))
            continue
        m = _RANGE.match(part)
        if not m:
            raise ValueError(_level_hint(part))
        a, b = float(m.group(1)), float(m.group(2))
        if not (math.isfinite(a) and math.isfinite(b)):
            raise ValueError(f"{part.strip()[:20]}... is too large for a level")
        lo, hi = min(a, b), max(a, b)
        frac |= lo != int(lo) or hi != int(hi)
        lo_i, hi_i = math.floor(lo), math.floor(hi)
        if hi_i - lo_i > MAX_LEVELS:
            raise ValueError(f"{part} spans more than {MAX_LEVELS} levels")
        out.update(range(lo_i, hi_i + 1))
    if len(out) > MAX_LEVELS:
        raise ValueError(f"more than {MAX_LEVELS} levels")
    return out, frac


# -- geometry ----------------------------------------------------------------------------------

def _seg_dist(p, a, b) -> float:
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L2))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def _ring_dist(p, ring) -> float:
    return min((_seg_dist(p, ring[i], ring[i + 1]) for i in range(len(ring) - 1)), default=math.inf)


def _area_centroid(rings_signed) -> tuple[float, tuple[float, float] | None]:
    A = cx = cy = 0.0
    for ring, sign in rings_signed:
        a = x = y = 0.0
        for (x0, y0), (x1, y1) in zip(ring, ring[1:]):
            cr = x0 * y1 - x1 * y0
            a += cr
            x += (x0 + x1) * cr
            y += (y0 + y1) * cr
        # orient every outer ring positively, every inner one negatively
        s = sign if a >= 0 else -sign
        A += s * a / 2
        cx += s * x / 6
        cy += s * y / 6
    if abs(A) < 1e-9:
        return 0.0, None
    return A, (cx / A, cy / A)


def _shared_length(ra, rb, tol) -> float:
    """Length of ``ra``'s boundary that runs along ``rb``'s boundary within ``tol``."""
    total = 0.0
    for p, q in zip(ra, ra[1:]):
        dx, dy = q[0] - p[0], q[1] - p[1]
        L = math.hypot(dx, dy)
        if L == 0:
            continue
        ux, uy = dx / L, dy / L
        for r, s in zip(rb, rb[1:]):
            # both ends of rb's segment near the line through p, q
            dr = abs((r[0] - p[0]) * uy - (r[1] - p[1]) * ux)
            ds = abs((s[0] - p[0]) * uy - (s[1] - p[1]) * ux)
            if dr > tol or ds > tol:
                continue
            tr = (r[0] - p[0]) * ux + (r[1] - p[1]) * uy
            ts = (s[0] - p[0]) * ux + (s[1] - p[1]) * uy
            lo, hi = max(0.0, min(tr, ts)), min(L, max(tr, ts))
            if hi > lo:
                total += hi - lo
    return total


class _Grid:
    """A uniform grid over bounding boxes (cell size ``size`` metres); boxes spanning more
    than :attr:`MAX_CELLS` cells are kept in one list that every query sees."""

    MAX_CELLS = 10_000

    def __init__(self, size: float):
        self.size = size
        self.cells: dict[tuple[int, int], list[int]] = defaultdict(list)
        self.big: list[int] = []

    def _range(self, box):
        s = self.size
        return (range(math.floor(box[0] / s), math.floor(box[2] / s) + 1),
                range(math.floor(box[1] / s), math.floor(box[3] / s) + 1))

    def add(self, i: int, box) -> None:
        xs, ys = self._range(box)
        if len(xs) * len(ys) > self.MAX_CELLS:
            self.big.append(i)
            return
        for gx in xs:
            for gy in ys:
                self.cells[(gx, gy)].append(i)

    def near(self, box) -> set[int]:
        xs, ys = self._range(box)
        out = set(self.big)
        if len(xs) * len(ys) > self.MAX_CELLS:
            for v in self.cells.values():
                out.update(v)
            return out
        for gx in xs:
            for gy in ys:
                out.update(self.cells.get((gx, gy), ()))
        return out


# -- outlines ----------------------------------------------------------------------------------

@dataclass
class _Outline:
    place: str
    kind: str                    # "way" | "relation"
    oid: int
    tags: dict[str, str]
    line: int | None
    rings: list[list[int]]       # node refs, closed
    inner: list[list[int]]
    levels: set[int] | None = None
    xy: list[list[tuple[float, float]]] = field(default_factory=list)       # all rings, metres
    outer_xy: list[list[tuple[float, float]]] = field(default_factory=list)
    box: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    label: str = "ro"
    open: bool = False
    parts: list[tuple[float, float, float, float]] = field(default_factory=list)   # rect/5 of each piece
    names: list[str] = field(default_factory=list)      # the place of each piece (the first: ``place``)

    @property
    def what(self) -> str:
        return f"{self.kind} {self.oid}"


def _place_name(prefix: str, oid: int) -> str:
    return f"{prefix}{oid}" if oid >= 0 else f"{prefix}m{-oid}"


def _is_place(tags: Mapping[str, str]) -> bool:
    return tags.get("indoor") in _PLACE_INDOOR or tags.get("buildingpart") in _PLACE_BUILDINGPART


def _at(osm: OsmData, line: int | None) -> dict:
    return {"path": osm.source, "line": line}


def _where(name: str, line: int | None, what: str | None = None) -> str:
    """``w1 (way 1, line 5)``; without the line where the input has none (OSM JSON)."""
    inside = [x for x in (what, None if line is None else f"line {line}") if x]
    return f"{name} ({', '.join(inside)})" if inside else name


def _check_nodes(osm: OsmData, refs: list[int], what: str, line) -> None:
    for r in refs:
        if r not in osm.nodes:
            raise InputError(f"missing node: {r} (in {what})", **_at(osm, line))


def _join_rings(osm: OsmData, rid: int, ways: list[int], line) -> list[list[int]]:
    segs = [list(osm.ways[w][0]) for w in ways]
    rings: list[list[int]] = []
    unused = [s for s in segs if len(s) >= 2]
    while unused:
        ring = unused.pop(0)
        guard = 0
        while ring[0] != ring[-1]:
            guard += 1
            for i, s in enumerate(unused):
                if s[0] == ring[-1]:
                    ring = ring + s[1:]
                elif s[-1] == ring[-1]:
                    ring = ring + s[::-1][1:]
                else:
                    continue
                unused.pop(i)
                break
            else:
                raise InputError(f"unclosed multipolygon ring: relation {rid} (ends at nodes {ring[0]} "
                                 f"and {ring[-1]})", **_at(osm, line))
            if guard > len(segs) + 1:
                raise InputError(f"unclosed multipolygon ring: relation {rid}", **_at(osm, line))
        if len(ring) < 4:
            raise InputError(f"degenerate multipolygon ring: relation {rid} ({len(ring) - 1} nodes)",
                             **_at(osm, line))
        rings.append(ring)
    return rings


def _outlines(osm: OsmData) -> list[_Outline]:
    out: list[_Outline] = []
    outer_of_mp: set[int] = set()      # ways an outline relation stands for
    for rid, (members, tags, line) in sorted(osm.relations.items()):
        if tags.get("type") != "multipolygon" or not _is_place(tags):
            continue
        outer, inner = [], []
        for kind, ref, role in members:
            if kind != "w":
                continue
            if ref not in osm.ways:
                raise InputError(f"missing way: {ref} (member of relation {rid})", **_at(osm, line))
            _check_nodes(osm, osm.ways[ref][0], f"way {ref}, member of relation {rid}", osm.ways[ref][2] or line)
            (inner if role == "inner" else outer).append(ref)
            if role != "inner":
                outer_of_mp.add(ref)
        if not outer:
            raise InputError(f"multipolygon without outer ways: relation {rid}", **_at(osm, line))
        out.append(_Outline(_place_name("r", rid), "relation", rid, tags, line,
                            _join_rings(osm, rid, outer, line),
                            _join_rings(osm, rid, inner, line) if inner else []))
    for wid, (refs, tags, line) in sorted(osm.ways.items()):
        if not _is_place(tags) or wid in outer_of_mp:   # old style: the relation's tags on its outer way
            continue
        _check_nodes(osm, refs, f"way {wid}", line)
        if len(refs) < 4 or refs[0] != refs[-1]:
            raise InputError(f"unclosed way: {wid} (an indoor outline must end at its first node; "
                             f"{len(refs)} nodes, {refs[0] if refs else '-'} ... {refs[-1] if refs else '-'})",
                             **_at(osm, line))
        out.append(_Outline(_place_name("w", wid), "way", wid, tags, line, [list(refs)], []))
    return out


# -- the import --------------------------------------------------------------------------------

def import_osm(path: str | Path, labels: Mapping[str, str] | None = None, *,
               goal: str | Iterable[str] | None = None, goal_label: str = "main",
               tolerance: float = 0.5, open_wall: float = 1.0, align: bool = True,
               strict: bool = False, name: str | None = None, start: str | None = None) -> World:
    """Read an OpenStreetMap indoor map (``.osm``, ``.osm.gz``, ``.osm.bz2``, ``.osm.pbf``)
    as a :class:`~relnav.world.World` (see the module docstring)."""
    p = Path(path)
    osm = read_osm(p)
    stem = p.name.split(".")[0] or "osm"
    return world_from_osm(osm, labels, goal=goal, goal_label=goal_label, tolerance=tolerance,
                          open_wall=open_wall, align=align, strict=strict, name=name,
                          default_name=stem, start=start, stacklevel=4)


def parse_osm(data: bytes | str, labels: Mapping[str, str] | None = None, *, source: str | None = None,
              goal=None, goal_label: str = "main", tolerance: float = 0.5, open_wall: float = 1.0,
              align: bool = True, strict: bool = False, name: str | None = None,
              start: str | None = None) -> World:
    """:func:`import_osm` of OSM XML or OSM JSON text or bytes."""
    osm = read_osm_data(data, source)
    return world_from_osm(osm, labels, goal=goal, goal_label=goal_label, tolerance=tolerance,
                          open_wall=open_wall, align=align, strict=strict, name=name, start=start,
                          stacklevel=4)


def world_from_osm(osm: OsmData, labels: Mapping[str, str] | None = None, *, goal=None,
                   goal_label: str = "main", tolerance: float = 0.5, open_wall: float = 1.0,
                   align: bool = True, strict: bool = False, name: str | None = None,
                   default_name: str = "osm", start: str | None = None, stacklevel: int = 3) -> World:
    """The pure core: parsed OSM objects in, a World out (see the module docstring)."""
    if goal_label not in LABELS:
        raise InputError(f"goal_label must be one of {', '.join(LABELS)}, got {goal_label!r}")
    if not (isinstance(tolerance, (int, float)) and math.isfinite(tolerance) and tolerance >= 0):
        raise InputError(f"tolerance must be a finite number >= 0, got {tolerance!r}")
    if not (isinstance(open_wall, (int, float)) and math.isfinite(open_wall) and open_wall > 0):
        raise InputError(f"open_wall must be a finite number > 0, got {open_wall!r}")
    src = osm.source
    warn = WarningCollector(src, strict=strict)
    for kind, oid, line, first, kept in osm.duplicates:
        where = "in the elements list" if line is None else f"(the first at line {first})"
        warn.defect("duplicated id, the copies differ (the highest version, then the most tags, kept)",
                    f"{_where(f'{kind} {oid}', line)}: kept {kept}", line,
                    error=f"{kind} {oid} appears twice {where} with a different version, tags or "
                          f"geometry: an OSM id names one {kind} (without --strict the copy of the "
                          f"highest version, then of the most tags, is kept)")
    for r in osm.remarks:
        warn.add("Overpass remark", r)
    matcher = LabelMatcher(label_mapping({**OSM_LABELS, **(labels or {})}))
    outlines = [o for o in _outlines(osm) if _label(o, matcher, warn)]
    if not outlines:
        raise InputError("no indoor outline (indoor=room|corridor|area or buildingpart=room|corridor|"
                         "hall|verticalpassage on a closed way or multipolygon)", path=src)
    _levels(osm, outlines, warn)
    proj = _project(osm, outlines, align)
    _parts(outlines, min(max(SNAP_MIN, tolerance), SNAP_MAX), warn)
    elevators, absorbed = _elevator_nodes(osm, outlines, proj, tolerance, matcher, warn)
    doors = _doors(osm, outlines, proj, tolerance, warn, skip=set(elevators) - absorbed)
    g = nx.Graph()
    for o in outlines:
        g.add_nodes_from(o.names)
        for i, a in enumerate(o.parts):                  # the pieces of a non-rectangular outline
            for j in range(i + 1, len(o.parts)):
                if touch(a, o.parts[j]):
                    g.add_edge(o.names[i], o.names[j])
    for i, j, pt in doors["edges"]:
        g.add_edge(*_part_pair(outlines[i], outlines[j], pt))
    for a, b in _open_links(outlines, tolerance, open_wall):
        g.add_edge(*_part_pair(a, b, None))
    by_place = {o.place: o for o in outlines}
    labels_of = {o.place: o.label for o in outlines}
    if goal_ids(goal):
        for gid in goal_ids(goal):
            labels_of[_resolve_id(gid, by_place, src)] = goal_label
    else:
        for p in sorted(doors["emergency"]):
            if labels_of[p] != goal_label:
                labels_of[p] = "eExit"
        for p in sorted(doors["entrances"]):
            labels_of[p] = goal_label
    if start is not None:
        start = _resolve_id(start, by_place, src)
    has_levels = any(o.levels is not None for o in outlines)
    owner = {}
    for o in outlines:
        c = _centroid(o)
        for k, (n, r) in enumerate(zip(o.names, o.parts or [None])):
            owner[n] = o
            attrs = {"label": labels_of[o.place]}
            if has_levels:
                attrs["floor"] = sorted(o.levels or {0})
            if r is not None:
                attrs["rect"] = r
            if len(o.parts) <= 1:
                attrs["x"], attrs["y"] = round(c[0], 3), round(c[1], 3)
            g.nodes[n].update(attrs)
    _place_elevators(elevators, outlines, g, has_levels, warn)
    lowest = {o.place: (min(o.levels or {0}), o.place) for o in outlines}
    groups = stacked_groups(((a.place, b.place) for a, b in _stacked_passages(outlines)), key=lowest.get)
    for group in groups:
        if any(g.nodes[p]["label"] == goal_label for p in group):
            g.nodes[group[0]]["label"] = goal_label
    alias = merge_places(g, groups)
    if start in alias:
        start = alias[start]
    g.graph.update(name=name or _building_name(osm) or default_name, goal_label=goal_label)
    if start is not None:
        g.graph["start"] = start
    for p in sorted(g.nodes):
        if g.degree(p) == 0:
            o = owner[p]
            warn.add("outline without any door", _where(p, o.line, o.what))
    goals = [p for p in g.nodes if g.nodes[p]["label"] == goal_label]
    if not goals:
        warn.add(f"no place labelled {goal_label} (the goal; no entrance=* node touches an outline)",
                 NO_GOAL_HINT)
    else:
        reach = set()
        for comp in nx.connected_components(g):
            if comp & set(goals):
                reach |= comp
        bad = sorted(p for p in g.nodes if p not in reach)
        if bad:
            warn.add(f"places that cannot reach a {goal_label} place", ", ".join(bad))
    warn.emit(stacklevel=stacklevel)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)   # its goal warning repeats the one above
        return world_from_nx(g, source=src)


def _resolve_id(gid: str, by_place: Mapping[str, _Outline], source) -> str:
    s = gid.strip()
    cands = [s]
    m = re.fullmatch(r"(way|relation|w|r)/?(-?\d+)", s)
    if m:
        prefix = m.group(1)[0]
        cands = [_place_name(prefix, int(m.group(2)))]
    elif re.fullmatch(r"-?\d+", s):
        cands = [_place_name("w", int(s)), _place_name("r", int(s))]
    for c in cands:
        if c in by_place:
            return c
    known = ", ".join(sorted(by_place)[:8]) + (" ..." if len(by_place) > 8 else "")
    raise InputError(f"{gid!r} names no indoor outline of the file (outlines: {known})", path=source)


def _building_name(osm: OsmData) -> str | None:
    for table in (osm.relations, osm.ways):
        for _oid, (_m, tags, _line) in sorted(table.items()):
            if (tags.get("building") or tags.get("type") == "building") and tags.get("name"):
                return tags["name"]
    return None


def _label(o: _Outline, matcher: LabelMatcher, warn) -> bool:
    """Set ``o.label`` and ``o.open``; False when the mapping drops the outline."""
    t = o.tags
    texts: list[str] = []
    vp = t.get("buildingpart:verticalpassage")
    if vp:
        texts += [vp, "vertical passage"]
    if t.get("stairs") == "yes":
        texts.append("stairs")
    if t.get("highway") in ("elevator", "steps"):
        texts.append(t["highway"])
    if t.get("elevator") == "yes":
        texts.append("elevator")
    for k in ("room", "buildingpart", "indoor"):
        if t.get(k):
            texts.append(t[k])
    lab = matcher.match(texts)
    if lab in ("ignore", "door"):
        return False
    if vp and lab != "vPass":
        lab = "vPass"
    if lab is None:
        warn.add("no label for outline (using ro)", f"{_where(o.place, o.line, o.what)} {texts!r}")
        lab = "ro"
    o.label = lab
    o.open = any((k, t.get(k)) in _OPEN for k in ("indoor", "buildingpart")) and lab != "vPass"
    return True


def _tag_levels(tags, what, warn, line: int | None = None) -> set[int] | None:
    """The levels of an element's ``level``, ``repeat_on`` and ``floorrange`` tags (None
    when it has none); an unreadable value is ignored and reported (``strict``: an error
    at ``line``, the element's)."""
    out: set[int] | None = None
    for key, as_range in (("level", False), ("repeat_on", False),
                          ("buildingpart:verticalpassage:floorrange", True)):
        v = tags.get(key)
        if v is None:
            continue
        try:
            lv, frac = parse_levels(v, as_range=as_range)
        except ValueError as exc:
            warn.defect("unreadable level (ignored)", f"{what} {key}={v!r}: {exc}", line,
                        error=f"{what}: {key}={v!r} is not a level value: {exc}")
            continue
        if frac:
            warn.add("fractional level (rounded down)", f"{what} {key}={v!r}")
        out = (out or set()) | lv
    return out


def _levels(osm: OsmData, outlines: list[_Outline], warn) -> None:
    # IndoorOSM: type=level relations (level=N), or building relations with level_N roles
    inherited: dict[tuple[str, int], set[int]] = defaultdict(set)
    role_level: dict[int, int] = {}
    for rid, (members, tags, _line) in osm.relations.items():
        if tags.get("type") == "building":
            for kind, ref, role in members:
                m = re.fullmatch(r"level_?(-?\d+)", role or "")
                if kind == "r" and m:
                    role_level[ref] = int(m.group(1))
    for rid, (members, tags, line) in osm.relations.items():
        if tags.get("type") != "level":
            continue
        lv = _tag_levels(tags, f"relation {rid}", warn, line)
        if lv is None and rid in role_level:
            lv = {role_level[rid]}
        if not lv:
            continue
        for kind, ref, _role in members:
            if kind in ("w", "r"):
                inherited[(kind, ref)] |= lv
    missing = []
    for o in outlines:
        lv = _tag_levels(o.tags, o.what, warn, o.line)
        if lv is None:
            lv = inherited.get((o.kind[0], o.oid)) or None
        o.levels = lv
        if lv is None:
            missing.append(o)
    if len(missing) < len(outlines):
        for o in missing:
            warn.add("outline without a level (put on level 0)", _where(o.place, o.line, o.what))
            o.levels = {0}


@dataclass
class _Projection:
    lat0: float
    lon0: float
    cos_t: float
    sin_t: float
    dx: float = 0.0
    dy: float = 0.0

    def raw(self, lat: float, lon: float) -> tuple[float, float]:
        x = math.radians(lon - self.lon0) * EARTH_RADIUS * math.cos(math.radians(self.lat0))
        y = math.radians(lat - self.lat0) * EARTH_RADIUS
        return (x * self.cos_t + y * self.sin_t, -x * self.sin_t + y * self.cos_t)

    def __call__(self, lat: float, lon: float) -> tuple[float, float]:
        x, y = self.raw(lat, lon)
        return (x - self.dx, y - self.dy)


def _project(osm: OsmData, outlines: list[_Outline], align: bool) -> _Projection:
    refs = {r for o in outlines for ring in o.rings + o.inner for r in ring}
    lats = [osm.nodes[r][0] for r in refs]
    lons = [osm.nodes[r][1] for r in refs]
    proj = _Projection(sum(lats) / len(lats), sum(lons) / len(lons), 1.0, 0.0)
    if align:
        s = c = 0.0
        for o in outlines:
            for ring in o.rings:
                pts = [proj.raw(osm.nodes[r][0], osm.nodes[r][1]) for r in ring]
                for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
                    L = math.hypot(x1 - x0, y1 - y0)
                    if L > 0:
                        a = math.atan2(y1 - y0, x1 - x0)
                        s += L * math.sin(4 * a)
                        c += L * math.cos(4 * a)
        theta = math.atan2(s, c) / 4 if (s or c) else 0.0
        if abs(theta) < 1e-9:
            theta = 0.0
        proj.cos_t, proj.sin_t = math.cos(theta), math.sin(theta)
    pts = [proj.raw(la, lo) for la, lo in zip(lats, lons)]
    proj.dx = min(x for x, _ in pts)
    proj.dy = min(y for _, y in pts)
    for o in outlines:
        o.outer_xy = [[proj(osm.nodes[r][0], osm.nodes[r][1]) for r in ring] for ring in o.rings]
        inner_xy = [[proj(osm.nodes[r][0], osm.nodes[r][1]) for r in ring] for ring in o.inner]
        o.xy = o.outer_xy + inner_xy
        xs = [x for ring in o.outer_xy for x, _ in ring]
        ys = [y for ring in o.outer_xy for _, y in ring]
        o.box = (min(xs), min(ys), max(xs), max(ys))
    return proj


def _doors(osm, outlines, proj, tol, warn, skip=frozenset()) -> dict:
    vertex_of: dict[int, list[int]] = defaultdict(list)
    for i, o in enumerate(outlines):
        for ring in o.rings + o.inner:
            for r in set(ring):
                vertex_of[r].append(i)
    grid = _Grid(max(10.0, 4 * tol))
    for i, o in enumerate(outlines):
        b = o.box
        grid.add(i, (b[0] - tol, b[1] - tol, b[2] + tol, b[3] + tol))
    edges: dict[tuple[int, int], tuple[float, float]] = {}
    entrances: set[str] = set()
    emergency: set[str] = set()

    def report(kind, detail, error):
        warn.defect(kind, detail, line, error=error)

    leveled = any(o.levels is not None for o in outlines)

    def on(lv):
        return f" on level {lv}" if leveled else ""

    for nid, (lat, lon, tags, line) in sorted(osm.nodes.items()):
        if nid in skip:
            continue
        entrance = tags.get("entrance")
        is_entrance = entrance not in (None, "no")
        if not (is_entrance or "door" in tags or tags.get("indoor") == "door"):
            continue
        pt = proj(lat, lon)
        own = _tag_levels(tags, f"node {nid}", warn, line)
        tagged = own is not None
        if own is None:
            own = set()
            for i in vertex_of.get(nid, ()):
                own |= outlines[i].levels or {0}
        near: list[tuple[float, int]] = []
        for i in grid.near((pt[0], pt[1], pt[0], pt[1])):
            o = outlines[i]
            if own and not own & (o.levels or {0}):
                continue
            b = o.box
            if not (b[0] - tol <= pt[0] <= b[2] + tol and b[1] - tol <= pt[1] <= b[3] + tol):
                continue
            d = 0.0 if i in vertex_of.get(nid, ()) else min(_ring_dist(pt, ring) for ring in o.xy)
            if d <= tol:
                near.append((d, i))
        near.sort(key=lambda di: (di[0], outlines[di[1]].place))
        levels = sorted(own) if own else sorted({lv for _, i in near for lv in (outlines[i].levels or {0})})
        touched: set[str] = set()
        if not near:
            at = f" on level{'s' if len(levels) > 1 else ''} {_and(levels)}" if levels and leveled else ""
            report("entrance touches no indoor outline" if is_entrance else "door touches no indoor outline",
                   _where(f"node {nid}", line),
                   f"{'entrance' if is_entrance else 'door'} node {nid} touches no indoor outline{at}: no "
                   f"outline's boundary passes within the tolerance ({tol:g} m) of it (without --strict "
                   f"it is left out)")
            continue
        lonely: dict[int, list[int]] = {}     # outline -> the levels where only it touches the door
        joins = False
        for lv in levels or [0]:
            side = [(d, i) for d, i in near if lv in (outlines[i].levels or {0})]
            names = [outlines[i].place for _, i in side]
            touched.update(names)
            joins = joins or len(side) >= 2

            def join(a, b):
                edges.setdefault((min(a, b), max(a, b)), pt)
            if len(side) == 2:
                join(side[0][1], side[1][1])
            elif len(side) == 1 and not is_entrance:
                lonely.setdefault(side[0][1], []).append(lv)
            elif len(side) >= 3:
                if side[2][0] - side[1][0] > 1e-6:
                    join(side[0][1], side[1][1])
                    report("door touches three or more outlines (joined the two nearest)",
                           f"node {nid} ({', '.join(names)}; joined {names[0]}, {names[1]})",
                           f"door node {nid} touches {len(names)} outlines{on(lv)} ({_and(names)}), "
                           f"and a door joins two (without --strict the two nearest, {names[0]} and "
                           f"{names[1]}, are joined)")
                else:
                    report("door touches three or more outlines (dropped: cannot tell which two)",
                           f"node {nid} ({', '.join(names)})",
                           f"door node {nid} touches {len(names)} outlines{on(lv)} ({_and(names)}) "
                           f"at the same distance, and a door joins two (without --strict it is dropped)")
        for i, lvs in lonely.items():
            o = outlines[i]
            if not tagged and len(o.levels or {0}) > 1:
                # a door without a level of its own on an outline of several levels (a
                # stairway way tagged level=0-3): it is on the levels where it meets another
                # outline; the outline's other levels are no missing side
                if not joins:
                    report("door touches one outline only",
                           f"node {nid} ({o.place}, level{'s' if len(lvs) > 1 else ''} "
                           f"{', '.join(map(str, lvs))})", _one_side(nid, o.place, lvs, tol, leveled))
            else:
                for lv in lvs:
                    report("door touches one outline only", f"node {nid} ({o.place}, level {lv})",
                           _one_side(nid, o.place, [lv], tol, leveled))
        if is_entrance:
            (emergency if entrance == "emergency" else entrances).update(touched)
    return {"edges": [(i, j, pt) for (i, j), pt in sorted(edges.items())], "entrances": entrances,
            "emergency": emergency}


def _one_side(nid, place, levels, tol, leveled=True) -> str:
    on = f" on level{'s' if len(levels) > 1 else ''} {_and(levels)}" if leveled else ""
    return (f"door node {nid} opens from {place} into no other outline{on}: a door joins two places, and no other outline's boundary passes within the "
            f"tolerance ({tol:g} m) of it (an entrance=* node needs one side only; without --strict the "
            f"door is left out there)")


def _and(items) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


@dataclass
class _Elevator:
    place: str
    nid: int
    line: int | None
    pt: tuple[float, float]
    label: str
    sides: dict[int, list[int]]           # level -> indices of the outlines it opens into


def _in_outline(pt, o: _Outline) -> bool:
    n = len(o.outer_xy)
    return any(inside_ring(pt, r) for r in o.outer_xy) and not any(inside_ring(pt, r) for r in o.xy[n:])


def _elevator_nodes(osm, outlines, proj, tol, matcher, warn) -> tuple[dict[int, _Elevator], set[int]]:
    """``highway=elevator`` nodes: an elevator mapped as a point.

    A node in a vertical-passage outline, or on one (within ``tol``) and in no other
    outline, is that passage (the second set: it may still be one of its doors).  Any other becomes a vertical passage
    ``n<id>`` on each of its levels (its own ``level``/``repeat_on``, else those of the
    outlines around it), opening on each level into the smallest outline it lies in, or
    else into those whose boundary passes within ``tol``.
    """
    out: dict[int, _Elevator] = {}
    absorbed: set[int] = set()
    vertex_of: dict[int, set[int]] = defaultdict(set)
    for i, o in enumerate(outlines):
        for ring in o.rings + o.inner:
            for r in ring:
                vertex_of[r].add(i)
    lifts = [(nid, n) for nid, n in sorted(osm.nodes.items()) if n[2].get("highway") == "elevator"]
    grid = _Grid(max(10.0, 4 * tol))
    if lifts:
        for i, o in enumerate(outlines):
            b = o.box
            grid.add(i, (b[0] - tol, b[1] - tol, b[2] + tol, b[3] + tol))
    for nid, (lat, lon, tags, line) in lifts:
        what = _where(f"node {nid}", line)
        pt = proj(lat, lon)
        own = _tag_levels(tags, f"node {nid}", warn, line)
        inside, near = [], []
        for i in sorted(grid.near((pt[0], pt[1], pt[0], pt[1]))):
            o = outlines[i]
            b = o.box
            if not (b[0] - tol <= pt[0] <= b[2] + tol and b[1] - tol <= pt[1] <= b[3] + tol):
                continue
            if own and not own & (o.levels or {0}):
                continue
            if i not in vertex_of.get(nid, ()) and _in_outline(pt, o):
                inside.append(i)
            elif i in vertex_of.get(nid, ()) or min(_ring_dist(pt, r) for r in o.xy) <= tol:
                near.append(i)
        vp_in = any(outlines[i].label == "vPass" for i in inside)
        vp_on = not inside and any(outlines[i].label == "vPass" for i in near)
        if vp_in or vp_on:                  # the elevator's own outline is mapped: it is that place
            absorbed.add(nid)
            continue
        lab = matcher.match(["elevator"])
        if lab in ("ignore", "door", None):
            continue
        levels = sorted(own) if own else sorted({lv for i in inside + near for lv in (outlines[i].levels or {0})})
        sides: dict[int, list[int]] = {}
        missed = []
        for lv in levels or [0]:
            ins = sorted((i for i in inside if lv in (outlines[i].levels or {0})),
                         key=lambda i: _box_area(outlines[i].box))
            nr = [i for i in near if lv in (outlines[i].levels or {0})]
            if ins:
                sides[lv] = ins[:1]
            elif nr:
                sides[lv] = nr
            else:
                missed.append(lv)
        on = f" on level{'s' if len(levels) > 1 else ''} {_and(levels)}" if levels else ""
        if not sides:
            warn.defect("elevator node lies in no indoor outline (dropped)", what, line,
                        error=f"elevator node {nid} ({_elevator_tags(tags)}) lies in no indoor outline{on}, "
                              f"and no outline's boundary passes within the tolerance ({tol:g} m) of it: "
                              f"an elevator opens into a place (without --strict it is dropped)")
            continue
        if missed:
            warn.defect("elevator node opens into no indoor outline on some of its levels (left off them)",
                        f"{what}, level {', '.join(map(str, missed))}", line,
                        error=f"elevator node {nid} ({_elevator_tags(tags)}) lies in no indoor outline on "
                              f"level{'s' if len(missed) > 1 else ''} {_and(missed)} of its levels "
                              f"{_and(levels)} (without --strict it is left off "
                              f"{'those levels' if len(missed) > 1 else 'that level'})")
        out[nid] = _Elevator(_place_name("n", nid), nid, line, pt, lab, sides)
    return out, absorbed


def _elevator_tags(tags) -> str:
    """The tags that make a node an elevator and give its levels, as ``k=v``."""
    keys = ("highway", "door", "indoor", "level", "repeat_on")
    return ", ".join(f"{k}={tags[k]}" for k in keys if k in tags)


def _box_area(b) -> float:
    return (b[2] - b[0]) * (b[3] - b[1])


def _place_elevators(elevators: dict[int, _Elevator], outlines, g, has_levels, warn) -> None:
    """Add each elevator node to ``g``: its floors, doors and a cabin rectangle of side
    :data:`CABIN` outside the nearest wall of the piece it opens into (the first wall
    whose cabin overlaps no other place on a common level)."""
    taken: list[tuple[tuple[float, float, float, float], set[int]]] = [
        (r, set(o.levels or {0})) for o in outlines for r in o.parts]
    for e in elevators.values():
        levels = set(e.sides)
        lv0 = min(levels)
        host = outlines[e.sides[lv0][0]]
        cabin = None
        if host.parts:
            k = min(range(len(host.parts)), key=lambda k: (rect_distance(e.pt, host.parts[k]), k))
            cands = _cabins(e.pt, host.parts[k])
            free = [c for c in cands
                    if not any(overlap(c, r) and fl & levels for r, fl in taken)]
            cabin = free[0] if free else cands[0]
            if not free:
                warn.add("no free wall for an elevator node's cabin (its rect/5 overlaps another place)",
                         f"node {e.nid} ({e.place} at {host.names[k]})")
            taken.append((cabin, levels))
        attrs = {"label": e.label, "x": round(e.pt[0], 3), "y": round(e.pt[1], 3)}
        if has_levels:
            attrs["floor"] = sorted(levels)
        if cabin is not None:
            attrs["rect"] = cabin
        g.add_node(e.place, **attrs)
        for lv in sorted(levels):
            for i in e.sides[lv]:
                o = outlines[i]
                if not o.parts or cabin is None:
                    g.add_edge(e.place, o.names[0])
                    continue
                k = min(range(len(o.parts)),
                        key=lambda k: (not touch(cabin, o.parts[k]), rect_distance(e.pt, o.parts[k]), k))
                g.add_edge(e.place, o.names[k])


def _cabins(pt, r) -> list[tuple[float, float, float, float]]:
    """Cabins of side :data:`CABIN` just outside each wall of rectangle ``r``, centred on
    ``pt``'s projection on the wall (clipped to the wall), nearest wall first."""
    x0, y0, x1, y1 = r
    h = CABIN / 2
    cx = min(max(pt[0], x0 + min(h, (x1 - x0) / 2)), x1 - min(h, (x1 - x0) / 2))
    cy = min(max(pt[1], y0 + min(h, (y1 - y0) / 2)), y1 - min(h, (y1 - y0) / 2))
    ax0, ax1 = max(x0, cx - h), min(x1, cx + h)
    ay0, ay1 = max(y0, cy - h), min(y1, cy + h)
    walls = [(abs(pt[1] - y0), (ax0, y0 - CABIN, ax1, y0)), (abs(y1 - pt[1]), (ax0, y1, ax1, y1 + CABIN)),
             (abs(pt[0] - x0), (x0 - CABIN, ay0, x0, ay1)), (abs(x1 - pt[0]), (x1, ay0, x1 + CABIN, ay1))]
    return [tuple(round(v, 3) for v in c) for _, c in sorted(walls, key=lambda dc: dc[0])]


def _common_level(a: _Outline, b: _Outline) -> bool:
    return bool((a.levels or {0}) & (b.levels or {0}))


def _boxes_meet(a, b, tol) -> bool:
    return a[0] - tol <= b[2] and b[0] - tol <= a[2] and a[1] - tol <= b[3] and b[1] - tol <= a[3]


def _open_links(outlines, tol, open_wall) -> list[tuple[_Outline, _Outline]]:
    opens = [o for o in outlines if o.open]
    grid = _Grid(10.0)
    for i, o in enumerate(opens):
        grid.add(i, o.box)
    out = []
    for i, a in enumerate(opens):
        ex = (a.box[0] - tol, a.box[1] - tol, a.box[2] + tol, a.box[3] + tol)
        for j in sorted(grid.near(ex)):
            if j <= i:
                continue
            b = opens[j]
            if not (_common_level(a, b) and _boxes_meet(a.box, b.box, tol)):
                continue
            shared = sum(_shared_length(ra, rb, tol) for ra in a.outer_xy for rb in b.outer_xy)
            ca, cb = _centroid(a), _centroid(b)
            inside = any(inside_ring(ca, r) for r in b.outer_xy) or any(inside_ring(cb, r) for r in a.outer_xy)
            if shared >= open_wall or inside:
                out.append((a, b))
    return out


def _stacked_passages(outlines) -> list[tuple[_Outline, _Outline]]:
    vps = [o for o in outlines if o.label == "vPass" and o.levels]
    out = []
    for i, a in enumerate(vps):
        for b in vps[i + 1:]:
            la, lb = a.levels or set(), b.levels or set()
            if la & lb or not any(abs(x - y) == 1 for x in la for y in lb):
                continue
            ox = min(a.box[2], b.box[2]) - max(a.box[0], b.box[0])
            oy = min(a.box[3], b.box[3]) - max(a.box[1], b.box[1])
            small = min((a.box[2] - a.box[0]) * (a.box[3] - a.box[1]), (b.box[2] - b.box[0]) * (b.box[3] - b.box[1]))
            if ox > 0 and oy > 0 and small > 0 and ox * oy >= 0.25 * small:
                out.append((a, b))
    return out


def _centroid(o: _Outline) -> tuple[float, float]:
    rings = [(r, 1) for r in o.outer_xy] + [(r, -1) for r in o.xy[len(o.outer_xy):]]
    _a, c = _area_centroid(rings)
    if c is None:
        pts = [p for r in o.outer_xy for p in r[:-1]] or [p for r in o.outer_xy for p in r]
        c = (sum(x for x, _ in pts) / len(pts), sum(y for _, y in pts) / len(pts))
    return c


def _parts(outlines, snap, warn) -> None:
    """Set each outline's ``parts`` (its rectangles, largest first) and their place ``names``.

    Every vertex coordinate is snapped (edges closer than ``snap`` meet).  A rectilinear
    outline (at least :data:`AXIS_SHARE` of its boundary along x or y) is tiled by
    :func:`~relnav.buildings.geometry.rect_partition`, cutting out the inner rings that
    another outline of a common level lies in (a room in a hall; a pillar or a shaft no
    place lies in is not cut out) and the outlines mapped inside it (an area inside a
    corridor); any other outline gets its bounding box.
    """
    sx = snap_map([x for o in outlines for ring in o.xy for x, _ in ring], snap)
    sy = snap_map([y for o in outlines for ring in o.xy for _, y in ring], snap)
    grid = _Grid(10.0)
    for i, o in enumerate(outlines):
        grid.add(i, o.box)

    def near(box):
        return [outlines[i] for i in sorted(grid.near(box))]
    for o in outlines:
        box = (sx[o.box[0]], sy[o.box[1]], sx[o.box[2]], sy[o.box[3]])
        parts: list = []
        if axis_share(o.xy, snap) >= AXIS_SHARE:
            outer = [[(sx[x], sy[y]) for x, y in ring] for ring in o.outer_xy]
            holes = [ring for ring in o.xy[len(o.outer_xy):] if _hole_holds_a_place(ring, o, near)]
            holes += [ring for q in _contained(o, near(o.box), snap) for ring in q.outer_xy]
            inner = [[(sx[x], sy[y]) for x, y in ring] for ring in holes]
            parts = rect_partition(outer, inner, min_side=MIN_PART)
        if not parts and box[2] > box[0] and box[3] > box[1]:
            parts = [box]
        if not parts:
            warn.add("outline without area (no rect/5)", _where(o.place, o.line, o.what))
        o.parts = [tuple(round(v, 3) for v in r) for r in parts]
        o.names = [o.place] + [f"{o.place}_{k}" for k in range(2, len(o.parts) + 1)]
        if len(o.parts) > 1:
            warn.add("outline split into rectangles (places joined without doors)",
                     f"{o.place} -> {', '.join(o.names)}")
            if not rects_connected(o.parts):
                warn.add("outline in separate pieces (pieces without a door of their own are unreachable)",
                         _where(o.place, o.line, o.what))


def _contained(o: _Outline, outlines, snap) -> list[_Outline]:
    """The outlines of a common level that lie inside ``o`` (an area mapped inside a corridor,
    a closet inside a room): their boxes within ``o``'s, their centroids inside ``o``."""
    b = o.box
    out = []
    for q in outlines:
        qb = q.box
        if not (qb[0] >= b[0] - snap and qb[1] >= b[1] - snap and qb[2] <= b[2] + snap and qb[3] <= b[3] + snap):
            continue
        if q is o or not _common_level(o, q):
            continue
        if _box_area(qb) >= _box_area(b) - 1e-9:
            continue
        if _in_outline(_centroid(q), o):
            out.append(q)
    return out


def _hole_holds_a_place(ring, o: _Outline, near) -> bool:
    xs, ys = [x for x, _ in ring], [y for _, y in ring]
    hole = (min(xs), min(ys), max(xs), max(ys))
    return any(q is not o and overlap(hole, q.box, 0.01) and _common_level(o, q) for q in near(hole))


def _part_pair(a: _Outline, b: _Outline, pt) -> tuple[str, str]:
    """The pieces of ``a`` and ``b`` that a door at ``pt`` (``None``: an open link) joins
    (:func:`~relnav.buildings.geometry.joining_pieces`)."""
    if len(a.parts) <= 1 and len(b.parts) <= 1:
        return a.names[0], b.names[0]
    i, j = joining_pieces(a.parts, b.parts, pt)
    return a.names[i], b.names[j]
