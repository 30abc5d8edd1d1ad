"""The batched grounding computes exactly the ground MDP of the per-state reference.

``tests/data/grounding/reference.pl`` is the grounding as it was before it was
compiled and batched (one model interpretation per state, one text line per
state, action and transition).  Both must give the same states, actions,
transitions, ids and order.
"""
from pathlib import Path

import numpy as np
import pytest

from relnav.bridge import get_engine
from relnav.loading import builtin_worlds, load_domain, load_world, read_world
from relnav.mdp.grounding import ground
from relnav.world import World

REFERENCE = Path(__file__).parent / "data" / "grounding" / "reference.pl"


def reference_ground(world, engine, initial=None):
    """The reference grounding, parsed into (states, absorbing, values, actions, transitions)."""
    engine._raw(f"use_module('{REFERENCE.as_posix()}')")
    domain = load_domain(engine=engine)
    wmod = load_world(world, engine=engine, domain=domain)
    import os
    import tempfile
    fd, tmp = tempfile.mkstemp(suffix=".txt")
    os.close(fd)
    try:
        if initial is None:
            engine.once("findall(S, W:initial(S), _I), "
                        "relnav_rmdp_reference:ground_mdp_reference(D, W, _I, F, _C)",
                        D=domain.module, W=wmod, F=tmp)
        else:
            engine.once("relnav_rmdp_reference:ground_mdp_reference(D, W, I, F, _C)",
                        D=domain.module, W=wmod, I=initial, F=tmp)
        states, absorbing, values, actions, trans = [], [], [], [], []
        for line in Path(tmp).read_text(encoding="utf-8").splitlines():
            tag, rest = line[0], line[2:]
            if tag == "s":
                sid, ab, val, text = rest.split(" ", 3)
                assert int(sid) == len(states)
                states.append(text); absorbing.append(int(ab)); values.append(float(val))
            elif tag == "a":
                aid, text = rest.split(" ", 1)
                assert int(aid) == len(actions)
                actions.append(text)
            else:
                s, a, d, p, r = rest.split(" ")
                trans.append((int(s), int(a), int(d), float(p), float(r)))
        return states, absorbing, values, actions, trans
    finally:
        os.unlink(tmp)
        engine.clear_module(wmod)


def assert_identical(world, initial=None):
    e = get_engine()
    mdp = ground(world, engine=e, initial=initial)
    states, absorbing, values, actions, trans = reference_ground(world, e, initial)
    assert mdp.states == states
    assert mdp.actions == actions
    assert mdp.absorbing.tolist() == [bool(a) for a in absorbing]
    assert mdp.value.tolist() == values
    ok = [(s, a, d, p, r) for s, a, d, p, r in trans]
    fail = [(s, a, s, 1.0 - p, 0.0) for s, a, d, p, r in trans if p < 1.0]
    want = ok + fail
    got = list(zip(mdp.src.tolist(), mdp.act.tolist(), mdp.dst.tolist(), mdp.prob.tolist(),
                   mdp.reward.tolist()))
    assert got == want
    assert mdp.src.dtype == np.int64 and mdp.prob.dtype == float


@pytest.mark.parametrize("name", builtin_worlds())
def test_builtin_worlds_ground_identically(name):
    assert_identical(read_world(name))


@pytest.mark.parametrize("n,seed,corridors", [(60, 1, "segments"), (300, 2, "junctions"),
                                              (1500, 3, "corridors"), (5000, 4, "segments")])
def test_generated_buildings_ground_identically(n, seed, corridors):
    from relnav.buildings.generator import generate_building

    assert_identical(generate_building(n, seed=seed, corridors=corridors))


def test_success_probability_and_odd_names_ground_identically():
    w = World("odd", {"it's": "ro", "a b": "hPass", "Ü": "vPass", "m": "main", "x\ty": "eExit"},
              (("it's", "a b"), ("a b", "Ü"), ("Ü", "m"), ("a b", "x\ty")),
              floors={"Ü": (0, 1)}, success_probability=1.0)
    assert_identical(w)


def test_given_initial_states_ground_identically():
    w = read_world("hotel_h")
    assert_identical(w, initial=[[__import__("relnav.prolog_text", fromlist=["Compound"]).Compound("in", ("r5",))]])


KEY_DOMAIN = """
% Two fluents, a picked-up key, constants, \\= constraints, several value rules.
fluent(in/1).
fluent(key/0).
fluent(nokey/0).
world_predicate(ro/1).
world_predicate(hPass/1).
world_predicate(vPass/1).
world_predicate(eExit/1).
world_predicate(main/1).
world_predicate(con/2).
action(move(R, R1), 0.8, [in(R), con(R, R1)], [in(R1)]).
action(pick(R), 0.5, [in(R), eExit(R), nokey], [in(R), key]).
action(jump(R, r4), 1, [in(R), vPass(R), R \\= r4], [in(r4)]).
action(skip(R, X), 0.7, [in(R), con(R, X), con(X, Y), Y \\= R], [in(Y)]).
value_rule(10, [in(R), main(R), key]).
value_rule(1, [in(R), main(R)]).
value_rule(0, []).
absorbing([in(R), main(R), key]).
constraint([in(R), in(R1)]).
constraint([key, nokey]).
"""


def test_a_domain_with_several_fluents_grounds_identically(tmp_path):
    from relnav.mdp import grounding
    from relnav.prolog_text import Compound

    path = tmp_path / "key.pl"
    path.write_text(KEY_DOMAIN, encoding="utf-8")
    e = get_engine()
    domain = load_domain(path, engine=e)
    w = read_world("hotel_h")
    init = [[Compound("in", ("r5",)), "nokey"], [Compound("in", ("r3",)), "nokey"]]
    mdp = grounding.ground(w, domain=domain, engine=e, initial=init)
    assert mdp.n_states == 12 and "[key, in(r1)]" in mdp.states and len(mdp.actions) > 20
    orig = load_domain
    try:
        globals()["load_domain"] = lambda engine=None: domain
        states, absorbing, values, actions, trans = reference_ground(w, e, init)
    finally:
        globals()["load_domain"] = orig
    assert mdp.states == states and mdp.actions == actions
    assert mdp.value.tolist() == values and mdp.absorbing.tolist() == [bool(a) for a in absorbing]
    got = list(zip(mdp.src.tolist(), mdp.act.tolist(), mdp.dst.tolist(), mdp.prob.tolist()))
    want = [(s, a, d, p) for s, a, d, p, r in trans] + [(s, a, s, 1 - p) for s, a, d, p, r in trans if p < 1]
    assert got == want
