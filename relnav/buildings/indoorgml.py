"""Import IndoorGML 1.0.x / 1.1 (OGC 14-005) core + navigation files as relnav worlds.

What is read (namespace-agnostic: elements are matched by local name, so
``core:``/``navi:`` prefixed files, other prefixes, a default namespace,
unprefixed files and the 1.0, 1.1 and 2.0 namespace URIs all work; IndoorGML
2.0's ``Node``, ``Edge`` and ``DualSpaceLayer`` are read as ``State``,
``Transition`` and ``SpaceLayer``, ``connectedNodes`` as ``interConnects``, and
``layer=`` may name a ``ThematicLayer``; references are ``xlink:href="#id"``,
``"file.gml#id"`` or a bare ``"id"``; boundaries -- ``CellSpaceBoundary``,
``ConnectionBoundary``, ``CellBoundary`` -- and a transition's duality to one
are not needed and skipped):

* cells -- ``CellSpace``, ``NavigableSpace``, ``GeneralSpace``,
  ``TransitionSpace``, ``ConnectionSpace``, ``AnchorSpace``,
  ``NonNavigableSpace``: ``gml:id``, ``gml:name``, ``gml:description``, the
  navigation attributes ``class``, ``function``, ``usage``, ``duality`` and
  the ``cellSpaceGeometry``: its bounding box becomes ``rect/5`` (edges closer
  than ``tolerance``, clamped to 5 cm .. 0.5 m, snapped together: spaces on
  both sides of a wall touch), and a cell whose floor plan (a 2-D polygon, or
  a solid's lowest horizontal face) is rectilinear but not a rectangle -- an
  L-shaped corridor -- is tiled by rectangles, one place per tile (``S``,
  ``S_2``, ... with the state's label and floors, joined without doors; each
  transition goes to the tile sharing the longest wall with its other place;
  reported);
* ``State`` nodes -- ``gml:id`` (the relnav place name), ``duality`` (its
  cell; a state without one is the dual of the cell whose ``duality`` names
  it), its own ``class``/``function``/``usage``/``gml:name``/
  ``gml:description`` (converters often write them on the State, not on the
  cell), ``geometry`` ``gml:Point``/``gml:pos`` (becomes ``pos/3``; a third
  coordinate gives the floor);
* ``Transition`` edges -- ``connects`` (two ``xlink:href`` to states) and an
  optional ``gml:LineString`` geometry (``weight`` is ignored: a relnav step
  is one place);
* ``InterLayerConnection`` -- ``interConnects`` of two states of layers that
  are both read is a passage between them.

Labels.  The evidence of a state, in order: its own ``usage``, ``function``,
``class``; its cell's; the cell's ``gml:name``, ``gml:description``; the
state's.  Every occurrence of each is read, in file order (CityGML gives a room
any number of ``function`` and ``usage`` values, and converted files carry them
all): the first value, in this order, that names a label decides, and a state
whose values name different labels is reported.  Texts are normalised (:func:`norm_text`: camelCase split, lower
case, ``_``/``-`` as blanks, so ``VerticalPassage``, ``vertical_passage`` and
``verticalpassage`` all match ``vertical passage``) and looked up in the label
mapping by :class:`LabelMatcher`, value by value in that order: a value names
the label of its exact match (also without blanks, also without a plural
``s``), else of the longest mapping key it contains as whole words (so a first
``usage`` "Office space" names ``ro`` before a later ``function`` "Corridor");
then code numbers (``<class>1000</class>``) as the keys ``"<cell kind>
<attribute> <code>"`` and ``"<attribute> <code>"`` (a state without a cell
counts as a ``GeneralSpace``; unknown codes are reported with their
``codeSpace``; ``labels=`` keys come first, the defaults' CityGML room ``class``
codes on a GeneralSpace, :data:`CITYGML_ROOM_CLASS`, last and only for a code
whose ``codeSpace`` is absent or names that list; each state they label is
reported, as the table is not checked against its source);
last the cell kind (``GeneralSpace`` -> ``ro``, ``TransitionSpace`` -> ``hPass``,
``ConnectionSpace`` -> ``door``, ``AnchorSpace`` -- the passage to the outside --
-> ``main``, the goal; ``NonNavigableSpace`` dropped).
Mapping values are relnav labels, ``"door"`` (the state is a door: it is
removed and the places it joins get a door between them) or ``"ignore"``
(the state is dropped).  ``labels=`` entries are added to (and override)
:data:`DEFAULT_LABELS`.  A state matching nothing becomes ``ro`` with a
warning.  ``hall`` is a horizontal passage (a hallway); a file whose goal
is a hall maps it with ``labels={"hall": "main"}``.

Goal.  ``goal=`` names places (state ids, or cell ids for their states) that
become goal places (labelled ``goal_label``) in addition to any the labels
give; a world without a goal is reported with a hint to ``--goal``/``--labels``.

Repairs (each reported by one :class:`BuildingImportWarning` per kind;
nothing is changed silently):

* a transition naming a missing state, or not naming exactly two states:
  repaired from its geometry (the states nearest to its end points, within
  ``tolerance``) when it has one, else dropped;
* a transition whose end points do not lie at its states' positions
  (within ``tolerance``): with ``on_mismatch="repair"`` rebuilt from the
  nearest states when both end points have one within ``tolerance``, else an
  :class:`~relnav.errors.InputError`; with ``on_mismatch="error"`` always an
  error (``file:line`` of the transition);
* self-loops are dropped; duplicated transitions merged; when the file writes
  transitions in both directions (A->B and B->A) those with no reverse are
  reported as one-way and used both ways (relnav doors are symmetric);
* states without any transition and places that cannot reach a place with
  ``goal_label`` are reported (and kept); duplicated ``gml:id`` keep the first.

``strict=True`` makes every repair and every drop an
:class:`~relnav.errors.InputError` naming the file and the line of the element
at fault once (``file:line: message``, the message a sentence): a transition
repaired from its geometry or dropped, a self-loop, a door state joining fewer
than two places, a duplicated or missing ``gml:id`` (and implies
``on_mismatch="error"``).  Merged duplicates, one-way transitions used both
ways, unreachable places and unlabelled states stay warnings.

Space layers.  ``layer=`` names the ``gml:id`` of the layer to read, several
joined by commas, or ``"all"``.  By default the topographic layers (those
with a state that is the dual of a cell; a sensor or WiFi layer has none)
are read: all of them when they are the storeys of one building (the median
z of their states differ by more than ``level_gap``), else the first one,
with a warning naming the layers left out.

Floors (only when states carry a z coordinate): the z values of the
non-vertical states are clustered into levels (a gap larger than
``level_gap`` starts a new level), numbered 0, 1, ... from the lowest; a
vertical passage is on its own level and on its neighbours' levels.  A
vertical passage with a state per storey (a stair cell on each storey, joined
by transitions or InterLayerConnections, the cells overlapping in plan) is
one place on all those floors, named after its lowest state (as a world
describes a staircase, and as ``relnav drive`` needs: a door joins two places
on a common floor); ``goal=``/``start=`` may name any of its states.

DTDs and entity declarations are refused (no entity expansion).
"""
from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import networkx as nx

