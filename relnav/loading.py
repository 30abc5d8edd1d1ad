"""Finding, reading and loading worlds and domains (all through the safe reader).

Worlds and domains are data files: they are read term by term by
``relnav_read`` (nothing in them is executed) and checked against their
vocabulary here, then their facts are added to Prolog modules of their own:

* a *world module* holds one building: label facts, ``place/1``, ``label/2``,
  doors ``con/2`` in both directions, ``floor/2``, optional
  ``success_probability/1``, and the domain's background-knowledge clauses;
* a *domain module* holds the RMDP: ``fluent/1``, ``action/4``,
  ``value_rule/2``, ``absorbing/1``, ``constraint/1``.

Two worlds loaded into one engine never see each other's facts.
"""
from __future__ import annotations

import os
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import InputError, UnsafeInputError
from .prolog_text import Compound, functor_args
from .prolog_text import String
from .world import FLOOR_BOUND, LABELS, WORLD_FACTS, WORLD_SINGLE_FACTS, World, world_vocabulary_text

PACKAGE_DIR = Path(__file__).resolve().parent
WORLDS_DIR = PACKAGE_DIR / "worlds"
DOMAINS_DIR = PACKAGE_DIR / "domains"
NAVIGATION_DOMAIN = DOMAINS_DIR / "navigation.pl"

DOMAIN_FACTS = {("fluent", 1), ("world_predicate", 1), ("background", 1), ("action", 4),
                ("value_rule", 2), ("absorbing", 1), ("constraint", 1)}


def builtin_worlds() -> list[str]:
    """Names of the worlds shipped with relnav."""
    return sorted(p.stem for p in WORLDS_DIR.glob("*.pl"))


def world_path(name_or_path: str | Path) -> Path:
    """The file of a built-in world name, or the given path if it exists.

    An argument that names a file (it has a suffix or a directory part) and
    does not exist is reported as a missing file, not as an unknown world.
    """
    p = Path(name_or_path)
    if p.is_file():
        return p
    if p.is_dir():
        raise InputError("is a directory, not a world file", path=str(p))
    text = str(name_or_path)
    if p.suffix or os.sep in text or (os.altsep and os.altsep in text):
        raise InputError("file does not exist", path=text)
    builtin = WORLDS_DIR / f"{text}.pl"
    if text and builtin.is_file():
        return builtin
    raise InputError(f"no such world: {text} (built-in worlds: {', '.join(builtin_worlds())}; "
                     "give a path to read a world file)")


def _world_spec() -> Compound:
    facts = [Compound("-", (name, list(kinds))) for name, kinds in WORLD_FACTS.items()]
    return Compound("spec", (list(LABELS), facts, list(WORLD_SINGLE_FACTS), FLOOR_BOUND,
                             String(world_vocabulary_text())))


def read_world(name_or_path: str | Path, engine=None, *, plain: bool = True) -> World:
    """Read and check a world file (built-in name or path) into a :class:`World`.

    A file of one plain fact a line (every file relnav writes) is read and
    checked in bulk by :func:`relnav.world_lines.read_plain_world`, without
    Prolog.  Any other file, and any file that fails a check, is read by the
    safe reader and checked against :data:`relnav.world.WORLD_FACTS` in
    Prolog (``relnav_world:read_world_file/4``), which hands back the world as
    a few tab-joined columns; every error names the file and the line.  Both
    give the same world; ``plain=False`` always takes the Prolog reader.
    """
    from .world_lines import read_plain_world

    path = world_path(name_or_path)
    if plain:
        world = read_plain_world(path)
        if world is not None:
            return world
    return _read_world_prolog(path, engine)


