"""The bounded executor's guarantee on small hand-made buildings.

Bad advice (adversarial, random, none), a hall reached only through a room with a policy that
sends the robot back to the corridor (issue 11's office), a visible goal that is not proposed,
label noise; and the executor's contract (same arguments, errors and result as ``navigate``).
"""
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from relnav.errors import InputError, ModelError
from relnav.navigation import (EXECUTORS, AdversarialPolicy, AllNeighboursPolicy, LabelPreferencePolicy,
                               NavResult, RandomAdvicePolicy, lrta_star, navigate, navigate_bounded)
from relnav.world import World

DATA = Path(__file__).parent / "data" / "navigation"


def world(labels, edges, **kw):
    return World(name="t", labels=labels, edges=tuple(edges), **kw)


def assert_valid(w, res):
    assert isinstance(res, NavResult)
    assert res.steps == len(res.path) - 1
    for a, b in zip(res.path, res.path[1:]):
        assert b in w.neighbours(a), (a, b)
    if res.reached:
        assert w.labels[res.path[-1]] == w.goal_label


class NoAdvice:
    def alternatives(self, view):
        return []


def comb(n=6, goal_at=0):
    """A corridor c0..c{n-1} with two rooms off every segment; the hall behind c{goal_at}."""
    labels = {f"c{i}": "hPass" for i in range(n)}
    edges = [(f"c{i}", f"c{i + 1}") for i in range(n - 1)]
    for i in range(n):
        for s in "ab":
            labels[f"r{i}{s}"] = "ro"
            edges.append((f"c{i}", f"r{i}{s}"))
    labels["hall"] = "main"
    edges.append((f"c{goal_at}", "hall"))
    return world(labels, edges, start=f"r{n - 1}a")


# Issue 11's office: the entrance hall is reached only through a room (the lobby); every
# other room is off the corridor f1-f2-f3-f4 or the dead-end corridor d.
OFFICE = world(
    {"f1": "hPass", "f2": "hPass", "f3": "hPass", "f4": "hPass", "d": "hPass", "lobby": "ro", "e": "main",
     "r1a": "ro", "r1b": "ro", "r2": "ro", "r3a": "ro", "r3b": "ro", "r4a": "ro", "r4b": "ro", "o": "ro"},
    [("f1", "f2"), ("f2", "f3"), ("f3", "f4"), ("f4", "d"), ("d", "o"), ("f2", "lobby"), ("lobby", "e"),
     ("f1", "r1a"), ("f1", "r1b"), ("f2", "r2"), ("f3", "r3a"), ("f3", "r3b"), ("f4", "r4a"), ("f4", "r4b")],
    start="r4b")


def mean_steps(fn, seeds):
    return float(np.mean([fn(s).steps for s in seeds]))


@pytest.fixture(scope="module")
def learned():
    from relnav.navigation.treepolicy import TreePolicy

    return TreePolicy.from_file(DATA / "e2_policy.pl")


def test_registry_and_contract():
    assert EXECUTORS == {"paper": navigate, "bounded": navigate_bounded}
    res = navigate_bounded(OFFICE, LabelPreferencePolicy(), seed=0)
    assert_valid(OFFICE, res)
    assert res.reached and res.method == "LabelPreferencePolicy"
    a, b = navigate_bounded(OFFICE, AllNeighboursPolicy(), seed=3), navigate_bounded(OFFICE, AllNeighboursPolicy(), seed=3)
    assert a.path == b.path and a.trace == b.trace


@pytest.mark.parametrize("kw,msg", [
    ({"start": "zz"}, "start"), ({"noise": 1.5}, "noise"), ({"strategy": 2}, "strategy"),
    ({"max_steps": -1}, "max_steps"), ({"seed": "x"}, "seed"), ({"on_enter": 3}, "on_enter")])
def test_validation(kw, msg):
    with pytest.raises(InputError, match=msg):
        navigate_bounded(OFFICE, LabelPreferencePolicy(), **kw)


