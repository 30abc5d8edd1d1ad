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

The same command also runs the T-R net experiment (§VIII-B/C; :func:`_trnet_task`):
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

import numpy as np

from relnav.rl import botworld_rl as br
from relnav.rl.episodes import run_learning_episode, success_rate
from relnav.rl.export import program_text, prototype_rules, rules_policy
from relnav.rl.prototypes import PrototypeLearner
from relnav.rl.regression import empirical_model, empirical_regression

PRIME_ORDER = br.PRIME_ORDER
BASE = dict(decay=0.1, rank_mix=0.5, rank_threshold=0.0, random_duration=(1, 40),
            lower_rule="paper", explore_credit="action_nearest", epsilon=0.0)
VARIANTS = {
    "paper": dict(),
    "repel": dict(lower_rule="repel"),
    "paper+eps0.05": dict(epsilon_after_priming=0.05),
    "paper+eps0.2": dict(epsilon_after_priming=0.2),
    "repel+eps0.2": dict(lower_rule="repel", epsilon_after_priming=0.2),
    "no-teacher": dict(prime_runs=0),
}
PROTOCOL = dict(prime_runs=5, continue_runs=300, block=50, eval_runs=100, max_steps=1000)
EVAL_SEED_BASE = 1_000_000


def _world():
    from relnav.sim.botworld import Botworld
    return Botworld()


def run_variant(name: str, seed: int, protocol: dict | None = None) -> dict:
    """One N3 variant (pure computation; returns tables, curves and counts).

    ``protocol`` overrides entries of :data:`PROTOCOL` (the variant's own
    settings, e.g. ``prime_runs=0`` of *no-teacher*, still win).
    """
    spec = dict(VARIANTS[name])
    base = {**PROTOCOL, **(protocol or {})}
    proto = {k: spec.pop(k, v) for k, v in base.items()}
    eps_after = spec.pop("epsilon_after_priming", 0.0)
    params = {**BASE, **spec}
    world = _world()
    rng = np.random.default_rng([seed, 1])
    learner = PrototypeLearner.nilsson(**params, seed=int(rng.integers(2**31))).reset_learning()
    eval_seeds = [EVAL_SEED_BASE + seed * 1000 + i for i in range(proto["eval_runs"])]
    ms = proto["max_steps"]
    evaluate = br.GreedyEvaluator(world, eval_seeds, ms)
    out = {"variant": name, "params": {**params, "epsilon_after_priming": eps_after},
           "protocol": proto}
    out["success_before"] = evaluate(learner.select)[0]
    out["priming"] = br.prime_backwards(world, learner, rng, proto["prime_runs"],
                                        order=PRIME_ORDER, max_steps=ms)
    out["table_primed"] = learner.table()
    out["success_primed"] = evaluate(learner.select)
    learner.epsilon = eps_after
    curve = [{"runs": 0, "greedy": out["success_primed"][0], "online": None}]
    kinds: dict[str, int] = {}
    ok_block = 0
    for k in range(proto["continue_runs"]):
        s = int(rng.integers(2**31))
        res = run_learning_episode(world, learner, features=br.nilsson_features,
                                   goal=br.goal, seed=s, max_steps=ms)
        ok_block += res.success
        for u in res.updates:
            kinds[u.kind] = kinds.get(u.kind, 0) + 1
        if (k + 1) % proto["block"] == 0:
            curve.append({"runs": k + 1,
                          "greedy": evaluate(learner.select)[0],
                          "online": ok_block / proto["block"]})
            ok_block = 0
    out["curve"] = curve
    out["update_kinds"] = kinds
    out["table_final"] = learner.table()
    out["success_final"] = evaluate(learner.select)
    rules = prototype_rules(learner, digits=6)
    pol = rules_policy(rules)
    out["export_agrees_on_all_512_inputs"] = br.policy_table(pol) == br.policy_table(learner.select)
    out["program"] = program_text(
        f"n3_{name.replace('+', '_').replace('.', '')}", rules, br.FEATURE_NAMES,
        goal=("x1", 0.5), binary=True, action_kinds={"grab": "ballistic"},
        comment=f"N3 ({name}, seed {seed}): migrating prototypes exported as a T-R program.\n"
                "Rule k: prototype k is at least as near as every later prototype.")
    out["program_success_python"] = evaluate(pol)
    out["evaluations"] = {"asked": evaluate.calls, "simulated": evaluate.runs}
    reg = empirical_regression(world, rules, features=br.nilsson_features, goal=br.goal,
                               seeds=eval_seeds, max_ticks=ms)
    out["regression_empirical"] = reg.as_dict()
    out["rule_names"] = ["goal"] + [r.name for r in rules]
    out["regression_examples"] = {int(k): v for k, v in reg.examples.items()}
    out["empirical_model"] = empirical_model(reg, br.FEATURE_NAMES)
    return out


def _variant_task(args) -> dict:
    return run_variant(*args)


def _run_in_interpreter(program: str, seeds, max_steps: int, policy) -> dict:
    """Run the exported program with :mod:`relnav.tr.interpreter` (if it is available)."""
    try:
        from relnav.rl.tr_run import run_program_on_botworld
        return run_program_on_botworld(program, seeds, max_steps, policy=policy)
    except Exception as e:   # the interpreter is owned elsewhere; report, do not fail N3
        return {"available": False, "reason": f"{type(e).__name__}: {e}"}


def _prolog_regression(program: str, model: str, workdir: Path) -> dict:
    try:
        from relnav.rl.regression import prolog_check
        return prolog_check(program, model, workdir)
    except Exception as e:
        return {"available": False, "reason": f"{type(e).__name__}: {e}"}


def _final_learner(res: dict) -> PrototypeLearner:
    """A learner holding a variant's final table (for re-deriving its policy)."""
    tab = res["table_final"]
    ln = PrototypeLearner([r["action"] for r in tab], [r["name"] for r in tab]).reset_learning()
    ln.positions_[:] = [r["position"] for r in tab]
    ln.masses_[:] = [r["mass"] for r in tab]
    ln.ranks_[:] = [r["rank"] for r in tab]
    return ln


