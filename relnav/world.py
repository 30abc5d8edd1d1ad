"""Buildings as data: places with one type label, symmetric doors, optional geometry.

A :class:`World` is the Python view of a world file.  A world file is a list of
Prolog facts (read by the safe loader, never consulted)::

    world(hotel_h).              % optional name
    ro(r5). hPass(r4). vPass(r2). eExit(r3). main(r1).   % one label per place
    con(r4, r5).                 % a door; symmetric, one direction suffices
    floor(r4, 1).                % optional: floor number (vertical passages may list several)
    pos(r4, 12.0, 3.5).          % optional: centre of the place in metres
    rect(r4, 10.0, 2.0, 14.0, 5.0).  % optional: axis-aligned extent x0,y0,x1,y1
    start(r5).                   % optional: default start place
    goal_label(main).            % optional: the label the robot must reach (default main)
    success_probability(0.9).    % optional: overrides the domain's action success probability

The vocabulary is :data:`WORLD_FACTS` (its one definition), and a file is
checked against it as it is read (:func:`relnav.loading.read_world`; every
error names the file and the line):

* place names are atoms (``ro(7)`` is rejected: write ``ro('7')``); a place
  has one label; every place another fact names is declared by a label fact;
  a door joins two different places; a file declares at least one place;
* ``floor/2`` takes an integer within :data:`FLOOR_BOUND`; ``pos/3`` and
  ``rect/5`` finite numbers (integers become floats), at most one of each per
  place (``pos/3`` wins over the centre of ``rect/5``);
* ``goal_label/1`` names one of the labels; ``success_probability/1`` is a
  number p with 0 < p <= 1; ``world/1``, ``start/1``, ``goal_label/1`` and
  ``success_probability/1`` are stated at most once;
* repeating a fact (``ro(a). ro(a).``, ``con(a, b). con(b, a).``) means
  nothing more than stating it once;
* the safe reader's rules hold as for every data file: no directives or
  rules, no variables, no ``'$VAR'/1`` terms or dicts, and the bounds of
  ``relnav_read:read_limit/2`` on depth, size and integer digits.

The place vocabulary is the paper's: ``ro`` (room), ``hPass`` (horizontal
passage: corridor, hall), ``vPass`` (vertical passage: stairs, elevator),
``eExit`` (emergency exit), ``main`` (entrance hall).  Offices, hotels with
several floors and imported IndoorGML maps all use these five labels.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from itertools import chain, islice, starmap
from operator import eq, lt
from typing import Iterable, Mapping

import networkx as nx

from .errors import InputError

#: The place labels, in the order used for reports.
LABELS: tuple[str, ...] = ("ro", "hPass", "vPass", "eExit", "main")

#: The vocabulary of a world file, its one definition: fact name -> the kinds of its
#: arguments.  ``place`` is an atom naming a place that a label fact declares (a number
#: is not a place name: write ``'7'``); ``floor`` an integer from ``-FLOOR_BOUND`` to
#: ``FLOOR_BOUND``; ``number`` a finite integer or float; ``label`` one of :data:`LABELS`;
#: ``probability`` a number p with 0 < p <= 1; ``name`` an atom.
WORLD_FACTS: dict[str, tuple[str, ...]] = {
    **{label: ("place",) for label in LABELS},
    "con": ("place", "place"),
    "floor": ("place", "floor"),
    "pos": ("place", "number", "number"),
    "rect": ("place", "number", "number", "number", "number"),
    "start": ("place",),
    "goal_label": ("label",),
    "success_probability": ("probability",),
    "world": ("name",),
}

#: Facts a world file may state at most once.
WORLD_SINGLE_FACTS: tuple[str, ...] = ("start", "goal_label", "success_probability", "world")

#: Floors are integers of at most this magnitude.
FLOOR_BOUND = 1_000_000


def world_vocabulary_text() -> str:
    """The world vocabulary as error messages list it."""
    others = ", ".join(f"{n}/{len(k)}" for n, k in WORLD_FACTS.items() if n not in LABELS)
    return f"labels {', '.join(LABELS)} (one argument each); {others}"


@dataclass(frozen=True)
class World:
    """An annotated topological map of a building.

    ``labels`` maps every place to one label of :data:`LABELS`; ``edges`` holds
    each door once as a sorted pair; ``floors`` maps a place to the floors it is
    on (a vertical passage may be on several); ``coords`` and ``rects`` are
    optional geometry.  Places and labels are Prolog atoms given as ``str``.
    """

    name: str
    labels: Mapping[str, str]
    edges: tuple[tuple[str, str], ...]
    floors: Mapping[str, tuple[int, ...]] = field(default_factory=dict)
    coords: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    rects: Mapping[str, tuple[float, float, float, float]] = field(default_factory=dict)
    start: str | None = None
    goal_label: str = "main"
    success_probability: float | None = None
    source: str | None = None

    def __post_init__(self) -> None:
        labels = self.labels
        if not set(labels.values()) <= set(LABELS):
            for place, label in labels.items():
                if label not in LABELS:
                    raise InputError(f"place {place!r} has label {label!r}, not one of {', '.join(LABELS)}",
                                     path=self.source)
        edges = self.edges
        ends = set(chain.from_iterable(edges))
        if not ends <= labels.keys() or any(starmap(eq, edges)):
            for a, b in edges:
                for p in (a, b):
                    if p not in labels:
                        raise InputError(f"con({a}, {b}) names undeclared place {p!r}", path=self.source)
                if a == b:
                    raise InputError(f"con({a}, {b}) connects a place to itself", path=self.source)
        if not (all(starmap(lt, edges)) and all(map(lt, edges, islice(edges, 1, None)))):
            norm = {(a, b) if a <= b else (b, a) for a, b in edges}
            object.__setattr__(self, "edges", tuple(sorted(norm)))
        elif not isinstance(edges, tuple):
            object.__setattr__(self, "edges", tuple(edges))
        for p in (self.floors.keys() | self.coords.keys() | self.rects.keys()) - labels.keys():
            raise InputError(f"geometry or floor given for undeclared place {p!r}", path=self.source)
        if self.start is not None and self.start not in labels:
            raise InputError(f"start({self.start}) names an undeclared place", path=self.source)

    # -- queries -----------------------------------------------------------
    @property
    def places(self) -> list[str]:
        """All places, sorted."""
        return sorted(self.labels)

    def graph(self) -> nx.Graph:
        """The door graph (undirected), nodes carry ``label`` and, when known, ``floor`` and ``pos``."""
        g = nx.Graph()
        for p in self.places:
            attrs = {"label": self.labels[p]}
            if p in self.floors:
                attrs["floor"] = min(self.floors[p])
            if p in self.coords:
                attrs["pos"] = self.coords[p]
            g.add_node(p, **attrs)
        g.add_edges_from(self.edges)
        return g

    def neighbours(self, place: str) -> list[str]:
        """Places one door away from ``place``, sorted (from an index built on first use)."""
        return list(self._adjacency().get(place, ()))

    def _adjacency(self) -> dict[str, tuple[str, ...]]:
        adj = self.__dict__.get("_adj")
        if adj is None:
            lists: dict[str, list[str]] = {}
            for a, b in self.edges:
                lists.setdefault(a, []).append(b)
                lists.setdefault(b, []).append(a)
            adj = {p: tuple(sorted(ns)) for p, ns in lists.items()}
            object.__setattr__(self, "_adj", adj)
        return adj

    def goals(self) -> list[str]:
        """Places carrying the goal label."""
        return [p for p in self.places if self.labels[p] == self.goal_label]

    def lowest_floor(self, place: str) -> int:
        """The lowest floor ``place`` is on; 0 when no floor is declared."""
        fl = self.floors.get(place)
        return min(fl) if fl else 0

    # -- conversion ----------------------------------------------------------
    @classmethod
    def from_facts(cls, facts: Iterable[tuple[str, tuple]], *, name: str | None = None,
                   source: str | None = None) -> "World":
        """Build a world from ``(functor, args)`` pairs as the safe loader returns them.

        Raises :class:`InputError` on facts outside the world vocabulary.
        """
        labels: dict[str, str] = {}
        edges: list[tuple[str, str]] = []
        floors: dict[str, list[int]] = {}
        coords: dict[str, tuple[float, float]] = {}
        rects: dict[str, tuple[float, float, float, float]] = {}
        start = None
        goal_label = "main"
        prob = None
        wname = name
        for functor, args in facts:
            key = (functor, len(args))
            if len(WORLD_FACTS.get(functor, ())) != len(args):
                raise InputError(f"{functor}/{len(args)} is not part of the world vocabulary "
                                 f"(allowed: {world_vocabulary_text()})", path=source)
            if functor in LABELS:
                p = str(args[0])
                if p in labels and labels[p] != functor:
                    raise InputError(f"place {p!r} has two labels: {labels[p]} and {functor}", path=source)
                labels[p] = functor
            elif key == ("con", 2):
                edges.append((str(args[0]), str(args[1])))
            elif key == ("floor", 2):
                floors.setdefault(str(args[0]), []).append(int(args[1]))
            elif key == ("pos", 3):
                coords[str(args[0])] = (float(args[1]), float(args[2]))
            elif key == ("rect", 5):
                rects[str(args[0])] = tuple(float(a) for a in args[1:])  # type: ignore[assignment]
            elif key == ("start", 1):
                start = str(args[0])
            elif key == ("goal_label", 1):
                goal_label = str(args[0])
            elif key == ("success_probability", 1):
                prob = float(args[0])
            elif key == ("world", 1):
                wname = wname or str(args[0])
        for p, r in rects.items():
            coords.setdefault(p, ((r[0] + r[2]) / 2, (r[1] + r[3]) / 2))
        return cls(name=wname or "world", labels=labels, edges=tuple(edges),
                   floors={p: tuple(sorted(set(f))) for p, f in floors.items()},
                   coords=coords, rects=rects, start=start, goal_label=goal_label,
                   success_probability=prob, source=source)

    def to_prolog(self) -> str:
        """The world as a world file (facts only), readable by the safe loader.

        Reading it back gives the same world: ``rect/5`` for every rectangle and
        ``pos/3`` for every position that is not the centre of its place's
        rectangle (a reader takes that centre when no ``pos/3`` is given).
        """
        from .prolog_text import atom  # local import: prolog_text is tiny and pure

        lines = [f"% relnav world file: {self.name}", f"world({atom(self.name)}).", ""]
        for p in self.places:
            lines.append(f"{self.labels[p]}({atom(p)}).")
        lines.append("")
        for a, b in self.edges:
            lines.append(f"con({atom(a)}, {atom(b)}).")
        if self.floors:
            lines.append("")
            for p in self.places:
                for f in self.floors.get(p, ()):
                    lines.append(f"floor({atom(p)}, {f}).")
        if self.rects:
            lines.append("")
            for p in self.places:
                if p in self.rects:
                    x0, y0, x1, y1 = (float(c) for c in self.rects[p])
                    lines.append(f"rect({atom(p)}, {x0!r}, {y0!r}, {x1!r}, {y1!r}).")
        pos = []
        for p in self.places:
            if p in self.coords:
                x, y = (float(c) for c in self.coords[p])
                r = self.rects.get(p)
                if r is None or (x, y) != ((float(r[0]) + float(r[2])) / 2, (float(r[1]) + float(r[3])) / 2):
                    pos.append(f"pos({atom(p)}, {x!r}, {y!r}).")
        if pos:
            lines.append("")
            lines += pos
        lines.append("")
        if self.start is not None:
            lines.append(f"start({atom(self.start)}).")
        if self.goal_label != "main":
            lines.append(f"goal_label({atom(self.goal_label)}).")
        if self.success_probability is not None:
            lines.append(f"success_probability({float(self.success_probability)!r}).")
        return "\n".join(lines) + "\n"