def test_bad_policy():
    with pytest.raises(InputError, match="alternatives"):
        navigate_bounded(OFFICE, object())

    class Bad:
        def alternatives(self, view):
            return ["nowhere"]
    with pytest.raises(ModelError, match="nowhere"):
        navigate_bounded(OFFICE, Bad(), seed=0)


def test_step_limit_unreachable_goal_and_start_on_goal():
    res = navigate_bounded(OFFICE, AllNeighboursPolicy(), seed=0, max_steps=2)
    assert not res.reached and res.steps == 2
    w = world({"s": "ro", "x": "hPass", "y": "ro", "g": "main", "g2": "hPass"},
              [("s", "x"), ("x", "y"), ("g", "g2")], start="s")
    res = navigate_bounded(w, AllNeighboursPolicy(), seed=1, max_steps=100)
    assert not res.reached and set(res.path) == {"s", "x", "y"} and res.trace[-1].reason == "exhausted"
    res = navigate_bounded(OFFICE, LabelPreferencePolicy(), "e", seed=0)
    assert res.reached and res.path == ["e"]


def test_on_enter_sees_every_place():
    seen = []
    res = navigate_bounded(OFFICE, RandomAdvicePolicy(5), seed=5, on_enter=lambda a, b: seen.append((a, b)))
    assert seen == list(zip(res.path, res.path[1:]))


# -- the guarantee -----------------------------------------------------------------------------
class Scripted:
    """Proposes ``script[place]`` (default: nothing)."""

    def __init__(self, script):
        self.script = script

    def alternatives(self, view):
        return list(self.script.get(view.place, []))


def test_hall_behind_a_room_is_entered_when_seen(learned):
    # in the lobby the learned policy proposes the corridor (gotoRHP), not the hall it sees
    from relnav.navigation import true_view

    assert learned.alternatives(true_view(OFFICE, "lobby")) == ["f2"]
    back = Scripted({"f2": ["lobby"], "lobby": ["f2"]})
    for seed in range(10):
        paper = navigate(OFFICE, learned, "lobby", seed=seed)
        assert paper.path[1] == "f2" and paper.steps > 1
        # arriving in the lobby with labels confirmed (f2 was entered without an inconsistency)
        res = navigate_bounded(OFFICE, back, "f2", seed=seed)
        assert res.path == ["f2", "lobby", "e"] and res.trace[-1].reason == "goal-seen"
        # starting there, nothing has confirmed the labels yet: the first decision follows the
        # advice; the next one takes the hall, two doors away, past the closer unvisited places
        res = navigate_bounded(OFFICE, learned, "lobby", seed=seed)
        assert res.path == ["lobby", "f2", "lobby", "e"], res.path
        assert [d.reason for d in res.trace] == ["policy", "goal-seen"]


def test_hall_behind_a_room_from_far_away(learned):
    # the learned policy misleads here (rooms are never proposed, the hall is behind one); the
    # paper executor needs about twice LRTA*'s steps, the bounded one stays near LRTA*
    seeds = range(40)
    lrta = mean_steps(lambda s: lrta_star(OFFICE, seed=s), seeds)
    for pol, bound in ((learned, 1.2), (LabelPreferencePolicy(("hPass",)), 1.2), (AdversarialPolicy(OFFICE), 1.5)):
        for s in seeds:
            res = navigate_bounded(OFFICE, pol, seed=s)
            assert_valid(OFFICE, res)
            assert res.reached
        bounded = mean_steps(lambda s: navigate_bounded(OFFICE, pol, seed=s), seeds)
        paper = mean_steps(lambda s: navigate(OFFICE, pol, seed=s), seeds)
        assert bounded <= bound * lrta, (pol, bounded, lrta)
        assert bounded < (0.75 if pol is learned else 1.0) * paper, (pol, bounded, paper)


def test_visible_goal_that_is_not_proposed():
    # at c2 the hall is behind a door; a corridor follower proposes only the corridors
    w = comb(5, goal_at=2)
    follower = LabelPreferencePolicy(("hPass",))
    for seed in range(10):
        assert navigate(w, follower, "c2", seed=seed).path[1] != "hall"
        # from c4 the robot reaches c2 with labels confirmed and enters the hall from there
        res = navigate_bounded(w, follower, "c4", seed=seed)
        assert res.reached and "c2" in res.path and res.path[res.path.index("c2") + 1] == "hall"
        # from c2 itself the first decision follows the advice (labels unconfirmed), the second
        # goes back for the hall
        res = navigate_bounded(w, follower, "c2", seed=seed)
        assert res.path[2:] == ["c2", "hall"] and res.trace[-1].reason == "goal-seen"