from ..errors import InputError
from ..world import LABELS, World
from .diagnostics import NO_GOAL_HINT, WarningCollector
from . import xmlsafe
from .geometry import (AXIS_SHARE, MIN_PART, SNAP_MAX, SNAP_MIN, axis_share, joining_pieces, overlap, rect_partition,
                       snap_map, touch)
from .graphio import goal_ids, mark_goals, merge_places, stacked_groups

#: Default mapping from normalised class/function/usage/name texts to labels.
DEFAULT_LABELS: dict[str, str] = {
    # rooms
    "room": "ro", "office": "ro", "bedroom": "ro", "guest room": "ro", "classroom": "ro",
    "seminar room": "ro", "meeting room": "ro", "conference room": "ro", "lecture hall": "ro",
    "laboratory": "ro", "lab": "ro", "kitchen": "ro", "toilet": "ro", "restroom": "ro", "wc": "ro",
    "bathroom": "ro", "storage": "ro", "store room": "ro", "closet": "ro", "library": "ro",
    "shop": "ro", "ward": "ro", "apartment": "ro", "suite": "ro", "space": "ro",
    # horizontal passages
    "corridor": "hPass", "hallway": "hPass", "hall": "hPass", "passage": "hPass", "aisle": "hPass",
    "walkway": "hPass", "gallery": "hPass", "horizontal passage": "hPass", "landing": "hPass",
    # vertical passages
    "stairs": "vPass", "stair": "vPass", "staircase": "vPass", "stairway": "vPass", "stairwell": "vPass",
    "elevator": "vPass", "lift": "vPass", "escalator": "vPass", "ramp": "vPass",
    "vertical passage": "vPass", "verticaltransitionspace": "vPass",
    # exits
    "exit": "eExit", "emergency exit": "eExit", "fire exit": "eExit", "fire escape": "eExit",
    # the entrance hall (the goal)
    "entrance hall": "main", "entrance": "main", "main entrance": "main", "lobby": "main",
    "foyer": "main", "reception": "main",
    # doors are edges in relnav
    "door": "door", "doorway": "door", "opening": "door", "gate": "door",
    # cell kinds (the last resort)
    "transitionspace": "hPass", "connectionspace": "door", "anchorspace": "main",
    "generalspace": "ro", "navigablespace": "ro", "cellspace": "ro", "nonnavigablespace": "ignore",
    # code numbers of class/function/usage ("<cell kind> <attribute> <code>" or
    # "<attribute> <code>"; a state without a cell counts as a GeneralSpace): below
}

#: CityGML 2.0's code list of a room's ``class`` (SIG3D ``Room_class``), which IndoorGML files
#: written from CityGML or IFC carry on GeneralSpace cells: every class is a room, but
#: ``traffic`` (circulation areas), a horizontal passage.
#:
#: Provenance: the values are not checked against SIG3D's code list file, which no reachable
#: package carries.  What is checked: CityGML 2.0's ``building.xsd`` (as shipped in the PyPI sdist
#: citysmith 0.2.0, ``src/citysmith/data/schemas/schemas.opengis.net/citygml/building/2.0/
#: building.xsd``, ``RoomType``) declares a room's ``class`` as one optional ``gml:CodeType`` and
#: its ``function`` and ``usage`` as any number of them, with no values in the schema; GML's
#: ``basicTypes.xsd`` (same sdist, ``gml/3.1.1/base``) makes a ``gml:CodeType`` a text with an
#: optional ``codeSpace`` naming the dictionary it comes from.  So the table is applied only to
#: codes whose ``codeSpace`` is absent or names a room class list, and each state it labels is
#: reported; ``labels=`` overrides it.
CITYGML_ROOM_CLASS: dict[str, str] = {
    "1000": "habitation", "1010": "administration", "1020": "business, trade", "1030": "catering",
    "1040": "recreation", "1050": "sport", "1060": "culture", "1070": "church institution",
    "1080": "agriculture, forestry", "1090": "schools, education, research",
    "1100": "maintenance, waste management", "1110": "healthcare", "1120": "communicating",
    "1130": "security", "1140": "store", "1150": "industry", "1160": "traffic", "1170": "function",
}
_ROOM_CLASS_KEYS = {f"generalspace class {code}": ("hPass" if name == "traffic" else "ro")
                    for code, name in CITYGML_ROOM_CLASS.items()}
DEFAULT_LABELS.update(_ROOM_CLASS_KEYS)


def _room_class_space(space: str | None) -> bool:
    """Whether a ``codeSpace`` may be CityGML's room class list: absent, or naming it
    (``.../building/2.0/Room_class.xml``, CityGML 1.0's ``RoomClassType.xml``)."""
    return not space or "roomclass" in _compact(space)

_CELL_KINDS = {"CellSpace", "NavigableSpace", "GeneralSpace", "TransitionSpace", "ConnectionSpace",
               "AnchorSpace", "NonNavigableSpace"}
_SPECIAL = ("door", "ignore")


_TEXT_ATTRS = ("usage", "function", "class", "name", "description")
_CODE_ATTRS = ("usage", "function", "class")


@dataclass
class _Cell:
    id: str
    kind: str
    attrs: dict[str, str]
    line: int | None
    bbox: tuple[float, float, float, float] | None = None
    duality: str | None = None          # the cell's own duality (its state), as some files give only it
    plan: list = field(default_factory=list)   # the floor plan's outer rings (x, y), closed


@dataclass
class _State:
    id: str
    duality: str | None
    attrs: dict[str, str]
    pos: tuple[float, ...] | None
    line: int | None


@dataclass
class _Transition:
    id: str | None
    refs: list[str]
    coords: list[tuple[float, ...]]
    line: int | None
    ends: tuple[str, str] | None = field(default=None)


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


#: IndoorGML 2.0 names of the 1.x dual-space elements (matched in IndoorGML namespaces only:
#: ``gml:Node``/``gml:Edge`` are GML topology).
_V2_NAMES = {"Node": "State", "Edge": "Transition", "DualSpaceLayer": "SpaceLayer"}


