"""``relnav reproduce e1|e2|e3|e4|e5|n1|n2|n3|all [--out DIR] [--jobs N] [--seed S] [--quick]
[--quiet] [--scheduler ADDRESS]``.

``all`` runs every experiment one after the other (each spreads its runs over
``--jobs`` processes) and writes ``reproduce.md``/``reproduce.json`` with the
wall time of each (:func:`relnav.experiments.reproduce.reproduce`).  ``--quick``
runs tiny configurations (for smoke tests; the numbers are not the experiment's).
On a terminal progress bars show on stderr; at the end each experiment's headline
and first table are printed (:func:`relnav.experiments.reproduce.headline_table`).
``--quiet`` drops the bars and the status lines.  ``--scheduler ADDRESS`` sends every
experiment's jobs to a Dask distributed scheduler (``pip install 'relnav[dask]'``) instead
of local processes; the same seed gives the same results either way.
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..errors import InputError

#: Experiment ids in the order ``all`` runs them (those of relnav.experiments.reproduce;
#: literal so that building the parser imports no experiment code; a test checks they agree).
EXPERIMENTS = ("e1", "e2", "e3", "e4", "e5", "n1", "n2", "n3")


def _status(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def cmd_reproduce(args) -> int:
    from .. import progress
    from .common import default_jobs, use_scheduler
    from .reproduce import headline_table, reproduce

    progress.configure(quiet=args.quiet)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = args.jobs if args.jobs is not None else default_jobs()
    if jobs < 1:
        raise InputError("--jobs must be at least 1")
    ids = list(EXPERIMENTS) if args.experiment == "all" else [args.experiment]
    with use_scheduler(args.scheduler):
        res = reproduce(ids, out, seed=args.seed, jobs=jobs, quick=args.quick,
                        keep_going=args.experiment == "all",
                        progress=(lambda _: None) if args.quiet else _status)
    for eid, summary in res["summary"].items():
        print(headline_table(eid, out, summary))
        print()
    print(f"results in {out}/ (total {res['total_seconds']:.1f} s)")
    if res["failed"]:
        print(f"relnav: error: experiment(s) failed: {', '.join(res['failed'])}", file=sys.stderr)
        return 1
    return 0


def add_parsers(sub) -> None:
    """Register ``reproduce`` on an argparse subparsers object."""
    p = sub.add_parser("reproduce", help="reproduce the papers' experiments (E1-E5, N1-N3)",
                       description="Run the experiments of the two papers; each writes <id>.md, "
                                   "<id>.json and plots into --out. Ends by printing each "
                                   "experiment's headline table.")
    p.add_argument("experiment", choices=EXPERIMENTS + ("all",),
                   help="an experiment id, or all (one after the other)")
    p.add_argument("--out", default="results", help="output directory")
    p.add_argument("--jobs", type=int, default=None, help="worker processes (default: all cores)")
    p.add_argument("--seed", type=int, default=0, help="seed of every random choice")
    p.add_argument("--quick", action="store_true",
                   help="tiny configurations (a smoke test; the numbers are not the experiment's)")
    p.add_argument("--quiet", action="store_true", help="no progress bars or status lines")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run the jobs on this Dask distributed scheduler, e.g. tcp://host:8786 "
                        "(default: local processes)")
    p.set_defaults(func=cmd_reproduce)
