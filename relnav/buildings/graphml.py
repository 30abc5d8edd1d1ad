"""Reading GraphML as the GraphML primer defines its attributes, with yEd's extension.

A GraphML attribute is declared by a ``<key>`` (``attr.name``, ``attr.type``, ``for``, an
optional ``<default>``); an element's value for it is the content of its own ``<data
key=...>``, else the key's ``<default>``, else undefined (the GraphML primer, section 2.4).

yEd writes what it draws into keys of its own, declared with ``yfiles.type`` and no
``attr.name`` (``nodegraphics``: a ``y:ShapeNode``, ``y:GenericNode``, ... with the
``y:Geometry`` and the ``y:NodeLabel`` texts), beside the GraphML attributes a user declares
in its properties manager.  So a node's visible ``y:NodeLabel`` is data of the
``nodegraphics`` key, not of a key named ``label``: it never overrides that key's ``<data>``
or ``<default>``.  Only where the ``label`` attribute is undefined (no such key, or no data and
no default) is the visible text used as the label, and likewise the centre of the
``y:Geometry`` (its y negated: yEd's y axis points down) for undefined ``x``/``y``.

networkx reads the file (types, defaults, nested graphs); a first pass with expat refuses DTDs
and entity declarations, as the other XML importers do, and records per node which keys it
has ``<data>`` for and what yEd drew.
"""
from __future__ import annotations

import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import networkx as nx

from ..errors import InputError
from . import xmlsafe

NS_GRAPHML = "http://graphml.graphdrawing.org/xmlns"
NS_Y = "http://www.yworks.com/xml/graphml"


@dataclass
class _Key:
    id: str
    domain: str             # the key's ``for``: node, edge, graph, all, ...
    name: str | None        # ``attr.name`` (None for yEd's own keys)
    yfiles: str | None      # ``yfiles.type``


@dataclass
class _NodeScan:
    data: dict[str, str] = field(default_factory=dict)     # key id -> the text of the node's <data>
    label: str | None = None                                # the first y:NodeLabel text
    geometry: dict[str, str] | None = None                  # the first y:Geometry's attributes


def scan(raw: bytes, source: str) -> tuple[dict[str, _Key], dict[str, _NodeScan]]:
    """The keys and, per node id, its ``<data>`` texts and yEd drawing (expat; DTDs refused)."""
    keys: dict[str, _Key] = {}
    nodes: dict[str, _NodeScan] = {}
    stack: list[tuple[str, str]] = []           # (namespace, local name) of the open elements
    node_ids: list[str | None] = []             # the open <node> elements' ids
    cur: dict[str, Any] = {"data": None, "text": [], "label": None}
    p = xml.parsers.expat.ParserCreate(namespace_separator=" ")

    def split(name):
        ns, _, local = name.rpartition(" ")
        return ns, local

    def start(name, attrs):
        ns, local = split(name)
        parent = stack[-1] if stack else None
        stack.append((ns, local))
        if ns == NS_GRAPHML and local == "key":
            kid = attrs.get("id")
            if kid is not None:
                keys[kid] = _Key(kid, attrs.get("for", "all"), attrs.get("attr.name"), attrs.get("yfiles.type"))
        elif ns == NS_GRAPHML and local == "node":
            nid = attrs.get("id")
            node_ids.append(nid)
            if nid is not None:
                nodes.setdefault(nid, _NodeScan())
        elif ns == NS_GRAPHML and local == "data" and parent == (NS_GRAPHML, "node") and node_ids[-1] is not None:
            cur["data"] = (node_ids[-1], attrs.get("key"), len(stack))
            cur["text"] = []
        elif ns == NS_Y and cur["data"] is not None:
            n = nodes[cur["data"][0]]
            if local == "NodeLabel" and n.label is None and cur["label"] is None:
                cur["label"] = (len(stack), [])
            elif local == "Geometry" and n.geometry is None:
                n.geometry = dict(attrs)

    def text(data):
        d = cur["data"]
        if d is not None and len(stack) == d[2]:
            cur["text"].append(data)
        lab = cur["label"]
        if lab is not None and len(stack) == lab[0]:
            lab[1].append(data)

    def end(name):
        ns, local = split(name)
        depth = len(stack)
        stack.pop()
        lab = cur["label"]
        if lab is not None and depth == lab[0]:
            nodes[cur["data"][0]].label = "".join(lab[1])
            cur["label"] = None
        d = cur["data"]
        if d is not None and depth == d[2]:
            nid, key, _ = d
            if key is not None:
                nodes[nid].data.setdefault(key, "".join(cur["text"]))
            cur["data"] = None
        if ns == NS_GRAPHML and local == "node":
            node_ids.pop()

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.CharacterDataHandler = text
    xmlsafe.parse(p, raw, source=source, what="GraphML")
    return keys, nodes


def read_graphml(path: str | Path) -> nx.Graph:
    """The graph of a GraphML file, every node's attributes as the GraphML primer defines them
    (its ``<data>``, else the key's ``<default>``), yEd's drawing used only for an undefined
    ``label``, ``x`` or ``y`` (see the module docstring).  :class:`InputError` naming the file
    (and line) for what cannot be read."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read graph file: {exc.strerror or exc}", path=str(p)) from None
    keys, scanned = scan(raw, str(p))
    try:
        g = nx.parse_graphml(raw)
    except Exception as exc:  # networkx / expat raise several types for malformed files
        raise InputError(f"not a readable GraphML file: {exc}", path=str(p)) from None
    if isinstance(g, (nx.MultiGraph, nx.MultiDiGraph)):
        g = nx.DiGraph(g) if g.is_directed() else nx.Graph(g)
    defaults = g.graph.pop("node_default", None) or {}
    g.graph.pop("edge_default", None)
    by_name: dict[str, list[str]] = {}
    for k in keys.values():
        if k.name is not None and k.domain in ("node", "all"):
            by_name.setdefault(k.name, []).append(k.id)
    for n, attrs in g.nodes(data=True):
        node = scanned.get(str(n), _NodeScan())
        for name in ("label", "x", "y"):       # networkx puts yEd's drawing under these names
            attrs.pop(name, None)
        for name in {"label", "x", "y"} | set(defaults):
            own = [node.data[k] for k in by_name.get(name, ()) if k in node.data]
            if own:
                attrs[name] = own[0].strip() if name in ("label", "x", "y") else attrs.get(name, own[0])
            elif name in defaults:
                attrs.setdefault(name, defaults[name])
        drawn = _drawn(node)
        for name, value in drawn.items():
            attrs.setdefault(name, value)
    return g


def _drawn(node: _NodeScan) -> dict[str, Any]:
    """What yEd drew for a node: its first label's text and its geometry's centre (y up)."""
    out: dict[str, Any] = {}
    if node.label is not None and node.label.strip():
        out["label"] = node.label.strip()
    geo = node.geometry
    if geo is not None:
        try:
            x, y = float(geo["x"]), float(geo["y"])
            w, h = float(geo.get("width", 0)), float(geo.get("height", 0))
        except (KeyError, ValueError):
            return out
        out["x"], out["y"] = x + w / 2, -(y + h / 2)
    return out
