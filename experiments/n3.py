"""N3: migrating prototype points on Botworld, primed backwards by a teacher (Nilsson §VIII-D).

Protocol (one *variant* = one set of learner parameters, all seeded from ``seed``):

1. Seven prototypes B, C, D, BB, CC, DD, E (move, turn ccw, turn cw, move, turn ccw,
   turn cw, grab), all at (1/2, ..., 1/2), rank and mass 0; inputs x1..x9 of
   :func:`relnav.rl.botworld_rl.nilsson_features`; goal x1 = 1 with rank 100.
2. Priming, backwards from the goal: for each stage E, B, C, D, BB, CC, DD the bot is
   placed ``prime_runs`` times at a random pose where that prototype's ideal rule is
   the highest true one, and the teacher (:func:`relnav.rl.botworld_rl.ideal_teacher`)
   selects the prototypes until the grab.
3. Continued learning without the teacher: ``continue_runs`` runs from the world's
   random starts.
4. Success of the greedy nearest-prototype policy (= the exported T-R program) on
   ``eval_runs`` held-out random starts: before priming, after priming, and after
   every block of continued learning.

Variants: the paper's rules; the "repel" variant of the lower-rank move; a stress
test with epsilon-exploration during continued learning; and no teacher at all; plus
further seeds of the paper's variant (stability over seeds).

The same command also runs the T-R net experiment (§VIII-B/C;
:func:`relnav.experiments.n3_trnet.trnet_task`):
T-R nets with sigmoid or product AND layers, with and without 100 teacher-driven
episodes, and tabular Q as a calibration, on Botworld (plus further seeds of the
nets), T-R nets on the corner world, the Squish learning curve on N1's inputs, and
writes ``trnet.md/.json/.png`` (learning curves against Squish and the prototypes,
the extracted programs, their measured regression property, a verdict computed
from the runs).  ``run(..., quick=True)`` (``relnav reproduce n3 --quick``) uses
tiny protocols: a smoke test whose figures are not the experiment's.
"""
from __future__ import annotations

import json
from pathlib import Path

from relnav.files import write_atomic
from relnav.rl.export import prototype_rules, rules_policy
from relnav.rl.trnet_protocol import TRNET_BOT, TRNET_CORNER

from .n3_checks import EVAL_SEED_BASE, prolog_regression, run_in_interpreter
from .n3_prototypes import (EXTRA_SEEDS, QUICK_PROTOCOL, VARIANTS,
                            distance_to_ideal, final_learner, run_variant, seed_summary)
from .n3_report import best_trnet, plot_prototypes, plot_trnet, prototype_markdown, trnet_markdown
from .n3_trnet import (TRNET_EXTRA_SEEDS, TRNET_TASKS, bot_eval_seeds, bot_protocol,
                       corner_protocol, squish_curve, trnet_task)


def _task(args) -> dict:
    """One unit of work of :func:`run` (module level: it runs in a spawned worker)."""
    kind, what, seed, quick = args
    import time
    t0 = time.perf_counter()
    if kind == "variant":
        out = run_variant(what, seed, QUICK_PROTOCOL if quick else None)
    elif kind == "trnet":
        out = trnet_task((what, seed, quick))
    else:
        return squish_curve(seed, quick)
    out["seconds"] = round(time.perf_counter() - t0, 2)
    return out


#: Relative run times of N3's tasks (seconds of one run of ``relnav reproduce n3 --jobs 2``
#: on a shared machine), for scheduling only: the Botworld T-R nets and tabular Q are the long
#: tasks, the prototype variants without exploration the short ones.
_COSTS = {("botworld", "trnet", "product", 0): 30, ("botworld", "trnet", "product", 100): 18,
          ("botworld", "trnet", "sigmoid", 0): 15, ("botworld", "trnet", "sigmoid", 100): 15,
          ("botworld", "tabular", None, 0): 19, ("corner", "trnet", "sigmoid", 0): 14,
          ("corner", "trnet", "sigmoid", 100): 8, "paper": 2, "repel": 2, "paper+eps0.05": 3,
          "paper+eps0.2": 10, "repel+eps0.2": 14, "no-teacher": 9, "squish": 2}


