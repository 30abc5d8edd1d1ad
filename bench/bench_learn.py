"""Benchmark: ``relnav show`` and ``relnav learn`` on generated buildings of 10^4 and 10^5 places (issue 12).

    python bench/bench_learn.py [--quick] [--sizes 10000 100000]

The machine is shared with other work, so absolute times are rough; each row is printed
with its ratio against a baseline measured in the same run:

1. whole commands in subprocesses, as a user runs them: ``relnav generate --places N``
   (the baseline: start-up, generating the building, writing its file), then
   ``relnav show FILE`` and ``relnav learn FILE --out P`` on that file.  Wall time,
   the child's CPU time, the ratio of each to ``generate``'s, and the child's peak
   resident memory (``ru_maxrss``).
2. the split of ``learn`` in this process (read the world, ground and solve it, the
   optimal traces from every start, the examples, the tree), so that the ratio
   above can be traced to its part.

``learn`` keeps *all* optimal actions per state and up to 16 traces per start
(``--max-per-start``), from every one of the N starts, and de-duplicates the local
interpretations before learning (a building has few distinct ones); the work is
therefore linear in the total length of the traces.

What the split showed (10^5 places, generated with seed 1, on the shared machine): 261,185
traces of 12.5 M steps, 104,489 distinct examples; CPU: the optimal traces 38 s (the
depth-first walk copying each path, and the step lists), the tree 23 s, the examples
6.5 s, reading the world 5.3 s, ground + solve 3.3 s.  Before one step object per
(state, action) was shared between the traces, every step built its interpretation
afresh: 10^4 places took 27.6 s of CPU and 1.65 GB, now 6.7 s and 0.28 GB.
"""
from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import tempfile
import time
from pathlib import Path


def _command(args: list[str]) -> tuple[float, float, float]:
    """Wall seconds, CPU seconds and peak RSS (MB) of ``relnav ARGS`` in a child process
    (its own resource usage, from ``wait4``)."""
    exe = Path(sys.executable).with_name("relnav")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "relnav.cli"]
    t = time.perf_counter()
    pid = os.fork()
    if pid == 0:                                      # the child: relnav, stdout discarded
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.execv(cmd[0], cmd + args)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - t
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise SystemExit(f"relnav {' '.join(args)} failed (exit {code})")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def bench_commands(n: int, tmp: Path) -> Path:
    path, pol = tmp / f"building_{n}.pl", tmp / f"policy_{n}.pl"
    print(f"\n== whole commands on a {n:,}-place building (subprocesses)")
    rows = [("generate", _command(["generate", "--places", str(n), "--seed", "1", "--out", str(path)]))]
    rows.append(("show", _command(["show", str(path)])))
    rows.append(("learn", _command(["learn", str(path), "--out", str(pol), "--quiet"])))
    (gw, gc, _) = rows[0][1]
    print(f"{'command':>10} {'wall s':>8} {'/generate':>10} {'cpu s':>8} {'/generate':>10} {'peak MB':>8}")
    for name, (w, c, mb) in rows:
        print(f"{name:>10} {w:>8.2f} {w / gw:>10.2f} {c:>8.2f} {c / gc:>10.2f} {mb:>8.0f}")
    clauses = sum(1 for line in pol.read_text().splitlines() if line.startswith("policy_"))
    print(f"  learned policy: {clauses} clauses")
    return path


def bench_learn_split(path: Path) -> None:
    from relnav.bridge import get_engine
    from relnav.loading import read_world
    from relnav.mdp.solve import solve_world
    from relnav.mdp.traces import optimal_traces
    from relnav.navigation.treepolicy import learn_policy, trace_examples

    get_engine()

    def timed(fn, *a, **kw):
        t, c = time.perf_counter(), time.process_time()
        out = fn(*a, **kw)
        return out, time.perf_counter() - t, time.process_time() - c

    w, tr, cr = timed(read_world, path)
    sol, ts, cs = timed(solve_world, w)
    traces, tt, ct = timed(optimal_traces, w, sol, max_per_start=16, seed=0)
    ex, te, ce = timed(trace_examples, traces)
    with contextlib.redirect_stderr(io.StringIO()):
        _, tl, cl = timed(learn_policy, traces=traces)
    steps = sum(len(t.steps) for t in traces)
    print(f"  learn split in this process ({len(traces):,} traces, {steps:,} steps, "
          f"{len(ex):,} distinct examples):")
    print(f"{'part':>22} {'wall s':>8} {'cpu s':>8} {'/read':>7}")
    for name, t, c in (("read world", tr, cr), ("ground + solve", ts, cs), ("optimal traces", tt, ct),
                       ("examples", te, ce), ("examples + tree", tl, cl)):
        print(f"{name:>22} {t:>8.2f} {c:>8.2f} {c / cr:>7.2f}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10^4 places only")
    ap.add_argument("--sizes", type=int, nargs="+", help="numbers of places (default 10^4 and 10^5)")
    a = ap.parse_args(argv)
    sizes = a.sizes or ([10_000] if a.quick else [10_000, 100_000])
    with tempfile.TemporaryDirectory() as d:
        for n in sizes:
            path = bench_commands(n, Path(d))
            bench_learn_split(path)


if __name__ == "__main__":
    main()
