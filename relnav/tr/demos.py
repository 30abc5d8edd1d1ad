"""Teacher runs on disk: one CSV file per run (for ``relnav tr learn``).

Format: a header ``name1,...,nameD,action``; one row per sample with the percept
vector and the teacher's action; the last row holds the goal vector with the
action ``goal``.  Every file of a directory must have the same header.
"""
from __future__ import annotations

import csv
import io
import math
import os
from pathlib import Path
from typing import Sequence

import numpy as np

from relnav.errors import InputError
from relnav.files import read_text, write_atomic
from relnav.tr.squish import Demo


def write_demo(path: str | os.PathLike, demo: Demo, names: Sequence[str]) -> None:
    """Write ``demo`` with input names ``names`` as a CSV file (atomically)."""
    buf = io.StringIO(newline="")
    w = csv.writer(buf)
    w.writerow(list(names) + ["action"])
    for x, a in zip(demo.X, demo.actions):
        w.writerow([repr(float(v)) for v in x] + [a])
    w.writerow([repr(float(v)) for v in demo.goal] + ["goal"])
    write_atomic(path, buf.getvalue())


#: Most percept columns a demo file may have (a learned condition mentions each one).
MAX_COLUMNS = 10_000


def read_demo(path: str | os.PathLike) -> tuple[Demo, list[str]]:
    """One demo file; :class:`InputError` naming file:line for anything malformed: not
    UTF-8, a field longer than the csv module allows, a value that is not a finite
    number, a wrong number of columns, more than :data:`MAX_COLUMNS` percepts, or a
    missing/duplicated goal row."""
    demo, names, _ = _read_demo(path)
    return demo, names


def _read_demo(path) -> tuple[Demo, list[str], int]:
    """:func:`read_demo`, and the line of the header."""
    path = str(path)
    if os.path.isdir(path):
        raise InputError("is a directory, not a demo file", path=path)
    text = read_text(path, "the demo file")
    reader = csv.reader(io.StringIO(text, newline=""))
    rows: list[list[str]] = []
    lines: list[int] = []
    try:
        for row in reader:
            if not any(v.strip() for v in row):
                continue                      # blank lines (a trailing one, spacing)
            rows.append([v.strip() for v in row])   # "a, b, action" as spreadsheets write it
            lines.append(reader.line_num)
            if len(rows) == 1 and len(row) > MAX_COLUMNS + 1:
                raise InputError(f"{len(row) - 1} percept columns; at most {MAX_COLUMNS} are supported",
                                 path=path, line=lines[0])
    except csv.Error as exc:
        raise InputError(f"malformed CSV: {exc}", path=path, line=reader.line_num) from None
    if not rows or rows[0][-1:] != ["action"] or len(rows[0]) < 2:
        raise InputError("a demo file needs a header name1,...,nameD,action", path=path,
                         line=lines[0] if lines else None)
    names = rows[0][:-1]
    bad = next((n for n in names if not n.strip()), None)
    if bad is not None:
        hint = (" (an index column, as pandas writes it? write the file with index=False)"
                if not names[0] else "")
        raise InputError("a percept name in the header is empty" + hint, path=path, line=lines[0])
    dup = sorted({n for n in names if names.count(n) > 1}) if len(set(names)) != len(names) else []
    if dup or "action" in names:
        raise InputError(f"the header names a column twice: {(dup or ['action'])[0]!r}", path=path,
                         line=lines[0])
    X, A = [], []
    for i, row in zip(lines[1:], rows[1:]):
        if len(row) != len(names) + 1:
            raise InputError(f"expected {len(names) + 1} columns, got {len(row)}", path=path, line=i)
        try:
            vals = [float(v) for v in row[:-1]]
        except ValueError:
            raise InputError("percept values must be numbers", path=path, line=i,
                             term=_cut(",".join(row))) from None
        if not all(math.isfinite(v) for v in vals):
            raise InputError("percept values must be finite numbers (no nan or inf)", path=path,
                             line=i, term=_cut(",".join(row)))
        if not row[-1].strip():
            raise InputError("the action column is empty", path=path, line=i)
        X.append(vals)
        A.append(row[-1])
    if len(A) < 2 or A[-1] != "goal" or "goal" in A[:-1]:
        raise InputError("a demo ends with exactly one goal row", path=path, line=lines[-1])
    return Demo(np.array(X[:-1]), A[:-1], np.array(X[-1])), names, lines[0]


def _cut(text: str, n: int = 200) -> str:
    return text if len(text) <= n else text[:n] + "..."


def read_demos(directory: str | os.PathLike) -> tuple[list[Demo], list[str]]:
    """Every ``*.csv`` file of ``directory`` (sorted by name); all must share one header."""
    d = Path(directory)
    if not d.exists():
        raise InputError("the demo folder does not exist", path=str(directory))
    if not d.is_dir():
        raise InputError("is not a folder of *.csv demo files", path=str(directory))
    files = sorted(d.glob("*.csv"))
    if not files:
        raise InputError("no *.csv demo files", path=str(directory))
    demos, names = [], None
    for f in files:
        dm, n, line = _read_demo(f)
        if names is not None and n != names:
            raise InputError(f"the header differs from that of {files[0]} (every demo file of a "
                             "folder must have the same header)", path=str(f), line=line)
        names = n
        demos.append(dm)
    return demos, names
