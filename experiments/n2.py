"""N2: corner finding with 16 noisy range sensors (Nilsson 2000, §VII-B, Willeke's runs).

Simulator: IR-SIM (PyPI ``ir-sim``, :mod:`relnav.sim.corner_irsim`; headless,
differential drive, 16-beam lidar, a rectangular enclosure and box obstacles drawn
per seed) with a sonar-like specular-loss model layered on the lidar ranges.
``backend="own"`` runs the same protocol on the fast ray-casting simulator
:mod:`relnav.sim.corner` instead (same geometry and noise model).

Protocol (everything seeded from ``seed``):

1. A scripted teacher (:class:`relnav.sim.corner.Teacher`, the joystick) drives
   ``n_demos`` runs from random starts in layouts with two obstacles (so some runs
   turn more than once: Willeke's repeated perceptual states), always ending in a
   corner; the inputs are the 16 noisy range readings.  ``n_sets`` independent
   sets of teacher runs are drawn; learned results are means over the sets.
2. Squish learns a program with per-node classifiers (logistic regression with and
   without Willeke's rule) and with nearest neighbour (``programs="all"`` adds a
   TLU with the rule and interval boxes).  Each is written as a T-R program file
   and read back safely.
3. Every program — and the hand-written one (``relnav/domains/corner_tr.pl``) — is
   run by the T-R interpreter from ``n_starts`` random starts and layouts (the same
   for every row) under the conditions of :data:`CONDITIONS`: plain T-R switching
   on raw readings (k = 1); each beam averaged over its last 3 readings; and
   Willeke's remedy, "confirm 3": the rule switches only after 3 consecutive
   evaluations agree ("three sonar readings in a row").
4. Measured: success (the goal rule fired in a true enclosure corner), false goals,
   runs with a collision and mean refused moves, steps, and *mid-turn
   mis-switches*: switches from a turning rule to forward while the heading is more
   than 10 degrees off the wall directions.

Outputs ``n2.md``, ``n2.json``, ``n2_<program>.pl`` and ``n2_trajectories.png``.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from relnav.files import write_atomic

ALL_PROGRAMS = (
    ("classifier+willeke", "classifier", {"willeke": True}),
    ("classifier", "classifier", {"willeke": False}),
    ("tlu+willeke", "classifier", {"willeke": True, "model": "tlu"}),
    ("nn", "nn", {"max_vectors": 25}),
    ("box", "box", {}),
)
#: The programs of the default run (the issue's: classifiers with and without
#: Willeke's rule, nearest neighbour).
PROGRAMS = tuple(p for p in ALL_PROGRAMS if p[0] in ("classifier+willeke", "classifier", "nn"))
MISALIGNED = math.radians(10)


def teacher_demos(n: int, seed: int, backend: str | None = "irsim"):
    """``n`` teacher runs, each in a layout with two obstacles; and their right turns."""
    from relnav.sim.corner import Teacher, random_layout
    from relnav.sim.corner_irsim import make_world
    from relnav.tr.squish import Demo
    world, teacher = make_world(backend), Teacher()
    demos, turns = [], []
    for i in range(n):
        layout = random_layout(np.random.default_rng([seed, i]), world.config, n=2)
        world.reset(seed=seed * 1000 + i, options={"obstacles": layout})
        teacher.reset()
        X, A = [], []
        for _ in range(world.config.max_steps):
            a = teacher(world)
            if a == "stop":
                break
            X.append(world.reading())
            A.append(a)
            world.step(a)
        demos.append(Demo(np.array(X), A, world.reading()))
        turns.append(sum(1 for p, q in zip(A, A[1:]) if p == "forward" and q == "turn_right"))
    return demos, turns


def evaluate(programs, root, starts, *, confirm=1, average=1, engine=None, trace_start=None,
             max_ticks=300, backend: str | None = "irsim", rows_only=False):
    """Run ``root`` from every start seed; summary (or the per-run rows) and one trace."""
    from relnav.sim.corner import CornerConfig, TRAdapter
    from relnav.sim.corner_irsim import make_world
    from relnav.tr.interpreter import Interpreter
    world = make_world(backend, CornerConfig(average=average))
    rows, trace = [], None
    with Interpreter(programs, engine=engine, confirm=confirm) as it:
        for s in starts:
            world.reset(seed=int(s))
            log = []

            class Logged(TRAdapter):
                def execute(self, action):
                    log.append((str(action), world.misalignment(), world.pose.copy()))
                    return super().execute(action)

            run = it.run(Logged(world), root, max_ticks=max_ticks, raise_on_error=False)
            mis = sum(1 for (a, _, _), (b, m, _) in zip(log, log[1:])
                      if a == "turn_right" and b == "forward" and m > MISALIGNED)
            goal = run.status == "goal"
            rows.append({"success": goal and world.in_corner(), "false_goal": goal and not world.in_corner(),
                         "collisions": world.collisions, "steps": len(run.ticks),
                         "misswitch": mis, "status": run.status})
            if trace_start is not None and s == trace_start:
                trace = (np.array([p for _, _, p in log] + [world.pose.copy()]), list(world.obstacles))
    if rows_only:
        return rows, trace
    return summarize(rows), trace


def summarize(rows: list) -> dict:
    ok = np.array([r["success"] for r in rows])
    steps = np.array([r["steps"] for r in rows])
    statuses: dict = {}
    for r in rows:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    return {"n": len(rows), "success": float(ok.mean()),
            "false_goal": float(np.mean([r["false_goal"] for r in rows])),
            "collision_runs": float(np.mean([r["collisions"] > 0 for r in rows])),
            "collisions_mean": float(np.mean([r["collisions"] for r in rows])),
            "steps_mean": float(steps[ok].mean()) if ok.any() else None,
            "steps_sd": float(steps[ok].std()) if ok.any() else None,
            "misswitch_mean": float(np.mean([r["misswitch"] for r in rows])),
            "statuses": statuses}


#: (label, confirm, average): plain T-R switching on raw readings (k = 1); each beam
#: the mean of its last 3 readings (k = 3); switch only after 3 agreeing evaluations
#: (Willeke's "three readings in a row").
ALL_CONDITIONS = (("k=1", 1, 1), ("mean of 3", 1, 3), ("confirm 3", 3, 1))
CONDITIONS = ALL_CONDITIONS
CHUNK = 10


def _task(t):
    """One (program, condition, chunk of starts) evaluation; module level so it runs in a
    spawned worker."""
    from relnav.bridge import get_engine
    from relnav.tr.program import load_programs
    label, dset, path, root, (cond, confirm, average), starts, trace_start, backend = t
    eng = get_engine()
    rows, tr = evaluate(load_programs(path, engine=eng), root, starts, confirm=confirm,
                        average=average, engine=eng, trace_start=trace_start,
                        backend=backend, rows_only=True)
    return label, dset, cond, rows, tr


METRICS = ("success", "false_goal", "collision_runs", "collisions_mean", "misswitch_mean")


def run(out_dir: Path, seed: int = 0, jobs: int = 1, *, n_starts: int = 24,
        n_demos: int = 20, n_sets: int = 2, conditions=CONDITIONS, programs=PROGRAMS,
        backend: str | None = None, quick: bool = False) -> dict:
    """Run N2 (see the module docstring); ``backend=None``: IR-SIM when installed
    (the ``sim`` extra), else the own simulator (named in ``n2.md``)."""
    import time
    from relnav.experiments.common import derive_seed, pool_map
    from relnav.sim.corner import BEAM_NAMES, HAND_PROGRAM
    from relnav.sim.corner_irsim import default_backend
    from relnav.tr.squish import Squish

    t0 = time.perf_counter()
    backend = backend or default_backend()
    if programs == "all":
        programs = ALL_PROGRAMS
    if quick:
        n_starts, n_demos, n_sets = 6, 6, 1
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    starts = [int(x) for x in np.random.default_rng(derive_seed(seed, 2)).integers(
        0, 2**31 - 1, size=n_starts)]

    chunks = [starts[i:i + CHUNK] for i in range(0, len(starts), CHUNK)]

    def jobs_of(label, dset, path, root, trace):
        return [(label, dset, path, root, c, ch, starts[0] if trace and c[1:] == (1, 1) and j == 0
                 else None, backend) for c in conditions for j, ch in enumerate(chunks)]

    tasks = jobs_of("hand-written", 0, str(HAND_PROGRAM), "find_corner", True)
    texts, sizes, turns = {}, {}, []
    for dset in range(n_sets):
        demos, t = teacher_demos(n_demos, derive_seed(seed, 1, dset) % 100_000, backend)
        turns.append(t)
        for label, gen, kw in programs:
            sq = Squish(gen, seed=seed, **kw).fit(demos)
            tag = label.replace("+", "_")
            name = "corner_" + tag
            text = sq.to_program(name, BEAM_NAMES, comment=f"N2, teacher set {dset} "
                                 f"({n_demos} runs), seed {seed}, {label}")
            path = out_dir / f"n2_{tag}_set{dset}.pl"
            write_atomic(path, text)
            if dset == 0:
                texts[label] = text
            sizes.setdefault(label, []).append(len(sq.tree_))
            tasks += jobs_of(label, dset, str(path), name, dset == 0)
    t_learn = time.perf_counter() - t0
    done = pool_map(_task, tasks, jobs=jobs, desc="n2")

    results, traces, rows = {}, {}, {}
    for label, dset, cond, rs, tr in done:
        rows.setdefault((label, cond), {}).setdefault(dset, []).extend(rs)
        if tr is not None:
            traces[label] = tr
    per_set = {k: [summarize(v[d]) for d in sorted(v)] for k, v in rows.items()}
    for (label, cond), rs in per_set.items():
        agg = {m: float(np.mean([r[m] for r in rs])) for m in METRICS}
        agg["success_sd"] = float(np.std([r["success"] for r in rs]))
        steps = [r["steps_mean"] for r in rs if r["steps_mean"] is not None]
        agg["steps_mean"] = float(np.mean(steps)) if steps else None
        agg["rules"] = 4 if label == "hand-written" else float(np.mean(sizes[label]))
        agg.update(program=label, condition=cond, sets=len(rs), per_set=rs)
        results[f"{label} / {cond}"] = agg
    summary = {"experiment": "N2", "seed": seed, "n_starts": n_starts, "n_demos": n_demos,
               "n_sets": n_sets, "demo_turns": turns, "results": results, "backend": backend,
               "seconds": {"demos_and_learning": round(t_learn, 1),
                           "total": round(time.perf_counter() - t0, 1)}, "jobs": jobs}
    k1 = [r for r in results.values() if r["condition"] == "k=1"]
    summary["headline"] = ", ".join(f"{r['program']} {100 * r['success']:.0f}%" for r in k1)
    write_atomic(out_dir / "n2.json", json.dumps(summary, indent=2, default=_jsonable))
    _plot(out_dir / "n2_trajectories.png", traces)
    write_atomic(out_dir / "n2.md", _markdown(summary, texts))
    return summary


def _jsonable(x):
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    if isinstance(x, np.bool_):
        return bool(x)
    raise TypeError(type(x))


def _markdown(s, texts) -> str:
    turns = "; ".join(", ".join(map(str, t)) for t in s["demo_turns"])
    sim = ("IR-SIM (headless; diff-drive robot, 16-beam lidar, enclosure and box obstacles; "
           "sonar-like specular loss layered on the lidar ranges)" if s["backend"] == "irsim"
           else "relnav's own ray-casting simulator (relnav/sim/corner.py)")
    lines = [f"# N2 — corner finding with 16 noisy range sensors (seed {s['seed']})", "",
             f"Simulator: {sim}. Wall time {s['seconds']['total']:.0f} s with {s['jobs']} "
             f"job(s) (teacher runs and learning {s['seconds']['demos_and_learning']:.0f} s).", "",
             f"{s['n_starts']} random starts and obstacle layouts (the same for every row). "
             f"Squish learned from {s['n_sets']} independent sets of {s['n_demos']} teacher "
             f"runs (right turns per run: {turns}); learned rows are means over the sets "
             "(± sd of the success rate across sets).", "",
             "Conditions: *k=1* plain T-R switching on raw readings; *mean of 3*: each beam is "
             "the mean of its last 3 readings; *confirm 3*: the active rule switches only after "
             "3 consecutive evaluations agree (Willeke's remedy, \"three sonar readings in a "
             "row\"). "
             "A *mid-turn mis-switch* is a switch from turning to forward while the heading is "
             "more than 10 degrees off the wall directions.", "",
             "| program | rules | condition | success | false goal | runs with collision | "
             "refused moves / run | mid-turn mis-switches / run | steps (successes) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in s["results"].values():
        steps = "–" if r["steps_mean"] is None else f"{r['steps_mean']:.0f}"
        sd = f" ± {100 * r['success_sd']:.0f}" if r["sets"] > 1 else ""
        rules = f"{r['rules']:.0f}" if float(r["rules"]).is_integer() else f"{r['rules']:.1f}"
        lines.append(f"| {r['program']} | {rules} | {r['condition']} | "
                     f"{100 * r['success']:.0f}%{sd} | {100 * r['false_goal']:.0f}% | "
                     f"{100 * r['collision_runs']:.0f}% | {r['collisions_mean']:.1f} | "
                     f"{r['misswitch_mean']:.2f} | {steps} |")
    lines += ["", "## Learned program (Squish, per-node logistic classifier, Willeke's rule; set 0)",
              "", "```prolog", texts["classifier+willeke"].rstrip(), "```", "",
              "![trajectories](n2_trajectories.png)", ""]
    return "\n".join(lines)


def _plot(path: Path, traces: dict) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle
    from relnav.sim.corner import CornerConfig
    c = CornerConfig()
    fig, ax = plt.subplots(figsize=(8.5, 4.8))
    ax.add_patch(Rectangle((0, 0), c.width, c.height, fill=False, lw=2))
    drawn = False
    for label, tr in traces.items():
        if tr is None:
            continue
        poses, obstacles = tr
        if not drawn:
            for x0, y0, x1, y1 in obstacles:
                ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, color="0.6"))
            drawn = True
        ax.plot(poses[:, 0], poses[:, 1], "-", lw=1.2, label=label)
        ax.plot(poses[0, 0], poses[0, 1], "o", ms=4, color=ax.lines[-1].get_color())
    ax.set_xlim(-0.2, c.width + 0.2)
    ax.set_ylim(-0.2, c.height + 0.2)
    ax.set_aspect("equal")
    ax.set_title("Corner finding: one start, each program (k = 1)")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