def test_at_noise_one_the_first_decision_is_lrta_s():
    # every label is wrong at noise 1: a "hall" seen at the start is never the hall.  Nothing
    # has confirmed the labels at the first decision, so without advice it is LRTA*'s (same seed)
    w = comb(6, goal_at=3)
    fooled = 0
    for seed in range(60):
        res = navigate_bounded(w, NoAdvice(), "c3", seed=seed, noise=1.0)
        first = res.trace[0]
        fooled += any(lab == "main" for lab in first.view.doors.values())
        assert first.reason == "frontier"
        assert first.route == lrta_star(w, "c3", seed=seed).trace[0].route
    assert fooled > 0  # some starts did see a false hall


@given(st.integers(0, 10 ** 6), st.integers(8, 40))
@settings(max_examples=25, deadline=None)
def test_at_noise_one_without_advice_it_is_lrta_until_a_label_is_trusted(seed, n):
    # at noise 1 no label is ever right; without advice the only rule that reads labels is
    # "goal-seen", and until it fires every route is LRTA*'s with the same seed
    from relnav.buildings import generate_building

    w = generate_building(n, seed=seed)
    lr = lrta_star(w, seed=seed)
    res = navigate_bounded(w, NoAdvice(), seed=seed, noise=1.0)
    assert_valid(w, res)
    k = next((i for i, d in enumerate(res.trace) if d.reason == "goal-seen"), None)
    if k is None:
        assert res.path == lr.path and res.reached == lr.reached
    else:
        assert [d.route for d in res.trace[:k]] == [d.route for d in lr.trace[:k]]
        assert w.labels[res.trace[k].choice] != w.goal_label  # a believed hall is never one here


def test_at_noise_one_it_scores_as_lrta(learned):
    # E4's target in miniature: at noise 1 the normalised success is LRTA*'s (paired seeds)
    from relnav.navigation import optimal_steps

    w = comb(6, goal_at=3)
    d = optimal_steps(w)
    starts = ["c2", "c4", "r3a", "r2b", "c0", "r5a"]

    def score(r, s):
        return d[s] / r.steps if r.reached else 0.0
    diff = [score(navigate_bounded(w, learned, s, seed=k, noise=1.0), s) - score(lrta_star(w, s, seed=k), s)
            for s in starts for k in range(40)]
    assert np.mean(diff) >= -0.02, np.mean(diff)


@pytest.mark.parametrize("goal_at", [0, 2, 5])
def test_adversarial_advice_costs_at_most_half_more_than_lrta(goal_at):
    w = comb(6, goal_at)
    adv = AdversarialPolicy(w)
    seeds = range(30)
    for start in ("r5a", "c3", "r0b"):
        lrta = mean_steps(lambda s: lrta_star(w, start, seed=s), seeds)
        bounded = mean_steps(lambda s: navigate_bounded(w, adv, start, seed=s), seeds)
        assert bounded <= 1.5 * lrta, (start, bounded, lrta)


def test_adversarial_advice_hurts_the_paper_executor():
    # the guarantee is not vacuous: the same advice makes the paper executor far worse
    w = comb(6, 0)
    adv = AdversarialPolicy(w)
    seeds = range(30)
    lrta = mean_steps(lambda s: lrta_star(w, "c3", seed=s), seeds)
    paper = mean_steps(lambda s: navigate(w, adv, "c3", seed=s), seeds)
    bounded = mean_steps(lambda s: navigate_bounded(w, adv, "c3", seed=s), seeds)
    assert paper > 1.5 * lrta > bounded