def _fmt_table(table, paper=None) -> list[str]:
    lines = ["| | " + " | ".join(br.FEATURE_NAMES) + " | mass | rank |",
             "|---|" + "---|" * 11]
    for row in table:
        pos = " | ".join(f"{v:.2f}" for v in row["position"])
        lines.append(f"| {row['name']} | {pos} | {row['mass']:.0f} | {row['rank']:.1f} |")
    return lines


def _paper_tables() -> list[str]:
    lines = ["Paper, learned (after priming and several untaught trials):", "",
             "| | " + " | ".join(br.FEATURE_NAMES) + " | mass | rank |", "|---|" + "---|" * 11]
    for n, (pos, m, r) in br.PAPER_LEARNED.items():
        lines.append(f"| {n} | " + " | ".join(f"{v:g}" for v in pos) + f" | {m} | {r} |")
    lines += ["", "Paper, ideal:", "", "| | " + " | ".join(br.FEATURE_NAMES) + " |",
              "|---|" + "---|" * 9]
    for n, pos in br.PAPER_IDEAL.items():
        lines.append(f"| {n} | " + " | ".join(f"{v:g}" for v in pos) + " |")
    return lines


def _distance_to_ideal(table) -> float:
    return float(np.mean([np.abs(np.array(r["position"]) - br.PAPER_IDEAL[r["name"]]).max()
                          for r in table]))


