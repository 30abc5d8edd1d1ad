"""``relnav reproduce e2|e3|e4|n1|n2|n3|all [--out DIR] [--jobs N] [--seed S] [--quick]``.

Each experiment is a module ``relnav.experiments.<id>`` (the repository's
``experiments/<id>.py``) with ``run(out_dir: Path, seed: int, jobs: int) -> dict``
writing ``<id>.md``, ``<id>.json`` and PNG plots into ``out_dir``.  ``all`` runs
every experiment that is installed, one after the other (each spreads its runs
over ``--jobs`` processes), and writes ``reproduce.md``/``reproduce.json`` with
the wall time of each.  ``--quick`` runs tiny configurations (for smoke tests;
the numbers are not the experiment's).
"""
from __future__ import annotations

import importlib
import inspect
import sys
import time
import traceback
from pathlib import Path

from ..errors import InputError

#: Experiment ids in the order ``all`` runs them.
EXPERIMENTS = ("e1", "e2", "e3", "e4", "n1", "n2", "n3")


def experiment_module(eid: str):
    """The module of experiment ``eid``, or ``None`` when it is not installed."""
    try:
        return importlib.import_module(f"relnav.experiments.{eid}")
    except ModuleNotFoundError as exc:
        if exc.name in (f"relnav.experiments.{eid}",):
            return None
        raise


def run_experiment(eid: str, out_dir: Path, *, seed: int = 0, jobs: int = 1, quick: bool = False) -> dict:
    """Run one experiment; returns its summary dict (plus ``wall_seconds``)."""
    mod = experiment_module(eid)
    if mod is None or not hasattr(mod, "run"):
        raise InputError(f"experiment {eid!r} is not installed (relnav.experiments.{eid}.run)")
    kwargs = {}
    params = inspect.signature(mod.run).parameters
    if quick and "quick" in params:
        kwargs["quick"] = True
    t0 = time.perf_counter()
    res = mod.run(Path(out_dir), seed=seed, jobs=jobs, **kwargs)
    wall = time.perf_counter() - t0
    if not isinstance(res, dict):
        res = {"result": res}
    return {**res, "wall_seconds": wall}


def cmd_reproduce(args) -> int:
    from .common import default_jobs, md_table, write_json, write_text

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = args.jobs if args.jobs is not None else default_jobs()
    if jobs < 1:
        raise InputError("--jobs must be at least 1")
    ids = list(EXPERIMENTS) if args.experiment == "all" else [args.experiment]
    rows, summary, failed = [], {}, []
    t_all = time.perf_counter()
    for eid in ids:
        mod = experiment_module(eid)
        if mod is None:
            print(f"== {eid}: not installed, skipped", file=sys.stderr)
            summary[eid] = {"status": "not installed"}
            rows.append((eid, "not installed", "-"))
            if args.experiment != "all":
                raise InputError(f"experiment {eid!r} is not installed")
            continue
        print(f"== {eid}: running (seed {args.seed}, {jobs} job(s)){' [quick]' if args.quick else ''}",
              file=sys.stderr, flush=True)
        try:
            res = run_experiment(eid, out, seed=args.seed, jobs=jobs, quick=args.quick)
        except Exception as exc:  # keep going with the other experiments under `all`
            if args.experiment != "all":
                raise
            traceback.print_exc()
            failed.append(eid)
            summary[eid] = {"status": "failed", "error": f"{type(exc).__name__}: {exc}"}
            rows.append((eid, "FAILED", "-"))
            continue
        wall = res.get("wall_seconds", 0.0)
        print(f"== {eid}: done in {wall:.1f} s", file=sys.stderr, flush=True)
        summary[eid] = {"status": "ok", "wall_seconds": round(wall, 2),
                        "headline": res.get("headline")}
        rows.append((eid, "ok", f"{wall:.1f}"))
    total = time.perf_counter() - t_all
    if args.experiment == "all" or len(ids) > 1:
        meta = {"seed": args.seed, "jobs": jobs, "quick": bool(args.quick),
                "timing": {"total_seconds": round(total, 2)}, "experiments": summary}
        write_json(out / "reproduce.json", meta)
        lines = [f"# relnav reproduce all (seed {args.seed}, {jobs} job(s){', quick' if args.quick else ''})",
                 "", md_table(("experiment", "status", "wall time [s]"), rows), "",
                 f"Total wall time: {total:.1f} s.", ""]
        for eid, s in summary.items():
            if s.get("headline"):
                lines.append(f"* **{eid}**: {s['headline']}")
        write_text(out / "reproduce.md", "\n".join(lines) + "\n")
    print(f"results in {out}/ (total {total:.1f} s)")
    if failed:
        print(f"relnav: error: experiment(s) failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


def add_parsers(sub) -> None:
    """Register ``reproduce`` on an argparse subparsers object."""
    p = sub.add_parser("reproduce", help="reproduce the papers' experiments (E1-E4, N1-N3)")
    p.add_argument("experiment", choices=EXPERIMENTS + ("all",))
    p.add_argument("--out", default="results", help="output directory (default results/)")
    p.add_argument("--jobs", type=int, default=None, help="worker processes (default: all cores)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--quick", action="store_true", help="tiny configurations (smoke test)")
    p.set_defaults(func=cmd_reproduce)
