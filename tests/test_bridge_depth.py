"""Terms cross the bridge at any depth up to the reader's bound, both ways, without recursion errors."""
import json

from hypothesis import given, settings, strategies as st

from relnav.prolog_text import (MAX_TERM_DEPTH, Compound, String, _term_iterative, _unflatten,
                                json_term_hook, term)


def _chain(n, leaf="x"):
    t = leaf
    for i in range(n):
        t = Compound(",", (Compound("a", (i,)), t))
    return t


def _left(n):
    t = "x"
    for i in range(n):
        t = Compound("f", (t, [i, Compound("g", (i,))]))
    return t


def test_depth_constant_is_the_prologs(engine):
    assert engine.apply("relnav_bridge", "max_term_depth", []) == MAX_TERM_DEPTH


def test_deep_terms_round_trip_through_query_and_apply(engine):
    for t in (_chain(MAX_TERM_DEPTH), _left(MAX_TERM_DEPTH), [[[[[1]]]]] * 3):
        back = engine.value("X = T", "X", T=t)
        assert term(back) == term(t)
    deep = _left(MAX_TERM_DEPTH)
    # apply puts the compound from its text: copy_term(Deep, Out)
    assert term(engine.apply("system", "copy_term", [deep])) == term(deep)


def test_deep_answers_built_in_prolog_decode(engine):
    n = MAX_TERM_DEPTH
    row = engine.once("numlist(1, N, L), foldl([X, A, f(A, X)]>>true, L, z, T)", N=n)
    t, depth = row["T"], 0
    while isinstance(t, Compound):
        t, depth = t.args[0], depth + 1
    assert depth == n and t == "z"


def test_long_lists_stay_flat_and_fast(engine):
    xs = engine.value("numlist(1, 100000, L)", "L")
    assert xs == list(range(1, 100001))


_atoms = st.text(min_size=0, max_size=5)
_leaf = st.one_of(_atoms, st.integers(-10**20, 10**20),
                  st.floats(allow_nan=False, allow_infinity=False),
                  _atoms.map(String))
_terms = st.recursive(_leaf, lambda kids: st.one_of(
    st.lists(kids, max_size=4),
    st.tuples(st.sampled_from(["f", "g", "Big name", "[]", ","]), st.lists(kids, min_size=1, max_size=3))
    .map(lambda p: Compound(p[0], tuple(p[1])))), max_leaves=30)


@settings(max_examples=200, deadline=None)
@given(_terms)
def test_iterative_writer_agrees_with_the_recursive_one(t):
    assert _term_iterative(t) == term(t)


@settings(max_examples=100, deadline=None)
@given(_terms)
def test_terms_round_trip_through_prolog(engine, t):
    assert term(engine.value("X = T", "X", T=t)) == term(t)


def test_flat_nodes_decode():
    nodes = json.loads('[{"c": "f", "n": 2}, {"l": 2}, 1, {"s": "x"}, {"c": "g", "n": 1}, []]',
                       object_hook=json_term_hook)
    assert _unflatten(nodes) == Compound("f", ([1, String("x")], Compound("g", ([],))))
