"""``relnav reproduce e1|e2|e3|e4|n1|n2|n3|all [--out DIR] [--jobs N] [--seed S] [--quick]``.

``all`` runs every experiment one after the other (each spreads its runs over
``--jobs`` processes) and writes ``reproduce.md``/``reproduce.json`` with the
wall time of each (:func:`relnav.experiments.reproduce.reproduce`).  ``--quick``
runs tiny configurations (for smoke tests; the numbers are not the experiment's).
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..errors import InputError

#: Experiment ids in the order ``all`` runs them (those of relnav.experiments.reproduce;
#: literal so that building the parser imports no experiment code; a test checks they agree).
EXPERIMENTS = ("e1", "e2", "e3", "e4", "n1", "n2", "n3")


def _progress(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def cmd_reproduce(args) -> int:
    from .common import default_jobs
    from .reproduce import reproduce

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = args.jobs if args.jobs is not None else default_jobs()
    if jobs < 1:
        raise InputError("--jobs must be at least 1")
    ids = list(EXPERIMENTS) if args.experiment == "all" else [args.experiment]
    res = reproduce(ids, out, seed=args.seed, jobs=jobs, quick=args.quick,
                    keep_going=args.experiment == "all", progress=_progress)
    print(f"results in {out}/ (total {res['total_seconds']:.1f} s)")
    if res["failed"]:
        print(f"relnav: error: experiment(s) failed: {', '.join(res['failed'])}", file=sys.stderr)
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