def task_cost(task) -> float:
    """The expected run time of a task of :func:`run` (:data:`_COSTS`; unknown kinds 10 s)."""
    kind, what = task[0], task[1]
    return _COSTS.get("squish" if kind == "squish" else tuple(what) if kind == "trnet" else what, 10)


def run(out_dir: Path, seed: int = 0, jobs: int = 1, quick: bool = False) -> dict:
    """N3 and the T-R net experiment, all runs spread over ``jobs`` processes.

    Writes ``n3.md/.json/.png``, ``n3_program.pl`` (prototypes) and
    ``trnet.md/.json/.png`` plus the extracted programs (T-R nets).  ``quick``
    runs tiny protocols (a smoke test; the figures are not the experiment's).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    from relnav.experiments.common import pool_map
    extra = [] if quick else [seed + k for k in range(1, EXTRA_SEEDS + 1)]
    tasks = ([("trnet", t, seed, quick) for t in TRNET_TASKS]
             + [("variant", n, seed, quick) for n in VARIANTS]
             + [("variant", "paper", s_, quick) for s_ in extra]
             + [("trnet", t, s_, quick) for s_ in extra[:TRNET_EXTRA_SEEDS] for t in TRNET_TASKS
                if t[:2] == ("botworld", "trnet")]
             + [("squish", None, seed, quick)])
    # longest first, so that the workers end together (results are put back in task order)
    order = sorted(range(len(tasks)), key=lambda i: (-task_cost(tasks[i]), i))
    done = pool_map(_task, [tasks[i] for i in order], jobs=jobs, desc="n3")
    outs = [None] * len(tasks)
    for i, o in zip(order, done):
        outs[i] = o
    nt, nv = len(TRNET_TASKS), len(VARIANTS)
    results = dict(zip(VARIANTS, outs[nt:nt + nv]))
    by_seed = {seed: results["paper"], **dict(zip(extra, outs[nt + nv:nt + nv + len(extra)]))}
    rep = prototype_report(results, out_dir, seed, by_seed)
    more = outs[nt + nv + len(extra):-1]
    for (_, _, s_, _), o in zip(tasks[nt + nv + len(extra):-1], more):
        o["seed"] = s_
    trn = trnet_report(outs[:nt], outs[-1], results["paper"], out_dir, seed, quick, more)
    s, best = rep["summary"]["paper"], best_trnet(trn["runs"])
    headline = (f"prototypes (paper's rules): success {s['success_before']:.2f} before, "
                f"{s['success_primed']:.2f} after priming, {s['success_final']:.2f} after "
                f"{results['paper']['protocol']['continue_runs']} untaught runs "
                f"(stable: {rep['stable'].get('paper')}); T-R net ({best['label']}): "
                f"{best['final_success']:.2f}")
    return {"headline": headline, "summary": rep["summary"], "stable": rep["stable"],
            "trnet": {r["label"]: r["final_success"] for r in trn["runs"]}, "quick": quick}


def prototype_report(results: dict, out_dir: Path, seed: int, by_seed: dict | None = None) -> dict:
    """Post-process the N3 variants; write ``n3.md``, ``n3.json``, ``n3.png``, the program.

    ``by_seed`` maps seeds to runs of the *paper* variant (the stability check over seeds).
    """
    main = results["paper"]
    write_atomic(out_dir / "n3_program.pl", main["program"])
    eval_seeds = [EVAL_SEED_BASE + seed * 1000 + i for i in range(main["protocol"]["eval_runs"])]
    pol = rules_policy(prototype_rules(final_learner(main), digits=6))
    main["interpreter"] = run_in_interpreter(main["program"], eval_seeds[:20],
                                              main["protocol"]["max_steps"], pol)
    write_atomic(out_dir / "n3_empirical_model.pl", main["empirical_model"])
    main["regression_prolog"] = prolog_regression(main["program"], main["empirical_model"],
                                                   out_dir / "n3_check")
    plot_prototypes(results, out_dir / "n3.png")
    summary = {n: {"success_before": r["success_before"],
                   "success_primed": r["success_primed"][0],
                   "success_final": r["success_final"][0],
                   "min_greedy_during_continued": min(c["greedy"] for c in r["curve"]),
                   "update_kinds": r["update_kinds"],
                   "mean_max_abs_dev_from_ideal": distance_to_ideal(r["table_final"])}
               for n, r in results.items()}
    stable = {n: s["min_greedy_during_continued"] >= s["success_primed"] - 0.05
              for n, s in summary.items() if results[n]["protocol"]["prime_runs"] > 0}
    report = {"experiment": "N3", "seed": seed, "summary": summary, "stable": stable,
              "seeds": {int(k): seed_summary(v) for k, v in (by_seed or {}).items()},
              "tables_by_seed": {int(k): v["table_final"] for k, v in (by_seed or {}).items()},
              "results": results}
    write_atomic(out_dir / "n3.json", json.dumps(report, indent=1, default=float))
    write_atomic(out_dir / "n3.md", prototype_markdown(report))
    return report


def trnet_report(outs: list, squish, proto: dict, out_dir: Path, seed: int,
                  quick: bool, more: list | None = None) -> dict:
    """Post-process the T-R net runs; write ``trnet.md/.json/.png`` and the programs.

    ``more`` are runs of the Botworld T-R nets with further seeds (key ``seed``).
    """
    n1 = None
    for cand in (out_dir / "n1.json", out_dir.parent / "n1.json"):
        if cand.exists():
            n1 = json.loads(cand.read_text())
            break
    best = best_trnet(outs)
    P = bot_protocol(quick)
    best["interpreter"] = run_in_interpreter(best["program"], bot_eval_seeds(P)[:20], 1000,
                                              rules_policy(extracted_rules(best)))
    best["regression_prolog"] = prolog_regression(best["program"], best["empirical_model"],
                                                   out_dir / "trnet_check")
    for o in outs:
        if "program" in o:
            write_atomic(out_dir / f"trnet_{'_'.join(str(v) for v in o['task'])}.pl", o["program"])
    for o in outs:
        o.setdefault("seed", seed)
    slim = [{k: o[k] for k in ("label", "seed", "final_success", "extracted_success",
                               "extracted_plain_success", "curve", "regression_empirical")}
            for o in (more or [])]
    report = {"experiment": "T-R nets", "seed": seed, "quick": quick, "runs": outs,
              "seed_runs": slim,
              "squish": squish, "prototypes_curve": proto_curve(proto),
              "prototypes_priming_runs": len(proto["priming"]), "n1": n1,
              "protocol": {"botworld": P, "corner": corner_protocol(quick),
                           "trnet_botworld": TRNET_BOT, "trnet_corner": TRNET_CORNER}}
    write_atomic(out_dir / "trnet.json", json.dumps(report, indent=1, default=float))
    plot_trnet(report, out_dir / "trnet.png")
    write_atomic(out_dir / "trnet.md", trnet_markdown(report))
    return report


def extracted_rules(run_out: dict):
    """The extracted rules of a Botworld T-R net run (stored as plain tuples)."""
    from relnav.rl.export import LinearRule
    return [LinearRule(n, a, tuple((tuple(w), t) for w, t in tests))
            for n, a, tests in run_out["rules"]]


def proto_curve(proto: dict) -> list[dict]:
    prime = len(proto["priming"])
    pts = [{"episodes": 0, "success": proto["success_before"]}]
    pts += [{"episodes": prime + c["runs"], "success": c["greedy"]} for c in proto["curve"]]
    return pts