def _plot(results: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, r in results.items():
        xs = [c["runs"] for c in r["curve"]]
        ax.plot(xs, [c["greedy"] for c in r["curve"]], marker="o", ms=3, label=name)
    ax.set_xlabel("continued learning runs (no teacher) after priming")
    ax.set_ylabel("greedy success rate (held-out starts)")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("N3: migrating prototypes on Botworld")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


QUICK_PROTOCOL = dict(prime_runs=2, continue_runs=20, block=10, eval_runs=20)
EXTRA_SEEDS = 4          # further seeds of the *paper* variant (stability over seeds)
TRNET_EXTRA_SEEDS = 2    # further seeds of the four Botworld T-R nets


def _seed_summary(r: dict) -> dict:
    s = {"success_before": r["success_before"], "success_primed": r["success_primed"][0],
         "success_final": r["success_final"][0],
         "min_greedy_during_continued": min(c["greedy"] for c in r["curve"])}
    s["stable"] = s["min_greedy_during_continued"] >= s["success_primed"] - 0.05
    return s


def _prototype_report(results: dict, out_dir: Path, seed: int, by_seed: dict | None = None) -> dict:
    """Post-process the N3 variants; write ``n3.md``, ``n3.json``, ``n3.png``, the program.

    ``by_seed`` maps seeds to runs of the *paper* variant (the stability check over seeds).
    """
    main = results["paper"]
    (out_dir / "n3_program.pl").write_text(main["program"])
    eval_seeds = [EVAL_SEED_BASE + seed * 1000 + i for i in range(main["protocol"]["eval_runs"])]
    pol = rules_policy(prototype_rules(_final_learner(main), digits=6))
    main["interpreter"] = _run_in_interpreter(main["program"], eval_seeds[:20],
                                              main["protocol"]["max_steps"], pol)
    (out_dir / "n3_empirical_model.pl").write_text(main["empirical_model"])
    main["regression_prolog"] = _prolog_regression(main["program"], main["empirical_model"],
                                                   out_dir / "n3_check")
    _plot(results, out_dir / "n3.png")
    summary = {n: {"success_before": r["success_before"],
                   "success_primed": r["success_primed"][0],
                   "success_final": r["success_final"][0],
                   "min_greedy_during_continued": min(c["greedy"] for c in r["curve"]),
                   "update_kinds": r["update_kinds"],
                   "mean_max_abs_dev_from_ideal": _distance_to_ideal(r["table_final"])}
               for n, r in results.items()}
    stable = {n: s["min_greedy_during_continued"] >= s["success_primed"] - 0.05
              for n, s in summary.items() if results[n]["protocol"]["prime_runs"] > 0}
    report = {"experiment": "N3", "seed": seed, "summary": summary, "stable": stable,
              "seeds": {int(k): _seed_summary(v) for k, v in (by_seed or {}).items()},
              "tables_by_seed": {int(k): v["table_final"] for k, v in (by_seed or {}).items()},
              "results": results}
    (out_dir / "n3.json").write_text(json.dumps(report, indent=1, default=float))
    (out_dir / "n3.md").write_text(_markdown(report))
    return report


def _task(args) -> dict:
    """One unit of work of :func:`run` (module level: it runs in a spawned worker)."""
    kind, what, seed, quick = args
    import time
    t0 = time.perf_counter()
    if kind == "variant":
        out = run_variant(what, seed, QUICK_PROTOCOL if quick else None)
    elif kind == "trnet":
        out = _trnet_task((what, seed, quick))
    else:
        return _squish_curve(seed, quick)
    out["seconds"] = round(time.perf_counter() - t0, 2)
    return out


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
    # longest first (the corner world's ray casting dominates), so the workers end together
    order = sorted(range(len(tasks)), key=lambda i: (tasks[i][0] != "trnet" or
                                                      tasks[i][1][0] != "corner", i))
    done = pool_map(_task, [tasks[i] for i in order], jobs=jobs, desc="n3")
    outs = [None] * len(tasks)
    for i, o in zip(order, done):
        outs[i] = o
    nt, nv = len(TRNET_TASKS), len(VARIANTS)
    results = dict(zip(VARIANTS, outs[nt:nt + nv]))
    by_seed = {seed: results["paper"], **dict(zip(extra, outs[nt + nv:nt + nv + len(extra)]))}
    rep = _prototype_report(results, out_dir, seed, by_seed)
    more = outs[nt + nv + len(extra):-1]
    for (_, _, s_, _), o in zip(tasks[nt + nv + len(extra):-1], more):
        o["seed"] = s_
    trn = _trnet_report(outs[:nt], outs[-1], results["paper"], out_dir, seed, quick, more)
    s, best = rep["summary"]["paper"], _best_trnet(trn["runs"])
    headline = (f"prototypes (paper's rules): success {s['success_before']:.2f} before, "
                f"{s['success_primed']:.2f} after priming, {s['success_final']:.2f} after "
                f"{results['paper']['protocol']['continue_runs']} untaught runs "
                f"(stable: {rep['stable'].get('paper')}); T-R net ({best['label']}): "
                f"{best['final_success']:.2f}")
    return {"headline": headline, "summary": rep["summary"], "stable": rep["stable"],
            "trnet": {r["label"]: r["final_success"] for r in trn["runs"]}, "quick": quick}


def _deviations(table, tol: float = 0.25) -> str:
    """Which learned coordinates differ from the paper's ideal table by more than ``tol``."""
    off = [f"{r['name']}.{br.FEATURE_NAMES[j]} = {v:.2f} (ideal {br.PAPER_IDEAL[r['name']][j]:g})"
           for r in table for j, v in enumerate(r["position"])
           if abs(v - br.PAPER_IDEAL[r["name"]][j]) > tol]
    if not off:
        return f"Every learned coordinate is within {tol} of the paper's ideal table."
    return (f"Coordinates more than {tol} from the paper's ideal table: " + "; ".join(off)
            + " (a prototype's position is the running mean of the inputs of its successful "
              "segments, so a coordinate such as x5 ends at the fraction of those inputs where it was 1).")


def _rank_mass_comparison(run: dict) -> str:
    tab = run["table_final"]
    ranks = [r["rank"] for r in tab]
    pr = [v[2] for v in br.PAPER_LEARNED.values()]
    ratio = np.mean([r["mass"] for r in tab]) / np.mean([v[1] for v in br.PAPER_LEARNED.values()])
    return (f"Our ranks span {min(ranks):.0f}–{max(ranks):.0f} (paper {min(pr)}–{max(pr)}): the "
            "decay per tick is small against the rank mix, so rank falls off little along the "
            f"chain E → B → C/D → BB → CC/DD; our masses are on average {ratio:.1f} times the "
            f"paper's after {run['protocol']['continue_runs']} untaught runs (the paper: "
            "\"several\").")


def _aliasing_check() -> str:
    """Show (by simulation) the aliased input just past the grab zone, where move is refused."""
    import math
    w = _world()
    c = w.config
    past = (0.0, -c.grab_dist + c.at_bar_depth + 0.05, math.pi / 2)
    approach = (0.0, 0.5 * (c.prep_y[1] - c.grab_dist), math.pi / 2)
    w.reset(options={"pose": past})
    x_past = br.nilsson_features(w)
    obs, *_ = w.step("move")
    blocked = bool(np.allclose(obs, past))
    w.reset(options={"pose": approach})
    x_app = br.nilsson_features(w)
    return (f"A likely way the skill is lost (checked in the simulator): just past the grab zone, "
            f"at {tuple(round(v, 2) for v in past[:2])} facing the bar, the input is "
            f"{[int(v) for v in x_past]} — {'the same as' if np.array_equal(x_past, x_app) else 'unlike'} "
            f"on the approach at {tuple(round(v, 2) for v in approach[:2])} — and `move` there is "
            f"{'refused by the bar body' if blocked else 'not refused'}; so an explored move that "
            "overshoots the grab zone leaves B (move) nearest while nothing changes, and B's rank "
            "decays to 0 during that segment (its mass is reset with it).")


def _first_below(curve, level: float = 0.5):
    return next((c["runs"] for c in curve if c["greedy"] < level), None)


def _reading(rep: dict) -> str:
    """The interpretation of the N3 runs; every figure in it is taken from ``rep``."""
    res, summ = rep["results"], rep["summary"]
    p = summ["paper"]
    k = p["update_kinds"]
    n_upd = sum(k.values()) or 1
    masses = [r["mass"] for r in res["paper"]["table_final"]]
    L = [f"**Reading.** With the paper's procedure the greedy success goes from "
         f"{p['success_before']:.2f} (untrained) to {p['success_primed']:.2f} after priming and is "
         f"{p['success_final']:.2f} after {res['paper']['protocol']['continue_runs']} untaught runs "
         f"(lowest value in between: {p['min_greedy_during_continued']:.2f}) — "
         + ("the skill is stable, as the paper reports. " if rep["stable"].get("paper")
            else "the skill is **not** stable here, unlike the paper's report. ")
         + f"{100 * k.get('higher', 0) / n_upd:.1f}% of the {n_upd} updates are \"higher\" "
         f"updates (a running mean towards the inputs of a successful segment; final masses "
         f"{min(masses):.0f}–{max(masses):.0f}), {k.get('lower', 0)} are \"lower\" updates: after "
         "priming no nearest prototype has rank 0, so the robot never explores and the "
         "lower-rank rule is hardly exercised."]
    if "repel" in res:
        same = res["repel"]["table_final"] == res["paper"]["table_final"]
        L.append(f"The *repel* variant of the lower-rank move gives {'the same final table' if same else 'a different final table'} "
                 f"(success {summ['repel']['success_final']:.2f}).")
    for n in ("paper+eps0.05", "paper+eps0.2", "repel+eps0.2"):
        if n in res:
            fb = _first_below(res[n]["curve"])
            L.append(f"Forced exploration *{n}*: " + (
                f"the greedy success fell below 0.5 by run {fb} and ends at "
                f"{summ[n]['success_final']:.2f} ({summ[n]['update_kinds'].get('none', 0)} segments "
                "ended without an update — random durations used up or ranks decayed to 0 — and "
                f"{summ[n]['update_kinds'].get('lower', 0)} lower-rank updates)."
                if fb is not None else
                f"still {summ[n]['success_final']:.2f} after the continued runs (lowest "
                f"{summ[n]['min_greedy_during_continued']:.2f})."))
    if any(_first_below(res[n]["curve"]) is not None for n in res if "eps" in n):
        L.append(_aliasing_check())
    if "no-teacher" in res:
        nt = res["no-teacher"]
        pos = sum(r["rank"] > 0 for r in nt["table_final"])
        L.append(f"Without the teacher: success {summ['no-teacher']['success_final']:.2f} after "
                 f"{nt['protocol']['continue_runs']} runs, {pos} of 7 prototypes with a positive "
                 "rank — random actions for random durations from random starts "
                 + ("never reached the grab." if pos == 0 else "reached the grab sometimes."))
    seeds = rep.get("seeds")
    if seeds and len(seeds) > 1:
        st = sum(v["stable"] for v in seeds.values())
        L.append(f"Over {len(seeds)} seeds of the *paper* variant the skill was stable in {st}.")
    prm = res["paper"]["params"]
    L += ["", "Differences from the paper: the inputs are the paper's (x4 the midline strip, x5 "
          "the preparatory box, x6..x9 true only when the bot *should* turn); the paper does not "
          f"give its decay rate, rank mix or random durations (ours: decay {prm['decay']} per tick, "
          f"rank mix {prm['rank_mix']}, random actions for {prm['random_duration'][0]}–"
          f"{prm['random_duration'][1]} ticks). "
          + _rank_mass_comparison(res["paper"]) + " "
          + _deviations(res["paper"]["table_final"])]
    return "\n".join(L)


def _markdown(rep: dict) -> str:
    res, summ = rep["results"], rep["summary"]
    main = res["paper"]
    L = ["# N3 — migrating prototype points on Botworld (Nilsson 2000, §VIII-D)", "",
         f"Seed {rep['seed']}. Published: *once primed by a teacher, further learning does not "
         "destroy the skill*.", "",
         "Protocol: 7 prototypes at 1/2, priming backwards from the goal "
         f"({main['protocol']['prime_runs']} teacher runs per stage, stages "
         f"{', '.join(PRIME_ORDER)}), then {main['protocol']['continue_runs']} runs without the "
         f"teacher from random starts; success = greedy nearest-prototype policy (the exported "
         f"T-R program) on {main['protocol']['eval_runs']} held-out random starts, "
         f"≤ {main['protocol']['max_steps']} ticks.", "",
         "| variant | before | after priming | after continued learning | min during continued | "
         "updates (higher/lower/equal/none) | stable |", "|---|---|---|---|---|---|---|"]
    for n, s in summ.items():
        k = s["update_kinds"]
        upd = "/".join(str(k.get(t, 0)) for t in ("higher", "lower", "equal", "none"))
        st = rep["stable"].get(n, "—")
        L.append(f"| {n} | {s['success_before']:.2f} | {s['success_primed']:.2f} | "
                 f"{s['success_final']:.2f} | {s['min_greedy_during_continued']:.2f} | {upd} | {st} |")
    L += ["", "Variants: *paper* = rules as printed (lower-rank move `P <- (mP - x_avg)/(m+1)`); "
          "*repel* = `P <- P + (P - x_avg)/(m+1)` clipped to [0,1]; *+eps0.2* = during continued "
          "learning a random action is explored at 20% of decisions even when the nearest rank is "
          "positive (stress test: forces lower-rank updates); *no-teacher* = no priming at all.", "",
          _reading(rep), ""]
    if len(rep.get("seeds") or {}) > 1:
        L += ["Variant *paper* over several seeds:", "",
              "| seed | before | after priming | after continued | min during continued | stable |",
              "|---|---|---|---|---|---|"]
        for sd, v in rep["seeds"].items():
            L.append(f"| {sd} | {v['success_before']:.2f} | {v['success_primed']:.2f} | "
                     f"{v['success_final']:.2f} | {v['min_greedy_during_continued']:.2f} | {v['stable']} |")
        L.append("")
    L += ["## Final prototype table (variant *paper*)", ""]
    L += _fmt_table(main["table_final"])
    L += ["", "Side by side with the paper (max |deviation| from the paper's ideal position):", "",
          "| prototype | action | mass | rank | paper mass | paper rank | dev. ours | dev. paper |",
          "|---|---|---|---|---|---|---|---|"]
    for row in main["table_final"]:
        ppos, pm, prk = br.PAPER_LEARNED[row["name"]]
        ideal = np.array(br.PAPER_IDEAL[row["name"]])
        L.append(f"| {row['name']} | {row['action']} | {row['mass']:.0f} | {row['rank']:.1f} | {pm} | "
                 f"{prk} | {np.abs(np.array(row['position']) - ideal).max():.2f} | "
                 f"{np.abs(np.array(ppos) - ideal).max():.2f} |")
    L += ["", "After priming only:", ""] + _fmt_table(main["table_primed"])
    L += ["", "## Final table of the stress variant *paper+eps0.2*", ""]
    L += _fmt_table(res["paper+eps0.2"]["table_final"])
    L += ["", "## Paper's tables", ""] + _paper_tables()
    L += ["", "Mean over prototypes of the max |deviation| from the paper's ideal table: " +
          ", ".join(f"{n} {s['mean_max_abs_dev_from_ideal']:.2f}" for n, s in summ.items()), ""]
    L += ["## Exported T-R program (variant *paper*)", "",
          f"Agrees with the nearest-prototype policy on all 512 binary inputs: "
          f"{main['export_agrees_on_all_512_inputs']}; success in Python "
          f"{main['program_success_python'][0]:.2f}.", ""]
    it = main.get("interpreter", {})
    if it.get("available"):
        L.append(f"Run by the T-R interpreter on {it['runs']} starts: success {it['success']:.2f}, "
                 f"same actions as Python at every tick: {it.get('agree')}.")
    else:
        L.append(f"T-R interpreter run: not done ({it.get('reason')}).")
    re_ = main["regression_empirical"]
    nm = main["rule_names"]
    L += ["", "Regression property, measured on the held-out runs (every activation of a rule "
          "should end with a higher rule active; `up`/`down`/`stuck`): " + ", ".join(
              f"{nm[int(i)]}: " + "/".join(f"{k} {v}" for k, v in c.items())
              for i, c in re_["rules"].items()) +
          f". Violating: {[nm[int(i)] for i in re_['violating_rules']] or 'none'}."]
    for i, (kind, frm, to) in sorted(main.get("regression_examples", {}).items()):
        L.append(f"Example for {nm[int(i)]}: {kind} from x = {[int(v) for v in frm]}"
                 + (f" to x = {[int(v) for v in to]}" if to else "") + ".")
    L.append("")
    rp = main.get("regression_prolog", {})
    if "regression_ok" in rp:
        L.append("Prolog check (`relnav.tr.analysis`) against the empirical action model "
                 "`n3_empirical_model.pl` (most frequent successor per observed state/action): "
                 f"regression {'holds' if rp['regression_ok'] else 'violated'}, "
                 f"complete: {rp['complete']}.")
    else:
        L.append(f"Prolog regression check not run: {rp.get('reason')}")
    L += ["", "```prolog", main["program"].rstrip(), "```", ""]
    return "\n".join(L)




# =====================================================================================
# T-R nets (§VIII-B/C) compared with tabular Q, migrating prototypes and Squish
# =====================================================================================
BOT_ACTIONS = ("move", "turn_ccw", "turn_cw", "grab")
TRNET_BOT = dict(n_conditions=8, and_gain=10.0, cond_gain=4.0, lr=0.1, gamma=0.9, epsilon=0.2,
                 init_scale=0.1, init_bias=-0.5)
TRNET_CORNER = dict(n_conditions=8, and_gain=10.0, cond_gain=4.0, lr=0.1, gamma=0.9,
                    epsilon=0.1, init_scale=0.1, init_bias=-0.5)
BOT_PROTOCOL = dict(episodes=1000, backward=600, replay=200, max_steps=600, eval_every=50,
                    eval_runs=50, tick_discount=0.99)
CORNER_PROTOCOL = dict(episodes=150, replay=200, max_steps=600, max_segment=15, eval_every=25,
                       eval_runs=10, tick_discount=0.99)
QUICK_BOT = dict(episodes=60, backward=40, replay=20, eval_every=20, eval_runs=10)
QUICK_CORNER = dict(episodes=6, replay=20, eval_every=3, eval_runs=2)


def _bot_protocol(quick: bool) -> dict:
    return {**BOT_PROTOCOL, **(QUICK_BOT if quick else {})}


def _corner_protocol(quick: bool) -> dict:
    return {**CORNER_PROTOCOL, **(QUICK_CORNER if quick else {})}


def _bot_eval_seeds(P: dict) -> list[int]:
    return [EVAL_SEED_BASE + 500 + i for i in range(P["eval_runs"])]


TRNET_TASKS = (
    ("botworld", "trnet", "sigmoid", 100),
    ("botworld", "trnet", "sigmoid", 0),
    ("botworld", "trnet", "product", 100),
    ("botworld", "trnet", "product", 0),
    ("botworld", "tabular", None, 0),
    ("corner", "trnet", "sigmoid", 100),
    ("corner", "trnet", "sigmoid", 0),
)
SQUISH_DEMOS = (1, 2, 3, 5, 8)


def _label(task) -> str:
    world, method, mode, teach = task
    name = "tabular Q" if method == "tabular" else f"T-R net ({mode})"
    return f"{world}: {name}" + (f", {teach} teacher episodes" if teach else ", no teacher")


def _bot_start_fn(world, protocol):
    order = [[r for r, _ in br.IDEAL_RULES].index(s) for s in PRIME_ORDER]

    def start(ep, rng):
        if ep < protocol["backward"]:     # backward curriculum: start near the goal first
            k = min(ep * len(order) // protocol["backward"], len(order) - 1)
            rule = order[int(rng.integers(k + 1))]
            return None, {"pose": br.sample_pose_for_rule(world, rule, rng)}
        return int(rng.integers(2**31)), None
    return start


def _trnet_task(args) -> dict:
    """One T-R net / tabular learning run (module level: runs in a spawned worker)."""
    task, seed, quick = args
    from relnav.rl.qlearning import TabularQ, run_q_episode, train_trnet
    from relnav.rl.trnet import TRNet, calibrate_rules
    wname, method, mode, teach = task
    if quick:
        teach = min(teach, 20)
    key = TRNET_TASKS.index(task)
    out = {"task": list(task), "label": _label((wname, method, mode, teach))}
    if wname == "botworld":
        world, P = _world(), _bot_protocol(quick)
        eval_seeds = _bot_eval_seeds(P)
        if method == "tabular":
            net = TabularQ(BOT_ACTIONS, lr=0.1, gamma=0.9, epsilon=TRNET_BOT["epsilon"],
                           seed=seed * 100 + key).reset_learning()
        else:
            net = TRNet(9, BOT_ACTIONS, and_mode=mode, seed=seed * 100 + key,
                        **TRNET_BOT).reset_learning()

        greedy = br.GreedyEvaluator(world, eval_seeds, 1000)

        def evaluate(n):
            return greedy(n.select)[0]
        curve = train_trnet(world, net, P["episodes"], features=br.nilsson_features,
                            goal=br.goal, start=_bot_start_fn(world, P),
                            teacher=lambda w, x: br.ideal_policy(x), teacher_episodes=teach,
                            replay=P["replay"], evaluate=evaluate, eval_every=P["eval_every"],
                            max_steps=P["max_steps"], tick_discount=P["tick_discount"])
        out["curve"] = curve
        out["final_success"] = greedy(net.select)[0]
        if method == "trnet":
            visited = _visited_inputs(world, net.select, eval_seeds)
            plain = net.extract_rules(digits=4)
            beh = net.extract_rules(digits=4, inputs=visited)
            rules = calibrate_rules(net, visited, digits=4)
            pol, pol_plain, pol_beh = rules_policy(rules), rules_policy(plain), rules_policy(beh)
            out["visited_inputs"] = len(visited)
            for tag, f in (("plain", pol_plain), ("behaviour", pol_beh), ("calibrated", pol)):
                out[f"extracted_{tag}_agrees_on_visited"] = float(np.mean(
                    [f(x) == net.select(x) for x in visited]))
            out["extracted_behaviour_success"] = greedy(pol_beh)[0]
            out["extracted_agrees_on_visited"] = out["extracted_calibrated_agrees_on_visited"]
            out["extracted_agrees_with_net_on_512"] = float(np.mean(
                [pol(x) == net.select(x) for x in br.BINARY_INPUTS]))
            used = sorted({next(k for k, r in enumerate(rules) if r.holds(x)) for x in visited})
            out["rules_used_on_visited_inputs"] = [k + 1 for k in used]
            out["rules"] = [(r.name, r.action, [(list(w), t) for w, t in r.tests]) for r in rules]
            out["extracted_plain_success"] = greedy(pol_plain)[0]
            out["extracted_success"] = greedy(pol)[0]
            out["evaluations"] = {"asked": greedy.calls, "simulated": greedy.runs}
            reg = empirical_regression(world, rules, features=br.nilsson_features,
                                       goal=br.goal, seeds=eval_seeds, max_ticks=1000)
            out["regression_empirical"] = reg.as_dict()
            out["rule_names"] = ["goal"] + [r.name for r in rules]
            out["empirical_model"] = empirical_model(reg, br.FEATURE_NAMES)
            out["program"] = program_text(
                f"trnet_{mode}_{teach}", rules, br.FEATURE_NAMES, goal=("x1", 0.5), binary=True,
                action_kinds={"grab": "ballistic"},
                comment=f"T-R net ({mode} AND layer) learned by TD(0) Q-learning on Botworld, "
                        f"{teach} teacher episodes, seed {seed}.\n"
                        "Rule k: condition unit k's hyperplane w . x >= theta (theta calibrated to\n"
                        "follow the net on the inputs its greedy policy visits); its action is the\n"
                        "net's most frequent greedy action where rule k is the first true rule.")
    else:
        from relnav.sim.corner import ACTIONS as CORNER_ACTIONS, CornerWorld, Teacher
        world, P = CornerWorld(), _corner_protocol(quick)
        rmax = world.config.range_max

        def feat(w):
            return w.reading() / rmax
        net = TRNet(16, CORNER_ACTIONS, and_mode=mode, seed=seed * 100 + key,
                    **TRNET_CORNER).reset_learning()
        drv = Teacher()

        def start(ep, rng):
            drv.reset()
            return int(rng.integers(2**31)), None
        eval_seeds = [EVAL_SEED_BASE + 700 + i for i in range(P["eval_runs"])]

        def evaluate(n):
            ok = sum(run_q_episode(world, n, features=feat, goal=None, seed=s, learn=False,
                                   binary=False, max_steps=P["max_steps"],
                                   max_segment=P["max_segment"]).success for s in eval_seeds)
            return ok / len(eval_seeds)
        curve = train_trnet(world, net, P["episodes"], features=feat, goal=None, start=start,
                            teacher=lambda w, x: drv(w), teacher_episodes=teach,
                            replay=P["replay"], evaluate=evaluate, eval_every=P["eval_every"],
                            binary=False, max_steps=P["max_steps"],
                            max_segment=P["max_segment"], tick_discount=P["tick_discount"])
        out["curve"] = curve
        out["final_success"] = curve[-1]["success"]
        rules = net.extract_rules(digits=3)
        from relnav.sim.corner import BEAM_NAMES
        out["program"] = program_text(
            f"corner_trnet_{mode}_{teach}", [r for r in rules], BEAM_NAMES,
            action_kinds={}, comment=f"T-R net on the corner world ({teach} teacher episodes, "
            f"seed {seed}); inputs are ranges / range_max.")
    return out


def _visited_inputs(world, policy, seeds) -> list[np.ndarray]:
    """The distinct inputs at which ``policy`` acts during runs from ``seeds``."""
    seen: dict = {}

    def recording(x):
        seen.setdefault(x.tobytes(), np.array(x))
        return policy(x)
    success_rate(world, recording, seeds, features=br.nilsson_features, goal=br.goal,
                 max_steps=1000)
    return list(seen.values())


def _squish_curve(seed: int, quick: bool = False):
    """Squish (N1 inputs) success vs number of teacher runs, Python evaluation.

    Returns the rows, or ``{"error": ...}`` if Squish (owned by the T-R issue) fails.
    """
    try:
        from relnav.experiments.n1 import INPUTS, teacher_demos
        from relnav.tr.squish import Squish
        world = _world()
        seeds = _bot_eval_seeds(_bot_protocol(quick))
        demos_n = SQUISH_DEMOS[:2] if quick else SQUISH_DEMOS

        def vec(w):
            p = w.percepts()
            return np.array([float(p[k]) for k in INPUTS])
        rows = []
        demos_all, _ = teacher_demos(max(demos_n), seed)
        for gen, kw in (("box", {}), ("classifier", {"willeke": True}), ("nn", {})):
            for n in demos_n:
                sq = Squish(gen, seed=seed, **kw).fit(demos_all[:n])

                def pol(x, sq=sq):
                    a = sq.predict(x[None, :])[0]
                    return "nil" if a is None else a
                rate = success_rate(world, pol, seeds, features=vec,
                                    goal=lambda x: bool(x[0] >= 0.5), max_steps=1000)[0]
                rows.append({"generalizer": gen, "demos": n, "success": rate})
        return rows
    except Exception as e:       # Squish is owned elsewhere; report, do not fail N3
        return {"error": f"{type(e).__name__}: {e}"}


def _trnet_report(outs: list, squish, proto: dict, out_dir: Path, seed: int,
                  quick: bool, more: list | None = None) -> dict:
    """Post-process the T-R net runs; write ``trnet.md/.json/.png`` and the programs.

    ``more`` are runs of the Botworld T-R nets with further seeds (key ``seed``).
    """
    n1 = None
    for cand in (out_dir / "n1.json", out_dir.parent / "n1.json"):
        if cand.exists():
            n1 = json.loads(cand.read_text())
            break
    best = _best_trnet(outs)
    P = _bot_protocol(quick)
    best["interpreter"] = _run_in_interpreter(best["program"], _bot_eval_seeds(P)[:20], 1000,
                                              rules_policy(_rules(best)))
    best["regression_prolog"] = _prolog_regression(best["program"], best["empirical_model"],
                                                   out_dir / "trnet_check")
    for o in outs:
        if "program" in o:
            (out_dir / f"trnet_{'_'.join(str(v) for v in o['task'])}.pl").write_text(o["program"])
    for o in outs:
        o.setdefault("seed", seed)
    slim = [{k: o[k] for k in ("label", "seed", "final_success", "extracted_success",
                               "extracted_plain_success", "curve", "regression_empirical")}
            for o in (more or [])]
    report = {"experiment": "T-R nets", "seed": seed, "quick": quick, "runs": outs,
              "seed_runs": slim,
              "squish": squish, "prototypes_curve": _proto_curve(proto),
              "prototypes_priming_runs": len(proto["priming"]), "n1": n1,
              "protocol": {"botworld": P, "corner": _corner_protocol(quick),
                           "trnet_botworld": TRNET_BOT, "trnet_corner": TRNET_CORNER}}
    (out_dir / "trnet.json").write_text(json.dumps(report, indent=1, default=float))
    _plot_trnet(report, out_dir / "trnet.png")
    (out_dir / "trnet.md").write_text(_trnet_markdown(report))
    return report


def _rules(run_out: dict):
    """The extracted rules of a Botworld T-R net run (stored as plain tuples)."""
    from relnav.rl.export import LinearRule
    return [LinearRule(n, a, tuple((tuple(w), t) for w, t in tests))
            for n, a, tests in run_out["rules"]]


def _proto_curve(proto: dict) -> list[dict]:
    prime = len(proto["priming"])
    pts = [{"episodes": 0, "success": proto["success_before"]}]
    pts += [{"episodes": prime + c["runs"], "success": c["greedy"]} for c in proto["curve"]]
    return pts


def _plot_trnet(rep: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    ax = axes[0]
    for r in rep["runs"]:
        if r["task"][0] != "botworld":
            continue
        ax.plot([c["episodes"] for c in r["curve"]], [c["success"] for c in r["curve"]],
                marker="o", ms=3, label=r["label"].replace("botworld: ", ""))
    pc = rep["prototypes_curve"]
    ax.plot([p["episodes"] for p in pc], [p["success"] for p in pc], "k--", marker="s", ms=3,
            label=f"migrating prototypes ({rep['prototypes_priming_runs']} teacher runs, then none)")
    if isinstance(rep["squish"], list):
        for gen in ("box", "classifier", "nn"):
            pts = [s for s in rep["squish"] if s["generalizer"] == gen]
            ax.plot([p["demos"] for p in pts], [p["success"] for p in pts], ":", marker="^",
                    ms=4, label=f"Squish/{gen} (x = teacher runs)")
    ax.set_xscale("symlog", linthresh=10)      # Squish needs 1-8 runs, the nets ~1000
    ax.set_xlabel("training episodes (teacher + own), symlog scale")
    ax.set_ylabel("greedy success rate (held-out starts)")
    ax.set_title("Botworld")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=7)
    ax = axes[1]
    for r in rep["runs"]:
        if r["task"][0] != "corner":
            continue
        ax.plot([c["episodes"] for c in r["curve"]], [c["success"] for c in r["curve"]],
                marker="o", ms=3, label=r["label"].replace("corner: ", ""))
    ax.set_xlabel("training episodes")
    ax.set_title("Corner world (16 range sensors)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _best_trnet(runs: list) -> dict:
    """The Botworld T-R net run whose extracted program does best (then the net; first wins)."""
    cands = [r for r in runs if r["task"][0] == "botworld" and r["task"][1] == "trnet"]
    return max(cands, key=lambda r: (r["extracted_success"], r["final_success"]))


def _pct(v) -> str:
    return "—" if v is None else f"{100 * v:.0f}%"


def _relapses(curve) -> bool:
    """Whether a learning curve reaches >= 0.95 and later falls below 0.5."""
    ys = [c["success"] for c in curve]
    hit = next((i for i, y in enumerate(ys) if y >= 0.95), None)
    return hit is not None and min(ys[hit:]) < 0.5


def _seeds_line(runs: list) -> str:
    ok = [r for r in runs if r["final_success"] >= 0.95]
    ex = [r for r in runs if r["extracted_success"] >= 0.95]
    n_seeds = len({r["seed"] for r in runs})
    return (f" Over {n_seeds} seeds: {len(ok)} of {len(runs)} Botworld T-R nets solve the task "
            f"(≥ 95%), {len(ex)} of {len(runs)} calibrated programs do.")


def _trnet_verdict(rep: dict) -> list[str]:
    """An honest reading of the measured T-R net results (every claim computed from the data)."""
    bot = [r for r in rep["runs"] if r["task"][0] == "botworld" and r["task"][1] == "trnet"]
    cor = [r for r in rep["runs"] if r["task"][0] == "corner"]
    tab = [r for r in rep["runs"] if r["task"][1] == "tabular"]
    short = (lambda r: r["label"].split(": ", 1)[1])
    solved = [r for r in bot if r["final_success"] >= 0.95]
    relapse = [r for r in bot if _relapses(r["curve"])]
    ex_ok = [r for r in bot if r["extracted_success"] >= 0.95]
    ex_plain = [r for r in bot if r["extracted_plain_success"] >= 0.95]
    ex_beh = [r for r in bot if r["extracted_behaviour_success"] >= 0.95]
    faithful = [r for r in solved if r["extracted_success"] >= r["final_success"] - 0.05]
    reg_ok = [r for r in bot if r["regression_empirical"]["holds"]]
    cor_best = max((max(c["success"] for c in r["curve"]) for r in cor), default=0.0)
    pc = rep["prototypes_curve"]
    L = ["## Verdict (computed from the runs above)", "",
         f"* Botworld: {len(solved)} of {len(bot)} T-R nets end with a greedy policy that succeeds "
         f"on ≥ 95% of the held-out starts"
         + (f" ({'; '.join(short(r) for r in solved)})" if solved else "")
         + f"; {len(relapse)} of {len(bot)} reach ≥ 95% at some evaluation and later fall below 50%."
         + (f" Tabular Q on the same inputs ends at {tab[0]['final_success']:.2f} "
            f"(relapses: {'yes' if _relapses(tab[0]['curve']) else 'no'})." if tab else "")
         + (_seeds_line(bot + rep.get("seed_runs", [])) if rep.get("seed_runs") else ""),
         f"* Extracted T-R program (linear threshold conditions) with ≥ 95% success: "
         f"{len(ex_plain)} of {len(bot)} runs read as *argmax V*, {len(ex_beh)} with the net's "
         f"actions, {len(ex_ok)} calibrated; of the {len(solved)} nets that solve the task, "
         f"{len(faithful)} yield a calibrated program as good as the net.  Where the readings "
         "differ the soft AND layer is not crisp: conditions sit near 1/2 and the net's choice "
         "mixes several associators, which a hard decision list cannot copy exactly.",
         f"* Regression property, measured on the held-out runs: holds in {len(reg_ok)} of "
         f"{len(bot)} extracted programs (Q-learning does not ask for it; Nilsson §VIII-C "
         "expects exactly this).",
         f"* Corner world (16 continuous ranges): best greedy success during training "
         f"{cor_best:.2f}" + (" — the T-R net did not learn corner finding with these settings."
                               if cor_best < 0.5 else "."),
         f"* For comparison, migrating prototypes primed by a teacher reach "
         f"{pc[-1]['success']:.2f} after {pc[-1]['episodes']} episodes.", ""]
    return L


def _trnet_markdown(rep: dict) -> str:
    L = ["# T-R nets trained by TD(0) Q-learning (Nilsson 2000, §VIII-B/C)", "",
         f"Seed {rep['seed']}{' (quick: tiny protocol, not the experiment figures)' if rep.get('quick') else ''}. "
         "The paper proposes T-R nets but reports no experiment.", "",
         f"Protocol (Botworld): {rep['protocol']['botworld']}; net: {rep['protocol']['trnet_botworld']}. "
         f"Corner world: {rep['protocol']['corner']}; net: {rep['protocol']['trnet_corner']}. "
         "Success = greedy policy on held-out random starts.", "",
         "Extracted programs, three readings of the same net (success on the held-out starts, "
         "and in brackets agreement with the net's action on the inputs its greedy policy "
         "visits): *argmax V* = condition `W_i . x >= -b_i`, action = largest associator weight; "
         "*net's actions* = same conditions, action = the net's majority action where the rule "
         "is first; *calibrated* = same hyperplane normals, thresholds re-fitted to follow the "
         "net (`relnav.rl.trnet.calibrate_rules`) — the program written out below.", "",
         "| run | success at end | best during training | argmax V | net's actions | "
         "calibrated | regression of calibrated (measured) | time [s] |",
         "|---|---|---|---|---|---|---|---|"]

    def cell(r, succ, agree):
        v = r.get(succ)
        return "—" if v is None else f"{v:.2f} ({_pct(r.get(agree))})"
    for r in rep["runs"]:
        best = max(c["success"] for c in r["curve"])
        rg = r.get("regression_empirical")
        L.append(f"| {r['label']} | {r['final_success']:.2f} | {best:.2f} | "
                 f"{cell(r, 'extracted_plain_success', 'extracted_plain_agrees_on_visited')} | "
                 f"{cell(r, 'extracted_behaviour_success', 'extracted_behaviour_agrees_on_visited')} | "
                 f"{cell(r, 'extracted_success', 'extracted_calibrated_agrees_on_visited')} | "
                 f"{'—' if rg is None else ('holds' if rg['holds'] else 'violated by rules ' + str(rg['violating_rules']))} | "
                 f"{r.get('seconds', float('nan')):.0f} |")
    if rep.get("seed_runs"):
        allr = [r for r in rep["runs"] if r["task"][:2] == ["botworld", "trnet"]] + rep["seed_runs"]
        labels = list(dict.fromkeys(r["label"] for r in allr))
        seeds = sorted({r["seed"] for r in allr})
        L += ["", "Botworld T-R nets over seeds (net's final success / calibrated program's success):",
              "", "| run | " + " | ".join(f"seed {s_}" for s_ in seeds) + " |",
              "|---|" + "---|" * len(seeds)]
        for lb in labels:
            cells = []
            for s_ in seeds:
                r = next((r for r in allr if r["label"] == lb and r["seed"] == s_), None)
                cells.append("—" if r is None else
                             f"{r['final_success']:.2f} / {r['extracted_success']:.2f}")
            L.append(f"| {lb.replace('botworld: ', '')} | " + " | ".join(cells) + " |")
    pc = rep["prototypes_curve"]
    L += ["", f"Migrating prototypes (N3, variant *paper*): {pc[-1]['success']:.2f} after "
          f"{pc[-1]['episodes']} episodes ({rep['prototypes_priming_runs']} of them teacher-primed).", ""]
    if isinstance(rep["squish"], list):
        demos_n = sorted({s["demos"] for s in rep["squish"]})
        L += ["Squish on N1's inputs (Python evaluation, same held-out starts):", "",
              "| generalizer | " + " | ".join(f"{n} runs" for n in demos_n) + " |",
              "|---|" + "---|" * len(demos_n)]
        for gen in ("box", "classifier", "nn"):
            pts = {s["demos"]: s["success"] for s in rep["squish"] if s["generalizer"] == gen}
            L.append(f"| {gen} | " + " | ".join(f"{pts[n]:.2f}" for n in demos_n) + " |")
    else:
        L.append(f"Squish: not run ({rep['squish'].get('error')}).")
    if rep.get("n1"):
        L += ["", "N1 (from n1.json): " + ", ".join(
            f"{k} {v['success']:.2f}" for k, v in rep["n1"]["results"].items()
            if isinstance(v, dict) and "success" in v)]
    L += [""] + _trnet_verdict(rep)
    best = _best_trnet(rep["runs"])
    L += [f"## Extracted program of '{best['label']}'", "",
          f"{best['visited_inputs']} distinct inputs are visited by the net's greedy policy on the "
          f"held-out starts; rules active there: {best['rules_used_on_visited_inputs']}. The "
          f"calibrated program takes the net's action on {_pct(best['extracted_agrees_on_visited'])} "
          f"of them ({_pct(best['extracted_plain_agrees_on_visited'])} read as *argmax V*) and on "
          f"{_pct(best['extracted_agrees_with_net_on_512'])} of all 512 binary inputs.", ""]
    it = best.get("interpreter", {})
    if it.get("available"):
        L.append(f"Run by the T-R interpreter on {it['runs']} starts: success {it['success']:.2f}; "
                 f"same actions as the Python rules at every tick: {it.get('agree')}.")
    else:
        L.append(f"T-R interpreter run: not done ({it.get('reason')}).")
    rp = best.get("regression_prolog", {})
    if "regression_ok" in rp:
        L.append(f"Prolog regression check against the empirical action model: "
                 f"{'holds' if rp['regression_ok'] else 'violated, rules ' + str(rp['violating_rules'])}.")
    L += ["", "```prolog", best["program"].rstrip(), "```", ""]
    return "\n".join(L)


if __name__ == "__main__":
    import sys
    _out = Path(sys.argv[1] if len(sys.argv) > 1 else "results")
    print(run(_out, 0, 2, quick="--quick" in sys.argv)["headline"])
