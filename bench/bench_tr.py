"""Benchmark: T-R interpreter ticks per second, 3-level nested program, 100-fact beliefs.

    python bench/bench_tr.py [--ticks 2000] [--facts 100]

Program ``top`` calls ``mid`` calls ``low``; each program has a few rules whose
conditions fail (arithmetic over the numeric percepts) above the active one, so
every tick evaluates the whole stack.  Each tick writes ``--facts`` percept facts
(``val(f<i>, X)``) into the belief store and evaluates the stack — one Prolog
query per tick.  Printed next to it, measured in the same process: one bare
pyswip query (``X = 1`` through pyswip's own ``Prolog.query``, on the bridge's
Prolog object), one bare bridge query ``eng.query("true")``, one ``set_facts`` of
the same beliefs, and one stack evaluation on unchanged beliefs.  Ratios are
against the bare pyswip query of the same run (the machine may be loaded).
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


class NoiseWorld:
    """``n`` numeric percepts in [0, 1) each tick (so the deepest rule stays active)."""

    def __init__(self, n: int, seed: int = 0):
        self.n = n
        self.rng = np.random.default_rng(seed)

    def percepts(self):
        return {f"f{i}": float(v) for i, v in enumerate(self.rng.random(self.n))}

    def execute(self, action) -> bool:
        return True


def timeit(fn, n):
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ticks", type=int, default=2000)
    ap.add_argument("--facts", type=int, default=100)
    a = ap.parse_args(argv)

    from relnav.bridge import get_engine
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs_text, percept_facts
    eng = get_engine()
    it = Interpreter(load_programs_text(PROGRAM), engine=eng)
    world = NoiseWorld(a.facts)
    it.run(world, "top", max_ticks=50, raise_on_error=False)     # warm up
    t = time.perf_counter()
    run = it.run(world, "top", max_ticks=a.ticks, raise_on_error=False)
    per_tick = (time.perf_counter() - t) / len(run.ticks)
    assert run.ticks[-1].path == (("top", 4), ("mid(b)", 3), ("low(b, c)", 3)), run.ticks[-1].path

    facts = percept_facts(world.percepts())
    pyswip_bare = eng.pyswip_round_trip

    for _ in range(200):
        pyswip_bare()
    raw = timeit(pyswip_bare, 2000)
    bare = timeit(lambda: eng.query("true"), 2000)
    setf = timeit(lambda: eng.set_facts(it.bm, facts), 500)
    step = timeit(lambda: eng.once("relnav_tr:tr_step(PM, BM, top, 32, P)", PM=it.pm, BM=it.bm), 500)
    it.close()
    print(f"T-R interpreter, 3-level nested program, {a.facts}-fact belief store, {len(run.ticks)} ticks")
    print("| measure | time per call | per second | x bare pyswip query |")
    print("|---|---:|---:|---:|")
    for name, s in (("interpreter tick (write beliefs + evaluate stack + act)", per_tick),
                    ("bare pyswip query Prolog.query(\"X = 1\")", raw),
                    ('bare bridge query eng.query("true")', bare),
                    (f"bridge set_facts of the same {a.facts} beliefs (generic path)", setf),
                    ("stack evaluation alone (tr_step/5)", step)):
        print(f"| {name} | {1e6 * s:.0f} µs | {1 / s:,.0f} | {s / raw:.1f} |")
    print(f"\ninterpreter: {1 / per_tick:,.0f} ticks/s; one tick costs {per_tick / raw:.1f} bare "
          f"pyswip queries ({per_tick / bare:.1f} bare bridge queries)")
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
