"""One reinforcement-learning session of a T-R program (what ``relnav tr rl`` runs).

Each session learns from scratch in the given world, seeded by ``seed``, and
returns ``(result, program)``: a JSON-able dict of success rates (on
``eval_runs`` held-out starts, seeds :func:`eval_seeds`) and the learned T-R
program's text.

* :func:`prototype_session` -- Nilsson's seven migrating prototypes on Botworld;
  with ``teacher`` primed backwards from the goal (``prime_runs`` per stage), then
  ``episodes`` runs without the teacher.
* :func:`trnet_botworld_session` / :func:`trnet_corner_session` -- a T-R net
  Q-learned for ``episodes`` episodes (the protocol of
  :mod:`relnav.rl.trnet_protocol`), the first ``teacher_episodes`` driven by the
  scripted teacher.  The program written is one reading of the net (:data:`EXPORTS`);
  on the corner world only ``argmax``.
"""
from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

from relnav import progress
from relnav.errors import InputError
from relnav.rl import botworld_rl as br
from relnav.rl import trnet_protocol as tp
from relnav.rl.episodes import run_learning_episode, success_rate
from relnav.rl.export import program_text, prototype_rules, rules_policy
from relnav.rl.prototypes import PrototypeLearner
from relnav.rl.trnet import TRNet, calibrate_rules


#: Readings of a trained T-R net as a T-R program (same conditions, the net's hyperplanes):
#: ``argmax`` -- each rule's action is its strongest associator (:meth:`TRNet.extract_rules`);
#: ``actions`` -- the net's most frequent greedy action at the visited inputs where the rule
#: is the first true one (``extract_rules(inputs=...)``); ``calibrated`` -- ``actions`` with the
#: thresholds re-fitted to follow the net on those inputs (:func:`calibrate_rules`).
EXPORTS = ("argmax", "actions", "calibrated")


def eval_seeds(seed: int, n: int) -> list[int]:
    """The seeds of the ``n`` held-out evaluation starts of a session seeded ``seed``."""
    return [2_000_000 + seed * 1000 + i for i in range(n)]


def prototype_session(world, *, seed: int = 0, teacher: bool = False, prime_runs: int = 5,
                      episodes: int | None = None, eval_runs: int = 100) -> tuple[dict, str]:
    """Migrating prototypes on a Botworld ``world`` (``episodes`` defaults to 100)."""
    rng = np.random.default_rng([seed, 1])
    ln = PrototypeLearner.nilsson(decay=0.1, random_duration=(1, 40),
                                  seed=int(rng.integers(2**31))).reset_learning()
    seeds = eval_seeds(seed, eval_runs)

    def rate():
        return success_rate(world, ln.select, seeds, features=br.nilsson_features,
                            goal=br.goal)[0]
    out = {"method": "prototypes", "world": "botworld", "seed": seed,
           "success_before": rate()}
    if teacher:
        br.prime_backwards(world, ln, rng, prime_runs)
        out["success_primed"] = rate()
    episodes = 100 if episodes is None else episodes
    online = sum(run_learning_episode(world, ln, features=br.nilsson_features, goal=br.goal,
                                      seed=int(rng.integers(2**31))).success
                 for _ in progress.track(range(episodes), desc="learning", unit="episode"))
    out.update(episodes=episodes, online_success=online / max(episodes, 1),
               success_final=rate(), table=ln.table())
    program = program_text("rl_prototypes", prototype_rules(ln, digits=6), br.FEATURE_NAMES,
                           goal=("x1", 0.5), binary=True, action_kinds={"grab": "ballistic"},
                           comment=f"relnav tr rl --method prototypes, seed {seed}")
    return out, program


def trnet_botworld_session(world, *, seed: int = 0, teacher_episodes: int = 0,
                           episodes: int | None = None, eval_runs: int = 100,
                           export: str = "calibrated") -> tuple[dict, str]:
    """A T-R net on a Botworld ``world`` (``episodes`` defaults to the N3 protocol's), written
    as the reading ``export`` (one of :data:`EXPORTS`)."""
    if export not in EXPORTS:
        raise InputError(f"unknown reading {export!r} of a T-R net (known: {', '.join(EXPORTS)})")
    P = dict(tp.BOT_PROTOCOL)
    if episodes is not None:
        P["episodes"] = episodes
        P["backward"] = min(P["backward"], int(0.6 * episodes))
    net = TRNet(9, tp.BOT_ACTIONS, seed=seed, **tp.TRNET_BOT).reset_learning()
    seeds = eval_seeds(seed, eval_runs)
    greedy = br.GreedyEvaluator(world, seeds)
    curve = tp.train_on_botworld(world, net, P, greedy, teacher_episodes)
    if export == "argmax":
        rules = net.extract_rules()
    else:
        visited = tp.visited_inputs(world, net.select, seeds)
        rules = (net.extract_rules(inputs=visited) if export == "actions"
                 else calibrate_rules(net, visited, digits=4))
    extracted = greedy(rules_policy(rules))[0]
    program = program_text("rl_trnet", rules, br.FEATURE_NAMES,
                           goal=("x1", 0.5), binary=True, action_kinds={"grab": "ballistic"},
                           comment=f"relnav tr rl --method trnet --export {export}, seed {seed}")
    result = _trnet_result("botworld", seed, teacher_episodes, P, curve, extracted)
    return {**result, "export": export}, program


def trnet_corner_session(world, teacher: Callable, actions: Sequence[str], names: Sequence[str], *,
                         seed: int = 0, teacher_episodes: int = 0, episodes: int | None = None,
                         eval_runs: int = 20) -> tuple[dict, str]:
    """A T-R net on a corner ``world`` with actions ``actions`` and range inputs ``names``;
    ``teacher(world)`` is the scripted teacher (with ``reset()``); at most 20 evaluation starts."""
    P = dict(tp.CORNER_PROTOCOL)
    if episodes is not None:
        P["episodes"] = episodes
    net = TRNet(16, actions, seed=seed, **tp.TRNET_CORNER).reset_learning()
    seeds = eval_seeds(seed, min(eval_runs, 20))
    curve = tp.train_on_corner(world, net, P, teacher, seeds, teacher_episodes)
    program = program_text("rl_trnet_corner", net.extract_rules(digits=3), names,
                           comment=f"relnav tr rl --method trnet --env corner, "
                                   f"seed {seed}; inputs are ranges / range_max")
    return {**_trnet_result("corner", seed, teacher_episodes, P, curve, None),
            "export": "argmax"}, program


def _trnet_result(world: str, seed: int, teach: int, P: dict, curve: list, extracted) -> dict:
    return {"method": "trnet", "world": world, "seed": seed,
            "teacher_episodes": teach, "episodes": P["episodes"], "curve": curve,
            "success_final": curve[-1]["success"] if curve else None,
            "extracted_program_success": extracted}
