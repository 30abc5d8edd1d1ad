"""Reading GraphML as the GraphML primer and schema define it, with yEd's extension.

Attributes.  A ``<key>`` declares one (``id``, ``attr.name``, ``attr.type`` -- ``boolean``,
``int``, ``long``, ``float``, ``double`` or ``string``, the schema's default --, ``for`` --
``node``, ``edge``, ``graph``, ..., or ``all``, the schema's default -- and an optional
``<default>``).  An element's value is the content of its own ``<data key=...>``, else the
``<default>`` of a key declared for its kind of element or for ``all``, else undefined (the
GraphML primer, section 2.4).  Node attributes become the node's, edge attributes the edge's,
the top ``<graph>``'s the graph's (``name``, ``start``, ``goal_label``).

A ``<data key>`` is resolved by the id and the kind of its element: a key declared for that
kind, else one for ``all`` (rustworkx gives a node key and an edge key the same id).  One id
declared twice for one kind with one ``attr.name`` is one key of the wider type (string >
double > float > long > int > boolean), as networkx writes an attribute of mixed types with
``named_key_ids``; with two names it is an error naming both lines.  A ``<data>`` naming a
key declared only for another kind, which the schema does not allow, is kept with a warning,
as networkx reads it.  ``attr.type="integer"`` (Gephi) is ``int``; another type outside the
schema (``yfiles``, ...) is read as ``string`` with a warning, unless relnav reads the
attribute (:data:`READ`), where it is an error.

yEd writes what it draws into keys of its own, declared with ``yfiles.type`` and no
``attr.name`` (``nodegraphics``: a ``y:ShapeNode``, ``y:GenericNode``, ... with the
``y:Geometry`` and the ``y:NodeLabel`` texts), beside the GraphML attributes a user declares
in its properties manager.  So a node's visible text is data of the ``nodegraphics`` key, not
of a key named ``label``: it never overrides that key's ``<data>`` or ``<default>``.  Only
where ``label`` is undefined is the first non-empty ``y:NodeLabel`` text the label; and only
where the node has no position of its own (none of ``x``, ``y``, ``pos``) is the centre of
the ``y:Geometry`` (its y negated: yEd's y axis points down) its ``x``/``y``.  A node with
one of ``x``/``y`` and neither the other nor ``pos`` is an error.

Nesting.  A node holding a nested ``<graph>`` (a yEd group or folder node,
``yfiles.foldertype="group"``/``"folder"``, written with its members inside it) is a container,
not a place: the nodes inside it are the places, and it is skipped with a warning, as are
edges to it.

Structure errors name the file and the element's line: a file with no ``<graph>`` or
several, a ``<key>``, ``<node>`` or ``<edge>`` without the attributes the schema requires, a
``<data>`` naming no declared key, a key id declared twice for one kind with two names, a
node declared twice, an edge naming an undeclared node, a hyperedge, a value that is not of
its key's type.  An edge ``directed="true"`` in an undirected graph is used both ways, with a
warning (as a directed graph's one-way edges are).

The file is read in one pass with expat, which refuses DTDs and entity declarations, as the
other XML importers do.
"""
from __future__ import annotations

import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import networkx as nx

from ..errors import InputError
from . import xmlsafe
from .diagnostics import WarningCollector

NS_GRAPHML = "http://graphml.graphdrawing.org/xmlns"
NS_Y = "http://www.yworks.com/xml/graphml"

_BOOL = {"true": True, "1": True, "false": False, "0": False}

#: The kinds of element a ``<data>`` belongs to, as a key's ``for`` names them.
KINDS = ("node", "edge", "graph")

#: The attributes relnav reads, per kind of element (a key of an unknown attr.type for one
#: of them is an error; for any other it is read as a string).
READ = {"node": frozenset({"label", "floor", "x", "y", "pos", "rect"}),
        "edge": frozenset(),
        "graph": frozenset({"name", "start", "goal_label"})}

#: attr.type from narrowest to widest: a key declared twice (one id, one kind, one name)
#: has the wider type, as networkx's writer picks it for mixed values.
WIDTH = ("boolean", "int", "long", "float", "double", "string")

#: attr.type names outside the schema that writers use, read as the schema type.
ALIASES = {"integer": "int"}      # Gephi; networkx reads it as int

#: attr.type -> (conversion of the text, what a value must be, for messages)
TYPES: dict[str, tuple[Callable[[str], Any], str]] = {
    "string": (str, "a text"),
    "int": (lambda t: int(t.strip()), "an integer"),
    "long": (lambda t: int(t.strip()), "an integer"),
    "float": (float, "a number"),
    "double": (float, "a number"),
    "boolean": (lambda t: _BOOL[t.strip().lower()], "true or false"),
}


