"""Trace files are read a chunk at a time, with the results and errors of one whole read."""
import pytest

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
