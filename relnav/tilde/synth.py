"""Synthetic ACE data sets with known target concepts (tests, benchmark).

Each generator returns ``(settings_text, kb_text, bg_text_or_None)`` in
ACE's file formats, deterministic in ``seed``:

* :func:`bongard` (key layout): pictures with triangles and circles and
  ``inside/3``; ``pos`` iff some triangle is inside some circle: needs a
  join of three literals and output variables;
* :func:`lookahead_graph` (models): ``pos`` iff some edge leads to a red
  node; every example has edges, so ``edge(X, Y)`` alone has no gain and
  only lookahead finds ``edge(X, Y), red(Y)``;
* :func:`numeric_price` (models): ``pos`` iff ``price(P)`` with ``P >= 50``;
  needs a numeric threshold.

Generators of ACE-sized data sets written in the layouts of the examples
that come with ACE (no real third-party ACE data set can be installed
here, so these stand in for them; the target concepts are known):

* :func:`ace_bongard`: Bongard pictures, keys (``bongard(1,pos).``,
  ``triangle(1,o1).``, ``config(1,o1,up).``, ``in(1,o1,o2).``, no
  ``classes/1``) or models layout; ``pos`` iff a triangle pointing up lies
  inside a circle;
* :func:`ace_mutagenesis_keys`: Mutagenesis in the shape of ACE's own files
  (key layout, the target defined in the background from a numeric
  activity, untyped ``eq/2``, lookahead over bonds with constant lists);
* :func:`ace_mutagenesis`: molecules in the models layout with
  ``atm(Atom, Element, Type, Charge)`` and ``bond(A1, A2, Type)`` facts,
  numeric ``lumo/1`` and ``logp/1``, a background file, ``lookahead``,
  ``minimal_cases`` and the I/O settings ACE files carry; ``pos`` iff the
  molecule has a nitrogen atom doubly bonded to an oxygen atom, or
  ``lumo =< -2.0``; labels flipped with probability ``noise``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np


def bongard(n: int, seed: int = 0, max_objects: int = 4) -> tuple[str, str, None]:
    rng = np.random.default_rng(seed)
    settings = "\n".join([
        "classes([pos, neg]).",
        "predict(bongard(+B, -C)).",
        "typed_language(yes).",
        "type(bongard(pic, class)).",
        "type(triangle(pic, obj)).",
        "type(circle(pic, obj)).",
        "type(inside(pic, obj, obj)).",
        "rmode(5: triangle(+B, +-X)).",
        "rmode(5: circle(+B, +-X)).",
        "rmode(5: inside(+B, +-X, +-Y)).",
        "minimal_cases(2).",
        "talking(0).", ""])
    lines = []
    for k in range(1, n + 1):
        m = int(rng.integers(2, max_objects + 1))
        shapes = rng.choice(["triangle", "circle"], size=m)
        facts = [f"{s}({k}, o{i})." for i, s in enumerate(shapes)]
        pos = False
        for i in range(m):
            for j in range(m):
                if i != j and rng.random() < 0.25:
                    facts.append(f"inside({k}, o{i}, o{j}).")
                    if shapes[i] == "triangle" and shapes[j] == "circle":
                        pos = True
        lines.append(f"bongard({k}, {'pos' if pos else 'neg'}).")
        lines += facts
    return settings, "\n".join(lines) + "\n", None


def lookahead_graph(n: int, seed: int = 0, lookahead: bool = True) -> tuple[str, str, None]:
    rng = np.random.default_rng(seed)
    settings = ["classes([pos, neg]).", "typed_language(yes).", "type(edge(node, node)).",
                "type(red(node)).", "rmode(1: edge(-X, -Y)).", "rmode(red(+X)).",
                "minimal_cases(2)."]
    if lookahead:
        settings.append("lookahead(edge(X, Y), red(+Y)).")
    lines = []
    for k in range(1, n + 1):
        m = int(rng.integers(3, 6))
        reds = {i for i in range(m) if rng.random() < 0.3}
        edges = {(int(rng.integers(m)), int(rng.integers(m))) for _ in range(m)}
        edges = {(a, b) for a, b in edges if a != b} or {(0, 1)}
        pos = any(b in reds for _, b in edges)
        lines.append(f"begin(model({k})).")
        lines.append("pos." if pos else "neg.")
        lines += [f"edge(n{a}, n{b})." for a, b in sorted(edges)]
        lines += [f"red(n{i})." for i in sorted(reds)]
        lines.append(f"end(model({k})).")
    return "\n".join(settings) + "\n", "\n".join(lines) + "\n", None


def numeric_price(n: int, seed: int = 0, noise: float = 0.0) -> tuple[str, str, None]:
    """``pos`` iff ``price >= 50``; colour is irrelevant; labels flipped with probability ``noise``."""
    rng = np.random.default_rng(seed)
    settings = ["classes([pos, neg]).", "typed_language(yes).", "type(price(amount)).",
                "type(colour(paint)).", "rmode((price(-P), +P >= #)).",
                "rmode((price(-P), +P < #)).", "rmode(colour(#)).", "minimal_cases(2)."]
    lines = []
    for k in range(1, n + 1):
        p = int(rng.integers(0, 10)) * 10
        col = str(rng.choice(["red", "green", "blue"]))
        pos = (p >= 50) != (rng.random() < noise)
        lines.append(f"begin(model({k})).")
        lines.append("pos." if pos else "neg.")
        lines.append(f"price({p}).")
        lines.append(f"colour({col}).")
        lines.append(f"end(model({k})).")
    return "\n".join(settings) + "\n", "\n".join(lines) + "\n", None


def ace_bongard(n: int, seed: int = 0, layout: str = "keys", min_objects: int = 8,
                max_objects: int = 16) -> tuple[str, str, None]:
    """Bongard pictures in ACE's key or model layout (see module docstring)."""
    if layout not in ("keys", "models"):
        raise ValueError("layout must be 'keys' or 'models'")
    rng = np.random.default_rng(seed)
    keys = layout == "keys"
    p = "+P, " if keys else ""
    pt = "pic," if keys else ""
    settings = [
        "% Bongard problems (ACE's example layout).",
        f"load({'key' if keys else 'models'}).",
        "talking(3).",
        "output_options([c45,prolog]).",
    ]
    if keys:                       # ACE's key layout: no classes/1, the target's values
        settings.append("predict(bongard(+B,-C)).")
    else:
        settings.append("classes([pos,neg]).")
    settings += [
        "typed_language(yes).",
        *(["type(bongard(pic,class))."] if keys else []),
        f"type(triangle({pt}obj)).", f"type(square({pt}obj)).", f"type(circle({pt}obj)).",
        f"type(config({pt}obj,dir)).", f"type(in({pt}obj,obj)).",
        f"rmode(5: triangle({p}+-S)).", f"rmode(5: square({p}+-S)).",
        f"rmode(5: circle({p}+-S)).", f"rmode(5: config({p}+S, #)).",
        f"rmode(5: in({p}+S1, +-S2)).",
        "minimal_cases(2).",
        "heuristic(gainratio).", ""]
    lines = []
    for k in range(1, n + 1):
        m = int(rng.integers(min_objects, max_objects + 1))
        shapes = rng.choice(["triangle", "square", "circle"], size=m)
        facts = []
        dirs = {}
        for i, sh in enumerate(shapes):
            facts.append(f"{sh}({k},o{i})." if keys else f"{sh}(o{i}).")
            if sh == "triangle":
                dirs[i] = str(rng.choice(["up", "down"]))
                facts.append(f"config({k},o{i},{dirs[i]})." if keys else f"config(o{i},{dirs[i]}).")
        pos = False
        for i in range(m):
            for j in range(m):
                if i != j and rng.random() < 1.2 / m:
                    facts.append(f"in({k},o{i},o{j})." if keys else f"in(o{i},o{j}).")
                    pos = pos or (shapes[i] == "triangle" and dirs.get(i) == "up"
                                  and shapes[j] == "circle")
        c = "pos" if pos else "neg"
        if keys:
            lines.append(f"bongard({k},{c}).")
            lines += facts
        else:
            lines += [f"begin(model({k})).", f"{c}."] + facts + [f"end(model({k})).", ""]
    return "\n".join(settings), "\n".join(lines) + "\n", None


