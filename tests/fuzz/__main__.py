"""``python -m tests.fuzz [--cases N] [--seed S] [--jobs J] [--timeout T] [--kind K ...]``.

Runs the reproducers of issue 12, then draws N cases (default 10,000) spread over the input kinds with hypothesis, runs them
on J worker processes (each case under a wall-clock limit of T seconds) and prints one
row per input kind: cases, successes, clear errors, tracebacks, crashes, hangs, unclear
errors (plus user output on stdout, and broken output promises).  Exits 1 unless there
are no tracebacks, crashes, hangs, unclear errors, foreign output or broken promises, i.e.
every error is clear.  ``--failures FILE`` writes every failing case (command, note,
detail) as JSON lines.
"""
from __future__ import annotations

import argparse
import json
import signal
import sys
import time

from .campaign import draw_cases, table
from .runner import BAD, run_parallel


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tests.fuzz", description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=10_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds before a case is a hang")
    ap.add_argument("--bridge-seconds", type=float, default=8.0,
                    help="the bridge's wall-clock limit per Prolog call in the workers")
    ap.add_argument("--kind", action="append", help="only these input kinds (repeatable)")
    ap.add_argument("--failures", help="write failing cases here (JSON lines)")
    ap.add_argument("--reproducers-only", action="store_true", help="run only the issue's reproducers")
    args = ap.parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))   # atexit then kills the workers
    t0 = time.monotonic()
    cases = draw_cases(0 if args.reproducers_only else args.cases, seed=args.seed, kinds=args.kind)
    print(f"drew {len(cases)} cases in {time.monotonic() - t0:.1f} s; running on {args.jobs} workers",
          flush=True)
    done = [0]

    def progress(res):
        done[0] += 1
        if res.outcome in BAD:
            print(f"  {res.outcome}: {res.case.describe()[:200]}\n      -> {res.detail[:300]}", flush=True)
        if done[0] % 500 == 0:
            print(f"  ... {done[0]}/{len(cases)} ({time.monotonic() - t0:.0f} s)", flush=True)

    results = run_parallel(cases, jobs=args.jobs, timeout=args.timeout, bridge_seconds=args.bridge_seconds,
                           progress=progress)
    print()
    print(table(results))
    print(f"\n{len(results)} cases in {time.monotonic() - t0:.0f} s")
    bad = [r for r in results if r.outcome in BAD]
    if args.failures:
        with open(args.failures, "w") as fh:
            for r in bad:
                fh.write(json.dumps({"kind": r.case.kind, "outcome": r.outcome, "note": r.case.note,
                                     "argv": r.case.argv, "detail": r.detail}) + "\n")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
