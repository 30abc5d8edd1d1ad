"""N1: Botworld bar grabbing with T-R programs (Nilsson 2000, §VII-A).

Protocol (everything seeded from ``seed``):

1. Nilsson's hand-written T-R tree (``relnav/domains/botworld_tr.pl``) is checked
   against the abstract action model (regression property, completeness) and run
   by the interpreter from ``n_starts`` random starts.
2. The scripted teacher (:class:`relnav.sim.botworld.Teacher`) drives ``n_demos``
   runs; the inputs are the perceptual predicates ``grabbing, at_bar,
   facing_bar, on_midline, facing_midline`` plus the turn-direction predicates
   ``ccwb, ccwg`` (Nilsson's single ``turn`` needs a direction).
3. Squish learns a program with each generaliser (box, per-node classifier with
   Willeke's rule, nearest neighbour); each is written as a T-R program file,
   read back through the safe loader and run by the interpreter from the same
   starts.  The learned box program is also checked against the model.

Outputs ``n1.md``, ``n1.json``, the learned programs ``n1_<generaliser>.pl`` and
``n1_trajectories.png`` in ``out_dir``.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from relnav.files import write_atomic

INPUTS = ("grabbing", "at_bar", "facing_bar", "on_midline", "facing_midline", "ccwb", "ccwg")
GENERALIZERS = (("box", {}), ("classifier", {"willeke": True}), ("nn", {}))
KINDS = {"grab": "ballistic"}


def _vector(world) -> np.ndarray:
    p = world.percepts()
    return np.array([float(p[k]) for k in INPUTS])


def teacher_demos(n: int, seed: int):
    """``n`` teacher runs from seeded random starts, as Squish demos."""
    from relnav.sim.botworld import Botworld, Teacher
    from relnav.tr.squish import Demo
    world, teacher = Botworld(), Teacher()
    demos, lengths = [], []
    for i in range(n):
        world.reset(seed=seed * 1000 + 500 + i)
        teacher.reset()
        X, A = [], []
        while not world.grabbing and world.steps < world.config.max_steps:
            a = teacher(world)
            X.append(_vector(world))
            A.append(a)
            world.step(a)
            while world.acting:      # the grab runs to completion
                world.step(a)
        demos.append(Demo(np.array(X), A, _vector(world)))
        lengths.append(world.steps)
    return demos, lengths


def evaluate(programs, root, starts, *, max_ticks=1000, engine=None, trace_start=None):
    """Run a program from each start seed; success, ticks, statuses (+ one trace)."""
    from relnav.sim.botworld import Botworld, TRAdapter
    from relnav.tr.interpreter import Interpreter
    world = Botworld()
    ok, ticks, statuses, trace = [], [], {}, None
    with Interpreter(programs, engine=engine) as it:
        for s in starts:
            world.reset(seed=int(s))
            poses = [world.pose.copy()]

            class Logged(TRAdapter):
                def execute(self, action):
                    done = super().execute(action)
                    poses.append(self.env.pose.copy())
                    return done

            run = it.run(Logged(world), root, max_ticks=max_ticks, raise_on_error=False)
            good = run.status == "goal" and world.grabbing
            ok.append(good)
            ticks.append(len(run.ticks))
            statuses[run.status] = statuses.get(run.status, 0) + 1
            if trace_start is not None and s == trace_start:
                trace = np.array(poses)
    ticks = np.array(ticks)
    okv = np.array(ok)
    return {"success": float(okv.mean()), "n": len(ok),
            "steps_mean": float(ticks[okv].mean()) if okv.any() else None,
            "steps_sd": float(ticks[okv].std()) if okv.any() else None,
            "statuses": statuses}, trace


def teacher_eval(starts):
    from relnav.sim.botworld import Botworld, Teacher
    world, teacher = Botworld(), Teacher()
    ok, steps = [], []
    for s in starts:
        world.reset(seed=int(s))
        teacher.reset()
        while not world.grabbing and world.steps < world.config.max_steps:
            world.step(teacher(world))
        ok.append(world.grabbing)
        steps.append(world.steps)
    ok, steps = np.array(ok), np.array(steps)
    return {"success": float(ok.mean()), "n": len(ok), "steps_mean": float(steps[ok].mean()),
            "steps_sd": float(steps[ok].std()), "statuses": {}}


def run(out_dir: Path, seed: int = 0, jobs: int = 1, *, n_starts: int = 100,
        n_demos: int = 5, quick: bool = False) -> dict:
    from relnav.bridge import get_engine
    from relnav.sim.botworld import HAND_PROGRAM, MODEL
    from relnav.tr.analysis import check_program
    from relnav.tr.program import load_programs
    from relnav.tr.squish import Squish

    if quick:
        n_starts, n_demos = 8, 3
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    eng = get_engine()
    rng = np.random.default_rng(seed)
    starts = rng.integers(0, 2**31 - 1, size=n_starts)
    trace_start = starts[0]

    hand = load_programs(HAND_PROGRAM, engine=eng)
    hand_check = check_program(hand, MODEL, engine=eng)
    results = {"teacher": teacher_eval(starts)}
    traces = {}
    results["hand-written"], traces["hand-written"] = evaluate(
        hand, "grab_bar", starts, engine=eng, trace_start=trace_start)

    demos, demo_lengths = teacher_demos(n_demos, seed)
    texts, checks, sizes = {}, {}, {}
    for gen, kw in GENERALIZERS:
        sq = Squish(gen, seed=seed, **kw).fit(demos)
        name = f"squish_{gen}"
        text = sq.to_program(name, INPUTS, action_kinds=KINDS,
                             comment=f"N1, {n_demos} teacher runs, seed {seed}")
        path = out_dir / f"n1_{gen}.pl"
        write_atomic(path, text)
        progs = load_programs(path, engine=eng)
        label = f"Squish/{gen}"
        results[label], traces[label] = evaluate(progs, name, starts, engine=eng,
                                                 trace_start=trace_start)
        sizes[label] = len(sq.tree_)
        texts[gen] = text
        if gen == "box":
            checks[label] = check_program(progs, MODEL, engine=eng)

    summary = {
        "experiment": "N1", "seed": seed, "n_starts": n_starts, "n_demos": n_demos,
        "demo_steps": demo_lengths, "inputs": list(INPUTS),
        "results": results, "rules": sizes,
        "hand_written_check": {"regression_ok": hand_check.regression_ok,
                               "complete": hand_check.complete},
        "learned_box_check": {k: {"regression_ok": v.regression_ok, "complete": v.complete,
                                  "violating_rules": v.violating_rules(),
                                  "uncovered": len(v.uncovered)} for k, v in checks.items()},
    }
    summary["headline"] = ", ".join(f"{k} {100 * r['success']:.0f}%" for k, r in results.items())
    write_atomic(out_dir / "n1.json", json.dumps(summary, indent=2, default=_jsonable))
    _plot(out_dir / "n1_trajectories.png", traces)
    write_atomic(out_dir / "n1.md", _markdown(summary, hand_check, checks, texts))
    return summary


def _jsonable(x):
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.floating,)):
        return float(x)
    if isinstance(x, np.bool_):
        return bool(x)
    raise TypeError(type(x))


def _fmt(r):
    if r["steps_mean"] is None:
        return f"| {100 * r['success']:.0f}% | – |"
    return f"| {100 * r['success']:.0f}% | {r['steps_mean']:.0f} ± {r['steps_sd']:.0f} |"


def _markdown(s, hand_check, checks, texts) -> str:
    lines = [f"# N1 — Botworld bar grabbing (seed {s['seed']})", "",
             f"{s['n_starts']} random starts (the same for every row); Squish learned from "
             f"{s['n_demos']} teacher runs ({', '.join(map(str, s['demo_steps']))} steps); "
             f"inputs: {', '.join(s['inputs'])}.", "",
             "| controller | rules | success | steps to grab (mean ± sd, successes) |",
             "|---|---|---|---|"]
    for k, r in s["results"].items():
        rules = s["rules"].get(k, 8 if k == "hand-written" else "–")
        lines.append(f"| {k} | {rules} " + _fmt(r))
    lines += ["", "Run endings: " + "; ".join(f"{k}: {r['statuses']}" for k, r in
                                              s["results"].items() if r["statuses"]), "",
              "## Analysis against the action model (`relnav/domains/botworld_model.pl`)", "",
              "```", hand_check.text(), "```", ""]
    for k, c in checks.items():
        lines += [f"Learned program {k}:", "", "```", c.text(), "```", ""]
    lines += ["## Learned program (Squish, interval boxes)", "", "```prolog",
              texts["box"].rstrip(), "```", "",
              "![trajectories](n1_trajectories.png)", ""]
    return "\n".join(lines)


def _plot(path: Path, traces: dict) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.plot([-1, 1], [0, 0], "k-", lw=4, label="bar")
    ax.plot([0, 0], [-5, -3], "g:", lw=2, label="preparatory area")
    styles = ["-", "--", "-.", ":"]
    for i, (k, tr) in enumerate(traces.items()):
        if tr is not None:
            ax.plot(tr[:, 0], tr[:, 1], styles[i % 4], lw=2.4 - 0.4 * i, label=k)
            ax.plot(tr[0, 0], tr[0, 1], "o", ms=4, color=ax.lines[-1].get_color())
    ax.set_aspect("equal")
    ax.set_title("Botworld: one start, each controller")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
