"""N3, part two: T-R nets (Nilsson §VIII-B/C) with sigmoid or product AND layers, with and
without teacher episodes, tabular Q as a calibration, T-R nets on the corner world, and
the Squish learning curve on N1's inputs.

:func:`trnet_task` is one learning run; the networks' settings are
:mod:`relnav.rl.trnet_protocol`'s (shared with ``relnav tr rl``).
"""
from __future__ import annotations

import numpy as np

from relnav.rl import botworld_rl as br
from relnav.rl import trnet_protocol as tp
from relnav.rl.episodes import success_rate
from relnav.rl.export import program_text, rules_policy
from relnav.rl.regression import empirical_model, empirical_regression
from relnav.rl.trnet_protocol import (BOT_ACTIONS, BOT_PROTOCOL, CORNER_PROTOCOL, TRNET_BOT,
                                      TRNET_CORNER)

from .n3_checks import EVAL_SEED_BASE, botworld

TRNET_EXTRA_SEEDS = 2    # further seeds of the four Botworld T-R nets


QUICK_BOT = dict(episodes=60, backward=40, replay=20, eval_every=20, eval_runs=10)


QUICK_CORNER = dict(episodes=6, replay=20, eval_every=3, eval_runs=2)


def bot_protocol(quick: bool) -> dict:
    return {**BOT_PROTOCOL, **(QUICK_BOT if quick else {})}


def corner_protocol(quick: bool) -> dict:
    return {**CORNER_PROTOCOL, **(QUICK_CORNER if quick else {})}


def bot_eval_seeds(P: dict) -> list[int]:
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


def trnet_task(args) -> dict:
    """One T-R net / tabular learning run (module level: runs in a spawned worker)."""
    task, seed, quick = args
    from relnav.rl.qlearning import TabularQ
    from relnav.rl.trnet import TRNet, calibrate_rules
    wname, method, mode, teach = task
    if quick:
        teach = min(teach, 20)
    key = TRNET_TASKS.index(task)
    out = {"task": list(task), "label": _label((wname, method, mode, teach))}
    if wname == "botworld":
        world, P = botworld(), bot_protocol(quick)
        eval_seeds = bot_eval_seeds(P)
        if method == "tabular":
            net = TabularQ(BOT_ACTIONS, lr=0.1, gamma=0.9, epsilon=TRNET_BOT["epsilon"],
                           seed=seed * 100 + key).reset_learning()
        else:
            net = TRNet(9, BOT_ACTIONS, and_mode=mode, seed=seed * 100 + key,
                        **TRNET_BOT).reset_learning()

        greedy = br.GreedyEvaluator(world, eval_seeds, 1000)
        curve = tp.train_on_botworld(world, net, P, greedy, teach)
        out["curve"] = curve
        out["final_success"] = greedy(net.select)[0]
        if method == "trnet":
            visited = tp.visited_inputs(world, net.select, eval_seeds)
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
        world, P = CornerWorld(), corner_protocol(quick)
        net = TRNet(16, CORNER_ACTIONS, and_mode=mode, seed=seed * 100 + key,
                    **TRNET_CORNER).reset_learning()
        eval_seeds = [EVAL_SEED_BASE + 700 + i for i in range(P["eval_runs"])]
        curve = tp.train_on_corner(world, net, P, Teacher(), eval_seeds, teach)
        out["curve"] = curve
        out["final_success"] = curve[-1]["success"]
        rules = net.extract_rules(digits=3)
        from relnav.sim.corner import BEAM_NAMES
        out["program"] = program_text(
            f"corner_trnet_{mode}_{teach}", [r for r in rules], BEAM_NAMES,
            action_kinds={}, comment=f"T-R net on the corner world ({teach} teacher episodes, "
            f"seed {seed}); inputs are ranges / range_max.")
    return out


def squish_curve(seed: int, quick: bool = False):
    """Squish (N1 inputs) success vs number of teacher runs, Python evaluation: one row per
    generaliser and number of demonstrations."""
    from relnav.experiments.n1 import INPUTS, teacher_demos
    from relnav.tr.squish import Squish
    world = botworld()
    seeds = bot_eval_seeds(bot_protocol(quick))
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