_ELEMENTS = (("c", 0.55, (22, 27, 10)), ("h", 0.27, (3, 1)), ("o", 0.1, (40, 45)),
             ("n", 0.06, (38, 32)), ("cl", 0.02, (93,)))


def ace_mutagenesis(n: int, seed: int = 0, noise: float = 0.03, min_atoms: int = 18,
                    max_atoms: int = 32) -> tuple[str, str, str]:
    """Mutagenesis-style molecules in ACE's model layout (see module docstring)."""
    rng = np.random.default_rng(seed)
    settings = "\n".join([
        "% Mutagenesis-style data (ACE's models layout).",
        "load(models).",
        "talking(4).",
        "output_options([c45,prolog]).",
        "use_packs(0).",
        "classes([pos,neg]).",
        "typed_language(yes).",
        "type(atm(atomid,element,atype,charge)).",
        "type(bond(atomid,atomid,btype)).",
        "type(lumo(energy)).",
        "type(logp(hydro)).",
        "type(ring_bond(atomid,atomid)).",
        "rmode(5: atm(-A, #, -T, -C)).",
        "rmode(5: bond(+A, -B, #)).",
        "rmode(3: ring_bond(+A, -B)).",
        "rmode(1: (lumo(-E), +E =< #)).",
        "rmode(1: (logp(-L), +L >= #)).",
        "lookahead(bond(A, B, _), atm(B, #, -T, -C)).",
        "lookahead(atm(_, _, _, C), +C >= #).",
        "max_lookahead(1).",
        "minimal_cases(5).",
        "heuristic(gainratio).",
        "confidence_level(0.25).",
        "granularity(10).", ""])
    bg = "\n".join(["% Background: aromatic (type 7) bonds.",
                     "ring_bond(A, B) :- bond(A, B, 7).", ""])
    names, probs = [e[0] for e in _ELEMENTS], np.array([e[1] for e in _ELEMENTS])
    lines = []
    for k in range(1, n + 1):
        m = int(rng.integers(min_atoms, max_atoms + 1))
        elem = list(rng.choice(names, size=m, p=probs / probs.sum()))
        if rng.random() < 0.45:                       # plant a nitro-like N=O pair
            i, j = rng.choice(m, size=2, replace=False)
            elem[i], elem[j] = "n", "o"
            planted = (int(i), int(j))
        else:
            planted = None
        types = [int(rng.choice(dict((e[0], e[2]) for e in _ELEMENTS)[el])) for el in elem]
        charge = [round(float(rng.normal(0.0, 0.2)) + (0.8 if el == "n" else 0.0), 3) for el in elem]
        bonds: dict[tuple[int, int], int] = {}
        for i in range(1, m):                          # a random spanning tree, then extra bonds
            j = int(rng.integers(0, i))
            bonds[(j, i)] = int(rng.choice([1, 1, 7, 7, 2]))
        for _ in range(m // 4):
            i, j = sorted(int(x) for x in rng.choice(m, size=2, replace=False))
            bonds.setdefault((i, j), int(rng.choice([1, 7])))
        if planted:
            bonds[tuple(sorted(planted))] = 2
        nitro = any(t == 2 and {elem[a], elem[b]} == {"n", "o"} for (a, b), t in bonds.items())
        lumo = round(float(rng.uniform(-3.5, 0.0)), 3)
        pos = nitro or lumo <= -2.0
        if rng.random() < noise:
            pos = not pos
        lines += [f"begin(model(d{k})).", "pos." if pos else "neg.",
                  f"lumo({lumo}).", f"logp({round(float(rng.uniform(0, 7)), 2)})."]
        lines += [f"atm(d{k}_{i},{el},{t},{c})." for i, (el, t, c) in enumerate(zip(elem, types, charge))]
        for (a, b), t in sorted(bonds.items()):
            lines.append(f"bond(d{k}_{a},d{k}_{b},{t}).")
            lines.append(f"bond(d{k}_{b},d{k}_{a},{t}).")
        lines += [f"end(model(d{k})).", ""]
    return settings, "\n".join(lines) + "\n", bg


#: Mutagenesis's 9 elements and 37 atom types (the types of each element as in the data).
MUTA_TYPES = {
    "c": (10, 14, 16, 19, 21, 22, 25, 26, 27, 28, 29, 35, 36, 41, 50, 51, 194, 195),
    "h": (1, 3, 8), "n": (31, 32, 34, 38, 52, 72), "o": (40, 42, 45, 49),
    "cl": (93,), "br": (94,), "f": (92,), "i": (95,), "s": (230, 232),
}
MUTA_ELEMENTS = tuple(sorted(MUTA_TYPES))
MUTA_ATYPES = tuple(sorted(t for ts in MUTA_TYPES.values() for t in ts))
MUTA_BTYPES = (1, 2, 3, 4, 5, 7)


def ace_mutagenesis_keys(n: int = 230, seed: int = 0, noise: float = 0.2,
                         unknown_keys: int = 8) -> tuple[str, str, str]:
    """Mutagenesis in the shape of ACE's own files (key layout, target in the background).

    ``.kb``: per molecule ``atm(M, A, Element, Type, Charge)`` (5 arguments;
    9 elements, 37 atom types), ``bond(M, A1, A2, BondType)`` (each bond
    once), ``lumo/2``, ``logp/2``, ``ind1/2``, ``inda/2``; no target facts.
    ``.s``: no ``classes/1``; ``predict(active(+M, -C))``; untyped
    ``type(eq(X, Y))``; ``rmode``s with constant lists of all elements and
    all atom types; two lookaheads over ``bond/4`` adding the element or
    the type of the bonded atom; ``max_lookahead(1)``.  ``.bg``: the numeric
    ``activity/2`` of every molecule, plus ``unknown_keys`` molecules the
    ``.kb`` never mentions; ``active(M, pos)``/``active(M, neg)`` defined
    from it; ``eq/2``; a helper ``ring_atom/2`` written with a disjunction.

    The concept: active iff a nitrogen of type 38 is doubly bonded to an
    oxygen of type 40, or ``lumo =< -1.4`` and ``ind1 = 1``; labels flipped
    with probability ``noise``.
    """
    rng = np.random.default_rng(seed)
    el_list = "[" + ",".join(MUTA_ELEMENTS) + "]"
    ty_list = "[" + ",".join(str(t) for t in MUTA_ATYPES) + "]"
    bt_list = "[" + ",".join(str(t) for t in MUTA_BTYPES) + "]"
    settings = "\n".join([
        "% Mutagenesis, 230 molecules (key layout; the target is defined in the background).",
        "load(key).",
        "talking(0).",
        "use_packs(ilp).",
        "tilde_mode(classify).",
        "output_options([c45,prolog]).",
        "predict(active(+M,-C)).",
        "typed_language(yes).",
        "type(active(mol,class)).",
        "type(atm(mol,atomid,element,atype,charge)).",
        "type(bond(mol,atomid,atomid,btype)).",
        "type(lumo(mol,energy)).",
        "type(logp(mol,hydro)).",
        "type(ind1(mol,ind)).",
        "type(inda(mol,ind)).",
        "type(ring_atom(mol,atomid)).",
        "type(eq(X,Y)).",
        f"rmode(10: atm(+M,+-A,#{el_list},-T,-Ch)).",
        f"rmode(10: atm(+M,+-A,-E,#{ty_list},-Ch)).",
        f"rmode(10: bond(+M,+A1,+-A2,#{bt_list})).",
        "rmode(3: ring_atom(+M,+A)).",
        "rmode(1: (lumo(+M,-L), +L =< #)).",
        "rmode(1: (logp(+M,-P), +P >= #)).",
        "rmode(1: (ind1(+M,-I), eq(+I,#[0,1]))).",
        "rmode(1: (inda(+M,-I), eq(+I,#[0,1]))).",
        f"lookahead(bond(M,A1,A2,_), atm(M,A2,#{el_list},_,_)).",
        f"lookahead(bond(M,A1,A2,_), atm(M,A2,_,#{ty_list},_)).",
        "lookahead(atm(_,_,_,_,Ch), +Ch >= #).",
        "max_lookahead(2).",
        "minimal_cases(4).",
        "heuristic(gainratio).",
        "pruning(c45).",
        "confidence_level(0.25).",
        "granularity(4).", ""])
    els = list(MUTA_ELEMENTS)
    probs = np.array([{"c": 0.5, "h": 0.3, "n": 0.06, "o": 0.1}.get(e, 0.008) for e in els])
    probs = probs / probs.sum()
    kb, acts = [], []
    for k in range(1, n + 1):
        m = f"d{k}"
        na = int(rng.integers(14, 38))
        elem = list(rng.choice(els, size=na, p=probs))
        types = [int(rng.choice(MUTA_TYPES[e])) for e in elem]
        bonds: dict[tuple[int, int], int] = {}
        for i in range(1, na):
            bonds[(int(rng.integers(0, i)), i)] = int(rng.choice([1, 1, 7, 7, 7, 2, 3, 4, 5]))
        for _ in range(na // 6):
            i, j = sorted(int(x) for x in rng.choice(na, size=2, replace=False))
            bonds.setdefault((i, j), int(rng.choice([1, 7])))
        if rng.random() < 0.35:                     # a nitro group: N (type 38) = O (type 40)
            i, j = (int(x) for x in rng.choice(na, size=2, replace=False))
            elem[i], types[i], elem[j], types[j] = "n", 38, "o", 40
            bonds[(min(i, j), max(i, j))] = 2
            if i > j:                                # the bond is written from the nitrogen
                bonds.pop((j, i), None)
                bonds[(i, j)] = 2
        nitro = any(t == 2 and types[a] == 38 and types[b] == 40 for (a, b), t in bonds.items())
        lumo = round(float(rng.uniform(-3.0, -0.5)), 3)
        ind1 = int(rng.random() < 0.5)
        act = nitro or (lumo <= -1.4 and ind1 == 1)
        if rng.random() < noise:
            act = not act
        activity = round(float(rng.uniform(0.1, 3.0)) * (1 if act else -1), 2)
        acts.append((m, activity))
        kb += [f"lumo({m},{lumo}).", f"logp({m},{round(float(rng.uniform(0.5, 7.0)), 2)}).",
               f"ind1({m},{ind1}).", f"inda({m},{int(rng.random() < 0.15)})."]
        charge = [round(float(rng.normal(0.0, 0.25)), 3) for _ in range(na)]
        kb += [f"atm({m},{m}_{i},{e},{t},{c})."
               for i, (e, t, c) in enumerate(zip(elem, types, charge))]
        kb += [f"bond({m},{m}_{a},{m}_{b},{t})." for (a, b), t in sorted(bonds.items())]
    for u in range(unknown_keys):                    # molecules the .kb never mentions
        acts.append((f"e{u + 1}", round(float(rng.uniform(-3.0, 3.0)), 2)))
    bg = "\n".join([
        "% Mutagenesis background: the log mutagenicity of each molecule, and the",
        "% classes defined from it (ACE's key layout: no target facts in the .kb).",
        "active(M, pos) :- activity(M, A), A > 0.",
        "active(M, neg) :- activity(M, A), A =< 0.",
        "",
        "eq(X, Y) :- X = Y.",
        "",
        "% an atom in an aromatic ring (bond type 7), whichever end of the bond it is",
        "ring_atom(M, A) :- bond(M, A, _, 7) ; bond(M, _, A, 7).",
        ""] + [f"activity({m},{a})." for m, a in acts]) + "\n"
    return settings, "\n".join(kb) + "\n", bg


def write_dataset(directory: str | Path, name: str, data: tuple) -> Path:
    """Write ``name.s``, ``name.kb`` (and ``name.bg``) into ``directory``; returns the .s path."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    s, kb, bg = data
    (d / f"{name}.s").write_text(s, encoding="utf-8")
    (d / f"{name}.kb").write_text(kb, encoding="utf-8")
    if bg is not None:
        (d / f"{name}.bg").write_text(bg, encoding="utf-8")
    return d / f"{name}.s"
