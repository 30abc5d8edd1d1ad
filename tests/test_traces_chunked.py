"""Trace files are read a chunk at a time, with the results and errors of one whole read."""
import pytest
from hypothesis import given, settings, strategies as st

from relnav.bridge import get_engine
from relnav.errors import InputError
from relnav.loading import read_world
from relnav.mdp.solve import solve_world
from relnav.mdp.traces import iter_trace_terms, optimal_traces, read_traces, write_traces

TRICKY = """% relnav traces, written by hand. A comment. With dots.
trace(1, hotel_h, 'r. 5').
/* a block comment. With a dot. And 'a quote. */
step(1, 0, [in('r. 5'), ro('r. 5'), con('r. 5', r4), hPass(r4)],
     gotoRHP('r. 5', r4)).   % a trailing comment. Dot.
trace(2, "w. x", r4).
step(2, 0, [in(r4), hPass(r4), con(r4, 'it''s'), ro('it''s'), note(0'., 0''', 0'a)], gotoHPR(r4, 'it''s')).
step(2, 1, [in('it''s'), ro('it''s'), x(=..), y('\\'. ')], gotoRHP('it''s', r4)).
step(1, 1, [in(r4), hPass(r4), z(1.5), w(- .)], gotoHPVP(r4, r2)).
"""


def rows(it):
    return [(rt.term, rt.line, rt.text) for rt in it]


@pytest.mark.parametrize("size", [1, 7, 40, 90, 150, 400])
def test_chunked_read_equals_whole_read(tmp_path, size):
    path = tmp_path / "t.pl"
    path.write_text(TRICKY, encoding="utf-8")
    whole = rows(get_engine().read_file(path))
    assert len(whole) == 6
    assert rows(iter_trace_terms(path, chunk_chars=size)) == whole


def test_written_traces_read_back_in_chunks(tmp_path):
    w = read_world("hotel_tall")
    traces = optimal_traces(w, solve_world(w))
    path = tmp_path / "t.pl"
    write_traces(path, traces)
    e = get_engine()
    whole = rows(e.read_file(path))
    for size in (50, 333, 4096):
        assert rows(iter_trace_terms(path, chunk_chars=size)) == whole
    import relnav.mdp.traces as tr
    old = tr.CHUNK_CHARS
    try:
        tr.CHUNK_CHARS = 100
        got = read_traces(path)
    finally:
        tr.CHUNK_CHARS = old
    assert [(t.id, t.start, [(s.place, s.facts, s.action) for s in t.steps]) for t in got] == \
        [(t.id, t.start, [(s.place, s.facts, s.action) for s in t.steps]) for t in traces]


@pytest.mark.parametrize("bad,line", [("step(2, 1, [in(r4)], gotoX(r4, r5).\n", 10),
                                      (":- initialization(halt).\n", 10),
                                      ("step(2, 1, [in('r4)], gotoX(r4, r5)).\n", 10)])
def test_errors_in_a_chunk_are_those_of_the_whole_file(tmp_path, bad, line):
    path = tmp_path / "t.pl"
    path.write_text(TRICKY + bad + "trace(3, w, r1).\n", encoding="utf-8")
    with pytest.raises(InputError) as whole:
        list(get_engine().read_file(path))
    for size in (1, 60, 300):
        with pytest.raises(InputError) as chunked:
            list(iter_trace_terms(path, chunk_chars=size))
        assert type(chunked.value) is type(whole.value)
        assert (chunked.value.path, chunked.value.line, chunked.value.message) == \
            (whole.value.path, whole.value.line, whole.value.message)
    assert whole.value.line == line


class _Reads:
    """Wraps the engine's ``read_text`` and records the length of every text it is given."""

    def __init__(self, monkeypatch):
        self.sizes = []
        eng = get_engine()
        real = eng.read_text
        monkeypatch.setattr(eng, "read_text",
                            lambda text, **kw: self.sizes.append(len(text)) or real(text, **kw))


def _big_trace_file(tmp_path):
    w = read_world("hotel_tall")
    path = tmp_path / "t.pl"
    write_traces(path, optimal_traces(w, solve_world(w)))
    return path


def test_a_file_is_read_from_the_disk_a_piece_at_a_time(tmp_path, monkeypatch):
    path = _big_trace_file(tmp_path)
    whole = rows(get_engine().read_file(path))
    reads = _Reads(monkeypatch)
    monkeypatch.setattr(type(path), "read_text", lambda *a, **k: pytest.fail("the whole file was read"))
    assert rows(iter_trace_terms(path, chunk_chars=2000)) == whole
    longest = max(len(rt[2]) for rt in whole)
    assert len(reads.sizes) > 10 and max(reads.sizes) < 2000 + 2 * longest