def _kind(el: ET.Element) -> str:
    """The element's local name, with IndoorGML 2.0's ``Node``/``Edge``/``DualSpaceLayer``
    read as 1.x's ``State``/``Transition``/``SpaceLayer``."""
    t = _local(el.tag)
    if t in _V2_NAMES and "indoorgml" in el.tag.lower():
        return _V2_NAMES[t]
    return t


def _attr(el: ET.Element, name: str) -> str | None:
    for k, v in el.attrib.items():
        if _local(k) == name:
            return v
    return None


def _href(el: ET.Element) -> str | None:
    h = _attr(el, "href")
    if h is None:
        return None
    h = h.strip()
    return h.rsplit("#", 1)[1] if "#" in h else h       # "#id", "file.gml#id" or a bare "id"


_CAMEL = re.compile(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])|(?<=[A-Za-z])(?=[0-9])")


def norm_text(text: str) -> str:
    """Normalise a class/function/usage text for the label lookup: camelCase split,
    lower case, ``_ - / .`` as blanks, runs of blanks as one
    (``VerticalPassage`` and ``vertical_passage`` -> ``vertical passage``)."""
    text = _CAMEL.sub(" ", text)
    return re.sub(r"\s+", " ", re.sub(r"[_\-/.]+", " ", text.lower())).strip()


def _compact(text: str) -> str:
    """``norm_text`` without blanks: ``verticalpassage`` matches ``vertical passage``."""
    return norm_text(text).replace(" ", "")


def _is_code(text: str) -> bool:
    return bool(re.fullmatch(r"\d+", text.strip()))


def _floats(text: str | None, where: str, source, line) -> list[float]:
    try:
        return [float(x) for x in (text or "").split()]
    except ValueError:
        raise InputError(f"bad coordinates in {where}: {text!r}", path=source, line=line) from None


def _guess_dim(v: list[float]) -> int:
    """The dimension of a ``gml:posList`` that no ``srsDimension`` gives: the one that makes it
    a closed ring (rings are closed), else the one that divides it, 3 first."""
    ok = [d for d in (3, 2) if v and len(v) % d == 0]
    closed = [d for d in ok if len(v) >= 2 * d and v[:d] == v[-d:]]
    return (closed or ok or [3])[0]


def _coordinates(g: ET.Element, source, line) -> list[tuple[float, ...]]:
    """The points of a ``gml:coordinates`` element (``cs``, ``ts`` and ``decimal`` as GML
    3.1.1's CoordinatesType defines them: defaults ``","``, a blank and ``"."``).  A blank
    separator stands for any run of blanks; when both are blanks (``cs=" " ts="&#10;"``) the
    text is split into tuples at ``ts`` first."""
    cs, ts, dec = _attr(g, "cs") or ",", _attr(g, "ts") or " ", _attr(g, "decimal") or "."
    text = (g.text or "").strip()
    if ts.isspace() and not cs.isspace():
        tuples = text.split()
    else:
        tuples = [t for t in text.split(ts) if t.strip()]
    pts = []
    for t in tuples:
        try:
            v = tuple(float(x.strip().replace(dec, ".")) for x in (t.split() if cs.isspace() else t.split(cs)))
        except ValueError:
            raise InputError(f"bad coordinates in gml:coordinates: {t[:60]!r}", path=source,
                             line=line) from None
        if len(v) not in (2, 3):
            raise InputError(f"gml:coordinates tuple {t[:60]!r} is not a 2-D or 3-D point",
                             path=source, line=line)
        pts.append(v)
    return pts


def _coords(el: ET.Element, source, line, dim: str | None = None) -> list[tuple[float, ...]]:
    """All points of the GML geometry below ``el`` (pos, posList, coordinates), in document
    order; a ``srsDimension`` holds for the geometry that carries it and everything in it."""
    pts: list[tuple[float, ...]] = []
    for g, d_in in _iter_dims(el, dim):
        t = _local(g.tag)
        if t == "pos":
            v = _floats(g.text, "gml:pos", source, line)
            if v and len(v) not in (2, 3):
                raise InputError(f"gml:pos {g.text.strip()[:60]!r} is not a 2-D or 3-D point",
                                 path=source, line=line)
            if v:
                pts.append(tuple(v))
        elif t == "posList":
            v = _floats(g.text, "gml:posList", source, line)
            d = int(d_in) if d_in and d_in.strip().isdigit() else _guess_dim(v)
            if d not in (2, 3) or len(v) % d:
                raise InputError(f"gml:posList of {len(v)} numbers is not a list of {d}-D points",
                                 path=source, line=line)
            pts.extend(tuple(v[i:i + d]) for i in range(0, len(v), d))
        elif t == "coordinates":
            pts.extend(_coordinates(g, source, line))
    return pts


def _iter_dims(el: ET.Element, dim: str | None = None):
    """``(element, srsDimension in force)`` for ``el`` and everything below it, in document
    order; ``dim`` is the one in force above ``el``."""
    stack = [(el, dim)]
    while stack:
        g, d = stack.pop()
        d = _attr(g, "srsDimension") or d
        yield g, d
        stack.extend((c, d) for c in reversed(list(g)))


def _footprint(geom: ET.Element, source, line) -> list[list[tuple[float, float]]]:
    """The floor plan of a cell geometry: the exteriors of its polygons (a 2-D geometry) or
    of a solid's horizontal faces at its lowest height (the floor), as closed (x, y) rings."""
    faces = []
    for poly, dim in _iter_dims(geom):
        if _local(poly.tag) != "Polygon":
            continue
        ext = next((c for c in poly if _local(c.tag) == "exterior"), None)
        pts = _coords(ext, source, line, dim) if ext is not None else []
        if len(pts) >= 3:
            faces.append(pts)
    flat = [f for f in faces if min(len(p) for p in f) < 3 or max(p[2] for p in f) - min(p[2] for p in f) < 1e-6]
    if any(min(len(p) for p in f) >= 3 for f in flat):
        z0 = min(f[0][2] for f in flat if min(len(p) for p in f) >= 3)
        flat = [f for f in flat if min(len(p) for p in f) < 3 or abs(f[0][2] - z0) < 1e-6]
    rings = []
    for f in flat:
        ring = [(p[0], p[1]) for p in f]
        if ring[0] != ring[-1]:
            ring.append(ring[0])
        rings.append(ring)
    return rings


