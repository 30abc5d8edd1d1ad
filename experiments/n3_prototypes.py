"""N3, part one: migrating prototype points on Botworld, primed backwards by a teacher
(Nilsson §VIII-D); the protocol is in :mod:`relnav.experiments.n3`'s docstring.

:func:`run_variant` is one variant (one set of learner parameters) from one seed.
"""
from __future__ import annotations

import numpy as np

from relnav.rl import botworld_rl as br
from relnav.rl.episodes import run_learning_episode
from relnav.rl.export import program_text, prototype_rules, rules_policy
from relnav.rl.prototypes import PrototypeLearner
from relnav.rl.regression import empirical_model, empirical_regression

from .n3_checks import EVAL_SEED_BASE, botworld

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


QUICK_PROTOCOL = dict(prime_runs=2, continue_runs=20, block=10, eval_runs=20)


EXTRA_SEEDS = 4          # further seeds of the *paper* variant (stability over seeds)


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
    world = botworld()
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


def variant_task(args) -> dict:
    return run_variant(*args)


def final_learner(res: dict) -> PrototypeLearner:
    """A learner holding a variant's final table (for re-deriving its policy)."""
    tab = res["table_final"]
    ln = PrototypeLearner([r["action"] for r in tab], [r["name"] for r in tab]).reset_learning()
    ln.positions_[:] = [r["position"] for r in tab]
    ln.masses_[:] = [r["mass"] for r in tab]
    ln.ranks_[:] = [r["rank"] for r in tab]
    return ln


def seed_summary(r: dict) -> dict:
    s = {"success_before": r["success_before"], "success_primed": r["success_primed"][0],
         "success_final": r["success_final"][0],
         "min_greedy_during_continued": min(c["greedy"] for c in r["curve"])}
    s["stable"] = s["min_greedy_during_continued"] >= s["success_primed"] - 0.05
    return s


def distance_to_ideal(table) -> float:
    return float(np.mean([np.abs(np.array(r["position"]) - br.PAPER_IDEAL[r["name"]]).max()
                          for r in table]))