def _read_world_prolog(path: Path, engine) -> World:
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    cols = None
    for escape in ("false", "true"):
        r = engine.value("relnav_world:read_world_file(F, S, [escape(E)], W)", "W",
                         F=str(path), S=_world_spec(), E=escape)
        name, goal, start, prob, texts, counts = r.args
        cols = _columns(texts, counts, escaped=escape == "true")
        if cols is not None:
            break
    if cols is None:  # pragma: no cover - escaped columns always split exactly
        raise InputError("world file could not be decoded", path=str(path))
    labels = dict(zip(cols["places"], cols["labels"]))
    floors: dict[str, list[int]] = {}
    for p, f in zip(cols["floor_p"], map(int, cols["floor_f"])):   # sorted, no repeats
        floors.setdefault(p, []).append(f)
    num = {k: list(map(float, cols[k])) for k in ("rect_x0", "rect_y0", "rect_x1", "rect_y1",
                                                   "pos_x", "pos_y")}
    rects = dict(zip(cols["rect_p"], zip(num["rect_x0"], num["rect_y0"], num["rect_x1"], num["rect_y1"])))
    coords = dict(zip(cols["rect_p"], zip([(a + b) / 2 for a, b in zip(num["rect_x0"], num["rect_x1"])],
                                          [(a + b) / 2 for a, b in zip(num["rect_y0"], num["rect_y1"])])))
    coords.update(zip(cols["pos_p"], zip(num["pos_x"], num["pos_y"])))
    return World(name=_some(name) or Path(path).stem, labels=labels,
                 edges=tuple(zip(cols["door_a"], cols["door_b"])),
                 floors={p: tuple(f) for p, f in floors.items()},
                 coords=coords, rects=rects, start=_some(start),
                 goal_label=_some(goal) or "main",
                 success_probability=None if _some(prob) is None else float(_some(prob)),
                 source=str(path))


def _some(v: Any) -> Any:
    return v.args[0] if isinstance(v, Compound) and v.name == "some" else None


def _columns(texts, counts, *, escaped: bool) -> dict[str, list[str]] | None:
    """The columns of ``read_world_file/4``, split; ``None`` if a field held a tab."""
    n = {c.args[0]: int(c.args[1]) for c in counts}
    out = {}
    for c in texts:
        key, text = c.args
        fields = str(text).split("\t") if n[key] else []
        if len(fields) != n[key]:
            return None
        if escaped:
            fields = [unescape_field(f) for f in fields]
        out[key] = fields
    return out


_FIELD_ESCAPES = {"\\": "\\\\", "\t": "\\t", "\n": "\\n", "\r": "\\r", "\0": "\\0"}
_FIELD_SPECIAL = re.compile("[\\\\\t\n\r\0]")
_FIELD_UNESCAPES = {"t": "\t", "n": "\n", "r": "\r", "0": "\0"}
_FIELD_ESCAPED = re.compile(r"\\(.)", re.S)


def escape_field(text: str) -> str:
    """``text`` as a field of relnav's tab-separated files: a backslash, a tab, a newline,
    a carriage return and a NUL are written ``\\\\``, ``\\t``, ``\\n``, ``\\r``, ``\\0``
    (so a field holds no tab and a line no line terminator).  The same escape as
    ``relnav_world:field_escape/2``; :func:`unescape_field` inverts it."""
    if _FIELD_SPECIAL.search(text) is None:
        return text
    return _FIELD_SPECIAL.sub(lambda m: _FIELD_ESCAPES[m.group()], text)


def unescape_field(field: str) -> str:
    """The text whose :func:`escape_field` is ``field`` (a backslash before any other
    character stands for that character, as in ``relnav_world:field_unescape/2``)."""
    if "\\" not in field:
        return field
    return _FIELD_ESCAPED.sub(lambda m: _FIELD_UNESCAPES.get(m.group(1), m.group(1)), field)


