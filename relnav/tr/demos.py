"""Teacher runs on disk: one CSV file per run (for ``relnav tr learn``).

Format: a header ``name1,...,nameD,action``; one row per sample with the percept
vector and the teacher's action; the last row holds the goal vector with the
action ``goal``.  Every file of a directory must have the same header.
"""
from __future__ import annotations

import csv
import os
from pathlib import Path
from typing import Sequence

import numpy as np

from relnav.errors import InputError
from relnav.files import atomic_open
from relnav.tr.squish import Demo


def write_demo(path: str | os.PathLike, demo: Demo, names: Sequence[str]) -> None:
    """Write one demo file (atomically)."""
    with atomic_open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(list(names) + ["action"])
        for x, a in zip(demo.X, demo.actions):
            w.writerow([repr(float(v)) for v in x] + [a])
        w.writerow([repr(float(v)) for v in demo.goal] + ["goal"])


def read_demo(path: str | os.PathLike) -> tuple[Demo, list[str]]:
    path = str(path)
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    if not rows or rows[0][-1:] != ["action"] or len(rows[0]) < 2:
        raise InputError("a demo file needs a header name1,...,nameD,action", path=path, line=1)
    names = rows[0][:-1]
    X, A = [], []
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(names) + 1:
            raise InputError(f"expected {len(names) + 1} columns, got {len(row)}", path=path, line=i)
        try:
            X.append([float(v) for v in row[:-1]])
        except ValueError:
            raise InputError("percept values must be numbers", path=path, line=i,
                             term=",".join(row)) from None
        A.append(row[-1])
    if len(A) < 2 or A[-1] != "goal" or "goal" in A[:-1]:
        raise InputError("a demo ends with exactly one goal row", path=path, line=len(rows))
    return Demo(np.array(X[:-1]), A[:-1], np.array(X[-1])), names


def read_demos(directory: str | os.PathLike) -> tuple[list[Demo], list[str]]:
    files = sorted(Path(directory).glob("*.csv"))
    if not files:
        raise InputError("no *.csv demo files", path=str(directory))
    demos, names = [], None
    for f in files:
        d, n = read_demo(f)
        if names is not None and n != names:
            raise InputError("the demo files have different headers", path=str(f), line=1)
        names = n
        demos.append(d)
    return demos, names
