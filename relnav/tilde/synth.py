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


def numeric_price(n: int, seed: int = 0) -> tuple[str, str, None]:
    rng = np.random.default_rng(seed)
    settings = ["classes([pos, neg]).", "typed_language(yes).", "type(price(amount)).",
                "type(colour(paint)).", "rmode((price(-P), +P >= #)).",
                "rmode(colour(#)).", "minimal_cases(2)."]
    lines = []
    for k in range(1, n + 1):
        p = int(rng.integers(0, 10)) * 10
        col = str(rng.choice(["red", "green", "blue"]))
        lines.append(f"begin(model({k})).")
        lines.append("pos." if p >= 50 else "neg.")
        lines.append(f"price({p}).")
        lines.append(f"colour({col}).")
        lines.append(f"end(model({k})).")
    return "\n".join(settings) + "\n", "\n".join(lines) + "\n", None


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