@dataclass
class Key:
    id: str
    domain: str             # the key's ``for``: node, edge, graph, all, ...
    name: str | None        # ``attr.name`` (None for yEd's own keys)
    type: str               # ``attr.type``
    yfiles: str | None      # ``yfiles.type``
    line: int
    default: str | None = None


@dataclass
class Element:
    """A ``<node>``, ``<edge>`` or the top ``<graph>``: its ``<data>`` and what yEd drew."""
    kind: str                                                    # node, edge or graph
    what: str                                                    # "node 'a'", "edge a-b", "the graph"
    line: int | None
    data: dict[str, tuple[str, int]] = field(default_factory=dict)   # key id -> (text, line)
    label: str | None = None                 # the first non-empty y:NodeLabel text
    geometry: dict[str, str] | None = None   # the first y:Geometry's attributes
    group: bool = False                      # holds a nested graph or is a yEd group/folder


@dataclass
class Document:
    keys: dict[tuple[str, str], Key]                      # (id, for) -> key
    nodes: dict[str, Element]
    edges: list[tuple[str, str, str | None, Element]]     # (source, target, directed, element)
    graph: Element
    directed: bool
    warnings: list[tuple[str, str]] = field(default_factory=list)    # (message, item)
    #: per kind: key id -> the key a <data> of that kind with that id stands for
    resolve: dict[str, dict[str, Key]] = field(default_factory=dict)
    #: per kind: (attr.name, value) of the keys with a <default> (the first per name)
    defaults: dict[str, list[tuple[str, Any]]] = field(default_factory=dict)


