"""The §IV-A executor on small hand-made maps with known outcomes."""
import pytest
from hypothesis import given, settings, strategies as st

from relnav.errors import InputError, ModelError
from relnav.navigation import (AllNeighboursPolicy, KnownMap, LabelPreferencePolicy, LocalView,
                               NavResult, Policy, navigate, true_view)
from relnav.world import World


def world(labels, edges, **kw):
    return World(name="t", labels=labels, edges=tuple(edges), **kw)


HOTEL_H = world({"r1": "main", "r2": "vPass", "r3": "eExit", "r4": "hPass", "r5": "ro", "r6": "vPass"},
                [("r1", "r2"), ("r1", "r6"), ("r2", "r3"), ("r2", "r4"), ("r4", "r5"), ("r4", "r6")],
                floors={"r1": (0,), "r2": (0, 1), "r3": (1,), "r4": (1,), "r5": (1,), "r6": (0, 1)},
                start="r5")

# s -> x; from x two corridors y and z; y is a dead end (only a room), z leads to the goal g.
FORK = world({"s": "ro", "x": "hPass", "y": "hPass", "y1": "ro", "z": "hPass", "g": "main"},
             [("s", "x"), ("x", "y"), ("x", "z"), ("y", "y1"), ("z", "g")], start="s")


def assert_valid(w, res):
    assert isinstance(res, NavResult)
    assert res.steps == len(res.path) - 1
    for a, b in zip(res.path, res.path[1:]):
        assert b in w.neighbours(a), (a, b)
    if res.reached:
        assert w.labels[res.path[-1]] == w.goal_label


def test_policies_implement_protocol():
    assert isinstance(LabelPreferencePolicy(), Policy)
    assert isinstance(AllNeighboursPolicy(), Policy)


def test_hotel_h_label_policy_takes_an_optimal_path():
    for seed in range(10):
        res = navigate(HOTEL_H, LabelPreferencePolicy(), seed=seed)
        assert_valid(HOTEL_H, res)
        assert res.reached and res.steps == 3
        assert res.path[:2] == ["r5", "r4"] and res.path[-1] == "r1"
        assert [d.reason for d in res.trace] == ["policy"] * 3
        assert res.method == "LabelPreferencePolicy"


def test_alts_backtracking_after_loop():
    outcomes = set()
    for seed in range(30):
        res = navigate(FORK, LabelPreferencePolicy(), seed=seed)
        assert_valid(FORK, res)
        assert res.reached
        outcomes.add(tuple(res.path))
        if res.path[2] == "y":
            # at y the policy proposes x (visited): a loop; the nearest AltS entry is z
            assert res.path == ["s", "x", "y", "x", "z", "g"]
            bt = [d for d in res.trace if d.reason == "backtrack"]
            assert len(bt) == 1 and bt[0].cause == "loop" and bt[0].choice == "z"
            assert bt[0].route == ("x", "z") and bt[0].place == "y"
            assert res.trace[1].alternatives == ("y", "z")
    assert outcomes == {("s", "x", "z", "g"), ("s", "x", "y", "x", "z", "g")}


class NoAdvice:
    def alternatives(self, view):
        return []


def test_dead_end_fills_alts_with_frontier():
    res = navigate(FORK, NoAdvice(), seed=0)
    assert_valid(FORK, res)
    assert res.reached
    assert res.trace[0].reason == "frontier" and res.trace[0].cause == "dead-end"
    assert {d.reason for d in res.trace} <= {"frontier", "backtrack"}
    assert all(d.cause == "dead-end" for d in res.trace)


def test_dead_end_with_alts_uses_them_first():
    # a policy that proposes both corridors at x and nothing anywhere else
    class Fork:
        def alternatives(self, view):
            return ["x"] if view.place == "s" else (["y", "z"] if view.place == "x" else [])
    runs = {tuple(navigate(FORK, Fork(), seed=s).path): [d.reason for d in navigate(FORK, Fork(), seed=s).trace]
            for s in range(20)}
    # y chosen: dead end at y, AltS = [z]; dead end at z, AltS empty -> frontier {y1, g}, g nearest
    assert runs[("s", "x", "y", "x", "z", "g")] == ["policy", "policy", "backtrack", "frontier"]
    # z chosen: dead end at z; AltS = [y] is used before the adjacent frontier place g
    assert runs[("s", "x", "z", "x", "y", "y1", "y", "x", "z", "g")] == \
        ["policy", "policy", "backtrack", "frontier", "backtrack"]
    assert len(runs) == 2


def test_most_recent_alternative_wins_ties():
    # hub h with two equally near AltS entries pushed at different times
    w = world({"s": "ro", "h": "hPass", "a": "hPass", "b": "hPass", "c": "ro", "g": "main"},
              [("s", "h"), ("h", "a"), ("h", "b"), ("a", "c"), ("b", "g")], start="s")

    class P:
        def alternatives(self, view):
            return {"s": ["h"], "h": ["a", "b"], "a": ["c"]}.get(view.place, [])
    for seed in range(20):
        res = navigate(w, P(), seed=seed)
        assert res.reached
        assert res.path[-1] == "g"


def test_unreachable_goal_ends_without_reaching():
    w = world({"s": "ro", "x": "hPass", "y": "ro", "g": "main", "g2": "hPass"},
              [("s", "x"), ("x", "y"), ("g", "g2")], start="s")
    for pol in (LabelPreferencePolicy(), AllNeighboursPolicy(), NoAdvice()):
        res = navigate(w, pol, seed=1, max_steps=100)
        assert not res.reached
        assert res.steps < 100
        assert set(res.path) == {"s", "x", "y"}
        assert res.trace[-1].reason == "exhausted"


