"""Benchmark of the TILDE learner (not a test): ``python bench/bench_tilde.py [--max 100000]``.

1. Generated relational data (the Bongard-style key-layout set of
   :mod:`relnav.tilde.synth`, needing a three-literal join) of 10^2 .. 10^5
   examples: load time, induction time, candidates evaluated, coverage
   calls, and the mean cost of evaluating one candidate, next to one native
   ``aggregate_all/3`` coverage query of the same candidates over the same
   (root) examples in the same process (``relnav_tilde:tilde_native_count/4``,
   timed inside Prolog), and the split of the coverage time into Prolog
   evaluation and bridge overhead.  Target: ratio <= 3.
2. ACE-layout data sets (Bongard in both layouts, mutagenesis-style
   models): load and induction time, tree size, training and held-out
   accuracy.
3. Navigation: 10^4 (local interpretation, action) examples from the optimal
   traces of generated buildings, learned with the bundled navigation bias.
   Target: <= 10 s.
4. Per-decision latency of a learned :class:`TreePolicy` next to a trivial
   bridge query (``true``).  Target: <= 3x.
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np


def native_per_candidate(ds, cands, repeat: int = 3) -> float:
    """Wall seconds of one native aggregate_all coverage query over all examples (mean over cands).

    Timed inside Prolog (``get_time/1``), best of ``repeat``: the bridge is not charged.
    """
    eng = ds.engine
    ids = [int(i) for i in ds.ids]
    best = np.inf
    for _ in range(repeat):
        r = eng.once("get_time(T0), forall(member(C, Cs), relnav_tilde:tilde_native_count(D, Is, C, _)), "
                     "get_time(T1), T is T1 - T0", D=ds.module, Is=ids, Cs=[list(c) for c in cands])
        best = min(best, float(r["T"]))
    return best / len(cands)


def learner_per_candidate(ds, cands, repeat: int = 3) -> float:
    """Wall seconds per candidate of the learner's scoring call (bridge included) at the root."""
    best = np.inf
    for _ in range(repeat):
        ds.set_node(999_999, ds.ids)
        t0 = time.perf_counter()
        ds.score(999_999, ds.root_path(), cands)
        best = min(best, time.perf_counter() - t0)
        ds.free_nodes()
    return best / len(cands)


def relational(sizes, seed: int = 0) -> list[dict]:
    from relnav.tilde import synth
    from relnav.tilde.data import Dataset
    from relnav.tilde.learner import TreeLearner
    from relnav.tilde.refine import Context, candidates

    rows = []
    with tempfile.TemporaryDirectory() as d:
        for n in sizes:
            spath = synth.write_dataset(d, f"bongard{n}", synth.bongard(n, seed))
            t0 = time.perf_counter()
            ds = Dataset.from_ace(spath)
            load = time.perf_counter() - t0
            m = TreeLearner().fit(ds)
            s = m.summary()
            # the root's candidates: one learner scoring call vs native queries of each
            ctx = Context(var_types=dict(ds.key_types()), path=frozenset(ds.root_path()),
                          next_var=2)
            cands = [c.lits for c in candidates(ds.settings, ctx, ds.constants, ds.thresholds)]
            ours = learner_per_candidate(ds, cands)
            native = native_per_candidate(ds, [ds.root_path() + tuple(c) for c in cands])
            rows.append({"examples": n, "facts": ds.n_facts, "load_s": load,
                         "induction_s": s["induction_seconds"], "coverage_s": s["coverage_seconds"],
                         "prolog_s": s["coverage_prolog_seconds"], "split_s": s["split_seconds"],
                         "candidates": s["candidates_evaluated"], "calls": s["coverage_calls"],
                         "nodes": s["nodes"], "accuracy": s["training_accuracy"],
                         "mean_us_per_candidate": 1e6 * s["coverage_seconds"] / max(1, s["candidates_evaluated"]),
                         "root_us_per_candidate": 1e6 * ours,
                         "native_us_per_candidate": 1e6 * native,
                         "ratio": ours / native if native > 0 else float("nan")})
            ds.close()
    return rows