def scan(raw: bytes, source: str) -> Document:
    """The keys, nodes, edges and top graph of a GraphML file (expat; DTDs refused)."""
    keys: dict[tuple[str, str], Key] = {}
    warnings: list[tuple[str, str]] = []
    nodes: dict[str, Element] = {}
    edges: list[tuple[str, str, str | None, Element]] = []
    refs: list[tuple[Element, str, int]] = []          # every <data>: (owner, key, line)
    stack: list[tuple[str, str]] = []                   # (namespace, local name) of the open elements
    owners: list[Element | None] = []                   # the open node/edge/graph elements
    top: dict[str, Any] = {"graph": None, "directed": False}
    cur: dict[str, Any] = {"data": None, "text": [], "label": None, "default": None, "key": None}
    p = xml.parsers.expat.ParserCreate(namespace_separator=" ")

    def fail(msg, line=None):
        raise InputError(msg, path=source, line=line or p.CurrentLineNumber)

    def split(name):
        ns, _, local = name.rpartition(" ")
        return ns, local

    def start(name, attrs):
        ns, local = split(name)
        parent = stack[-1][1] if stack and stack[-1][0] in (NS_GRAPHML, "") else None   # GraphML's
        stack.append((ns, local))
        line = p.CurrentLineNumber
        if ns in (NS_GRAPHML, ""):             # files written without the namespace are read too
            if local == "key":
                kid = attrs.get("id")
                if kid is None:
                    fail("a <key> without an id (GraphML requires one: <data key=...> names it)")
                dom, name = attrs.get("for", "all"), attrs.get("attr.name")
                typ = attrs.get("attr.type", "string")
                typ = ALIASES.get(typ, typ)
                if typ not in TYPES:
                    reads = READ.get(dom, READ["node"] | READ["graph"] if dom == "all" else frozenset())
                    if name in reads:
                        fail(f"key {kid!r}: attr.type={typ!r} is not a GraphML type ({', '.join(TYPES)}), "
                             f"and relnav reads its attribute {name!r}")
                    warnings.append(("keys of an attr.type outside GraphML read as strings",
                                     f"{kid!r} attr.type={typ!r} (line {line})"))
                    typ = "string"
                prev = keys.get((kid, dom))
                if prev is None:
                    keys[(kid, dom)] = cur["key"] = Key(kid, dom, name, typ, attrs.get("yfiles.type"), line)
                elif prev.name != name:
                    fail(f"key {kid!r} for {dom!r} is declared twice with different attr.name: "
                         f"{prev.name!r} at line {prev.line}, {name!r} at line {line}")
                else:
                    prev.type = max(prev.type, typ, key=WIDTH.index)
                    cur["key"] = prev
            elif local == "default" and parent == "key":
                cur["default"] = (cur["key"], len(stack), [])
            elif local == "graph":
                if parent == "graphml":
                    if top["graph"] is not None:
                        fail(f"a second top-level <graph> (the first at line {top['graph'].line}): "
                             f"relnav imports one building, one graph, per file")
                    top["graph"] = Element("graph", "the graph", line)
                    top["directed"] = attrs.get("edgedefault") == "directed"
                    owners.append(top["graph"])
                else:
                    if parent == "node" and owners and owners[-1] is not None:
                        owners[-1].group = True
                    owners.append(None)
            elif local == "node":
                nid = attrs.get("id")
                if nid is None:
                    fail("a <node> without an id (GraphML requires one: edges name nodes by it)")
                if nid in nodes:
                    fail(f"node {nid!r} is declared twice (first at line {nodes[nid].line})")
                n = nodes[nid] = Element("node", f"node {nid!r}", line)
                n.group = attrs.get("yfiles.foldertype") in ("group", "folder")
                owners.append(n)
            elif local == "edge":
                src, dst = attrs.get("source"), attrs.get("target")
                if src is None or dst is None:
                    fail(f"an <edge> without a {'source' if src is None else 'target'} "
                         f"(GraphML requires both)")
                e = Element("edge", f"edge {src}-{dst}", line)
                edges.append((src, dst, attrs.get("directed"), e))
                owners.append(e)
            elif local == "hyperedge":
                fail("a <hyperedge>: relnav reads edges of two ends (<edge source=... target=...>)")
            elif local == "data":
                owner = owners[-1] if parent in ("node", "edge", "graph") and owners else None
                kid = attrs.get("key")
                if kid is None:
                    where = f"{owner.what}: " if owner is not None else ""
                    fail(f"{where}a <data> without a key attribute (GraphML requires one)")
                if owner is not None:
                    refs.append((owner, kid, line))
                    cur["data"] = (owner, kid, len(stack), line)
                    cur["text"] = []
        elif ns == NS_Y and cur["data"] is not None:
            owner = cur["data"][0]
            if local == "NodeLabel" and owner.label is None and cur["label"] is None:
                cur["label"] = (len(stack), [])
            elif local == "Geometry" and owner.geometry is None:
                owner.geometry = dict(attrs)

    def text(data):
        d = cur["data"]
        if d is not None and len(stack) == d[2]:
            cur["text"].append(data)
        lab = cur["label"]
        if lab is not None and len(stack) == lab[0]:
            lab[1].append(data)
        dflt = cur["default"]
        if dflt is not None and len(stack) == dflt[1]:
            dflt[2].append(data)

    def end(name):
        ns, local = split(name)
        depth = len(stack)
        stack.pop()
        lab = cur["label"]
        if lab is not None and depth == lab[0]:
            t = "".join(lab[1]).strip()
            if t:
                cur["data"][0].label = t
            cur["label"] = None
        d = cur["data"]
        if d is not None and depth == d[2]:
            owner, key, _, line = d
            owner.data.setdefault(key, ("".join(cur["text"]), line))
            cur["data"] = None
        dflt = cur["default"]
        if dflt is not None and depth == dflt[1]:
            if dflt[0].default is None:      # a repeated key keeps the first <default>
                dflt[0].default = "".join(dflt[2])
            cur["default"] = None
        if ns in (NS_GRAPHML, "") and local in ("node", "edge", "graph"):
            owners.pop()

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.CharacterDataHandler = text
    xmlsafe.parse(p, raw, source=source, what="GraphML")
    if top["graph"] is None:
        raise InputError("no <graph> in the file (a GraphML file holds its graph in <graphml><graph>)",
                         path=source)
    resolve = {kind: {k.id: k for k in keys.values() if k.domain == "all"} for kind in KINDS}
    for kind in KINDS:
        resolve[kind].update((k.id, k) for k in keys.values() if k.domain == kind)
    anywhere: dict[str, Key] = {}
    for k in keys.values():
        anywhere.setdefault(k.id, k)
    for owner, kid, line in refs:
        if kid in resolve[owner.kind]:
            continue
        k = anywhere.get(kid)
        if k is None:
            known = ", ".join(sorted({i for i, _d in keys})) or "none"
            raise InputError(f"{owner.what}: <data key={kid!r}> names no declared <key> (declared: {known})",
                             path=source, line=line)
        # The schema allows only keys declared for the element's kind (or all); networkx,
        # igraph and yEd read such data all the same, so it is kept, as theirs.
        warnings.append(("<data> for a key declared for another kind of element kept",
                         f"{owner.what} key {kid!r} (for={k.domain!r}, line {line})"))
        resolve[owner.kind][kid] = k
    defaults: dict[str, list[tuple[str, Any]]] = {}
    for kind in KINDS:
        seen: dict[str, Any] = {}
        for k in keys.values():
            if k.domain in (kind, "all") and k.name is not None and k.default is not None:
                v = _value(k, k.default, None, None, source, True)
                seen.setdefault(k.name, v)
        defaults[kind] = list(seen.items())
    for k in keys.values():
        if k.default is not None:
            _value(k, k.default, None, None, source, True)
    return Document(keys, nodes, edges, top["graph"], top["directed"], warnings, resolve, defaults)


