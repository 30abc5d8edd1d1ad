"""Optimal path, uninformed LRTA* (greedy mapping) and random walk on graphs with known answers."""
import pytest

from relnav.errors import InputError
from relnav.navigation import lrta_star, optimal_path, optimal_steps, random_walk
from relnav.world import World


def world(labels, edges, **kw):
    return World(name="t", labels=labels, edges=tuple(edges), **kw)


LINE = world({"a": "ro", "b": "hPass", "c": "hPass", "d": "main"},
             [("a", "b"), ("b", "c"), ("c", "d")], start="a")
HUB = world({"h": "hPass", "r1": "ro", "r2": "ro", "r3": "ro", "g": "main"},
            [("h", "r1"), ("h", "r2"), ("h", "r3"), ("h", "g")], start="h")


def test_optimal():
    res = optimal_path(LINE)
    assert res.path == ["a", "b", "c", "d"] and res.steps == 3 and res.reached
    assert res.method == "optimal"
    assert optimal_path(LINE, "d").steps == 0
    assert optimal_steps(LINE) == {"d": 0, "c": 1, "b": 2, "a": 3}
    w = world({"a": "ro", "b": "ro", "g": "main"}, [("a", "b")], start="a")
    res = optimal_path(w)
    assert not res.reached and res.path == ["a"]


def test_lrta_on_line_is_the_line():
    res = lrta_star(LINE, seed=0)
    assert res.path == ["a", "b", "c", "d"] and res.reached and res.method == "lrta*"


def test_lrta_tie_break_is_seeded_and_both_ways_occur():
    w = world({"a": "ro", "b": "hPass", "c": "main"}, [("a", "b"), ("b", "c")], start="b")
    paths = {tuple(lrta_star(w, seed=s).path) for s in range(20)}
    assert paths == {("b", "c"), ("b", "a", "b", "c")}
    assert lrta_star(w, seed=5).path == lrta_star(w, seed=5).path


def test_lrta_on_hub_visits_leaves_and_returns():
    for s in range(20):
        res = lrta_star(HUB, seed=s)
        assert res.reached
        k = len([p for p in res.path if p.startswith("r")])
        assert res.steps == 2 * k + 1                # each room visited costs there and back
        assert res.path[0::2] == ["h"] * (k + 1)


def test_lrta_ignores_labels():
    # goal behind a door is not preferred: uninformed
    assert {lrta_star(HUB, seed=s).steps for s in range(30)} == {1, 3, 5, 7}


def test_lrta_travels_shortest_known_path():
    # a - b - c ; b - d - e(main).  From c (start) the frontier after c,b is {a, d}
    w = world({"a": "ro", "b": "hPass", "c": "ro", "d": "hPass", "e": "main"},
              [("a", "b"), ("b", "c"), ("b", "d"), ("d", "e")], start="c")
    paths = {tuple(lrta_star(w, seed=s).path) for s in range(20)}
    assert paths == {("c", "b", "d", "e"), ("c", "b", "a", "b", "d", "e")}


def test_lrta_unreachable_and_limit():
    w = world({"a": "ro", "b": "hPass", "g": "main"}, [("a", "b")], start="a")
    res = lrta_star(w, seed=0, max_steps=50)
    assert not res.reached and res.path == ["a", "b"] and res.trace[-1].reason == "exhausted"
    res = lrta_star(LINE, seed=0, max_steps=2)
    assert not res.reached and res.steps == 2


def test_random_walk():
    res = random_walk(LINE, seed=1, max_steps=1000)
    assert res.reached and res.path[-1] == "d" and res.method == "random"
    assert res.path == random_walk(LINE, seed=1, max_steps=1000).path
    for a, b in zip(res.path, res.path[1:]):
        assert b in LINE.neighbours(a)
    res = random_walk(LINE, seed=1, max_steps=2)
    assert not res.reached and res.steps == 2


def test_validation():
    with pytest.raises(InputError):
        lrta_star(LINE, "zz", seed=0)
    with pytest.raises(InputError):
        random_walk(LINE, seed=0, max_steps=-3)
