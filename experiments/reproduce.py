"""Running the experiments: the registry of experiment modules, one run, and the summary
files of ``relnav reproduce all``.

Each experiment is a module ``relnav.experiments.<id>`` (the repository's
``experiments/<id>.py``) with ``run(out_dir: Path, seed: int, jobs: int) -> dict``
writing ``<id>.md``, ``<id>.json`` and PNG plots into ``out_dir``; a ``quick``
keyword, when ``run`` has one, selects tiny configurations.

:func:`headline_table` is what ``relnav reproduce`` prints of each experiment at the end:
its headline sentence and the first table of its ``<id>.md``, which every experiment
writes with its key figures first.
"""
from __future__ import annotations

import importlib
import inspect
import time
import traceback
from pathlib import Path
from typing import Callable

from .. import progress as _progress
from ..errors import InputError

#: Experiment ids in the order ``all`` runs them.
EXPERIMENTS = ("e1", "e2", "e3", "e4", "e5", "n1", "n2", "n3")


def experiment_module(eid: str):
    """The module of experiment ``eid``; :class:`InputError` for an unknown id."""
    if eid not in EXPERIMENTS:
        raise InputError(f"unknown experiment {eid!r} (known: {', '.join(EXPERIMENTS)})")
    return importlib.import_module(f"relnav.experiments.{eid}")


def run_experiment(eid: str, out_dir: Path, *, seed: int = 0, jobs: int = 1, quick: bool = False) -> dict:
    """Run one experiment; returns its summary dict (plus ``wall_seconds``)."""
    mod = experiment_module(eid)
    kwargs = {}
    if quick and "quick" in inspect.signature(mod.run).parameters:
        kwargs["quick"] = True
    t0 = time.perf_counter()
    res = mod.run(Path(out_dir), seed=seed, jobs=jobs, **kwargs)
    wall = time.perf_counter() - t0
    if not isinstance(res, dict):
        res = {"result": res}
    return {**res, "wall_seconds": wall}


def reproduce(ids, out: Path, *, seed: int = 0, jobs: int = 1, quick: bool = False,
              keep_going: bool = False, progress: Callable[[str], None] = lambda _: None) -> dict:
    """Run the experiments ``ids`` one after the other into ``out``.

    With ``keep_going`` a failing experiment is reported (its traceback through
    ``progress``) and the others still run; otherwise its exception propagates.
    For more than one id (or ``keep_going``) ``reproduce.md``/``reproduce.json`` are
    written with the wall time and headline of each.  Returns ``{"summary", "failed",
    "total_seconds"}``.
    """
    from .common import md_table, write_json, write_text

    rows, summary, failed = [], {}, []
    t_all = time.perf_counter()
    for eid in _progress.track(ids, desc="experiments", unit="experiment") if len(ids) > 1 else ids:
        progress(f"== {eid}: running (seed {seed}, {jobs} job(s)){' [quick]' if quick else ''}")
        try:
            res = run_experiment(eid, out, seed=seed, jobs=jobs, quick=quick)
        except Exception as exc:  # keep going with the other experiments under `all`
            if not keep_going:
                raise
            progress(traceback.format_exc().rstrip("\n"))
            failed.append(eid)
            summary[eid] = {"status": "failed", "error": f"{type(exc).__name__}: {exc}"}
            rows.append((eid, "FAILED", "-"))
            continue
        wall = res.get("wall_seconds", 0.0)
        progress(f"== {eid}: done in {wall:.1f} s")
        summary[eid] = {"status": "ok", "wall_seconds": round(wall, 2),
                        "headline": res.get("headline")}
        rows.append((eid, "ok", f"{wall:.1f}"))
    total = time.perf_counter() - t_all
    if keep_going or len(ids) > 1:
        meta = {"seed": seed, "jobs": jobs, "quick": bool(quick),
                "timing": {"total_seconds": round(total, 2)}, "experiments": summary}
        write_json(out / "reproduce.json", meta)
        lines = [f"# relnav reproduce all (seed {seed}, {jobs} job(s){', quick' if quick else ''})",
                 "", md_table(("experiment", "status", "wall time [s]"), rows), "",
                 f"Total wall time: {total:.1f} s.", ""]
        for eid, s in summary.items():
            if s.get("headline"):
                lines.append(f"* **{eid}**: {s['headline']}")
        write_text(out / "reproduce.md", "\n".join(lines) + "\n")
    return {"summary": summary, "failed": failed, "total_seconds": total}


def first_table(markdown: str) -> list[list[str]]:
    """The cells of the first pipe table of ``markdown`` outside fenced code blocks (header
    first, the ``|---|`` rule dropped); ``[]`` when there is none."""
    rows: list[list[str]] = []
    fenced = False
    for line in markdown.splitlines():
        stripped = line.strip()
        if stripped.startswith("```"):
            fenced = not fenced
            continue
        if not fenced and stripped.startswith("|") and stripped.endswith("|") and len(stripped) > 1:
            cells = [c.strip() for c in stripped[1:-1].split("|")]
            if not all(set(c) <= set("-: ") and c for c in cells):
                rows.append(cells)
        elif rows:
            break
    return rows


def headline_table(eid: str, out: Path, summary: dict) -> str:
    """Text for the terminal: ``== eid (wall time)``, the headline sentence and the first
    table of ``out/<eid>.md`` with aligned columns."""
    lines = [f"== {eid} ({summary.get('wall_seconds', 0.0):.1f} s)"]
    if summary.get("status") == "failed":
        return "\n".join(lines + [f"  FAILED: {summary.get('error')}"])
    if summary.get("headline"):
        lines.append(f"  {summary['headline']}")
    md = Path(out) / f"{eid}.md"
    rows = first_table(md.read_text(encoding="utf-8")) if md.exists() else []
    if rows:
        n = max(len(r) for r in rows)
        rows = [r + [""] * (n - len(r)) for r in rows]
        width = [max(len(r[i]) for r in rows) for i in range(n)]
        for j, r in enumerate(rows):
            lines.append("  " + "  ".join(c.ljust(w) for c, w in zip(r, width)).rstrip())
            if j == 0:
                lines.append("  " + "  ".join("-" * w for w in width))
    lines.append(f"  (details: {md})")
    return "\n".join(lines)
