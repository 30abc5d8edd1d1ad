"""Benchmark: one T-R interpreter tick, 3-level nested program, 100 numeric percepts.

    python bench/bench_tr.py [--ticks 2000] [--facts 100]

Program ``top`` calls ``mid`` calls ``low``; each program has a few rules whose
conditions fail (arithmetic over the numeric percepts) above the active one, so
every tick evaluates the whole stack.  The world reports ``--facts`` random
percepts ``f<i>`` per tick.  Printed in the same process: one bare pyswip query
(``X = 1`` through pyswip's own ``Prolog.query``), the baseline of every ratio,
and the issue's figure for a tick before this work (229-331 us, 7.5x the bare
pyswip query when measured here).  Times are per call, as CPU time of the
calling thread (``time.thread_time``) and as wall time: the machine is shared
(2 cores, several users), and under load wall times inflate unevenly; the CPU
ratios are the ones to compare.

Where a tick's time went (cProfile of ``Interpreter.run`` and SWI-Prolog's
``statistics/2`` around the Prolog side, 100 percepts): about 40% in passing the
100 values through the C interface (two ctypes calls per value), 30% in Prolog
retracting and asserting 100 ``val/2`` facts and checking ``predicate_property``
for every belief lookup, the rest in the bridge call, answer decoding and
``term()`` of the path.  Now a tick (``relnav_tr:tr_tick/8``) changes no
database: the values arrive as one term behind a name index; only the percepts
the programs can observe cross the bridge (``tr_observed/2``: here 11 of 100 -
a program that reads ``val(X, _)`` with ``X`` unbound gets all of them, the row
"all percepts observed"); a tick whose answer text repeats is not decoded again.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

PROGRAM = """
tr_program(top). tr_program(mid(X)). tr_program(low(X, Y)).
tr_rule(top, 1, (val(f0, A), A > 2.0), nil).
tr_rule(top, 2, (val(f1, A), val(f2, B), A + B > 3.0), durative(stop)).
tr_rule(top, 3, (val(f3, A), A < -1.0), call(mid(a))).
tr_rule(top, 4, true, call(mid(b))).
tr_rule(mid(X), 1, (val(f4, A), A > 2.0), nil).
tr_rule(mid(X), 2, (val(f5, A), val(f6, B), A * B > 5.0), durative(wait(X))).
tr_rule(mid(X), 3, true, call(low(X, c))).
tr_rule(low(X, Y), 1, (val(f7, A), A > 2.0), nil).
tr_rule(low(X, Y), 2, (val(f8, A), A > 1.5, val(f9, B), B > 1.5), durative(turn(X))).
tr_rule(low(X, Y), 3, (val(f10, A), A >= 0.0), durative(go(X, Y))).
"""

#: The same program with a condition in its first rule that reads every percept
#: (``val(N, V)`` with N unbound), so all of them cross the bridge each tick.
PROGRAM_ALL = PROGRAM.replace("(val(f0, A), A > 2.0)", "(val(f0, A), A > 2.0 ; val(_N, V), V > 5.0)", 1)

ISSUE_TICK_US = (229, 331)


class NoiseWorld:
    """``n`` numeric percepts in [0, 1) each tick (so the deepest rule stays active)."""

    def __init__(self, n: int, seed: int = 0):
        self.n = n
        self.names = [f"f{i}" for i in range(n)]
        self.rng = np.random.default_rng(seed)

    def percepts(self):
        return dict(zip(self.names, self.rng.random(self.n).tolist()))

    def execute(self, action) -> bool:
        return True


def timeit(fn, n, clock=time.perf_counter):
    t = clock()
    for _ in range(n):
        fn()
    return (clock() - t) / n


def both(fn, n, rounds=3):
    """(CPU seconds, wall seconds) per call, the best of ``rounds``."""
    cpu = min(timeit(fn, n, time.thread_time) for _ in range(rounds))
    wall = min(timeit(fn, n) for _ in range(rounds))
    return cpu, wall


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ticks", type=int, default=2000)
    ap.add_argument("--facts", type=int, default=100)
    a = ap.parse_args(argv)

    from relnav.bridge import get_engine
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs_text
    eng = get_engine()
    world = NoiseWorld(a.facts)
    rows = []
    for label, text in (("interpreter tick (percepts + evaluate stack + act)", PROGRAM),
                        ("interpreter tick, all percepts observed", PROGRAM_ALL)):
        it = Interpreter(load_programs_text(text), engine=eng)
        it.run(world, "top", max_ticks=50, raise_on_error=False)     # warm up
        n = a.ticks

        def one_run(it=it, n=n):
            run = it.run(world, "top", max_ticks=n, raise_on_error=False)
            assert len(run.ticks) == n
            assert run.ticks[-1].path == (("top", 4), ("mid(b)", 3), ("low(b, c)", 3)), run.ticks[-1].path
        cpu, wall = both(one_run, 1)
        rows.append((label, cpu / n, wall / n))
        it.close()
    wcpu, wwall = both(world.percepts, 2000)
    rows.insert(1, ("  of which the world's percepts()", wcpu, wwall))
    for _ in range(200):
        eng.pyswip_round_trip()
    base = both(eng.pyswip_round_trip, 2000)
    rows.append(("bare pyswip query Prolog.query(\"X = 1\") (baseline)", *base))
    rows.append(('bare bridge query eng.query("true")', *both(lambda: eng.query("true"), 2000)))
    rows.append(("bare bridge apply (relnav_bridge:max_term_depth/1)",
                 *both(lambda: eng.apply("relnav_bridge", "max_term_depth", []), 2000)))
    print(f"T-R interpreter, 3-level nested program, {a.facts} percepts, {a.ticks} ticks per run")
    print("| measure | CPU per call | x bare pyswip (CPU) | wall per call | x bare pyswip (wall) |")
    print("|---|---:|---:|---:|---:|")
    for name, c, w in rows:
        print(f"| {name} | {1e6 * c:.0f} us | {c / base[0]:.2f} | {1e6 * w:.0f} us | {w / base[1]:.2f} |")
    tick = rows[0][1]
    print(f"\none tick: {1e6 * tick:.0f} us CPU = {tick / base[0]:.2f} bare pyswip queries "
          f"(issue's baseline: {ISSUE_TICK_US[0]}-{ISSUE_TICK_US[1]} us, 7.5x; target <= 100 us); "
          f"without the world's percepts: {1e6 * (tick - wcpu):.0f} us")
    corner_worlds(a.ticks // 4)


def corner_worlds(n: int) -> None:
    """One step of the N2 corner world (forward/turn mix, sensing included) on IR-SIM
    and on the own ray-casting simulator, in the same process."""
    from relnav.sim.corner import CornerWorld
    from relnav.sim.corner_irsim import IrsimCornerWorld, available
    worlds = [("own ray casting (relnav/sim/corner.py)", CornerWorld())]
    if available():
        worlds.insert(0, ("IR-SIM (relnav/sim/corner_irsim.py)", IrsimCornerWorld()))
    acts = ("forward", "forward", "turn_right", "forward", "turn_left")
    res = []
    for name, w in worlds:
        w.reset(seed=1)

        def step(k=[0]):
            k[0] += 1
            w.step(acts[k[0] % len(acts)])
            if k[0] % 100 == 0:
                w.reset(seed=k[0])
        step()
        res.append((name, timeit(step, n)))
    base = res[-1][1]
    print(f"\ncorner world (N2), {n} steps each")
    print("| simulator | time per step | steps/s | x own |")
    print("|---|---:|---:|---:|")
    for name, s in res:
        print(f"| {name} | {1e6 * s:.0f} µs | {1 / s:,.0f} | {s / base:.1f} |")


if __name__ == "__main__":
    main()
