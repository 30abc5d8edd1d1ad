"""The interpreter's tick fast path gives the same evaluation as the generic path.

The fast path sends only the percepts the programs can observe
(``relnav_tr:tr_observed/2``) and keeps them as one term instead of asserting
facts; both must not change which rules are active, for any percepts.
"""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from relnav.tr.interpreter import Interpreter
from relnav.tr.program import load_programs_text, percept_facts

FIXED = """
tr_program(top).
tr_rule(top, 1, (val(a, X), X > 0.8), nil).
tr_rule(top, 2, (door_open, val(b, Y), Y < 0.3), durative(go)).
tr_rule(top, 3, near(c), durative(turn)).
tr_rule(top, 4, nn(pick, 1), ballistic(grab)).
tr_rule(top, 5, true, call(sub(d))).
tr_program(sub(P)).
tr_rule(sub(P), 1, aggregate_all(count, (member(N, [a, b]), val(N, V), V > 0.5), 2), durative(wait)).
tr_rule(sub(P), 2, true, durative(idle)).
tr_define(near(N), (val(N, V), V < 0.1)).
tr_features(pick, [a, c]).
tr_proto(pick, 1, [0.9, 0.1]).
tr_proto(pick, 2, [0.1, 0.9]).
"""

OPEN = """
tr_program(top).
tr_rule(top, 1, (val(N, V), V > 0.95), durative(look(N))).
tr_rule(top, 2, true, durative(idle)).
"""

PARAM = """
tr_program(top).
tr_rule(top, 1, true, call(watch(b))).
tr_program(watch(N)).
tr_rule(watch(N), 1, (val(N, V), V > 0.5), durative(go)).
tr_rule(watch(N), 2, true, durative(idle)).
"""


def _interp(text, engine):
    return Interpreter(load_programs_text(text, engine=engine), engine=engine)


def test_observed_percepts(engine):
    it = _interp(FIXED, engine)
    try:
        # member(N, [a, b]) binds N only at run time: val(N, _) is not a fixed name
        assert it._observed is None
    finally:
        it.close()
    fixed = FIXED.replace("(member(N, [a, b]), val(N, V), V > 0.5)", "(val(a, V), V > 0.5)")
    it = _interp(fixed, engine)
    try:
        assert it._observed == (("a", "b", "c"), ("a", "c", "door_open"))   # nn features: either
    finally:
        it.close()
    for text in (OPEN, PARAM):
        it = _interp(text, engine)
        try:
            assert it._observed is None
        finally:
            it.close()


def _percepts(draw_values, names):
    return dict(zip(names, draw_values))


_names = ["a", "b", "c", "d", "door_open", "noise1", "noise2"]
_value = st.one_of(st.floats(0, 1), st.booleans(), st.integers(0, 2), st.sampled_from(["x", "y"]))


@settings(max_examples=60, deadline=None)
@given(st.lists(_value, min_size=len(_names), max_size=len(_names)), st.integers(0, 6))
def test_fast_path_equals_generic_path(engine, values, drop):
    percepts = dict(zip(_names, values))
    percepts.pop(_names[drop])
    fixed = FIXED.replace("(member(N, [a, b]), val(N, V), V > 0.5)", "(val(a, V), V > 0.5)")
    for text in (fixed, FIXED, OPEN, PARAM):
        it = _interp(text, engine)
        try:
            fast = it.evaluate(percepts, "top")
            slow = it.evaluate(percept_facts(percepts), "top")     # a list: the generic path
            assert fast == slow, (text, percepts)
        finally:
            it.close()


def test_numpy_scalars_and_repeated_ticks(engine):
    it = _interp(FIXED.replace("(member(N, [a, b]), val(N, V), V > 0.5)", "(val(a, V), V > 0.5)"),
                 engine)
    try:
        rng = np.random.default_rng(3)
        for _ in range(50):
            p = {n: np.float64(v) for n, v in zip("abcd", rng.random(4))}
            p["door_open"] = np.bool_(rng.random() < 0.5)
            assert it.evaluate(p, "top") == it.evaluate(percept_facts(p), "top")
    finally:
        it.close()
