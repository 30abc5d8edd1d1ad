"""Squish stages on hand-made teacher strings (Nilsson §VI)."""
import numpy as np
import pytest

from relnav.errors import InputError
from relnav.tr.squish import (Demo, Squish, build_tree, collapse_chains, merge_siblings,
                              negatives, squish_tree)


def d(xs, acts, goal):
    return Demo(np.array(xs, float).reshape(len(xs), -1), acts, np.array(goal, float))


def shape(nodes):
    return [(n.action, n.parent, sorted(n.X[:, 0].tolist())) for n in nodes]


def test_tree_is_one_chain_per_run_below_the_goal():
    nodes = build_tree([d([0, 1, 2], ["a", "a", "b"], [3])])
    assert shape(nodes) == [("nil", None, [3]), ("b", 0, [2]), ("a", 1, [1]), ("a", 2, [0])]


def test_collapse_chains_of_identical_actions():
    nodes = collapse_chains(build_tree([d([0, 1, 2, 3], ["a", "a", "b", "a"], [9])]))
    assert shape(nodes) == [("nil", None, [9]), ("a", 0, [3]), ("b", 1, [2]), ("a", 2, [0, 1])]


def test_merge_siblings_recursively():
    demos = [d([0, 1, 2], ["a", "a", "b"], [3]), d([5, 6], ["a", "b"], [7]),
             d([8], ["c"], [7])]
    nodes = squish_tree(demos)
    assert shape(nodes) == [("nil", None, [3, 7, 7]), ("b", 0, [2, 6]), ("c", 0, [8]),
                            ("a", 1, [0, 1, 5])]
    assert [n.depth for n in nodes] == [0, 1, 1, 2]


def test_negatives_and_willekes_rule():
    # run 1: a b a -> goal ; the two 'a' nodes see the same vector 1.0
    demos = [d([1, 2, 1], ["a", "b", "a"], [0]), d([4], ["c"], [0])]
    nodes = squish_tree(demos)
    acts = [n.action for n in nodes]
    assert acts == ["nil", "a", "c", "b", "a"]
    top_a = 1
    assert sorted(negatives(nodes, top_a, willeke=False)[:, 0]) == [1.0, 2.0, 4.0]
    assert sorted(negatives(nodes, top_a, willeke=True)[:, 0]) == [2.0, 4.0]


def test_box_generaliser_readable_intervals():
    demos = [d([[3, 5], [3, 6], [5, 7], [4, 4]], ["a"] * 4, [10, 10]),
             d([[0, 0]], ["b"], [10, 10])]
    sq = Squish("box", margin=0.1).fit(demos)
    assert [n.action for n in sq.tree_] == ["nil", "a", "b"]
    lo, hi = sq.conditions_[1]
    assert lo[0] <= 3 and hi[0] >= 5 and lo[1] <= 4 and hi[1] >= 7
    assert sq.predict([[4, 5], [0.1, 0.1]]) == ["a", "b"]
    text = sq.to_program("p", ["x1", "x2"])
    assert "val(x1, V1), V1 >= 2.0" in text and "durative(a)" in text


def test_box_binary_components_become_literals():
    demos = [d([[0, 1], [0, 1]], ["turn", "turn"], [1, 1]), d([[1, 0]], ["move"], [1, 1])]
    sq = Squish("box").fit(demos)
    text = sq.to_program("p", ["facing", "clear"])
    assert "(\\+ facing, clear)" in text
    assert "(facing, \\+ clear)" in text


def test_classifier_generaliser_interpolates():
    rng = np.random.default_rng(0)
    demos = []
    for _ in range(3):
        xs = np.r_[rng.uniform(0, 3, 5), rng.uniform(5, 8, 5)]
        demos.append(d(sorted(xs), ["b"] * 5 + ["a"] * 5, [10]))
    for model in ("logistic", "tlu"):
        sq = Squish("classifier", model=model).fit(demos)
        assert sq.predict([[1.5], [6.5], [10]]) == ["b", "a", "nil"]
    assert ">=" in sq.to_program("p", ["x"])


def test_nearest_neighbour_ties_go_to_the_higher_node():
    demos = [d([[0.0], [2.0]], ["b", "a"], [4.0])]
    sq = Squish("nn").fit(demos)
    assert [n.action for n in sq.tree_] == ["nil", "a", "b"]
    assert sq.predict([[1.0]]) == ["a"]      # equidistant from a (2.0) and b (0.0)
    assert sq.predict([[3.0]]) == ["nil"]    # tie between goal and a
    assert "tr_proto(p, 3, [0.0])." in sq.to_program("p", ["x"])


def test_bad_input():
    with pytest.raises(InputError):
        Squish("forest").fit([d([0], ["a"], [1])])
    with pytest.raises(InputError):
        Squish().fit([])


@pytest.mark.parametrize("gen", ["box", "classifier", "nn"])
def test_written_program_agrees_with_predict(gen):
    """The exported Prolog conditions decide exactly as Squish.predict does."""
    pytest.importorskip("relnav.bridge")
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs_text
    rng = np.random.default_rng(1)
    demos = []
    for _ in range(3):
        xs = np.c_[np.sort(rng.uniform(0, 8, 8)), rng.integers(0, 2, 8)]
        demos.append(d(xs.tolist(), ["b"] * 4 + ["a"] * 4, [10, 1]))
    sq = Squish(gen).fit(demos)
    it = Interpreter(load_programs_text(sq.to_program("p", ["r", "flag"])))
    X = np.c_[rng.uniform(-1, 11, 40), rng.integers(0, 2, 40)]
    for x, want in zip(X, sq.active(X)):
        path = it.evaluate({"r": float(x[0]), "flag": bool(x[1])}, "p")
        got = path[-1].args[1] - 1 if path[-1].name == "step" else -1
        assert got == want, (x, path)
