"""``relnav learn`` streams: the examples, and so the policy file, are those of the kept traces.

:mod:`relnav.policies.learning` walks each world's optimal traces without keeping them and
stores each (state, action) once (:class:`relnav.tilde.data.ExampleStore`); these tests pin it
to ``trace_examples(optimal_traces(...))`` and ``learn_policy(traces=...)`` example by example
and byte by byte.
"""
from __future__ import annotations

import pytest

from relnav.bridge import get_engine
from relnav.buildings.families import generate_family
from relnav.buildings.generator import generate_building
from relnav.errors import InputError
from relnav.loading import read_world
from relnav.mdp.solve import solve_world
from relnav.mdp.traces import optimal_traces, write_traces
from relnav.navigation.treepolicy import NAVIGATION_BIAS, learn_policy, trace_examples
from relnav.policies.learning import add_optimal_examples, learn_from_sources
from relnav.prolog_text import Compound
from relnav.tilde.data import Dataset, Example, ExampleStore
from relnav.tilde.settings import read_settings


class _Recorder:
    """A store that records what it is given (every call is a new (state, action))."""

    def __init__(self):
        self.rows = []

    def add(self, facts, label, name=None, group=None):
        self.rows.append((tuple(facts), label, name, group))
        return True


def _worlds():
    return [read_world("hotel_h"), read_world("e2_train_1"),
            generate_building(300, seed=4), generate_family("atrium", places=120, seed=2),
            generate_family("campus", places=200, seed=5)]


@pytest.mark.parametrize("max_per_start,seed", [(16, 0), (3, 7), (1, 1)])
def test_streamed_examples_are_the_distinct_steps_of_the_traces(max_per_start, seed):
    for w in _worlds():
        sol = solve_world(w)
        traces = optimal_traces(w, sol, max_per_start=max_per_start, seed=seed)
        want = [(e.facts, e.label, e.name, w.name) for e in trace_examples(traces)]
        rec = _Recorder()
        n = add_optimal_examples(rec, w, sol, max_per_start=max_per_start, seed=seed)
        assert n == len(traces), w.name
        assert rec.rows == want, w.name


def test_policy_file_is_byte_identical_to_learning_from_kept_traces(tmp_path):
    worlds = _worlds()
    for w in worlds[:3] + [worlds]:
        group = w if isinstance(w, list) else [w]
        traces = []
        for x in group:
            traces += optimal_traces(x, solve_world(x), seed=3)
        kept = learn_policy(traces=traces)
        streamed = learn_from_sources(group, seed=3)
        assert streamed.text == kept.text
        assert streamed.learner.dataset_.n == kept.learner.dataset_.n


def test_trace_file_and_world_of_the_same_name_share_examples(tmp_path):
    w = read_world("hotel_tall")
    traces = optimal_traces(w, solve_world(w), seed=0)
    path = tmp_path / "tall.pl"
    write_traces(path, traces)
    both = learn_from_sources([str(path), "hotel_tall", "office_a"])
    other = optimal_traces(read_world("office_a"), solve_world(read_world("office_a")))
    kept = learn_policy(traces=traces + traces + other)
    assert both.text == kept.text
    assert both.learner.dataset_.n == len(trace_examples(traces + other))


def test_a_world_without_traces_is_an_error(tmp_path):
    p = tmp_path / "nogoal.pl"
    p.write_text("world(nogoal).\nro(a).\nro(b).\ncon(a, b).\neExit(c).\n")
    with pytest.raises(InputError, match="gives no traces"):
        learn_from_sources([str(p)])


def test_sketch_world_without_a_sketch_source_is_an_error():
    with pytest.raises(InputError, match=r"--sketch-world .*no source is a sketch file"):
        learn_from_sources(["hotel_h"], sketch_world="e2_test")


def test_sketch_file_for_a_world_not_built_in_names_the_header_line(tmp_path):
    p = tmp_path / "s.txt"
    p.write_text("# drawn by hand\n\nworld: building_30\nr1 r2 r3\n")
    with pytest.raises(InputError, match="which is not built in") as ei:
        learn_from_sources([str(p)])
    assert str(ei.value).startswith(f"{p}:3: ")


