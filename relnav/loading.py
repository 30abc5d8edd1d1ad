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
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import InputError
from .prolog_text import Compound, functor_args
from .world import LABELS, World

PACKAGE_DIR = Path(__file__).resolve().parent
WORLDS_DIR = PACKAGE_DIR / "worlds"
DOMAINS_DIR = PACKAGE_DIR / "domains"
NAVIGATION_DOMAIN = DOMAINS_DIR / "navigation.pl"

#: Facts a world file may contain: name -> allowed arities.
WORLD_VOCABULARY: dict[str, tuple[int, ...]] = {
    **{label: (1,) for label in LABELS},
    "con": (2,), "floor": (2,), "pos": (3,), "rect": (5,), "start": (1,),
    "goal_label": (1,), "success_probability": (1,), "world": (1,),
}

DOMAIN_FACTS = {("fluent", 1), ("world_predicate", 1), ("background", 1), ("action", 4),
                ("value_rule", 2), ("absorbing", 1), ("constraint", 1)}


def builtin_worlds() -> list[str]:
    """Names of the worlds shipped with relnav."""
    return sorted(p.stem for p in WORLDS_DIR.glob("*.pl"))


def world_path(name_or_path: str | Path) -> Path:
    """The file of a built-in world name, or the given path if it exists."""
    p = Path(name_or_path)
    if p.suffix == ".pl" and p.exists():
        return p
    builtin = WORLDS_DIR / f"{name_or_path}.pl"
    if builtin.exists():
        return builtin
    if p.exists():
        return p
    raise InputError(f"no such world: {name_or_path!s} (built-in worlds: {', '.join(builtin_worlds())})")


def read_world(name_or_path: str | Path, engine=None) -> World:
    """Read and validate a world file (built-in name or path) into a :class:`World`."""
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    path = world_path(name_or_path)
    facts = []
    for rt in engine.read_file(path):
        name, args = functor_args(rt.term)
        if len(args) not in WORLD_VOCABULARY.get(name, ()):
            raise InputError(f"{name}/{len(args)} is not part of the world vocabulary "
                             f"(allowed: labels {', '.join(LABELS)}; con/2, floor/2, pos/3, rect/5, "
                             f"start/1, goal_label/1, success_probability/1, world/1)",
                             path=str(path), line=rt.line, term=rt.text)
        if not all(isinstance(a, (str, int, float)) for a in args):
            raise InputError("world facts must be ground atoms or numbers", path=str(path),
                             line=rt.line, term=rt.text)
        facts.append((name, args, rt))
    declared = {str(a[0]) for n, a, _ in facts if n in LABELS}
    for name, args, rt in facts:
        if name in ("con", "floor", "pos", "rect", "start"):
            for p in (args[:2] if name == "con" else args[:1]):
                if str(p) not in declared:
                    raise InputError(f"{name}/{len(args)} names undeclared place {p!s} "
                                     f"(declare it with a label fact such as ro({p!s}))",
                                     path=str(path), line=rt.line, term=rt.text)
    try:
        return World.from_facts([(n, a) for n, a, _ in facts], source=str(path),
                                name=None)
    except InputError as exc:
        raise InputError(exc.message, path=str(path)) from None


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
            allowed.append(_indicator(t.args[0], path, rt))
    return allowed


def _indicator(t: Any, path: Path, rt) -> tuple[str, int]:
    if isinstance(t, Compound) and t.name == "/" and len(t.args) == 2 and isinstance(t.args[1], int):
        return (str(t.args[0]), int(t.args[1]))
    raise InputError("expected Name/Arity", path=str(path), line=rt.line, term=rt.text)


def _tsv_field(text: str) -> str:
    if "\\" in text or "\t" in text or "\n" in text or "\0" in text:
        return (text.replace("\\", "\\\\").replace("\t", "\\t").replace("\n", "\\n")
                .replace("\0", "\\0"))
    return text


def _world_tsv(world: World) -> str:
    """The rows ``relnav_world:add_world_tsv/3`` reads: labels, doors, floors."""
    f = _tsv_field
    rows = [f"l\t{f(p)}\t{f(world.labels[p])}" for p in world.places]
    rows += [f"d\t{f(a)}\t{f(b)}" for a, b in world.edges]
    rows += [f"f\t{f(p)}\t{int(fl)}" for p, fls in sorted(world.floors.items()) for fl in fls]
    return "\n".join(rows) + "\n"


def load_world(world: World, engine=None, domain: Domain | None = None) -> str:
    """Add ``world``'s facts (and the domain's background knowledge) to a new module.

    The module gets, for every place P labelled L, ``L(P)``, ``place(P)`` and
    ``label(P, L)``; doors ``con/2`` in both directions; ``floor/2``; and
    ``success_probability/1`` when the world sets it.  They cross the bridge
    as one tab-separated file read by ``relnav_world:add_world_tsv/3`` (parsing
    the same facts as one large term costs several times more).
    """
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    module = engine.new_module("world")
    extra = ([Compound("success_probability", (float(world.success_probability),))]
             if world.success_probability is not None else [])
    fd, tmp = tempfile.mkstemp(prefix="relnav-world-", suffix=".tsv")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(_world_tsv(world))
        engine.once("relnav_world:add_world_tsv(M, F, Xs)", M=module, F=tmp, Xs=extra)
    finally:
        os.unlink(tmp)
    if domain is not None:
        domain.install(engine, module)
        for name, arity in domain.world_predicates:
            engine.once("dynamic(M:N/A)", M=module, N=name, A=arity)
    return module