def _value(key: Key, text: str, owner: Element | None, line: int | None, source: str, default: bool) -> Any:
    conv, must = TYPES[key.type]
    try:
        v = conv(text)
    except (ValueError, KeyError, OverflowError):
        what = f"the <default> of key {key.id!r}" if default or owner is None else f"{owner.what}: {key.name!r}"
        raise InputError(f"{what} is {text[:40]!r}, not {must} (key {key.id!r} has attr.type {key.type})",
                         path=source, line=key.line if default else line) from None
    return v.strip() if key.name == "label" and isinstance(v, str) else v


def _attributes(doc: Document, owner: Element, source: str) -> dict[str, Any]:
    """The GraphML attributes of ``owner``: its own ``<data>``, else a key's ``<default>``,
    for the keys of its kind (or all)."""
    resolve = doc.resolve[owner.kind]
    out: dict[str, Any] = {}
    by: dict[str, Key] = {}
    for kid, (text, line) in owner.data.items():
        k = resolve[kid]
        if k.name is None:
            continue
        v = _value(k, text, owner, line, source, False)
        if k.name in out and repr(out[k.name]) != repr(v):
            both = sorted([(by[k.name], out[k.name]), (k, v)], key=lambda kv: kv[0].line)
            which = ", ".join(f"{v!r} (key {k.id!r})" for k, v in both)
            raise InputError(f"{owner.what} has several values for {k.name!r}: {which}", path=source,
                             line=owner.line)
        out[k.name], by[k.name] = v, k
    for name, v in doc.defaults[owner.kind]:
        if name not in out:
            out[name] = v
    return out


def _drawn_centre(node: Element) -> tuple[float, float] | None:
    """The centre of the box yEd drew for a node (y up), if it drew one."""
    geo = node.geometry
    if geo is None:
        return None
    try:
        x, y = float(geo["x"]), float(geo["y"])
        w, h = float(geo.get("width", 0)), float(geo.get("height", 0))
    except (KeyError, ValueError):
        return None
    return x + w / 2, -(y + h / 2)


def read_graphml_lines(path: str | Path) -> tuple[nx.Graph, dict[str, int], int | None]:
    """:func:`read_graphml`, the line of each node's ``<node>`` element and the line of the
    top ``<graph>`` element."""
    p = Path(path)
    src = str(p)
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read graph file: {exc.strerror or exc}", path=src) from None
    doc = scan(raw, src)
    warn = WarningCollector(src)
    for msg, item in doc.warnings:
        warn.add(msg, item)
    g: nx.Graph = nx.DiGraph() if doc.directed else nx.Graph()
    g.graph.update(_attributes(doc, doc.graph, src))
    lines: dict[str, int] = {}
    for nid, node in doc.nodes.items():
        if node.group:
            warn.add("group nodes skipped (containers: the nodes inside them are the places)",
                     f"{nid} (line {node.line})")
            continue
        attrs = _attributes(doc, node, src)
        if "label" not in attrs and node.label is not None:
            attrs["label"] = node.label
        own = [a for a in ("x", "y", "pos") if attrs.get(a) is not None]
        if own in (["x"], ["y"]):
            other = "y" if own == ["x"] else "x"
            raise InputError(f"{node.what} has {'an' if own[0] == 'x' else 'a'} {own[0]} attribute but no "
                             f"{other} (give both, or pos; a writer may have left out a coordinate it "
                             f"could not write, such as NaN)", path=src, line=node.line)
        if not own:
            centre = _drawn_centre(node)
            if centre is not None:
                attrs["x"], attrs["y"] = centre
        g.add_node(nid)                 # attribute names are data: none may clash with a parameter
        g.nodes[nid].update(attrs)
        lines[nid] = node.line
    for a, b, directed, e in doc.edges:
        for end in (a, b):
            if end not in doc.nodes:
                raise InputError(f"{e.what} names node {end!r}, which the file does not declare "
                                 f"(no <node id={end!r}>)", path=src, line=e.line)
        if doc.nodes[a].group or doc.nodes[b].group:
            warn.add("edges to group nodes dropped (a group is not a place)", f"{a}-{b} (line {e.line})")
            continue
        attrs = _attributes(doc, e, src)
        g.add_edge(a, b)
        g.edges[a, b].update(attrs)
        if doc.directed and directed == "false":
            g.add_edge(b, a)
            g.edges[b, a].update(attrs)
        elif not doc.directed and directed == "true" and a != b:
            warn.add("one-way edges used both ways", f"{a}->{b} (line {e.line})")
    warn.emit(stacklevel=4)
    return g, lines, doc.graph.line


def read_graphml(path: str | Path) -> nx.Graph:
    """The graph of a GraphML file, every node's attributes as the GraphML primer defines them
    (its ``<data>``, else the ``<default>`` of its key), yEd's drawing used only for an
    undefined ``label`` and for a node without a position (see the module docstring); group
    nodes left out.  :class:`InputError` naming the file and line for what cannot be read."""
    return read_graphml_lines(path)[0]