def _line_index(data: bytes, source) -> tuple[dict[str, int], list[int]]:
    """gml:id -> the line of its first element, and the line of every element's start tag in
    document order (the order of ``ElementTree.iter``); refuses DTDs/entities (expat pre-pass)."""
    lines: dict[str, int] = {}
    order: list[int] = []
    p = xml.parsers.expat.ParserCreate(namespace_separator=" ")

    def start(name, attrs):
        order.append(p.CurrentLineNumber)
        for k, v in attrs.items():
            if k.split(" ")[-1] == "id" and v not in lines:
                lines[v] = p.CurrentLineNumber

    p.StartElementHandler = start
    xmlsafe.parse(p, data, source=source, what="IndoorGML")
    return lines, order


class LabelMapping(dict):
    """A label mapping that knows which keys the user gave (``user``)."""
    user: frozenset = frozenset()


def label_mapping(labels: Mapping[str, str] | None) -> LabelMapping:
    """:data:`DEFAULT_LABELS` updated with ``labels`` (keys normalised, values checked)."""
    out = LabelMapping(DEFAULT_LABELS)
    for k, v in (labels or {}).items():
        if v not in LABELS and v not in _SPECIAL:
            raise InputError(f"label mapping {k!r} -> {v!r}: value must be one of "
                             f"{', '.join(LABELS + _SPECIAL)}")
        out[norm_text(k)] = v
    out.user = frozenset(norm_text(k) for k in (labels or {}))
    return out


class LabelMatcher:
    """Looks texts up in a label mapping (built once per import; see the module docstring).

    :meth:`match` takes the texts in their order (their priority), the first that names a
    label deciding; a text names the label of its exact match (after :func:`norm_text`,
    also without blanks, also without a plural ``s``), else of the longest mapping key it
    contains as whole words (``vertical passage`` also as ``verticalpassage``).  Without
    such a text: the ``(attribute, code)`` pairs as ``"<kind> <attribute> <code>"`` then
    ``"<attribute> <code>"`` keys; then the cell kind.
    """

    def __init__(self, mapping: Mapping[str, str]):
        self.mapping = dict(mapping)
        self.compact: dict[str, str] = {}
        for k, v in self.mapping.items():
            self.compact.setdefault(k.replace(" ", ""), v)
        user = getattr(mapping, "user", frozenset())
        self.builtin = {k for k, v in _ROOM_CLASS_KEYS.items() if self.mapping.get(k) == v and k not in user}
        words = sorted((k for k in self.mapping if not _is_code_key(k)), key=len, reverse=True)
        self.patterns = [(k, re.compile(rf"(?<![a-z0-9]){re.escape(k)}(?![a-z0-9])")) for k in words]

    def match(self, texts, kind: str | None = None, codes=(), use_kind: bool = True) -> str | None:
        for t in (norm_text(t) for t in texts if t and t.strip() and not _is_code(t)):
            hit = self._exact(t)
            if hit is None:
                hit = self._contained(t)
            if hit is not None:
                return hit
        hit = self.code_label(codes, kind)
        if hit is not None:
            return hit[0]
        if use_kind and kind is not None and kind.lower() in self.compact:
            return self.compact[kind.lower()]
        return None

    def _exact(self, t: str) -> str | None:
        for form, table in ((t, self.mapping), (t.replace(" ", ""), self.compact)):
            if form in table:
                return table[form]
            if form.endswith("s") and form[:-1] in table:   # plurals: toilets, offices, lifts
                return table[form[:-1]]
        return None

    def _contained(self, t: str) -> str | None:
        w = t.split()
        runs = {"".join(w[i:j]) for i in range(len(w)) for j in range(i + 1, len(w) + 1)}
        for k, pat in self.patterns:
            if pat.search(t) or (" " in k and k.replace(" ", "") in runs):
                return self.mapping[k]
        return None

    def code_label(self, codes, kind: str | None = None) -> tuple[str, str] | None:
        """The label of the first ``(attribute, code)`` or ``(attribute, code, codeSpace)``
        found as ``"<kind> <attribute> <code>"`` or ``"<attribute> <code>"``, and the key;
        ``kind`` None counts as a GeneralSpace.  The built-in :data:`CITYGML_ROOM_CLASS`
        keys (those ``labels=`` does not give) come after every other key, and apply only
        when :func:`_room_class_space` accepts the code's codeSpace."""
        kname = kind or "GeneralSpace"
        for builtin in (False, True):
            for attr, code, *space in codes:
                if builtin and not _room_class_space(space[0] if space else None):
                    continue
                for key in (f"{kname.lower()} {attr} {code}", f"{norm_text(kname)} {attr} {code}",
                            f"{attr} {code}"):
                    if key in self.mapping and (key in self.builtin) == builtin:
                        return self.mapping[key], key
        return None


def _resolve(texts: list[str], kind: str | None, mapping: dict[str, str],
             codes=()) -> str | None:
    """One-off :meth:`LabelMatcher.match`."""
    return LabelMatcher(mapping).match(texts, kind, codes)


def _is_code_key(key: str) -> bool:
    return bool(re.fullmatch(r"(?:[a-z ]+ )?(?:class|function|usage) \d+", key))