def ace_layouts(seed: int = 0) -> list[dict]:
    """Load and learn the ACE-layout data sets of :mod:`relnav.tilde.synth` (held-out accuracy too)."""
    from relnav.tilde import synth
    from relnav.tilde.data import Dataset
    from relnav.tilde.learner import TreeLearner

    rows = []
    with tempfile.TemporaryDirectory() as d:
        for name, gen, n in (("bongard, keys", lambda k, s: synth.ace_bongard(k, s), 700),
                             ("bongard, models", lambda k, s: synth.ace_bongard(k, s, "models"), 700),
                             ("mutagenesis-style, models", synth.ace_mutagenesis, 300)):
            tag = name.split(",")[0].split("-")[0] + str(len(rows))
            t0 = time.perf_counter()
            ds = Dataset.from_ace(synth.write_dataset(d, tag, gen(n, seed)))
            load = time.perf_counter() - t0
            m = TreeLearner().fit(ds)
            s = m.summary()
            test = Dataset.from_ace(synth.write_dataset(d, tag + "t", gen(n, seed + 1)))
            rows.append({"name": name, "examples": ds.n, "facts": ds.n_facts, "load_s": load,
                         "induction_s": s["induction_seconds"], "candidates": s["candidates_evaluated"],
                         "nodes": s["nodes"], "train": s["training_accuracy"], "test": m.score(test)})
            ds.close()
            test.close()
    return rows


def navigation(n_target: int = 10_000, seed: int = 0) -> dict:
    from relnav.buildings.generator import generate_building
    from relnav.mdp.solve import solve_world
    from relnav.mdp.traces import optimal_traces
    from relnav.navigation.treepolicy import learn_policy, trace_examples

    traces, n, s = [], 0, 0
    t0 = time.perf_counter()
    while n < n_target:
        w = generate_building(40, seed=seed * 1000 + s)
        tr = optimal_traces(w, solve_world(w), max_per_start=8, seed=s)
        traces += tr
        n = len(trace_examples(traces, dedupe=False))
        s += 1
    gen = time.perf_counter() - t0
    # exactly n_target examples: cut the last trace list
    kept, count = [], 0
    for tr in traces:
        if count >= n_target:
            break
        kept.append(tr)
        count += len(tr.steps)
    t0 = time.perf_counter()
    pol = learn_policy(traces=kept, dedupe=False)
    learn = time.perf_counter() - t0
    summ = pol.learner.summary()
    return {"buildings": s, "examples": pol.learner.dataset_.n, "traces_s": gen, "learn_s": learn,
            "induction_s": summ["induction_seconds"], "nodes": summ["nodes"],
            "coverage_s": summ["coverage_seconds"], "prolog_s": summ["coverage_prolog_seconds"],
            "accuracy": summ["training_accuracy"], "candidates": summ["candidates_evaluated"],
            "policy": pol}