@dataclass
class Domain:
    """An RMDP domain loaded into a Prolog module.

    ``actions`` lists the abstract action names in file order;
    ``background`` the (name, arity) of background-knowledge predicates;
    ``bk_clauses`` their clauses (plus ``initial/1``), installed into each
    world module by :meth:`install`.
    """

    module: str
    path: str
    actions: list[str]
    action_arity: dict[str, int]
    fluents: list[tuple[str, int]]
    world_predicates: list[tuple[str, int]]
    background: list[tuple[str, int]]
    bk_clauses: list[Any] = field(default_factory=list)

    def install(self, engine, world_module: str) -> None:
        """Add the domain's background knowledge to a world module."""
        engine.add_facts(world_module, self.bk_clauses)


def load_domain(path: str | Path | None = None, engine=None) -> Domain:
    """Read a domain file (default: the built-in navigation domain) into a new module."""
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    path = Path(path) if path is not None else NAVIGATION_DOMAIN
    if not path.exists():
        raise InputError("domain file does not exist", path=str(path))
    # First pass: declarations, to know which rules and calls are allowed.
    terms = engine.read_file(path, allow_clauses=True,
                             allowed=_declared_calls(engine, path))
    facts, bk = [], []
    decl = {"background": [], "world_predicate": [], "fluent": []}
    for rt in terms:
        t = rt.term
        if isinstance(t, Compound) and t.name in decl and len(t.args) == 1:
            decl[t.name].append(_indicator(t.args[0], path, rt))
    bk_heads = set(decl["background"]) | {("initial", 1)}
    callable_preds = [Compound("/", (n, a)) for n, a in
                      set(decl["world_predicate"]) | bk_heads]
    fluents = [Compound("/", (n, a)) for n, a in decl["fluent"]]
    actions: list[str] = []
    arity: dict[str, int] = {}
    for rt in terms:
        t = rt.term
        is_rule = isinstance(t, Compound) and t.name == ":-" and len(t.args) == 2
        head = t.args[0] if is_rule else t
        name, args = functor_args(head)
        if (name, len(args)) in bk_heads:
            bk.append(t)
        elif (name, len(args)) in DOMAIN_FACTS and not is_rule:
            if name in ("action", "value_rule", "absorbing", "constraint"):
                # the conjunction's atoms are called when states are matched: safe calls only
                engine.once("relnav_read:check_domain_goals(X, F, L, Al, Fl)", X=String(rt.text),
                            F=str(path), L=int(rt.line), Al=callable_preds, Fl=fluents)
            facts.append(t)
            if name == "action":
                aname, aargs = functor_args(args[0])
                if aname not in arity:
                    actions.append(aname)
                arity[aname] = len(aargs)
                if not isinstance(args[1], (int, float)) or not 0 < float(args[1]) <= 1:
                    raise InputError("action success probability must be a number in (0, 1]",
                                     path=str(path), line=rt.line, term=rt.text)
        else:
            raise InputError(f"{name}/{len(args)} is neither an RMDP declaration nor a declared "
                             "background predicate (declare it with background(Name/Arity))",
                             path=str(path), line=rt.line, term=rt.text)
    module = engine.new_module("domain")
    engine.add_facts(module, facts)
    return Domain(module=module, path=str(path), actions=actions, action_arity=arity,
                  fluents=decl["fluent"], world_predicates=decl["world_predicate"],
                  background=decl["background"], bk_clauses=bk)


def _declared_calls(engine, path: Path) -> list[tuple[str, int]]:
    """Predicates a domain's rule bodies may call: its world and background predicates.

    Read with bodies unchecked (directives are still rejected); the second,
    checking read in :func:`load_domain` uses this list.
    """
    allowed = [("initial", 1)]
    for rt in engine.read_file(path, allow_clauses=True, check_bodies=False):
        t = rt.term
        if isinstance(t, Compound) and t.name in ("world_predicate", "background") and len(t.args) == 1:
            name, arity = _indicator(t.args[0], path, rt)
            if engine.once("relnav_read:declared_foreign(K, N, A)", K=t.name, N=name,
                           A=arity) is not None:
                raise UnsafeInputError(
                    f"{name}/{arity} is a built-in or library predicate or a control construct of "
                    f"Prolog; a domain may declare as "
                    f"{t.name} only predicates its own clauses or the world define",
                    path=str(path), line=rt.line, term=rt.text)
            allowed.append((name, arity))
    return allowed


