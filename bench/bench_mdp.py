"""Benchmark: grounding and solving (issues 2 and 15).

The machine is shared (2 cores, other engineers' jobs): absolute times are
rough, so every row prints its baseline measured in the same run and the ratio.

Rows
----
1. Ground + solve a generated building of 10^3..10^5 places in-process
   (target for 10^5: <= 3 s), next to the generator's time for the same
   building, with the phases of relnav.mdp.grounding.ground: loading the
   world into Prolog, grounding (the bulk path of relnav.mdp.tokens, which
   the navigation domain takes), removing the world module, solving.  The
   general grounding (ground_mdp/5 and parsing its file) is timed on the same
   world, its MDP compared with the bulk one, and the per-state grounding it
   replaced (tests/data/grounding/reference.pl) timed beside it.
2. Solving alone: relnav's solve (exact log-space Dijkstra + one checking
   value-iteration sweep) next to bare scipy value iteration from V = 0 to the
   same tolerance on the same CSR model.
3. Ground + solve 10^6 places in a child process (target <= 60 s, peak
   memory <= 4 GB), next to the generator's time in that process; wall and
   CPU seconds.
4. ``relnav solve W.pl --json`` on a 10^5-place file, the whole command
   (target <= 3x ``relnav generate`` of it), with where its time goes.
5. A synthetic MDP of 10^6 states x 4 actions x 3 successors: seconds per
   Bellman sweep next to a bare scipy CSR mat-vec loop and pymdptoolbox.

What the profiles showed (cProfile; SWI-Prolog profile/1), 10^5 places
----------------------------------------------------------------------
Before: ground + solve 8.1 s wall (loaded), of which the Prolog fixpoint
5.0 s: every state interpreted the whole model (19 abstract actions, each
through member_all/call_all/oi_ok with include/msort/sort), ids kept as
asserted clauses looked up by term_hash, one format/3 per state, action and
transition (518k calls, 13%); parsing that text line by line in Python 1.0 s;
value iteration 0.54 s (197 sweeps) plus 0.2 s of Python loops building the
optimal-action lists and a 418k-entry successor dict.  ``relnav solve
--json`` under cProfile: reading the world file 42 s of 57 s (relnav.loading),
grounding + solving 9.4 s, json.dump 3.7 s -- but that last figure is the
profiler's overhead on the pure-Python indenting encoder: timed plainly,
json.dump of the 10^5-place report takes 0.3-0.4 s, no more than a hand-made
writer joining C-encoded strings (tried, and dropped).
After: the model is compiled once into one clause whose abstract actions
share their common prefixes (query packs: in(R) is matched once per state,
then the label of R, then the doors), the frontier is matched 4096 states per
findall, ids live in tries, and numbers are written as whole lines by
atomic_list_concat/3: the fixpoint takes about 40% of the CPU time of the old
one on the same world; what remains is mostly writing the 3x10^5 state and
action texts (write_term/3) and the trie look-ups.  Python parses each number
line with one numpy call.  Solving is Dijkstra on the log-space graph
(exact at any distance, see relnav.mdp.exact) and one checking sweep.  Loading the world into Prolog
(relnav.loading.load_world) and reading the world file are not part of this
module and are printed as their own lines.

Profile of this round (SWI-Prolog profile/1 on the fixpoint and the world
load, cProfile on the solve), 10^5 places: loading the world into Prolog
0.9 s, of which splitting the tab-separated text into atoms 28% and assertz
of its 609,037 facts 21%; the fixpoint 2.3-2.6 s, spread thin: matching the
packed actions (g_applicable/4 and the world look-ups below it) 30%,
numbering states and actions in tries 20% (trie_destroy/1 alone 7-10%),
writing 3x10^5 texts (write_term/3) 9% and the number columns 14%, of which
formatting 2x10^5 equal probabilities as floats was half (each distinct
float is now written once); clearing the world module by retracting 6x10^5
clauses 0.3 s; in the solve, building 10^5 lists of optimal actions took
half of its 0.28 s (they are a view over the optimal pairs now).
At 10^6 places the load grew faster than the place count (0.8 s at 10^5,
4.7 s at 3x10^5, 30-32 s at 10^6, stacks at their 1 GB limit): the whole
world was one list of 1.2x10^7 atoms on the global stack, walked by every
garbage collection.  It is now read a line of 4096 records at a time, each
line's facts added before the next is read (2.5 s at 3x10^5: linear), and
the module is removed by abolishing its predicates (remove_world/1, a
seventh of retracting them in a micro-benchmark).  Before this round, 10^6
places took about 66 s of CPU and 4.06-4.2 GB; the fixpoint adds up to
1.9 GB (its tries of 10^6 states and 2x10^6 ground actions about 0.6 GB).

Profile of the last round (profile/1, cProfile, statistics/2 around single
steps; load 2-5), 10^5 places.  ``relnav solve --json``: json.dump(indent=2)
to sys.stdout cost 0.74 s CPU, json.dumps and one write of the same text 0.29 s
(the stream path writes 1.1x10^6 pieces through the text stream); the CLI now
writes once.  A hand-made writer producing the same bytes (C string encoder per
item, containers joined) also took 0.29 s: not kept.  The per-place optimal
action names took 0.20 s (one sequence look-up per place); now slices of one
list of names, 0.12 s.  In a fresh process every phase costs what it costs in
this one; start-up is imports 0.4 s (numpy + scipy 0.2, networkx 0.085 -- but
``relnav generate`` imports it too) and Prolog with the domain 0.12 s.  The
fixpoint (2.0-2.3 s) stays spread thin: trie_destroy/1 of the two tries
0.19 s (8%), the world look-ups 20% (each neighbour is tried against up to
five label predicates of the packed actions), write_term/3 7%, trie_lookup/3
6%, garbage collection 6%.  Numbering a ground action by trying
trie_insert/3 first does not work: it raises a permission error, not a
failure, for a key held with another value.  Removing the world module:
abolishing its 6x10^5 clauses takes 0.10-0.18 s on a fresh module but 0.22 s
after the fixpoint, because the indexes the grounding made (con/2, ro/1,
floor/2: 0.05-0.07 s each against 0.015-0.025) are taken down clause by
clause; static predicates (compile_predicates/1) abolish in two thirds of the
time in a micro-benchmark.  States are now numbered in their trie by the id
alone and Prolog no longer writes a reward column: a success is rewarded with
its successor's value, which the state block already holds, so Python takes
it from there (fixpoint + parse 1.82-1.95 s against 2.04-2.07 s in
alternating runs).

Profile of this round (statistics/2 around each bridge call, profile/1 on
the Prolog ones, a timer on each step of the Python one), 10^5 places,
load 2-5: the fixpoint of ground_mdp/5 (1.9-2.2 s CPU) stays spread thin
(write_term/3 9%, trie_destroy/1 8%, the world look-ups 20%, trie_lookup/3
and trie_insert/3 11%, garbage collection 6%): numbering 3x10^5 terms in
tries, matching each state on its own and writing each term as text cost
about the same, and no single change halves it.  The navigation domain is a
*token model* (one fluent in/1; every action replaces in(R) by in(R1)), so
its ground actions are the solutions of a join of fact columns: the bulk
path (relnav.mdp.tokens) fetches the facts the actions match once (0.1 s),
joins them on integer codes in numpy (0.1 s), calls the background rule
lowestconnected/2 in Prolog on the 314 (place, door) tuples that reach it,
sorts and numbers the (action, probability, outcome) triples as
ground_mdp/5 does (0.1 s) and writes the texts only where a name is not a
plain atom (0.12-0.15 s for the plain ones).  It took 1.0-1.4 s at first:
numpy's hashed unique on codes (0.17 s of the texts alone; now a mask), the
cyclic garbage collector walking the growing heap (0.05-0.2 s; paused),
value rules and absorbing conditions evaluated per state in Prolog (0.1 s;
now the same joins), and a two-argument index SWI-Prolog built on con/2
because the first call of it came from lowestconnected/2 with both
arguments bound (0.1 s to build, 0.07 s more to free with the world; the
facts are now looked up once first-argument-first, as under ground_mdp/5).
Loading the world: splitting the text into atoms was 37% of it and a third
of the fields were record tags; the facts now cross as column blocks.
Removing the world is 0.25 s, mostly the hash indexes of con/2 and floor/2
taken down clause by clause (0.1 s of the 0.3 s); without them abolishing
the 6x10^5 clauses takes 0.1 s.

Run:  .venv/bin/python bench/bench_mdp.py [--quick] [--only buildings|million|command|sweeps]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "tests" / "data" / "grounding" / "reference.pl"


def _timed(fn, *a, **k):
    w, c = time.perf_counter(), time.process_time()
    out = fn(*a, **k)
    return out, time.perf_counter() - w, time.process_time() - c


def _phases(world, engine, domain):
    """Ground + solve as relnav.mdp.grounding.ground does it (the bulk path of
    relnav.mdp.tokens for the navigation domain), timed step by step."""
    from relnav.loading import load_world, remove_world
    from relnav.mdp.solve import solve_mdp
    from relnav.mdp.tokens import ground_tokens

    wmod, t_load, c_load = _timed(load_world, world, engine=engine, domain=domain)
    mdp, t_fix, c_fix = _timed(ground_tokens, engine, domain.module, wmod)
    _, t_clear, c_clear = _timed(remove_world, wmod, engine)
    if mdp is None:
        raise SystemExit("the navigation domain did not take the bulk path")
    sol, t_solve, c_solve = _timed(solve_mdp, mdp)
    return mdp, sol, dict(load=(t_load, c_load), ground=(t_fix, c_fix),
                          remove=(t_clear, c_clear), solve=(t_solve, c_solve))


def _general_phases(world, engine, domain):
    """The general grounding (ground_mdp/5 and parsing its file) on the same world."""
    from relnav.loading import load_world, remove_world
    from relnav.mdp.grounding import parse_ground_file

    fd, tmp = tempfile.mkstemp(suffix=".txt")
    os.close(fd)
    wmod = load_world(world, engine=engine, domain=domain)
    try:
        _, t_fix, c_fix = _timed(engine.once, "findall(S, W:initial(S), _I), "
                                 "relnav_rmdp:ground_mdp(D, W, _I, F, _C)",
                                 D=domain.module, W=wmod, F=tmp)
        mdp, t_parse, c_parse = _timed(parse_ground_file, Path(tmp))
    finally:
        remove_world(wmod, engine)
        os.unlink(tmp)
    return mdp, (t_fix + t_parse, c_fix + c_parse)


def _same_mdp(a, b) -> bool:
    return (a.states == b.states and a.actions == b.actions and a.place == b.place
            and all(np.array_equal(getattr(a, f), getattr(b, f))
                    for f in ("src", "act", "dst", "prob", "reward", "absorbing", "value")))


def _reference_fixpoint(world, engine, domain):
    from relnav.loading import load_world

    engine._raw(f"use_module({json.dumps(REFERENCE.as_posix())})")
    fd, tmp = tempfile.mkstemp(suffix=".txt")
    os.close(fd)
    wmod = load_world(world, engine=engine, domain=domain)
    try:
        _, t, c = _timed(engine.once, "findall(S, W:initial(S), _I), "
                         "relnav_rmdp_reference:ground_mdp_reference(D, W, _I, F, _C)",
                         D=domain.module, W=wmod, F=tmp)
    finally:
        engine.clear_module(wmod)
        os.unlink(tmp)
    return t, c


def bench_buildings(sizes, with_reference=True):
    from relnav.bridge import get_engine
    from relnav.buildings.generator import generate_building
    from relnav.loading import load_domain

    engine = get_engine()
    domain = load_domain(engine=engine)
    print("\n== 1. ground + solve, generated buildings   [wall s / CPU s]")
    for n in sizes:
        w, t_gen, c_gen = _timed(generate_building, n, seed=1)
        mdp, sol, ph = _phases(w, engine, domain)
        total = sum(v[0] for v in ph.values())
        ctotal = sum(v[1] for v in ph.values())
        print(f"{n:>8} places: {mdp.n_states} states, {len(mdp.src)} transitions")
        print("          " + "  ".join(f"{k} {v[0]:.2f}/{v[1]:.2f}" for k, v in ph.items()))
        target = "  (target <= 3 s)" if n == 10 ** 5 else ""
        print(f"          ground+solve {total:.2f} s wall, {ctotal:.2f} s CPU{target}; "
              f"generator {t_gen:.2f}/{c_gen:.2f}; ratio ground+solve/generate "
              f"{total / t_gen:.2f} wall, {ctotal / c_gen:.2f} CPU")
        general, (t_g, c_g) = _general_phases(w, engine, domain)
        print(f"          bulk grounding {ph['ground'][0]:.2f}/{ph['ground'][1]:.2f} vs the general "
              f"ground_mdp/5 + parse {t_g:.2f}/{c_g:.2f}: ratio {ph['ground'][1] / c_g:.2f} CPU; "
              f"identical MDP: {_same_mdp(mdp, general)}")
        if with_reference:
            t_ref, c_ref = _reference_fixpoint(w, engine, domain)
            print(f"          general grounding vs the per-state reference {t_ref:.2f}/{c_ref:.2f}: "
                  f"ratio {c_g / c_ref:.2f} CPU")
        bench_solve_only(mdp)


def bench_solve_only(mdp, rounds=3):
    from relnav.mdp.solve import solve_mdp
    from relnav.mdp.value_iteration import compile_pairs

    m = compile_pairs(mdp.n_states, mdp.src, mdp.act, mdp.dst, mdp.prob, mdp.reward)
    P, R, idx = m.P, m.R, m.starts[:-1][m.has_action]
    act_states = np.flatnonzero(m.has_action)

    def bare():                       # value iteration from 0 to the same tolerance
        V = np.zeros(m.n_states)
        for _ in range(10_000):
            Vn = np.zeros_like(V)
            Vn[act_states] = np.maximum.reduceat(R + 0.9 * (P @ V), idx)
            if np.abs(Vn - V).max() < 1e-9:
                return Vn
            V = Vn
        return V

    ours, theirs = [], []
    for _ in range(rounds):
        _, t, _ = _timed(solve_mdp, mdp)
        ours.append(t)
        _, t, _ = _timed(bare)
        theirs.append(t)
    print(f"          solve {statistics.median(ours):.3f} s (exact + check, optimal sets, successors) vs "
          f"bare scipy value iteration {statistics.median(theirs):.3f} s: ratio "
          f"{statistics.median(ours) / statistics.median(theirs):.2f} (median of {rounds})")


def bench_million(n=10 ** 6):
    """Row 3, in a child process so that its peak memory is its own."""
    code = f"""
