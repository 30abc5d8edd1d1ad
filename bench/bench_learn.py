"""Benchmark: ``relnav show`` and ``relnav learn`` on generated buildings of 10^4 and 10^5 places (issue 12).

    python bench/bench_learn.py [--quick] [--sizes 10000 100000] [--trace-sizes 10000]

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
3. learning from a trace file against learning from the world it came from (the
   baseline), in subprocesses of the same run: ``relnav traces W --out T``, then
   ``relnav learn W`` and ``relnav learn T`` (whose policy files must be
   byte-identical; the line says so), and the file's clauses only read through the
   bridge (:func:`relnav.mdp.traces.iter_trace_terms`, nothing kept) in a forked
   child: wall, CPU and peak RSS, each with its ratio to ``learn W``'s.

``learn`` keeps *all* optimal actions per state and up to 16 traces per start
(``--max-per-start``), from every one of the N starts, and learns from the distinct
(local interpretation, ground action) pairs of those traces.  It never keeps the
traces (:mod:`relnav.policies.learning`): the walk of each start's optimal paths
emits each (state, action) the first time it is met, its interpretation goes into the
learner's example store (:class:`relnav.tilde.data.ExampleStore`) as Prolog text, sent
a batch at a time.  Memory is bounded by the building (its world, its MDP, one
example per (state, optimal action)), not by the traces.

What profiling found (10^5 places, generated with seed 1; cProfile, tracemalloc and
RSS per stage).  The trace-keeping learner peaked at 1.97 GB and 77 s CPU for
261,185 traces of 12.5 M steps that gave 104,489 distinct examples:

* the traces themselves, about 730 MB: 12.5 M step references in 261,185 trace
  lists, and each start's depth-first walk copying its path at every branch (196 MB
  of live path copies at the worst start);
* parsing the text of every ground action of the MDP with the safe reader, 550 MB
  and 6 s, though only the actions of the examples are needed;
* the examples crossing the bridge as one term, about 480 MB for a moment;
* the walk's CPU: ``solution.optimal[s]`` and ``successors.get`` (a binary search
  each) asked at every step, and a permutation drawn even at a state with one
  optimal action (which draws no random number).

The streamed learner keeps a tree of shared path prefixes per start, emits only the
steps after the part an earlier path of the start already had, memoises the two
lookups, parses only the examples' actions (a batch at a time), and stores the
examples a batch at a time: peak 0.64-0.66 GB and 28-33 s CPU at 10^5 places, with the
byte-identical policy file (``tests/test_policy_streaming.py`` pins the examples and
the file to the trace-keeping path).  What is left is the building: reading and
solving it (about 465 MB at 10^5 places, what ``relnav solve`` needs too), the
examples in Prolog, and the tree.

A trace file is read a piece at a time from the disk and its steps are never kept
(:func:`relnav.policies.learning.add_trace_file_examples` keeps each distinct example
once).  At 10^4 places (seed 1: a 211 MB file of 637,640 steps, 24,110 traces) the
whole-file reader this replaced peaked at 5.4 GB (463 s wall).  Streaming alone brought
that to 2.0 GB: the rest was the bridge, whose every call left about twice its
answer's size in SWI-Prolog's string buffers (``PL_get_nchars`` outside a foreign
predicate; fixed with ``PL_STRINGS_MARK``).  Now (load 4.3 on 2 cores): learning from
the file peaks at 198 MB against 184 MB from the world (1.07x), with byte-identical
policy files; its CPU time is 158 s against 2.2 s (73x), of which reading the clauses
through the safe reader is 117 s (about 1 microsecond per character of the file, in
Prolog) and the checks, the examples' texts and the store the rest.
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


def _in_child(fn) -> tuple[float, float, float]:
    """Wall seconds, CPU seconds and peak RSS (MB) of ``fn()`` run in a forked child."""
    t = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        code = 0
        try:
            fn()
        except BaseException:                         # noqa: BLE001 - reported by the exit code
            import traceback

            traceback.print_exc()
            code = 1
        os._exit(code)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - t
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit("the child process failed")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def _read_terms(path: Path) -> None:
    from relnav.mdp.traces import iter_trace_terms

    for _ in iter_trace_terms(path):
        pass


def bench_trace_file(n: int, tmp: Path) -> None:
    """``relnav learn`` from a trace file against ``relnav learn`` from the world it came from."""
    world, traces = tmp / f"tbuilding_{n}.pl", tmp / f"traces_{n}.pl"
    (tmp / "w").mkdir(exist_ok=True), (tmp / "t").mkdir(exist_ok=True)
    pw, pt = tmp / "w" / f"policy_{n}.pl", tmp / "t" / f"policy_{n}.pl"
    print(f"\n== learning from a trace file against learning from its world ({n:,} places, subprocesses)")
    _command(["generate", "--places", str(n), "--seed", "1", "--out", str(world)])
    rows = [("traces", _command(["traces", str(world), "--out", str(traces), "--quiet"])),
            ("learn world", _command(["learn", str(world), "--out", str(pw), "--quiet"])),
            ("learn traces", _command(["learn", str(traces), "--out", str(pt), "--quiet"])),
            ("read terms", _in_child(lambda: _read_terms(traces)))]
    size = traces.stat().st_size
    steps = sum(1 for line in open(traces, encoding="utf-8") if line.startswith("step("))
    print(f"  trace file: {size / 2**20:,.0f} MB, {steps:,} steps; the two policy files are "
          f"{'byte-identical' if pw.read_bytes() == pt.read_bytes() else 'DIFFERENT'}")
    (ww, wc, wm) = rows[1][1]
    print(f"{'run':>13} {'wall s':>8} {'/world':>7} {'cpu s':>8} {'/world':>7} {'peak MB':>8} {'/world':>7}")
    for name, (w, c, mb) in rows:
        print(f"{name:>13} {w:>8.2f} {w / ww:>7.2f} {c:>8.2f} {c / wc:>7.2f} {mb:>8.0f} {mb / wm:>7.2f}")
    print("  (traces: relnav traces writing the file, which keeps the traces; read terms: the file's\n"
          "   clauses read through the bridge a piece at a time and dropped, in a forked child)")


def bench_learn_split(path: Path) -> None:
    import resource

    from relnav.bridge import get_engine
    from relnav.loading import load_domain, read_world
    from relnav.mdp.solve import solve_world
    from relnav.navigation.treepolicy import (NAVIGATION_BIAS, PolicyLearner, background_clauses,
                                              policy_text)
    from relnav.policies.learning import add_optimal_examples
    from relnav.tilde.data import ExampleStore
    from relnav.tilde.settings import read_settings

    engine = get_engine()
    settings, domain = read_settings(NAVIGATION_BIAS, engine), load_domain(engine=engine)

    def timed(fn, *a, **kw):
        t, c = time.perf_counter(), time.process_time()
        out = fn(*a, **kw)
        return out, time.perf_counter() - t, time.process_time() - c

    def tree(store):
        ds = store.dataset(background_clauses(domain, engine), classes=domain.actions)
        with contextlib.redirect_stderr(io.StringIO()):
            return policy_text(PolicyLearner(domain=domain).fit(ds)), ds.n

    w, tr, cr = timed(read_world, path)
    sol, ts, cs = timed(solve_world, w)
    store = ExampleStore(settings, engine=engine, distinct=True)
    n_traces, te, ce = timed(add_optimal_examples, store, w, sol)
    (_, n_ex), tl, cl = timed(tree, store)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"  learn split in this process ({n_traces:,} traces walked, {n_ex:,} distinct examples, "
          f"peak {peak:.0f} MB):")
    print(f"{'part':>22} {'wall s':>8} {'cpu s':>8} {'/read':>7}")
    for name, t, c in (("read world", tr, cr), ("ground + solve", ts, cs),
                       ("walk traces, examples", te, ce), ("tree + policy text", tl, cl)):
        print(f"{name:>22} {t:>8.2f} {c:>8.2f} {c / cr:>7.2f}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10^4 places only")
    ap.add_argument("--sizes", type=int, nargs="*", help="numbers of places (default 10^4 and 10^5; none: skip)")
    ap.add_argument("--trace-sizes", type=int, nargs="*",
                    help="places of the buildings whose trace files are learned from (default 10^4; "
                         "2,000 with --quick; none: skip)")
    a = ap.parse_args(argv)
    sizes = a.sizes if a.sizes is not None else ([10_000] if a.quick else [10_000, 100_000])
    tsizes = a.trace_sizes if a.trace_sizes is not None else ([2_000] if a.quick else [10_000])
    with tempfile.TemporaryDirectory() as d:
        for n in sizes:
            path = bench_commands(n, Path(d))
            bench_learn_split(path)
        for n in tsizes:
            bench_trace_file(n, Path(d))


if __name__ == "__main__":
    main()