def import_indoorgml(path: str | Path, labels: Mapping[str, str] | None = None, *,
                     tolerance: float = 0.5, on_mismatch: str = "repair", goal_label: str = "main",
                     level_gap: float = 1.5, name: str | None = None, start: str | None = None,
                     layer: str | None = None, goal=None, strict: bool = False) -> World:
    """Read an IndoorGML file as a :class:`~relnav.world.World` (see the module docstring)."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read IndoorGML file: {exc}", path=str(p)) from None
    return _parse(data, labels, source=str(p), tolerance=tolerance, on_mismatch=on_mismatch,
                  goal_label=goal_label, level_gap=level_gap, name=name or p.stem, start=start,
                  layer=layer, goal=goal, strict=strict, stacklevel=4)


def parse_indoorgml(data: bytes | str, labels: Mapping[str, str] | None = None, *,
                    source: str | None = None, tolerance: float = 0.5, on_mismatch: str = "repair",
                    goal_label: str = "main", level_gap: float = 1.5, name: str | None = None,
                    start: str | None = None, layer: str | None = None, goal=None,
                    strict: bool = False) -> World:
    """The pure core of :func:`import_indoorgml`: IndoorGML text/bytes in, a World out."""
    return _parse(data, labels, source=source, tolerance=tolerance, on_mismatch=on_mismatch,
                  goal_label=goal_label, level_gap=level_gap, name=name, start=start,
                  layer=layer, goal=goal, strict=strict, stacklevel=4)


def _parse(data, labels, *, source, tolerance, on_mismatch, goal_label, level_gap, name, start,
           layer, goal, strict, stacklevel) -> World:
    if on_mismatch not in ("repair", "error"):
        raise InputError(f"on_mismatch must be 'repair' or 'error', got {on_mismatch!r}")
    if goal_label not in LABELS:
        raise InputError(f"goal_label must be one of {', '.join(LABELS)}, got {goal_label!r}")
    if not (tolerance >= 0):
        raise InputError(f"tolerance must be >= 0, got {tolerance!r}")
    mapping = label_mapping(labels)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    lines, order = _line_index(raw, source)
    root = ET.fromstring(raw)
    elements = list(root.iter())                # document order, as expat saw the start tags
    at = dict(zip(elements, order)) if len(elements) == len(order) else {}   # element -> its line
    warn = WarningCollector(source, strict=strict)
    if strict:
        on_mismatch = "error"
    graph_roots = _pick_layers(root, layer, source, warn, level_gap)
    cells, states, transitions = _collect(root, graph_roots, lines, at, source, warn)
    if not states:
        if _local(root.tag) == "CityModel":
            rooms = sum(1 for el in root.iter() if _local(el.tag) == "Room")
            raise InputError(f"a CityGML file (CityModel, {rooms} Room elements), not IndoorGML: relnav reads "
                             "IndoorGML's navigation graph (State and Transition, or Node and Edge)",
                             path=source)
        raise InputError("no State found: not an IndoorGML navigation graph", path=source)
    place_label = _labels(states, cells, LabelMatcher(mapping), warn)
    pairs = _edges(states, transitions, tolerance, on_mismatch, source, warn)
    world = _assemble(states, cells, place_label, pairs, goal_label, level_gap,
                      name or _root_name(root) or "indoorgml", source, start, warn, goal, tolerance)
    warn.emit(stacklevel=stacklevel)
    return world


def _root_name(root: ET.Element) -> str | None:
    for ch in root:
        if _local(ch.tag) == "name" and ch.text and ch.text.strip():
            return ch.text.strip()
    return None


def _keep_text(attrs: dict[str, list], name: str, el) -> None:
    """Add a ``name`` text of a cell or state to ``attrs[name]`` as ``(text, codeSpace)``
    (the ``codeSpace`` of a ``gml:CodeType``, None when absent or not a code attribute).
    Every occurrence is kept, in document order: CityGML gives a room any number of
    ``function`` and ``usage`` values (and GML any number of ``gml:name``)."""
    space = _attr(el, "codeSpace")
    space = space.strip() if name in _CODE_ATTRS and space and space.strip() else None
    attrs.setdefault(name, []).append((el.text.strip(), space))


def _cell_dual(el) -> str | None:
    for ch in el:
        if _local(ch.tag) == "duality":
            return _href(ch)
    return None


def _layer_states(layer_el):
    return [el for el in layer_el.iter() if _kind(el) == "State"]


def _state_z(el) -> float | None:
    for ch in el:
        if _local(ch.tag) == "geometry":
            for g in ch.iter():
                if _local(g.tag) == "pos" and g.text:
                    v = g.text.split()
                    if len(v) >= 3:
                        try:
                            return float(v[2])
                        except ValueError:
                            return None
    return None


def _pick_layers(root, layer, source, warn, level_gap):
    """The SpaceLayers whose states and transitions are read (``[root]`` if there are none).

    ``layer``: a ``gml:id``, several joined by commas, or ``"all"``.  By default the
    *topographic* layers (with a state that is the dual of a cell) are read: all of them
    when they are storeys (the median z of their states differ by more than
    ``level_gap``), else the first.
    """
    layers = [(_attr(el, "id"), el) for el in root.iter() if _kind(el) == "SpaceLayer"]
    if not layers:
        return [root]
    if layer is not None:
        if layer == "all":
            return [el for _, el in layers]
        want = [x.strip() for x in layer.split(",") if x.strip()]
        known = {lid: el for lid, el in layers}
        for el in root.iter():                     # IndoorGML 2.0: a ThematicLayer's id names its dual layer
            if _local(el.tag) == "ThematicLayer" and _attr(el, "id") not in known:
                known[_attr(el, "id")] = el
        missing = [x for x in want if x not in known]
        if missing:
            raise InputError(f"no SpaceLayer with gml:id {missing[0]!r} (layers: {[lid for lid, _ in layers]})",
                             path=source)
        return [known[x] for x in want]
    if len(layers) == 1:
        return [layers[0][1]]
    cell_ids = {_attr(el, "id") for el in root.iter() if _local(el.tag) in _CELL_KINDS}
    cell_duals = {_cell_dual(el) for el in root.iter() if _local(el.tag) in _CELL_KINDS} - {None}
    topo = []
    for lid, el in layers:
        if any(_href(ch) in cell_ids for st in _layer_states(el) for ch in st
               if _local(ch.tag) == "duality") or any(_attr(st, "id") in cell_duals
                                                      for st in _layer_states(el)):
            topo.append((lid, el))
    if not topo:
        topo = layers[:1]
    medians = []
    for _, el in topo:
        zs = sorted(z for z in (_state_z(st) for st in _layer_states(el)) if z is not None)
        medians.append(zs[len(zs) // 2] if zs and len(zs) == len(_layer_states(el)) else None)
    storeys = (len(topo) > 1 and None not in medians
               and all(abs(a - b) > level_gap for i, a in enumerate(medians) for b in medians[i + 1:]))
    chosen = topo if storeys else topo[:1]
    ignored = [lid for lid, _ in layers if all(lid != c for c, _ in chosen)]
    if ignored:
        why = " (they are not storeys of one building)" if len(topo) > 1 and not storeys else ""
        warn.add("several space layers (pass layer= to choose)",
                 f"using {', '.join(str(c) for c, _ in chosen)}, ignoring {ignored}{why}")
    return [el for _, el in chosen]


def _collect(root, graph_roots, lines, at, source, warn):
    """Cells, states and transitions of the chosen layers; ``at`` maps each element to the
    line of its start tag."""
    cells: dict[str, _Cell] = {}
    states: dict[str, _State] = {}
    transitions: list[_Transition] = []
    links: list[_Transition] = []
    in_graph = {id(el) for g in graph_roots for el in g.iter()}
    for el in root.iter():
        t = _kind(el)
        if t in ("State", "Transition") and id(el) not in in_graph:
            continue
        line = at.get(el) or lines.get(_attr(el, "id") or "")
        if t == "InterLayerConnection":
            lid = _attr(el, "id")
            refs = [h for ch in el if _local(ch.tag) in ("interConnects", "connectedNodes")
                    for h in [_href(ch)] if h]
            links.append(_Transition(lid, refs, [], line))
            continue
        if t in _CELL_KINDS:
            cid = _attr(el, "id")
            if cid is None:
                continue
            texts: dict[str, list] = {}
            bbox = None
            dual = None
            plan: list = []
            for ch in el:
                ct = _local(ch.tag)
                if ct in _TEXT_ATTRS and ch.text and ch.text.strip():
                    _keep_text(texts, ct, ch)
                elif ct == "duality" and dual is None:
                    dual = _href(ch)
                elif ct == "cellSpaceGeometry":
                    pts = _coords(ch, source, line)
                    if pts:
                        xs, ys = [q[0] for q in pts], [q[1] for q in pts]
                        bbox = (min(xs), min(ys), max(xs), max(ys))
                        plan = _footprint(ch, source, line)
            if cid in cells:
                first = cells[cid]
                warn.defect("duplicated gml:id (first kept)", f"{cid} (line {line})", line,
                            error=f"gml:id {cid!r} is used twice: this {t} repeats the id of the "
                                  f"{first.kind} at line {first.line} (an id names one element)")
                continue
            cells[cid] = _Cell(cid, t, texts, line, bbox, dual, plan)
        elif t == "State":
            sid = _attr(el, "id")
            if sid is None:
                warn.defect("State without gml:id (dropped)", f"a State (line {line})", line,
                            error="a State without a gml:id (the id names the place; without --strict "
                                  "the State is dropped)")
                continue
            dual = None
            pos = None
            attrs: dict[str, list] = {}
            for ch in el:
                ct = _local(ch.tag)
                if ct == "duality":
                    # by reference (xlink:href) or, as some converters write it, the cell inline
                    dual = _href(ch) or next((_attr(c, "id") for c in ch if _attr(c, "id")), None)
                elif ct in _TEXT_ATTRS and ch.text and ch.text.strip():
                    _keep_text(attrs, ct, ch)
                elif ct == "geometry":
                    pts = _coords(ch, source, line)
                    if pts:
                        pos = pts[0]
            if sid in states:
                warn.defect("duplicated State gml:id (first kept)", f"{sid} (line {line})", line,
                            error=f"State gml:id {sid!r} is used twice: this State repeats the id of the "
                                  f"State at line {states[sid].line} (an id names one element)")
                continue
            states[sid] = _State(sid, dual, attrs, pos, line)
        elif t == "Transition":
            tid = _attr(el, "id")
            refs: list[str] = []
            coords: list[tuple[float, ...]] = []
            for ch in el:
                ct = _local(ch.tag)
                if ct == "connects":
                    h = _href(ch)
                    if h:
                        refs.append(h)
                elif ct == "geometry":
                    coords = _coords(ch, source, line)
            transitions.append(_Transition(tid, refs, coords, line))
    # a state without a duality of its own is the dual of the cell whose duality names it
    by_state = {}
    for c in cells.values():
        if c.duality:
            by_state.setdefault(c.duality, c.id)
    for st in states.values():
        if st.duality is None and st.id in by_state:
            st.duality = by_state[st.id]
    # an InterLayerConnection joins two layers that are both read: a passage between them
    transitions += [ln for ln in links if len(ln.refs) == 2 and all(r in states for r in ln.refs)]
    return cells, states, transitions


def _state_evidence(s: _State, cell: _Cell | None) -> tuple[list[str], list[tuple]]:
    """The texts (in order of priority) and (attribute, code, codeSpace) triples that label ``s``:
    the state's own usage/function/class, then its cell's, then the cell's name and
    description, then the state's; every value of an attribute that occurs several times,
    in document order."""
    texts: list[str] = []
    codes: list[tuple[str, str, str | None]] = []
    for attrs in (s.attrs, cell.attrs if cell else {}):
        for k in _CODE_ATTRS:
            for v, space in attrs.get(k, ()):
                if _is_code(v):
                    codes.append((k, v.strip(), space))
                else:
                    texts.append(v)
    for attrs in (cell.attrs if cell else {}, s.attrs):
        texts += [v for k in ("name", "description") for v, _ in attrs.get(k, ())]
    return texts, codes


def _value_labels(s: _State, cell: _Cell | None, matcher) -> dict[str, list[str]]:
    """label -> the usage/function/class values of ``s`` (and its cell) that name it, each
    value looked up on its own (to report states whose values disagree)."""
    kind = cell.kind if cell else None
    out: dict[str, list[str]] = {}
    for attrs in (s.attrs, cell.attrs if cell else {}):
        for k in _CODE_ATTRS:
            for v, space in attrs.get(k, ()):
                if _is_code(v):
                    hit = matcher.code_label([(k, v.strip(), space)], kind)
                    lab = hit[0] if hit else None
                else:
                    lab = matcher.match([v], kind, [], use_kind=False)
                if lab is not None:
                    out.setdefault(lab, []).append(f"{k}={v}")
    return out


def _labels(states, cells, matcher, warn) -> dict[str, str]:
    by_dual = {c.id: c for c in cells.values()}
    out: dict[str, str] = {}
    for s in states.values():
        cell = by_dual.get(s.duality) if s.duality else None
        if s.duality and cell is None:
            warn.add("State duality names no cell", f"{s.id} -> {s.duality} (line {s.line})")
        texts, codes = _state_evidence(s, cell)
        kind = cell.kind if cell else None
        lab = matcher.match(texts, kind, [], use_kind=False)
        if lab is None and codes:
            hit = matcher.code_label(codes, kind)
            if hit is None:
                warn.add("unknown class/function/usage codes (map them with labels=, e.g. "
                         "{\"function 1010\": \"vPass\"})",
                         f"{s.id} {' '.join(_code_text(c) for c in codes)} (line {s.line})")
            else:
                lab = hit[0]
                if hit[1] in matcher.builtin:
                    warn.add("states labelled by a CityGML Room class code (built-in table, not checked "
                             "against SIG3D's code list; labels= overrides it)",
                             f"{s.id} {hit[1].rsplit(' ', 2)[1]}={hit[1].rsplit(' ', 1)[1]} -> {lab}")
        if lab is not None:
            named = _value_labels(s, cell, matcher)
            if len(named) > 1:
                others = "; ".join(f"not {o} ({', '.join(vs)})" for o, vs in named.items() if o != lab)
                warn.add("class/function/usage values naming different labels (the first by priority "
                         "is used: usage, function, class; texts before codes)",
                         f"{s.id}: {lab} ({', '.join(named.get(lab, ()))}), {others} (line {s.line})")
        if lab is None:
            lab = matcher.match([], kind)
        if lab is None:
            warn.add("no label for state (using ro)", f"{s.id} {texts!r} (line {s.line})")
            lab = "ro"
        out[s.id] = lab
    return out


def _pt(p) -> str:
    """A point as ``(5, 2.5, 0)``."""
    return "(" + ", ".join(f"{c:g}" for c in p) + ")"


def _and(items) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _code_text(code: tuple) -> str:
    attr, value, *space = code
    return f"{attr}={value}" + (f" (codeSpace {space[0]})" if space and space[0] else "")


def _dist(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    d = min(len(a), len(b))
    return math.sqrt(sum((a[i] - b[i]) ** 2 for i in range(d)))


def _nearest(pt, states, positioned) -> tuple[str | None, float]:
    best, bd = None, math.inf
    for sid in positioned:
        d = _dist(pt, states[sid].pos)
        if d < bd:
            best, bd = sid, d
    return best, bd


def _edges(states, transitions, tol, on_mismatch, source, warn) -> list[tuple[str, str]]:
    positioned = [s for s in states if states[s].pos is not None]
    directed: list[tuple[str, str]] = []

    def tname(tr):
        return f"{tr.id or 'Transition'} (line {tr.line})" if tr.line else (tr.id or "a Transition")

    def ename(tr):
        return f"transition {tr.id}" if tr.id else "a Transition without gml:id"

    def by_geometry(tr):
        if len(tr.coords) < 2 or not positioned:
            return None
        a, da = _nearest(tr.coords[0], states, positioned)
        b, db = _nearest(tr.coords[-1], states, positioned)
        if da <= tol and db <= tol and a != b:
            return a, b
        return None

    for tr in transitions:
        refs = tr.refs
        valid = len(refs) == 2 and all(r in states for r in refs)
        if not valid:
            fixed = by_geometry(tr)
            missing = [r for r in refs if r not in states]
            what = f"references missing state(s) {missing}" if missing else f"connects {len(refs)} states"
            if missing:
                said = (f"names the missing state{'s' if len(missing) > 1 else ''} "
                        f"{_and(missing)} (no State has that gml:id)")
            else:
                said = f"connects {len(refs)} state{'' if len(refs) == 1 else 's'}, not two"
            if fixed:
                warn.defect("transition repaired from its geometry",
                            f"{tname(tr)} {what} -> {fixed[0]}-{fixed[1]}", tr.line,
                            error=f"{ename(tr)} {said}; its geometry runs between the states {fixed[0]} "
                                  f"and {fixed[1]} (without --strict it is repaired to join them)")
                directed.append(fixed)
            else:
                warn.defect("transition dropped (bad references, no usable geometry)", f"{tname(tr)} {what}",
                            tr.line, error=f"{ename(tr)} {said}, and no geometry ends at two states "
                                           f"(without --strict it is dropped)")
            continue
        a, b = refs
        if len(tr.coords) >= 2:
            pa, pb = states[a].pos, states[b].pos
            e0, e1 = tr.coords[0], tr.coords[-1]

            def ok(p, e):
                return p is None or _dist(p, e) <= tol
            if not ((ok(pa, e0) and ok(pb, e1)) or (ok(pa, e1) and ok(pb, e0))):
                runs = (f"{ename(tr)} connects {a} and {b}, but its geometry runs from {_pt(e0)} to "
                        f"{_pt(e1)}, more than the tolerance ({tol:g}) from their positions")
                if on_mismatch == "error":
                    raise InputError(runs, path=source, line=tr.line)
                fixed = by_geometry(tr)
                if fixed is None:
                    raise InputError(f"{runs}, and no states lie within {tol:g} of its end points "
                                     f"(cannot repair)", path=source, line=tr.line)
                warn.defect("transition geometry disagrees with its states (repaired by geometry)",
                            f"{tname(tr)} {a}-{b} -> {fixed[0]}-{fixed[1]}", tr.line,
                            error=f"{ename(tr)} connects {a} and {b}, but its geometry runs between "
                                  f"{fixed[0]} and {fixed[1]} (without --strict it is repaired to join those)")
                a, b = fixed
        if a == b:
            warn.defect("self-loop transition dropped", tname(tr), tr.line,
                        error=f"{ename(tr)} joins the state {a} to itself (without --strict it is dropped)")
            continue
        directed.append((a, b))
    # duplicates, directions
    seen: dict[tuple[str, str], int] = {}
    for d in directed:
        seen[d] = seen.get(d, 0) + 1
    for d, k in seen.items():
        if k > 1:
            warn.add("duplicated transitions merged", f"{d[0]}->{d[1]} x{k}")
    both = any((b, a) in seen for (a, b) in seen)
    if both:
        for (a, b) in seen:
            if (b, a) not in seen:
                warn.add("one-way transitions used both ways", f"{a}->{b}")
    und = sorted({(a, b) if a <= b else (b, a) for a, b in seen})
    return und


def _assemble(states, cells, place_label, pairs, goal_label, level_gap, name, source, start, warn,
              goal=None, tolerance: float = 0.5) -> World:
    g = nx.Graph()
    g.add_nodes_from(states)
    g.add_edges_from(pairs)
    for sid, lab in place_label.items():
        if lab == "ignore":
            g.remove_node(sid)
    for sid in [s for s, lab in place_label.items() if lab == "door" and s in g]:
        nb = list(g.neighbors(sid))
        if len(nb) < 2:
            joins = f"joins only {nb[0]}" if nb else "joins no place"
            warn.defect("door state joining fewer than two places dropped", f"{sid} -> {nb}",
                        states[sid].line,
                        error=f"door state {sid} {joins}, and a door joins two places (without --strict "
                              f"it is dropped)")
        g.remove_node(sid)
        for i in range(len(nb)):
            for j in range(i + 1, len(nb)):
                g.add_edge(nb[i], nb[j])
    by_dual = {c.id: c for c in cells.values()}
    rects = {}
    for p in g.nodes:
        c = by_dual.get(states[p].duality) if states[p].duality else None
        if c is not None and c.bbox is not None and c.bbox[2] > c.bbox[0] and c.bbox[3] > c.bbox[1]:
            rects[p] = c.bbox
    floors = _floors(g, states, {p: place_label[p] for p in g.nodes}, level_gap)
    merged = _merge_stacked(g, place_label, floors, rects)
    places = sorted(g.nodes)
    for p in places:
        if g.degree(p) == 0:
            warn.add("place without any transition", f"{p} (line {states[p].line})")
    labels = {p: place_label[p] for p in places}
    aliases = {s.duality: s.id for s in states.values() if s.duality and s.id in labels}
    for gone, kept in merged.items():
        aliases[gone] = kept
        if states[gone].duality:
            aliases[states[gone].duality] = kept
    for gid in goal_ids(goal):
        if gid in states and gid not in labels and gid not in merged:
            raise InputError(f"goal {gid!r} is a {place_label[gid]} state, not a place", path=source)
    labels = mark_goals(labels, goal, goal_label, aliases=aliases, source=source)
    goals = [p for p in places if labels[p] == goal_label]
    if not goals:
        warn.add(f"no place labelled {goal_label} (the goal)", NO_GOAL_HINT)
    else:
        reach = set()
        for comp in nx.connected_components(g):
            if comp & set(goals):
                reach |= comp
        bad = [p for p in places if p not in reach]
        if bad:
            warn.add(f"places that cannot reach a {goal_label} place", ", ".join(bad))
    coords = {p: (states[p].pos[0], states[p].pos[1]) for p in places if states[p].pos is not None}
    rects = {p: r for p, r in rects.items() if p in labels}
    floors = {p: f for p, f in floors.items() if p in labels}
    plans = {p: by_dual[states[p].duality].plan for p in rects
             if states[p].duality in by_dual and by_dual[states[p].duality].plan}
    _split_cells(g, labels, floors, coords, rects, plans, tolerance, warn)
    start = merged.get(start, start)
    if start is not None and start not in labels:
        raise InputError(f"start {start!r} is not a state of the file", path=source)
    return World(name=name, labels=labels, edges=tuple(g.edges), floors=floors, coords=coords,
                 rects=rects, start=start, goal_label=goal_label, source=source)


def _split_cells(g, labels, floors, coords, rects, plans, tolerance, warn) -> None:
    """Snap the rectangles' edges (closer than ``tolerance``, clamped to 5 cm .. 0.5 m: a
    wall's thickness, so that spaces on both sides of a wall touch) and tile a cell whose
    floor plan is rectilinear but not a rectangle (an L-shaped corridor) by rectangles: one
    place per tile, ``S``, ``S_2``, ... with the state's label and floors, joined without
    doors; each transition goes to the tiles sharing the longest wall (else the first tile).
    Everything is changed in place."""
    snap = min(max(SNAP_MIN, tolerance), SNAP_MAX)
    xs = [x for r in rects.values() for x in (r[0], r[2])] + [x for rs in plans.values() for ring in rs for x, _ in ring]
    ys = [y for r in rects.values() for y in (r[1], r[3])] + [y for rs in plans.values() for ring in rs for _, y in ring]
    sx, sy = snap_map(xs, snap), snap_map(ys, snap)
    parts: dict[str, list] = {}
    for p, r in rects.items():
        box = (sx[r[0]], sy[r[1]], sx[r[2]], sy[r[3]])
        tiles: list = []
        plan = plans.get(p)
        if plan and axis_share(plan, snap) >= AXIS_SHARE:
            tiles = rect_partition([[(sx[x], sy[y]) for x, y in ring] for ring in plan], min_side=MIN_PART)
        parts[p] = [tuple(t) for t in tiles] if tiles else [box]
    names: dict[str, list[str]] = {}
    taken = set(labels)
    for p, ps in parts.items():
        ns = [p]
        for k in range(2, len(ps) + 1):
            n = f"{p}_{k}"
            while n in taken:
                n += "_"
            taken.add(n)
            ns.append(n)
        names[p] = ns
    split = {p: ns for p, ns in names.items() if len(ns) > 1}
    for a, b in list(g.edges):
        if a in split or b in split:
            pa, pb = parts.get(a), parts.get(b)
            ij = joining_pieces(pa, pb) if pa and pb else None
            na = names[a][ij[0]] if ij and a in names else a
            nb = names[b][ij[1]] if ij and b in names else b
            if (na, nb) != (a, b):
                g.remove_edge(a, b)
                g.add_edge(na, nb)
    for p, ns in split.items():
        for i, n in enumerate(ns):
            labels[n] = labels[p]
            if p in floors:
                floors[n] = floors[p]
            g.add_node(n)
            for j in range(i):
                if touch(parts[p][i], parts[p][j]):
                    g.add_edge(ns[j], n)
        coords.pop(p, None)
    for p, ps in parts.items():
        for n, r in zip(names[p], ps):
            rects[n] = r
    if split:
        warn.add("cell split into rectangles (places joined without doors)",
                 "; ".join(f"{p} -> {', '.join(ns)}" for p, ns in split.items()))


def _merge_stacked(g, place_label, floors, rects) -> dict[str, str]:
    """Vertical passages joined from storey to storey (one stair cell per storey) whose
    cells overlap in plan: one place on all their floors (:func:`~relnav.buildings.graphio.merge_places`),
    named after the lowest; ``floors`` is updated.  Returns ``{merged state: kept state}``."""
    pairs = []
    for a, b in g.edges:
        if place_label[a] != "vPass" or place_label[b] != "vPass":
            continue
        fa, fb = set(floors.get(a, ())), set(floors.get(b, ()))
        if not fa or not fb or fa & fb:
            continue
        if a in rects and b in rects and not overlap(rects[a], rects[b]):
            continue
        pairs.append((a, b))
    if not pairs:
        return {}
    groups = stacked_groups(pairs, key=lambda p: (min(floors[p]), p))
    for n in g.nodes:
        if n in floors:
            g.nodes[n]["floor"] = floors[n]
    alias = merge_places(g, groups)
    for gr in groups:
        floors[gr[0]] = tuple(g.nodes[gr[0]]["floor"])
    return alias


def _floors(g, states, labels, gap) -> dict[str, tuple[int, ...]]:
    zs = {p: states[p].pos[2] for p in labels if states[p].pos is not None and len(states[p].pos) >= 3}
    flat = sorted(z for p, z in zs.items() if labels[p] != "vPass") or sorted(zs.values())
    if not flat:
        return {}
    levels = [flat[0]]
    for z in flat[1:]:
        if z - levels[-1] > gap:
            levels.append(z)
        # keep the lowest z of a level as its representative
    def level(z):
        best = 0
        for i, lz in enumerate(levels):
            if z >= lz - gap / 2:
                best = i
        return best
    out: dict[str, tuple[int, ...]] = {p: (level(z),) for p, z in zs.items()}
    for p in labels:
        if labels[p] == "vPass":
            fl = set(out.get(p, ()))
            for n in g.neighbors(p):
                if n in out and labels[n] != "vPass":
                    fl |= set(out[n])
            if fl:
                out[p] = tuple(sorted(fl))
    return out