import resource, time
from relnav.buildings.generator import generate_building
from relnav.mdp.grounding import ground
from relnav.mdp.solve import solve_mdp
def timed(f, *a):
    w, c = time.perf_counter(), time.process_time()
    out = f(*a)
    return out, time.perf_counter() - w, time.process_time() - c
w, gw, gc = timed(lambda: generate_building({n}, seed=1))
mdp, aw, ac = timed(ground, w)
sol, bw, bc = timed(solve_mdp, mdp)
print(gw, gc, aw, ac, bw, bc, mdp.n_states, len(mdp.src),
      resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
"""
    print(f"\n== 3. ground + solve {n:,} places (child process)   [wall s / CPU s]")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    if out.returncode:
        raise SystemExit(f"the 10^6 run failed:\n{out.stderr}")
    gw, gc, aw, ac, bw, bc, ns, nt, rss = out.stdout.split()
    gw, gc, aw, ac, bw, bc = map(float, (gw, gc, aw, ac, bw, bc))
    print(f"generator {gw:.1f}/{gc:.1f}; ground {aw:.1f}/{ac:.1f} + solve {bw:.1f}/{bc:.1f} = "
          f"{aw + bw:.1f}/{ac + bc:.1f} (target <= 60 s), ratio to generator "
          f"{(aw + bw) / gw:.2f} wall, {(ac + bc) / gc:.2f} CPU; {ns} states, {nt} transitions; "
          f"peak memory {float(rss) / 1024:.2f} GB (target <= 4 GB)")


def _command(cmd: list[str]) -> tuple[float, float, bytes]:
    """Wall and CPU seconds (the child's user + system time) and output of a command."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), out.stdout


def bench_solve_command(n=10 ** 5):
    """Row 4: the whole command against the generator command, then where the time goes."""
    relnav = [sys.executable, "-m", "relnav.cli"]
    print(f"\n== 4. relnav solve W.pl --json, {n:,} places, whole command   [wall s / CPU s]")
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "w.pl"
        t_gen, c_gen, _ = _command(relnav + ["generate", "--places", str(n), "--seed", "1",
                                             "--out", str(path)])
        t_solve, c_solve, out = _command(relnav + ["solve", str(path), "--json"])
        print(f"relnav generate {t_gen:.1f}/{c_gen:.1f}; relnav solve --json {t_solve:.1f}/{c_solve:.1f} "
              f"({len(out) / 1e6:.0f} MB): ratio {t_solve / t_gen:.2f} wall, {c_solve / c_gen:.2f} CPU "
              "(target <= 3)")
        from relnav.loading import read_world
        from relnav.mdp.report import solution_data
        from relnav.mdp.solve import solve_world

        w, _, c_read = _timed(read_world, path)
        sol, _, c_gs = _timed(solve_world, w)
        data, _, c_data = _timed(solution_data, w.name, sol)
        _, _, c_json = _timed(json.dumps, data, indent=2, ensure_ascii=False)
        c_start = c_solve - c_read - c_gs - c_data - c_json
        print(f"in-process CPU: read the world file {c_read:.1f} s (relnav.loading); ground + solve "
              f"{c_gs:.1f} s; report {c_data:.2f} s; JSON {c_json:.2f} s; the rest "
              f"(about {c_start:.1f} s) is start-up: interpreter, imports, Prolog and its modules")


def synthetic(n_states, n_actions=4, n_succ=3, seed=0):
    rng = np.random.default_rng(seed)
    src = np.repeat(np.arange(n_states), n_actions * n_succ)
    act = np.tile(np.repeat(np.arange(n_actions), n_succ), n_states)
    dst = rng.integers(0, n_states, size=len(src))
    prob = rng.random(len(src)).reshape(-1, n_succ)
    prob /= prob.sum(axis=1, keepdims=True)
    reward = (rng.random(len(src)) < 0.01).astype(float)
    return src, act, dst, prob.ravel(), reward


def bench_sweeps(n_states, sweeps, with_mdptoolbox_up_to, rounds=5):
    from relnav.mdp.value_iteration import _vi_core, compile_pairs

    print(f"\n== 5. synthetic MDP: {n_states:,} states x 4 actions x 3 successors")
    src, act, dst, prob, reward = synthetic(n_states)
    t = time.perf_counter()
    model = compile_pairs(n_states, src, act, dst, prob, reward)
    print(f"compile (pairs, CSR): {time.perf_counter() - t:.2f} s")
    # relnav (a fixed number of sweeps: tol=-1 never stops early) and the same sweep written
    # directly with scipy, in interleaved rounds so that load from other processes hits both
    # alike; the ratio is taken per round, medians over the rounds
    P, R, idx = model.P, model.R, model.starts[:-1][model.has_action]

    def bare(k):
        V = np.zeros(n_states)
        for _ in range(k):
            Q = R + 0.9 * (P @ V)
            V = np.maximum.reduceat(Q, idx)

    _vi_core(model, 0.9, -1.0, 1, None)
    bare(1)
    ours, theirs = [], []
    for _ in range(rounds):
        t = time.perf_counter()
        _vi_core(model, 0.9, -1.0, sweeps, None)
        ours.append((time.perf_counter() - t) / sweeps)
        t = time.perf_counter()
        bare(sweeps)
        theirs.append((time.perf_counter() - t) / sweeps)
    ratios = [a / b for a, b in zip(ours, theirs)]
    relnav_s = statistics.median(ours)
    print(f"relnav value_iteration: {relnav_s * 1e3:8.1f} ms/sweep")
    print(f"bare scipy CSR loop:    {statistics.median(theirs) * 1e3:8.1f} ms/sweep   ratio relnav/bare = "
          f"{statistics.median(ratios):.2f} (median of {rounds} interleaved rounds, range "
          f"{min(ratios):.2f}-{max(ratios):.2f}; target <= 1.2)")
    try:
        import mdptoolbox.mdp as mdpt
    except ImportError:
        print("pymdptoolbox: not installed (pip install -e '.[bench]')")
        return
    for n in [10 ** k for k in range(2, 8) if 10 ** k <= with_mdptoolbox_up_to]:
        s2, a2, d2, p2, r2 = synthetic(n)
        Ps = [sp.csr_matrix((p2[a2 == a], (s2[a2 == a], d2[a2 == a])), shape=(n, n)) for a in range(4)]
        Rs = np.stack([np.bincount(s2[a2 == a], weights=(p2 * r2)[a2 == a], minlength=n)
                       for a in range(4)], axis=1)
        t = time.perf_counter()
        try:
            vi = mdpt.ValueIteration(Ps, Rs, 0.9, epsilon=1e-300, max_iter=sweeps)
        except MemoryError as exc:
            print(f"pymdptoolbox n={n:>9,}: unusable: its input check needs an n x n dense "
                  f"array ({str(exc).split('for an array')[0].strip()})")
            break
        setup = time.perf_counter() - t
        t = time.perf_counter()
        vi.run()
        per = (time.perf_counter() - t) / max(vi.iter, 1)
        m = compile_pairs(n, s2, a2, d2, p2, r2)
        t = time.perf_counter()
        _vi_core(m, 0.9, -1.0, sweeps, None)
        ours = (time.perf_counter() - t) / sweeps
        print(f"pymdptoolbox n={n:>9,}: set-up+checks {setup:7.2f} s, {per * 1e3:8.2f} ms/sweep "
              f"(relnav {ours * 1e3:7.2f} ms/sweep)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes (seconds, not minutes)")
    ap.add_argument("--only", choices=["buildings", "million", "command", "sweeps"], action="append",
                    help="run only these rows (repeatable)")
    args = ap.parse_args()
    only = set(args.only or ["buildings", "million", "command", "sweeps"])
    if args.quick:
        only.discard("million")
    if "buildings" in only:
        bench_buildings([10 ** 3, 10 ** 4] if args.quick else [10 ** 3, 10 ** 4, 10 ** 5])
    if "million" in only:
        bench_million()
    if "command" in only:
        bench_solve_command(10 ** 4 if args.quick else 10 ** 5)
    if "sweeps" in only:
        if args.quick:
            bench_sweeps(10 ** 5, 5, 10 ** 4)
        else:
            bench_sweeps(10 ** 6, 10, 10 ** 5)


if __name__ == "__main__":
    main()