def test_sketch_file_is_read_once(tmp_path, monkeypatch):
    """The sketch file is parsed once, and the paths are validated against the built-in world."""
    import relnav.buildings.sketch as sketch

    calls = []
    real = sketch.parse_sketch_file
    monkeypatch.setattr(sketch, "parse_sketch_file", lambda *a, **k: calls.append(1) or real(*a, **k))
    p = tmp_path / "s.txt"
    p.write_text("world: e2_test\nr6 n_c w_c s_c lobby\n")
    learn_from_sources([str(p)])
    assert len(calls) == 1
    p.write_text("world: e2_test\nr6 n_c lobby\n")
    with pytest.raises(InputError, match="no door between") as ei:
        learn_from_sources([str(p)])
    assert ei.value.line == 2


# -- the example store ---------------------------------------------------------------------

SETTINGS = None


def _settings():
    global SETTINGS
    if SETTINGS is None:
        SETTINGS = read_settings(NAVIGATION_BIAS, get_engine())
    return SETTINGS


def _examples():
    f = lambda *a: Compound(*a)  # noqa: E731
    return [Example((f("in", ("r1",)), f("ro", ("r1",)), f("con", ("r1", "Hall 2")), f("hPass", ("Hall 2",))),
                    "gotoRHP", f("gotoRHP", ("r1", "Hall 2"))),
            Example((f("in", ("h",)), f("hPass", ("h",)), f("floor", ("h", 1))), "gotoHPVP"),
            Example((f("in", ("v",)), f("vPass", ("v",))), "gotoVPLC", 7)]


def _state(ds):
    return (ds.classes, ds.y.tolist(), ds.names, ds.n_facts, ds.example_facts())


def test_batches_store_what_one_call_stores():
    one = Dataset.from_examples(_examples(), _settings())
    with ExampleStore(_settings(), batch_chars=1) as store:       # one bridge call per example
        for e in _examples():
            store.add(e.facts, e.label, e.name)
        many = store.dataset()
    assert _state(many) == _state(one)
    assert one.names == [Compound("gotoRHP", ("r1", "Hall 2")), 2, 7]
    one.close(), many.close()


def test_distinct_skips_repeats_within_a_group_only():
    with ExampleStore(_settings(), distinct=True) as store:
        e = _examples()[0]
        assert store.add(e.facts, e.label, e.name, group="w")
        assert not store.add(e.facts, e.label, e.name, group="w")
        assert store.add(e.facts, e.label, e.name, group="v")
        assert store.add(e.facts, e.label, None, group="w")         # another name
        assert len(store) == 3
        ds = store.dataset()
    assert ds.n == 3
    ds.close()


def test_class_order_is_applied_and_checked():
    with ExampleStore(_settings()) as store:
        for e in _examples():
            store.add(e.facts, e.label, e.name)
        ds = store.dataset(classes=["gotoVPLC", "gotoRHP", "gotoHPVP", "gotoRM"])
    assert ds.classes == ["gotoVPLC", "gotoRHP", "gotoHPVP", "gotoRM"]
    assert ds.y.tolist() == [1, 2, 0]
    ds.close()
    store = ExampleStore(_settings())
    e = _examples()[0]
    store.add(e.facts, e.label)
    with pytest.raises(InputError, match="class 'gotoRHP' is not in classes/1"):
        store.dataset(classes=["gotoHPVP"])


def test_fixed_classes_reject_a_label_and_the_store_is_dropped():
    eng = get_engine()
    with pytest.raises(InputError, match="class 'gotoHPVP' is not in classes/1"):
        with ExampleStore(_settings(), classes=["gotoRHP"]) as store:
            for e in _examples():
                store.add(e.facts, e.label, e.name)
    assert eng.value("relnav_tilde:tilde_examples(D, Rs)", "Rs", D=store.module) == []
    with pytest.raises(InputError, match="example set is empty"):
        ExampleStore(_settings()).dataset()


def test_leaf_actions_do_not_depend_on_earlier_learning():
    # each leaf binding is scored with its own temporary clause: one left behind by a
    # choice point made a later option count the earlier one's instances too (in some
    # calls of a process only, as the clause indexes changed)
    w = read_world("hotel_h")
    traces = optimal_traces(w, solve_world(w), seed=3)
    texts = [learn_policy(traces=traces).text for _ in range(6)]
    assert all(t == texts[0] for t in texts)
    assert "gotoHPVP(A,_) :- in(A),hPass(A)" in texts[0]


def test_the_api_learns_from_worlds_without_keeping_traces_and_gives_the_same_policy():
    import relnav
    from relnav.navigation.treepolicy import learn_policy as keep_traces

    worlds = ["hotel_h", "e2_train_1"]
    assert relnav.learn_policy(worlds, seed=2).text == keep_traces(worlds, seed=2).text
    assert relnav.learn_policy(worlds, dedupe=False).text == keep_traces(worlds, dedupe=False).text
