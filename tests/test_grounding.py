"""Grounding hotel h gives exactly the paper's states and transitions."""
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from relnav.loading import read_world
from relnav.mdp.grounding import ground
from relnav.mdp.solve import solve_world
from relnav.world import World


@pytest.fixture(scope="module")
def hotel():
    return read_world("hotel_h")


def test_hotel_h_is_fig1(hotel):
    assert hotel.labels == {"r1": "main", "r2": "vPass", "r3": "eExit", "r4": "hPass",
                            "r5": "ro", "r6": "vPass"}
    assert set(hotel.edges) == {("r1", "r2"), ("r1", "r6"), ("r2", "r3"), ("r2", "r4"),
                                ("r4", "r5"), ("r4", "r6")}


def test_hotel_h_ground_mdp(hotel):
    mdp = ground(hotel)
    assert sorted(mdp.states) == [f"[in(r{i})]" for i in range(1, 7)]
    assert sorted(mdp.actions) == sorted([
        "gotoVPLC(r2, r1)", "gotoVPHP(r2, r4)", "gotoVPEE(r2, r3)", "gotoEEVP(r3, r2)",
        "gotoHPVP(r4, r2)", "gotoHPVP(r4, r6)", "gotoHPR(r4, r5)", "gotoRHP(r5, r4)",
        "gotoVPHP(r6, r4)", "gotoVPLC(r6, r1)"])
    absorbing = {mdp.place[i] for i in range(mdp.n_states) if mdp.absorbing[i]}
    assert absorbing == {"r1"}
    trans = {(mdp.place[s], mdp.actions[a], mdp.place[d], round(p, 9), r)
             for s, a, d, p, r in zip(mdp.src, mdp.act, mdp.dst, mdp.prob, mdp.reward)}
    assert len(trans) == 20  # 10 actions x (success, failure)
    assert ("r5", "gotoRHP(r5, r4)", "r4", 0.9, 0.0) in trans
    assert ("r5", "gotoRHP(r5, r4)", "r5", 0.1, 0.0) in trans
    assert ("r2", "gotoVPLC(r2, r1)", "r1", 0.9, 10.0) in trans


def test_hotel_h_optimal_actions(hotel):
    opt = solve_world(hotel).place_optimal()
    assert opt["r5"] == ["gotoRHP(r5, r4)"]
    assert sorted(opt["r4"]) == ["gotoHPVP(r4, r2)", "gotoHPVP(r4, r6)"]
    assert opt["r2"] == ["gotoVPLC(r2, r1)"] and opt["r6"] == ["gotoVPLC(r6, r1)"]
    assert opt["r1"] == []


def test_world_success_probability_overrides_domain():
    w = World("p", {"a": "ro", "b": "main"}, (("a", "b"),), success_probability=0.5)
    mdp = ground(w)
    assert sorted(set(mdp.prob.round(9))) == [0.5]


def test_unreachable_goal_is_reported_and_values_stay_finite():
    w = World("split", {"a": "ro", "b": "hPass", "c": "main", "x": "ro", "y": "ro"},
              (("a", "b"), ("b", "c"), ("x", "y")))
    sol = solve_world(w, max_iter=100_000)
    assert sol.vi.converged
    assert {sol.mdp.place[s] for s in sol.unreachable} == {"x", "y"}
    vals = sol.place_values()
    assert vals["x"] == 0.0 and vals["y"] == 0.0 and vals["a"] > 0
    assert sol.place_optimal()["x"] == []


@settings(max_examples=25, deadline=None)
@example(["0", "\x00", "a\tb", "c\\d\ne", "it's", "Ünïcödé ☃"])
@given(st.lists(st.text(min_size=1, max_size=8), min_size=2, max_size=5, unique=True))
def test_load_world_keeps_any_place_name(names):
    """Place names with tabs, newlines, backslashes, quotes or unicode reach Prolog unchanged."""
    from relnav.bridge import get_engine
    from relnav.loading import load_world
    from relnav.world import World

    labels = {n: ("main" if i == 0 else "ro") for i, n in enumerate(names)}
    edges = tuple(tuple(sorted((names[i], names[i + 1]))) for i in range(len(names) - 1))
    w = World(name="odd", labels=labels, edges=edges, floors={names[0]: (0, 1)})
    e = get_engine()
    m = load_world(w, engine=e)
    try:
        got = {r["P"]: r["L"] for r in e.query("label(P, L)", module=m)}
        assert got == labels
        cons = {(r["A"], r["B"]) for r in e.query("con(A, B)", module=m)}
        assert cons == {(a, b) for a, b in edges} | {(b, a) for a, b in edges}
        assert e.query("floor(P, F)", module=m) == [{"P": names[0], "F": 0}, {"P": names[0], "F": 1}]
    finally:
        e.clear_module(m)