@pytest.mark.parametrize("policy", [NoAdvice(), AllNeighboursPolicy(), "random"])
def test_worthless_advice_costs_at_most_a_tenth_more_than_lrta(policy):
    for w in (comb(6, 0), comb(6, 3), OFFICE):
        seeds = range(30)
        lrta = mean_steps(lambda s: lrta_star(w, seed=s), seeds)
        pol = (lambda s: RandomAdvicePolicy(10 ** 6 + s)) if policy == "random" else (lambda s: policy)
        bounded = mean_steps(lambda s: navigate_bounded(w, pol(s), seed=s), seeds)
        assert bounded <= 1.1 * lrta, (w.start, bounded, lrta)


@given(st.integers(0, 10 ** 6), st.integers(8, 40))
@settings(max_examples=25, deadline=None)
def test_without_advice_it_is_lrta_until_it_sees_the_goal(seed, n):
    # same seed: the same closest-frontier choices as LRTA*, except that a goal seen (labels
    # confirmed) is entered next by the shortest known way; LRTA* could only beat that through a
    # loop it has not seen yet, which does not happen in these buildings (checked on 1,500 runs)
    from relnav.buildings import generate_building

    w = generate_building(n, seed=seed)
    lr = lrta_star(w, seed=seed)
    res = navigate_bounded(w, NoAdvice(), seed=seed)
    assert_valid(w, res)
    assert res.reached == lr.reached
    assert res.steps <= lr.steps
    k = next((i for i, d in enumerate(res.trace) if d.reason == "goal-seen"), len(res.trace))
    mine = [d.route for d in res.trace[:k]]
    theirs = [d.route for d in lr.trace[:k]]
    assert mine == theirs


@pytest.mark.parametrize("strategy", [0, 1])
@pytest.mark.parametrize("noise", [0.3, 1.0])
def test_noise(noise, strategy, learned):
    w = comb(6, 0)
    seeds = range(30)
    lrta = mean_steps(lambda s: lrta_star(w, seed=s), seeds)
    for pol in (learned, RandomAdvicePolicy(1), AdversarialPolicy(w)):
        runs = [navigate_bounded(w, pol, seed=s, noise=noise, strategy=strategy) for s in seeds]
        for r in runs:
            assert_valid(w, r)
            assert r.reached
        assert sum(r.inconsistencies for r in runs) > 0
        assert np.mean([r.steps for r in runs]) <= 1.5 * lrta
    a = navigate_bounded(w, learned, seed=4, noise=noise, strategy=strategy)
    b = navigate_bounded(w, learned, seed=4, noise=noise, strategy=strategy)
    assert a.path == b.path and a.flips == b.flips


def test_strategy0_goes_back_only_while_the_advice_is_trusted(learned):
    w = comb(6, 0)
    backs = 0
    for s in range(30):
        res = navigate_bounded(w, learned, seed=s, noise=0.3, strategy=0)
        for i, d in enumerate(res.trace):
            if d.reason == "inconsistent-back":
                backs += 1
                assert res.trace[i - 1].choice == d.place
    assert backs > 0


def test_the_benchmark_builds_the_experiments_through_their_public_api():
    """bench/bench_executor.py reproduces E3's and E4's setup with their public functions,
    so that a change in either experiment reaches the benchmark (no private names)."""
    import ast

    src = Path(__file__).parents[1] / "bench" / "bench_executor.py"
    private = [f"{n.value.id}.{n.attr} (line {n.lineno})" for n in ast.walk(ast.parse(src.read_text()))
               if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name)
               and n.value.id in ("e2", "e3", "e4", "e5") and n.attr.startswith("_")]
    assert private == []


def test_e3_starts_and_seeds_are_those_of_its_protocol():
    from relnav.experiments import e3
    from relnav.experiments.common import derive_seed, rng

    hotels = e3.make_hotels(5, 3, (15, 20), (1, 3))
    starts = e3.restart_starts(5, hotels, 4)
    for i, h in enumerate(hotels):
        cand, r = e3.non_goal_starts(h), rng(5, e3._START, i)
        assert starts[i] == [cand[int(r.integers(len(cand)))] for _ in range(4)]
    assert e3.run_seed(5, 2, 1, "handdrawn") == derive_seed(5, e3._RUN, 2, 1, 2)
