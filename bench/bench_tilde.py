"""Benchmark of the TILDE learner (not a test): ``python bench/bench_tilde.py [--max 100000]``.

1. Generated relational data (the Bongard-style key-layout set of
   :mod:`relnav.tilde.synth`, needing a three-literal join) of 10^2 .. 10^5
   examples: load time, induction time, candidates evaluated, coverage
   calls, and the mean cost of evaluating one candidate, next to one native
   ``aggregate_all/3`` coverage query of the same candidates over the same
   (root) examples in the same process (``relnav_tilde:tilde_native_count/4``,
   timed inside Prolog), and the split of the coverage time into Prolog
   evaluation and bridge overhead.  Target: ratio <= 3.
2. ACE-layout data sets (Bongard in both layouts, 392 pictures as ACE's set, mutagenesis-style
   models): load and induction time, tree size, training and held-out
   accuracy.
3. Mutagenesis-sized (issue 15): :func:`relnav.tilde.synth.ace_mutagenesis_keys`,
   230 molecules, about 13,500 facts (5-argument ``atm/5``), modes with constant
   lists of 9 elements and 37 atom types, two lookaheads over ``bond/4`` and a
   charge threshold (``max_lookahead(2)``), about 10^5 candidates.  Prints the
   induction time, candidates and coverage calls with query packs, and, in the
   same process, the old per-candidate path (one compiled query
   ``Path, Candidate`` per candidate, run over the node's examples) on the
   candidates of the root and of the tree's first two test nodes (the whole
   induction that way takes minutes: 434 s against 5.1 s on a loaded machine),
   with the ratio; both give the same counts and the same tree.  Target: <= 4.4 s
   (ACE's time on the real set).

   Profile.  SWI-Prolog's ``profile/1`` of the per-candidate path on 600
   candidates of the node ``atm(A,B,C,40,D), D>=0.344`` over the 230 molecules:
   138,000 calls of ``'$tilde_key'/2`` and 146,129 of ``atm/6`` (600 x 230: the
   node's path is proved again for every candidate and example, with all its
   solutions when the candidate fails), 122,132 of ``>=/2``, 600 assert/erase
   (1.1 %); 82 % of the time is the per-candidate loop's own calls of the
   compiled queries.  The query pack proves the path once per example and
   stops as soon as every candidate is decided.  cProfile of the whole
   induction with packs: the scoring inside Prolog ~45 %, writing and parsing
   the candidates' text at the bridge ~30 % (cut from ~45 % by sending the
   forest of literals instead of each candidate's full list), generating the
   candidates in Python (``refine.candidates``) ~25 %.  The pack's own
   bookkeeping (a meta-call, an error handler and counters per trie node and
   example) costs a few times a compiled query's per literal: on the small
   Bongard and models-layout sets it was up to 3x slower than per-candidate
   queries, so the learner picks the pack per node only where it saves many
   proofs (``Dataset.score``: a path of three literals or more, or most
   literals shared); both ways give the same counts.  The machine is shared:
   absolute times vary with its load (3.4 s idle, 10-11 s at load 8 for the
   same induction), the ratios measured in one run much less.
4. Navigation: 10^4 (local interpretation, action) examples from the optimal
   traces of generated buildings, learned with the bundled navigation bias.
   Target: <= 10 s.
5. Per-decision latency of a learned :class:`TreePolicy` next to a trivial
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
        for name, gen, n in (("bongard, keys", lambda k, s: synth.ace_bongard(k, s), 392),
                             ("bongard, models", lambda k, s: synth.ace_bongard(k, s, "models"), 392),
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


def mutagenesis(seed: int = 0) -> dict:
    """Induction on the Mutagenesis-sized set with query packs; per-candidate baseline on 3 nodes."""
    from relnav.tilde import synth
    from relnav.tilde.data import Dataset
    from relnav.tilde.learner import TreeLearner
    from relnav.tilde.refine import Context, candidates
    from relnav.tilde.tree import Node

    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        ds = Dataset.from_ace(synth.write_dataset(d, "muta", synth.ace_mutagenesis_keys(230, seed)))
        load = time.perf_counter() - t0
        c0 = time.process_time()
        m = TreeLearner().fit(ds)
        cpu = time.process_time() - c0              # Prolog runs in this process: counted too
        s = m.summary()
        # the root and its first two test nodes on the yes side, scored both ways
        nodes, t = [], m.unpruned_tree_
        path, ctx = ds.root_path(), Context(var_types=dict(ds.key_types()),
                                            path=frozenset(ds.root_path()), next_var=2)
        while isinstance(t, Node) and len(nodes) < 3:
            nodes.append((path, ctx))
            vt = {**ctx.var_types, **dict(t.new_vars)}
            nv = max([ctx.next_var] + [v + 1 for v, _ in t.new_vars])
            uses = {**ctx.mode_uses, t.mode: ctx.mode_uses.get(t.mode, 0) + 1}
            path = path + tuple(t.conj)
            ctx = Context(var_types=vt, mode_uses=uses, path=ctx.path | frozenset(t.conj), next_var=nv)
            t = t.yes
        pack_s = base_s = 0.0
        n_cands = 0
        for i, (p, c) in enumerate(nodes):
            cands = [x.lits for x in candidates(ds.settings, c, ds.constants, ds.thresholds)]
            n_cands += len(cands)
            ds.set_node(900_000 + i, ds.ids)
            ids = [int(x) for x in ds.ids]
            ds.set_node(900_000 + i, ids)
            ds.query_packs = True
            t0 = time.perf_counter()
            a = ds.score(900_000 + i, p, cands)
            pack_s += time.perf_counter() - t0
            ds.query_packs = False
            t0 = time.perf_counter()
            b = ds.score(900_000 + i, p, cands)
            base_s += time.perf_counter() - t0
            ds.query_packs = None
            assert (a == b).all(), "query pack and per-candidate counts differ"
        ds.free_nodes()
        ds.close()
    return {"examples": ds.n, "facts": ds.n_facts, "load_s": load,
            "induction_s": s["induction_seconds"], "induction_cpu_s": cpu,
            "candidates": s["candidates_evaluated"],
            "calls": s["coverage_calls"], "prolog_s": s["coverage_prolog_seconds"],
            "nodes": s["nodes"], "accuracy": s["training_accuracy"],
            "sample_nodes": len(nodes), "sample_candidates": n_cands, "pack_s": pack_s,
            "per_candidate_s": base_s, "ratio": base_s / pack_s if pack_s else float("nan")}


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
    ap.add_argument("--only", choices=("mutagenesis",), help="run one section only")
    a = ap.parse_args(argv)
    if a.only == "mutagenesis":
        mu = mutagenesis(a.seed)
        print(mu)
        return 0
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
    print("ACE-layout data sets (relnav.tilde.synth; held-out set of the same size, next seed; "
          "Bongard as large as ACE's, whose induction ACE reports as 0.23 s):")
    print(f"{'data set':>27} {'examples':>8} {'facts':>7} {'load s':>7} {'induct s':>8} {'cands':>6} "
          f"{'nodes':>5} {'train':>6} {'test':>6}")
    for r in ace_layouts(a.seed):
        print(f"{r['name']:>27} {r['examples']:>8} {r['facts']:>7} {r['load_s']:>7.2f} "
              f"{r['induction_s']:>8.2f} {r['candidates']:>6} {r['nodes']:>5} {r['train']:>6.3f} "
              f"{r['test']:>6.3f}")
    print()
    mu = mutagenesis(a.seed)
    print(f"Mutagenesis-sized (synth.ace_mutagenesis_keys: {mu['examples']} molecules, {mu['facts']} "
          f"facts): induction {mu['induction_s']:.2f} s wall, {mu['induction_cpu_s']:.2f} s CPU "
          f"[target <= 4.4 s], "
          f"{mu['candidates']} candidates in {mu['calls']} coverage calls ({mu['prolog_s']:.2f} s inside "
          f"Prolog), {mu['nodes']} nodes, training accuracy {mu['accuracy']:.4f}")
    print(f"  same {mu['sample_candidates']} candidates of {mu['sample_nodes']} nodes (root and its "
          f"first yes-descendants), same counts: query pack {mu['pack_s']:.2f} s, per-candidate "
          f"queries {mu['per_candidate_s']:.2f} s, ratio {mu['ratio']:.1f} x")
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