def test_a_quoted_atom_longer_than_the_look_ahead_is_read_whole(tmp_path):
    long = "x. y. " * 400                                       # full stops the scan must not take
    text = TRICKY + f"step(2, 2, [in(r4), note('{long}')], gotoX(r4, r5)).\n" + TRICKY.replace("trace(", "t(")
    path = tmp_path / "t.pl"
    path.write_text(text, encoding="utf-8")
    whole = rows(get_engine().read_file(path))
    for size in (1, 30, 200):
        assert rows(iter_trace_terms(path, chunk_chars=size)) == whole


@pytest.mark.parametrize("bad,what", [("step(2, 1, [in(r4)], gotoX(r4, r5).\n", "operator expected"),
                                      (":- initialization(halt).\n", "directive"),
                                      ("step(1, 0, [in(r4)], x(Y)) :- true.\n", ""),
                                      ("step(2, 1, [in(r4)] gotoX(r4, r5)).\n", "")])
def test_a_bad_line_far_into_a_file_is_reported_from_a_bounded_read(tmp_path, monkeypatch, bad, what):
    path = _big_trace_file(tmp_path)
    lines = path.read_text().splitlines(keepends=True)
    at = len(lines) * 3 // 4
    path.write_text("".join(lines[:at] + [bad] + lines[at:]), encoding="utf-8")
    with pytest.raises(InputError) as whole:
        list(get_engine().read_file(path))
    assert whole.value.line == at + 1 and what in whole.value.message
    reads = _Reads(monkeypatch)
    with pytest.raises(InputError) as chunked:
        list(iter_trace_terms(path, chunk_chars=3000))
    assert type(chunked.value) is type(whole.value)
    assert (chunked.value.path, chunked.value.line, chunked.value.message, chunked.value.term) == \
        (whole.value.path, whole.value.line, whole.value.message, whole.value.term)
    assert max(reads.sizes) < 4 * 3000 + 4000 < path.stat().st_size / 4


def test_an_unclosed_quote_far_into_a_file_is_reported_as_by_the_whole_read(tmp_path):
    path = _big_trace_file(tmp_path)
    lines = path.read_text().splitlines(keepends=True)
    at = len(lines) // 2
    path.write_text("".join(lines[:at] + ["step(2, 1, [in('r4)], gotoX(r4, r5)).\n"] + lines[at:]),
                    encoding="utf-8")
    with pytest.raises(InputError) as whole:
        list(get_engine().read_file(path))
    with pytest.raises(InputError) as chunked:
        list(iter_trace_terms(path, chunk_chars=500))
    assert (chunked.value.line, chunked.value.message) == (whole.value.line, whole.value.message)


def test_a_byte_that_is_not_utf8_far_into_a_file_is_reported_as_by_the_whole_read(tmp_path):
    path = _big_trace_file(tmp_path)
    data = path.read_bytes()
    cut = data.index(b"\n", len(data) * 3 // 4) + 1
    path.write_bytes(data[:cut] + b"% caf\xe9\n" + data[cut:])
    e = get_engine()
    try:
        whole = ("ok", rows(e.read_file(path)))
    except InputError as exc:
        whole = ("error", exc.line, exc.message)
    try:
        chunked = ("ok", rows(iter_trace_terms(path, chunk_chars=1000)))
    except InputError as exc:
        chunked = ("error", exc.line, exc.message)
    assert chunked == whole


def test_nothing_after_an_end_of_file_clause_is_read(tmp_path):
    path = _big_trace_file(tmp_path)
    lines = path.read_text().splitlines(keepends=True)
    at = len(lines) // 2
    path.write_text("".join(lines[:at] + ["end_of_file.\n", "this is not read\n"] + lines[at:]),
                    encoding="utf-8")
    whole = rows(get_engine().read_file(path))
    assert len(whole) == at - 1                     # the first line is a comment
    assert rows(iter_trace_terms(path, chunk_chars=3000)) == whole


@given(st.lists(st.tuples(st.integers(1, 3), st.integers(0, 12)), max_size=60),
       st.lists(st.integers(1, 3), min_size=60, max_size=60))
@settings(max_examples=300, deadline=None)
def test_step_lines_remember_the_line_of_every_step(keys, gaps):
    """The runs of (trace, index) -> line answer as a dict of every step would."""
    from relnav.mdp.traces import _StepLines

    seen, ref, line = _StepLines(), {}, 1
    for (tid, idx), gap in zip(keys, gaps):
        assert seen.line_of(tid, idx) == ref.get((tid, idx))
        if (tid, idx) not in ref:
            seen.add(tid, idx, line)
            ref[(tid, idx)] = line
        line += gap
    for tid in range(1, 4):
        for idx in range(14):
            assert seen.line_of(tid, idx) == ref.get((tid, idx))