def test_step_limit():
    w = world({f"p{i}": "hPass" for i in range(10)} | {"g": "main"},
              [(f"p{i}", f"p{i+1}") for i in range(9)] + [("p9", "g")], start="p0")
    res = navigate(w, AllNeighboursPolicy(), seed=0, max_steps=4)
    assert not res.reached and res.steps == 4
    assert navigate(w, AllNeighboursPolicy(), seed=0, max_steps=10).reached
    assert not navigate(w, AllNeighboursPolicy(), seed=0, max_steps=0).reached


def test_start_on_goal():
    res = navigate(HOTEL_H, LabelPreferencePolicy(), "r1", seed=0)
    assert res.reached and res.steps == 0 and res.path == ["r1"]


def test_travel_passes_and_notices_goal():
    # backtracking through an unvisited known place counts it as a step
    res = navigate(FORK, AllNeighboursPolicy(), seed=3)
    assert_valid(FORK, res)
    assert res.reached


def test_bad_policy_raises_model_error():
    class Bad:
        def alternatives(self, view):
            return ["nowhere"]
    with pytest.raises(ModelError, match="nowhere"):
        navigate(FORK, Bad(), seed=0)


@pytest.mark.parametrize("kw,msg", [
    ({"start": "zz"}, "start"), ({"noise": 1.5}, "noise"), ({"strategy": 2}, "strategy"),
    ({"max_steps": -1}, "max_steps"), ({"seed": "x"}, "seed")])
def test_validation(kw, msg):
    with pytest.raises(InputError, match=msg):
        navigate(FORK, LabelPreferencePolicy(), **kw)


def test_validation_policy_and_goal():
    with pytest.raises(InputError, match="alternatives"):
        navigate(FORK, object())
    nogoal = world({"a": "ro", "b": "hPass"}, [("a", "b")], start="a")
    with pytest.raises(InputError, match="goal"):
        navigate(nogoal, LabelPreferencePolicy())
    nostart = world({"a": "ro", "b": "main"}, [("a", "b")])
    with pytest.raises(InputError, match="start"):
        navigate(nostart, LabelPreferencePolicy())


def test_determinism():
    a = navigate(FORK, AllNeighboursPolicy(), seed=7)
    b = navigate(FORK, AllNeighboursPolicy(), seed=7)
    assert a.path == b.path and a.trace == b.trace


def test_label_policy_vpass_down_and_lowest_floor():
    pol = LabelPreferencePolicy()
    v = LocalView("c", "hPass", {"st": "vPass", "up": "vPass", "r": "ro", "c2": "hPass"},
                  {"c": (1,), "st": (0, 1), "up": (1, 2), "r": (1,), "c2": (1,)})
    assert pol.alternatives(v) == ["st"]
    v2 = LocalView("st", "vPass", {"c0": "hPass", "c1": "hPass", "c2": "hPass"},
                   {"st": (0, 1, 2), "c0": (0,), "c1": (1,), "c2": (2,)})
    assert pol.alternatives(v2) == ["c0"]
    assert pol.alternatives(LocalView("x", "ro", {"a": "main", "b": "hPass"})) == ["a"]
    assert LabelPreferencePolicy(["ro"]).alternatives(LocalView("x", "ro", {"b": "hPass"})) == []
    with pytest.raises(InputError):
        LabelPreferencePolicy(["room"])


def test_known_map():
    km = KnownMap()
    km.observe(true_view(FORK, "s"))
    km.observe(true_view(FORK, "x"))
    assert km.visited == {"s", "x"}
    assert km.frontier() == ["y", "z"]
    assert km.shortest_path("s", "z") == ["s", "x", "z"]
    assert km.labels["z"] == "hPass"
    closest, paths = km.nearest("s", ["y", "z"])
    assert closest == ["y", "z"] and paths[0] == ["s", "x", "y"]
    with pytest.raises(InputError):
        km.shortest_path("s", "g")


@st.composite
def random_worlds(draw):
    n = draw(st.integers(2, 12))
    labs = draw(st.lists(st.sampled_from(["ro", "hPass", "vPass", "eExit", "main"]), min_size=n, max_size=n))
    labs[draw(st.integers(0, n - 1))] = "main"
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    edges = draw(st.lists(st.sampled_from(pairs), max_size=3 * n, unique=True)) if pairs else []
    w = world({f"p{i}": l for i, l in enumerate(labs)}, [(f"p{a}", f"p{b}") for a, b in edges])
    return w, f"p{draw(st.integers(0, n - 1))}"


@settings(max_examples=60, deadline=None)
@given(random_worlds(), st.integers(0, 10), st.sampled_from([0.0, 0.3]), st.sampled_from([0, 1]))
def test_executor_properties(ws, seed, noise, strategy):
    import networkx as nx
    w, start = ws
    g = w.graph()
    reachable = any(nx.has_path(g, start, t) for t in w.goals())
    for pol in (LabelPreferencePolicy(), AllNeighboursPolicy()):
        res = navigate(w, pol, start, seed=seed, max_steps=1000, noise=noise, strategy=strategy)
        assert_valid(w, res)
        assert res.reached == reachable


def test_view_facts_are_the_local_interpretation():
    v = true_view(HOTEL_H, "r4")
    assert v.facts() == sorted([
        ("con", ("r4", "r2")), ("con", ("r4", "r5")), ("con", ("r4", "r6")),
        ("floor", ("r2", 0)), ("floor", ("r2", 1)), ("floor", ("r4", 1)), ("floor", ("r5", 1)),
        ("floor", ("r6", 0)), ("floor", ("r6", 1)),
        ("hPass", ("r4",)), ("in", ("r4",)), ("ro", ("r5",)), ("vPass", ("r2",)), ("vPass", ("r6",))])
    assert v.doors == {"r2": "vPass", "r5": "ro", "r6": "vPass"} and v.label == "hPass"