def latency(pol, repeat: int = 2000) -> dict:
    from relnav.bridge import get_engine
    from relnav.prolog_text import Compound as C

    eng = get_engine()
    state = [C("in", ("r4",)), C("hPass", ("r4",)), C("con", ("r4", "r2")), C("vPass", ("r2",)),
             C("con", ("r4", "r5")), C("ro", ("r5",)), C("con", ("r4", "r6")), C("vPass", ("r6",)),
             C("floor", ("r4", 1)), C("floor", ("r2", 0)), C("floor", ("r2", 1)), C("floor", ("r5", 1)),
             C("floor", ("r6", 0)), C("floor", ("r6", 1))]
    memo, pol.memo = pol.memo, None          # time real decisions, not memo hits
    pyswip_trivial = eng.pyswip_round_trip
    for _ in range(50):
        pol.decide(state)
        eng.once("true")
        pyswip_trivial()
    t0 = time.perf_counter()
    for _ in range(repeat):
        eng.once("true")
    trivial = (time.perf_counter() - t0) / repeat
    t0 = time.perf_counter()
    for _ in range(repeat):
        pyswip_trivial()
    raw = (time.perf_counter() - t0) / repeat
    t0 = time.perf_counter()
    for _ in range(repeat):
        pol.decide(state)
    dec = (time.perf_counter() - t0) / repeat
    r = eng.once("term_string(S, T), get_time(T0), "
                 "forall(between(1, 1000, _), relnav_policy:policy_decide(M, S, _, _)), "
                 "get_time(T1), D is (T1 - T0) / 1000", T=pol._state_text(state), M=pol.module)
    pol.memo = {} if memo is None else memo
    pol.decide(state)
    t0 = time.perf_counter()
    for _ in range(repeat):
        pol.decide(state)
    hit = (time.perf_counter() - t0) / repeat
    return {"trivial_us": 1e6 * trivial, "pyswip_us": 1e6 * raw, "decision_us": 1e6 * dec,
            "ratio": dec / trivial, "ratio_pyswip": dec / raw,
            "prolog_us": 1e6 * float(r["D"]), "memo_us": 1e6 * hit}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--max", type=int, default=100_000, help="largest relational data set")
    ap.add_argument("--nav", type=int, default=10_000, help="navigation examples")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args(argv)
    sizes = [n for n in (100, 1_000, 10_000, 100_000) if n <= a.max]
    print("Relational (Bongard-style, key layout, 3-literal join); times in seconds, costs in us:")
    print(f"{'examples':>9} {'facts':>8} {'load':>6} {'induct':>7} {'cover':>7} {'prolog':>7} {'split':>6} "
          f"{'cands':>5} {'calls':>5} {'nodes':>5} {'acc':>5} {'mean/cand':>10} {'root/cand':>10} "
          f"{'native':>10} {'ratio':>6}")
    for r in relational(sizes, a.seed):
        print(f"{r['examples']:>9} {r['facts']:>8} {r['load_s']:>6.2f} {r['induction_s']:>7.2f} "
              f"{r['coverage_s']:>7.2f} {r['prolog_s']:>7.2f} {r['split_s']:>6.2f} {r['candidates']:>5} {r['calls']:>5} "
              f"{r['nodes']:>5} {r['accuracy']:>5.3f} {r['mean_us_per_candidate']:>10.1f} "
              f"{r['root_us_per_candidate']:>10.1f} {r['native_us_per_candidate']:>10.1f} "
              f"{r['ratio']:>6.2f}")
    print("  cover = wall time of the learner's coverage calls (bridge included), prolog = time "
          "inside Prolog of those calls;")
    print("  split = wall time of storing node sets (root, and the chosen test's yes/no split at "
          "every node);")
    print("  mean/cand = cover / candidates over the whole induction (nodes shrink with depth); "
          "root/cand = one scoring")
    print("  call of all root candidates over all examples, per candidate; native = one "
          "aggregate_all/3 count query of the")
    print("  same candidate over the same examples, timed inside Prolog (best of 3); ratio = "
          "root/cand / native (target <= 3).")
    print()
    print("ACE-layout data sets (relnav.tilde.synth; held-out set of the same size, next seed):")
    print(f"{'data set':>27} {'examples':>8} {'facts':>7} {'load s':>7} {'induct s':>8} {'cands':>6} "
          f"{'nodes':>5} {'train':>6} {'test':>6}")
    for r in ace_layouts(a.seed):
        print(f"{r['name']:>27} {r['examples']:>8} {r['facts']:>7} {r['load_s']:>7.2f} "
              f"{r['induction_s']:>8.2f} {r['candidates']:>6} {r['nodes']:>5} {r['train']:>6.3f} "
              f"{r['test']:>6.3f}")
    print()
    nav = navigation(a.nav, a.seed)
    print(f"Navigation: {nav['examples']} examples from {nav['buildings']} generated buildings "
          f"(traces {nav['traces_s']:.1f} s): learned in {nav['learn_s']:.2f} s "
          f"(induction {nav['induction_s']:.2f} s, of it coverage {nav['coverage_s']:.2f} s, "
          f"{nav['prolog_s']:.2f} s inside Prolog; {nav['candidates']} candidates), "
          f"{nav['nodes']} nodes, training accuracy {nav['accuracy']:.3f}  [target <= 10 s]")
    lat = latency(nav["policy"])
    print(f"Policy decision on one corridor state with floors (14 facts): {lat['decision_us']:.0f} us = "
          f"{lat['ratio_pyswip']:.2f} x a trivial pyswip query ({lat['pyswip_us']:.0f} us), "
          f"{lat['ratio']:.2f} x a trivial bridge query ({lat['trivial_us']:.0f} us); of it "
          f"{lat['prolog_us']:.0f} us evaluating the policy inside Prolog; a repeated state (memo hit): "
          f"{lat['memo_us']:.1f} us.\n  (The decision latency target, <= 3 x the pyswip query over the "
          f"views of a whole building, is measured by bench/bench_navigation.py.)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