def _indicator(t: Any, path: Path, rt) -> tuple[str, int]:
    if isinstance(t, Compound) and t.name == "/" and len(t.args) == 2 and isinstance(t.args[1], int):
        return (str(t.args[0]), int(t.args[1]))
    raise InputError("expected Name/Arity", path=str(path), line=rt.line, term=rt.text)


#: Records per block of the file ``add_world_tsv/3`` reads (it adds a block's facts before
#: reading the next, so this bounds what Prolog holds at once).
TSV_RECORDS_PER_LINE = 4096


def _world_tsv(world: World) -> tuple[str, bool]:
    """The blocks ``relnav_world:add_world_tsv/4`` reads (labels, doors, floors), and
    whether any field is escaped."""
    places, labels = world.places, world.labels
    fl = world.floors
    floors = ([(p, fl[p]) for p in places if p in fl] if fl.keys() <= labels.keys()
              else sorted(fl.items()))
    fp = [p for p, fls in floors for _ in fls]
    text = {}                       # few distinct floors: each written once
    ff = [text[fl] if fl in text else text.setdefault(fl, str(int(fl)))
          for _, fls in floors for fl in fls]
    cols = [("l", places, list(map(labels.__getitem__, places))),
            ("d", [a for a, _ in world.edges], [b for _, b in world.edges]),
            ("f", fp, ff)]
    escaped = bool(_FIELD_SPECIAL.search("".join(places)))
    if escaped:
        cols = [(k, [escape_field(f) for f in xs], [escape_field(f) for f in ys])
                for k, xs, ys in cols]
    step = TSV_RECORDS_PER_LINE
    return "".join(f"{k} {len(xs[i:i + step])}\n" + "\t".join(xs[i:i + step]) + "\n"
                   + "\t".join(ys[i:i + step]) + "\n"
                   for k, xs, ys in cols for i in range(0, len(xs), step)), escaped


def load_world(world: World, engine=None, domain: Domain | None = None) -> str:
    """Add ``world``'s facts (and the domain's background knowledge) to a new module.

    The module gets, for every place P labelled L, ``L(P)``, ``place(P)`` and
    ``label(P, L)``; doors ``con/2`` in both directions; ``floor/2``; and
    ``success_probability/1`` when the world sets it.  They cross the bridge
    as one tab-separated file read by ``relnav_world:add_world_tsv/4`` (parsing
    the same facts as one large term costs several times more).  Remove the
    module with :func:`remove_world`.
    """
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    module = engine.new_module("world")
    extra = ([Compound("success_probability", (float(world.success_probability),))]
             if world.success_probability is not None else [])
    fd, tmp = tempfile.mkstemp(prefix="relnav-world-", suffix=".tsv")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            text, escaped = _world_tsv(world)
            fh.write(text)
        engine.once("relnav_world:add_world_tsv(M, F, Xs, [escaped(E)])", M=module, F=tmp, Xs=extra,
                    E="true" if escaped else "false")
    finally:
        os.unlink(tmp)
    if domain is not None:
        domain.install(engine, module)
        if domain.bk_clauses:       # the module now runs the domain file's code: its errors name it
            engine.note_file(module, domain.path)
        for name, arity in domain.world_predicates:
            engine.once("dynamic(M:N/A)", M=module, N=name, A=arity)
    return module


def remove_world(module: str, engine=None) -> None:
    """Remove a world module made by :func:`load_world` (every predicate in it, at once)."""
    from relnav.bridge import get_engine

    (engine or get_engine()).once("relnav_world:remove_world(M)", M=module)
