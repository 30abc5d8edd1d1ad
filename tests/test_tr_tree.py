"""Learned navigation trees as T-R programs (relnav/navigation/tr_program.py)."""
from pathlib import Path

import pytest

pytest.importorskip("relnav.bridge")

from relnav.prolog_text import term  # noqa: E402
from relnav.navigation.tr_program import (NO_MOVE, NavigationWorld, compare, decide,  # noqa: E402
                                 navigation_model, tree_program)
from relnav.tr.program import load_programs_text, pretty  # noqa: E402

WORLDS = sorted((Path(__file__).resolve().parent.parent / "relnav" / "worlds").glob("*.pl"))


@pytest.fixture(scope="module")
def policy(engine):
    from relnav.navigation.treepolicy import learn_policy
    return learn_policy()           # the built-in training buildings (E1's training set)


@pytest.fixture(scope="module")
def converted(policy):
    return tree_program(policy)


def test_program_is_readable_goal_first_and_loads_safely(converted):
    ps = load_programs_text(converted.text)
    rules = ps["navigate"].rules
    assert pretty(rules[0].condition) == "in(P), main(P)" and rules[0].action.kind == "nil"
    assert all(r.action.kind == "durative" for r in rules[1:])
    assert "tr_define(lowestconnected(A, B)," in converted.text
    assert "in(A), ro(A), con(A, B), hPass(B)" in converted.text
    assert sorted(set(converted.leaf_of.values())) == list(range(0, max(converted.leaf_of.values()) + 1))


def test_converted_program_agrees_with_the_tree_on_every_state_of_every_builtin_world(
        engine, policy, converted):
    from relnav.loading import read_world
    worlds = [read_world(p, engine) for p in WORLDS]
    res = compare(policy, converted, worlds, engine=engine)
    assert res["states"] == sum(len(w.places) for w in worlds) > 100
    assert res["disagreements"] == [] and res["agree"] == res["states"]


def test_agreement_is_not_vacuous(engine, policy, converted):
    """A T-R program with two leaf rules swapped disagrees with the tree somewhere."""
    from relnav.loading import read_world
    lines = converted.text.splitlines()
    rules = [i for i, l in enumerate(lines) if l.startswith("tr_rule(navigate, 2,")]
    text = converted.text.replace("tr_rule(navigate, 2,", "tr_rule(navigate, 99,")
    bad = type(converted)(text, converted.leaf_of, converted.name)
    res = compare(policy, bad, [read_world(p, engine) for p in WORLDS], engine=engine)
    assert rules and res["disagreements"]


def test_runs_on_the_hotel_with_the_interpreter(engine, policy, converted):
    from relnav.loading import read_world
    from relnav.tr.interpreter import Interpreter
    world = read_world("hotel_h", engine)
    with Interpreter(load_programs_text(converted.text)) as it:
        for start in world.places:
            nw = NavigationWorld(world, start)
            run = it.run(nw, "navigate", max_ticks=40, raise_on_error=False)
            # every executed move is one the tree proposes in that place
            for place, tick, nxt in zip(nw.path, run.ticks, nw.path[1:]):
                leaf, acts = policy.decide(nw_view(world, place))
                assert converted.leaf_of[tick.rule] == leaf
                assert (nxt == place and not acts) or nxt in {str(a.args[-1]) for a in acts}
            if run.status == "goal":
                assert nw.place in world.goals()


def nw_view(world, place):
    return NavigationWorld(world, place).percepts()


def test_regression_check_against_the_hotel_domain(engine, converted):
    """The Prolog check agrees with a direct Python evaluation of the property."""
    from relnav.loading import load_domain, read_world
    from relnav.tr.analysis import check_program
    world = read_world("hotel_h", engine)
    domain = load_domain(engine=engine)
    ps = load_programs_text(converted.text)
    rep = check_program(ps, navigation_model(world, domain.actions), "navigate", engine=engine)
    assert rep.complete and not rep.unchecked
    pm = engine.new_module("trnavchk")
    engine.set_facts(pm, ps.facts())
    expect = set()
    try:
        for p in world.places:
            rule, acts = decide(engine, pm, nw_view(world, p))
            for a in acts:
                if a == "nil":
                    continue
                inner = a.args[0]
                nxt = p if inner == NO_MOVE else str(inner.args[-1])
                if decide(engine, pm, nw_view(world, nxt))[0] >= rule:
                    expect.add(rule)
    finally:
        engine.clear_module(pm)
    assert set(rep.violating_rules()) == expect
