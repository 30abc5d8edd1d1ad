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


# -- trace files: read a piece at a time, the examples of read_traces ---------------------------

class _Distinct(_Recorder):
    """A recorder that skips what a distinct :class:`ExampleStore` skips (same text, same group)."""

    def __init__(self):
        super().__init__()
        self._seen = set()

    def add(self, facts, label, name=None, group=None):
        from relnav.prolog_text import term

        key = (group, term(list(facts)), label, term(name))
        if key in self._seen:
            return False
        self._seen.add(key)
        return super().add(facts, label, name, group)


def _shuffled(path, seed):
    """The trace file's facts in a random order (trace/3 facts after steps of theirs, too)."""
    import random

    lines = path.read_text().splitlines()
    head, facts = lines[0], lines[1:]
    random.Random(seed).shuffle(facts)
    out = path.with_name(f"shuffled_{seed}_{path.name}")
    out.write_text("\n".join([head] + facts) + "\n")
    return out


@pytest.fixture(scope="module")
def trace_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("traces")
    out = []
    for w in _worlds()[1:4]:
        p = d / f"{w.name}.pl"
        write_traces(p, optimal_traces(w, solve_world(w), seed=3))
        out.append((w, p))
    return out


@pytest.mark.parametrize("chunk", [None, 700])
def test_a_trace_file_gives_the_examples_of_its_read_traces(trace_files, chunk):
    from relnav.mdp.traces import read_traces
    from relnav.policies.learning import add_trace_examples, add_trace_file_examples

    for w, path in trace_files:
        for p in (path, _shuffled(path, 1), _shuffled(path, 2)):
            want, got = _Distinct(), _Distinct()
            n = add_trace_examples(want, read_traces(p))
            assert add_trace_file_examples(got, p, chunk_chars=chunk) == n
            assert got.rows == want.rows, p.name


def test_learning_from_a_trace_file_equals_learning_from_its_world(trace_files, tmp_path, monkeypatch):
    """Byte-identical policy files from the world and from the trace file written from it
    (``relnav traces``), the file read in many pieces."""
    import relnav.mdp.traces as tr
    from relnav.cli import main

    monkeypatch.setattr(tr, "CHUNK_CHARS", 5000)
    for w, path in trace_files:
        assert path.stat().st_size > 4 * 5000
        from_world = learn_from_sources([w], seed=3)
        from_file = learn_from_sources([str(path)], seed=3)
        assert from_file.text == from_world.text
        assert from_file.learner.dataset_.n == from_world.learner.dataset_.n
    wfile, a, b = tmp_path / "w.pl", tmp_path / "a" / "p.pl", tmp_path / "b" / "p.pl"
    a.parent.mkdir(), b.parent.mkdir()
    assert main(["generate", "--places", "300", "--seed", "4", "--out", str(wfile)]) == 0
    tfile = tmp_path / "t.pl"
    assert main(["traces", str(wfile), "--seed", "3", "--out", str(tfile)]) == 0
    assert main(["learn", str(wfile), "--seed", "3", "--out", str(a), "--quiet"]) == 0
    assert main(["learn", str(tfile), "--seed", "3", "--out", str(b), "--quiet"]) == 0
    assert a.read_bytes() == b.read_bytes()


def _error(fn):
    with pytest.raises(InputError) as ei:
        fn()
    e = ei.value
    return type(e), e.path, e.line, e.message, e.term


@pytest.mark.parametrize("bad", [
    "step(1, 0, [in(r5)], shell(ls)).",
    "step(1, 0, [in(X)], gotoRHP(r5, r4)).",
    "ro(r1).",
    "step(1, 0, [in(r5)], gotoRHP(r5, r4).",
    "step(1, 0, [in(r5)], gotoRHP(r5, r4)) :- true.",
    "trace(1, w, r1).",
    "step(9999, 0, [in(r5)], gotoRHP(r5, r4)).",
])
def test_a_bad_fact_far_into_a_trace_file_is_the_error_of_read_traces(trace_files, tmp_path,
                                                                       monkeypatch, capsys, bad):
    import relnav.mdp.traces as tr
    from relnav.cli import main
    from relnav.loading import load_domain
    from relnav.policies.learning import add_trace_file_examples

    _, path = trace_files[2]
    lines = path.read_text().splitlines(keepends=True)
    at = len(lines) * 9 // 10
    p = tmp_path / "bad.pl"
    p.write_text("".join(lines[:at] + [bad + "\n"] + lines[at:]))
    monkeypatch.setattr(tr, "CHUNK_CHARS", 3000)
    acts = load_domain().action_arity
    want = _error(lambda: tr.read_traces(p, actions=acts))
    assert want[2] == at + 1
    assert _error(lambda: add_trace_file_examples(_Distinct(), p, actions=acts)) == want
    out = tmp_path / "p.pl"
    assert main(["learn", str(p), "--out", str(out), "--quiet"]) == 2
    assert f"{p}:{at + 1}: " in capsys.readouterr().err
    assert not out.exists() and not list(tmp_path.glob("*.tmp"))


@pytest.mark.parametrize("text", [
    "trace(1, w, a).\nstep(1, 0, [in(a)], gotoRHP(a, b)).\nstep(3, 1, [in(b)], gotoRHP(b, a)).\n"
    "step(2, 0, [in(b)], gotoRHP(b, a)).\nstep(3, 0, [in(a)], gotoRHP(a, b)).\n",
    "step(2, 0, [in(b)], gotoRHP(b, a)).\ntrace(2, w, b).\nstep(1, 0, [in(a)], gotoRHP(a, b)).\n",
    "% nothing\n",
    "step(1, 0, [in(a)], gotoRHP(a, b)).\n",
])
def test_the_whole_file_checks_are_those_of_read_traces(tmp_path, text):
    from relnav.mdp.traces import read_traces
    from relnav.policies.learning import add_trace_file_examples

    p = tmp_path / "t.pl"
    p.write_text(text)
    assert _error(lambda: add_trace_file_examples(_Distinct(), p)) == _error(lambda: read_traces(p))


def test_steps_before_their_trace_fact_join_its_world(tmp_path):
    from relnav.mdp.traces import read_traces
    from relnav.policies.learning import add_trace_examples, add_trace_file_examples

    p = tmp_path / "t.pl"
    p.write_text("step(2, 1, [in(b), ro(b)], gotoRHP(b, a)).\nstep(1, 0, [in(b), ro(b)], gotoRHP(b, a)).\n"
                 "step(2, 0, [in(a), ro(a)], gotoRHP(a, b)).\ntrace(2, w, a).\ntrace(1, w, b).\n"
                 "trace(3, v, b).\nstep(3, 0, [in(b), ro(b)], gotoRHP(b, a)).\n")
    want, got = _Distinct(), _Distinct()
    assert add_trace_file_examples(got, p) == add_trace_examples(want, read_traces(p)) == 3
    assert got.rows == want.rows
    assert [r[3] for r in got.rows] == ["w", "w", "v"]
