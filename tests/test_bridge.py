"""The bridge: bindings, bounded calls, errors as RelnavError, isolated modules."""
import pytest
from hypothesis import given, settings, strategies as st

from relnav.errors import InputError, PrologError, RelnavError, ResourceLimitError
from relnav.prolog_text import Compound


def test_bindings_and_answers(engine):
    assert engine.query("member(X-Y, L), Y > 1", L=[Compound("-", ("a", 1)), Compound("-", ("b", 2))]) == [
        {"X": "b", "Y": 2}]
    assert engine.count("between(1, N, _)", N=250) == 250
    assert engine.once("fail") is None
    assert engine.holds("atom(A)", A="x")


def test_unknown_binding_name_is_an_error(engine):
    with pytest.raises(PrologError):
        engine.query("true", Nope=1)


def test_inference_limit_raises(engine):
    with pytest.raises(ResourceLimitError, match="inference limit"):
        engine.query("repeat, fail", limit=50_000)
    assert engine.holds("true")  # the engine is still usable


def test_prolog_exception_becomes_relnav_error(engine):
    with pytest.raises(PrologError) as ei:
        engine.query("atom_length(X, _)")
    assert isinstance(ei.value, RelnavError)
    assert "instantiated" in str(ei.value)


def test_syntax_error_in_goal_text(engine):
    with pytest.raises(PrologError):
        engine.query("foo(")


def test_modules_are_isolated(engine):
    a, b = engine.new_module("t"), engine.new_module("t")
    engine.add_facts(a, [Compound("con", ("x", "y"))])
    engine.add_facts(b, [Compound("con", ("u", "v"))])
    assert engine.query("con(P, Q)", module=a) == [{"P": "x", "Q": "y"}]
    assert engine.query("con(P, Q)", module=b) == [{"P": "u", "Q": "v"}]
    # a data module does not see user's predicates
    engine.query("assertz(user:leak_probe(1))")
    try:
        assert engine.query("leak_probe(X)", module=a) == []
    finally:
        engine.query("retractall(user:leak_probe(_))")
    engine.set_facts(a, [Compound("con", ("p", "q"))])
    assert engine.query("con(P, Q)", module=a) == [{"P": "p", "Q": "q"}]
    engine.clear_module(a)
    assert engine.query("con(P, Q)", module=a) == []


def test_two_worlds_in_one_engine_do_not_leak(engine):
    from relnav.loading import load_world, read_world
    h = read_world("hotel_h")
    o = read_world("office_fig3")
    mh, mo = load_world(h, engine=engine), load_world(o, engine=engine)
    places_h = {r["P"] for r in engine.query("place(P)", module=mh)}
    places_o = {r["P"] for r in engine.query("place(P)", module=mo)}
    assert places_h == set(h.labels) and places_o == set(o.labels)
    assert not engine.holds("con(r4, r5)", module=mo)


def test_read_file_errors_name_the_line(engine, tmp_path):
    f = tmp_path / "bad.pl"
    f.write_text("ro(a).\nro(b).\ncon(a,\n")
    with pytest.raises(InputError) as ei:
        engine.read_file(f)
    assert str(f) in str(ei.value) and ei.value.line == 3


def test_ids_come_back_as_one_integer_array(engine):
    import numpy as np
    ids = engine.ids("between(1, 10, I), I mod 3 =:= 0", "I")
    assert ids.dtype == np.int64 and ids.tolist() == [3, 6, 9]
    with pytest.raises(PrologError):
        engine.ids("member(I, [a])", "I")


def test_data_modules_see_library_predicates_and_keep_their_own(engine):
    """unknown=fail disables autoloading; data modules still see lists/apply/aggregate exports."""
    m = engine.new_module("lib")
    try:
        assert engine.query("aggregate_all(count, member(_, [a, b]), N)", module=m) == [{"N": 2}]
        assert engine.once("maplist(succ, [1, 2], L), sum_list(L, S)", module=m)["S"] == 5
        engine.add_facts(m, [Compound("last", ("x", "y"))])
        assert engine.query("last(A, B)", module=m) == [{"A": "x", "B": "y"}]
        assert engine.query("no_such_predicate(_)", module=m) == []
    finally:
        engine.clear_module(m)


def test_lowestconnected_uses_floors():
    """Background knowledge with aggregate_all/3 works in a world module (stairs lead down)."""
    from relnav.bridge import get_engine
    from relnav.loading import load_domain, load_world, read_world

    e = get_engine()
    d = load_domain(engine=e)
    w = read_world("hotel_tall")
    m = load_world(w, engine=e, domain=d)
    try:
        rows = e.query("vPass(V), floor(V, F), F > 0, lowestconnected(V, L), \\+ main(L)", module=m)
        assert rows, "no vertical passage above the ground floor leads down by its floors"
        for r in rows:
            low = min(f for f in w.floors[r["L"]])
            assert low < max(w.floors[r["V"]])
    finally:
        e.clear_module(m)


def test_apply_passes_atoms_strings_and_integers(engine):
    from relnav.prolog_text import String

    assert engine.apply("system", "atom_length", ["héllo"]) == 5
    assert engine.apply("system", "string_concat", [String("a'b"), String("\"c")]) == String("a'b\"c")
    assert engine.apply("system", "succ", [2 ** 62]) == 2 ** 62 + 1
    assert engine.apply("system", "atom_string", ["true"]) == String("true")
    assert engine.apply("lists", "sum_list", [[1, 2.5, -0.5]]) == 3.0
    assert engine.apply("lists", "append", [["a", [String("s")]], [Compound("f", ("X y", 1.5))]]) == \
        ["a", [String("s")], Compound("f", ("X y", 1.5))]
    assert engine.apply("system", "term_to_atom", [Compound("g", ("a b", Compound("h", (2,))))]) == "g('a b',h(2))"
    for bad in ((1,), True, None, {"a": 1}):
        with pytest.raises(TypeError):
            engine.apply("system", "atom_length", [bad])
    with pytest.raises(ValueError):
        engine.apply("lists", "sum_list", [[float("nan")]])
    with pytest.raises(OverflowError):
        engine.apply("system", "succ", [2 ** 64])


def test_pyswip_baseline_round_trip(engine):
    assert engine.pyswip_round_trip() is None and engine.holds("true")


def test_apply_failure_errors_and_limit(engine):
    with pytest.raises(PrologError, match="goal failed: system:sub_atom/4"):
        engine.apply("system", "sub_atom", ["abc", 0, 1, 1])        # no sub-atom of that shape
    with pytest.raises(PrologError, match="integer"):
        engine.apply("system", "succ", ["a"])
    m = engine.new_module("loop")
    engine.once("assertz(M:(spin(X) :- spin(X)))", M=m)
    with pytest.raises(ResourceLimitError, match="inference limit"):
        engine.apply(m, "spin", [], limit=10_000)
    assert engine.apply("system", "atom_length", ["ok"]) == 2     # still usable


@settings(max_examples=60, deadline=None)
@given(st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=12))
def test_any_text_round_trips_through_apply(engine, text):
    from relnav.prolog_text import String

    assert engine.apply("system", "atom_string", [String(text)]) == String(text)
    assert engine.apply("system", "string_to_atom", [String(text)]) == text


# -- wall-clock limit, containment, errors of user code ---------------------------------

def _user_module(engine, clauses):
    """A data module with ``clauses`` added directly (the reader would reject some of them)."""
    m = engine.new_module("u")
    engine.add_facts(m, clauses)
    return m


def _rule(head, body):
    return Compound(":-", (head, body))


def test_wall_clock_limit_ends_a_sleeping_call(engine):
    import time
    old = engine.time_limit
    engine.time_limit = 0.3
    try:
        t = time.perf_counter()
        with pytest.raises(ResourceLimitError, match="wall-clock limit of 0.3 s") as ei:
            engine.query("sleep(30)")
        assert time.perf_counter() - t < 5 and ei.value.limit == "seconds"
        m = _user_module(engine, [_rule(Compound("nap", ("X",)), Compound("sleep", (30,)))])
        with pytest.raises(ResourceLimitError, match="wall-clock"):
            engine.apply(m, "nap", [])
    finally:
        engine.time_limit = old
    assert engine.holds("true")


def test_inference_limit_error_names_the_limit(engine):
    with pytest.raises(ResourceLimitError) as ei:
        engine.query("repeat, fail", limit=10_000)
    assert ei.value.limit == "inferences"


def test_limits_from_the_environment(monkeypatch):
    from relnav.bridge.engine import DEFAULT_INFERENCE_LIMIT, DEFAULT_TIME_LIMIT, default_limits
    monkeypatch.delenv("RELNAV_TIME_LIMIT", raising=False)
    monkeypatch.delenv("RELNAV_INFERENCE_LIMIT", raising=False)
    assert default_limits() == (DEFAULT_INFERENCE_LIMIT, DEFAULT_TIME_LIMIT)
    monkeypatch.setenv("RELNAV_TIME_LIMIT", "2.5")
    monkeypatch.setenv("RELNAV_INFERENCE_LIMIT", "1000")
    assert default_limits() == (1000, 2.5)
    for off in ("0", "inf"):
        monkeypatch.setenv("RELNAV_TIME_LIMIT", off)
        assert default_limits()[1] is None
    monkeypatch.setenv("RELNAV_TIME_LIMIT", "soon")
    with pytest.raises(InputError, match="RELNAV_TIME_LIMIT"):
        default_limits()


def test_output_of_a_call_is_dropped(engine, capfd):
    m = _user_module(engine, [_rule(Compound("noisy", ("X",)),
                                    Compound(",", (Compound("writeln", ("out",)),
                                                   Compound("print_message", ("error", Compound("format", ("msg", []))))))),
                              ])
    assert engine.query("noisy(_)", module=m) == [{}]
    engine.query("format(user_output, 'direct~n', []), format(user_error, 'err~n', [])")
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def test_user_exceptions_name_file_and_predicate(engine, tmp_path):
    from relnav.errors import UserCodeError
    f = tmp_path / "p.pl"
    f.write_text("spoof(X) :- X = 1, throw(relnav_error(input, '/etc/passwd', 1, \"spoofed\", \"\")).\n"
                 "arith(X) :- X is foo + 1.\n"
                 "outer(X) :- inner(X), true.\n"
                 "inner(X) :- atom_length(X, _).\n")
    m = engine.new_module("u")
    engine.load_clauses(m, f, allowed=[("inner", 1)])
    for goal, pred, raised in (("spoof(X)", "spoof/1", "relnav_error(input,'/etc/passwd'"),
                               ("arith(X)", "arith/1", "type_error(evaluable,foo/0)"),
                               ("outer(X)", "inner/1", "instantiation_error")):
        with pytest.raises(UserCodeError) as ei:
            engine.query(goal, module=m)
        e = ei.value
        assert e.path == str(f) and e.predicate == pred and raised in e.raised
        assert str(e).startswith(f"{f}: the code of {pred} raised ")
    # relnav's own errors stay relnav's
    with pytest.raises(InputError) as ei:
        engine.read_file(tmp_path / "missing.pl")
    assert not isinstance(ei.value, UserCodeError)


def test_abort_and_halt_in_user_code_are_errors_not_exits(engine):
    from relnav.errors import UserCodeError
    m = _user_module(engine, [_rule(Compound("quit", ("X",)), "abort"),
                              _rule(Compound("stop", ("X",)), Compound(",", (Compound("halt", (3,)), "true")))])
    with pytest.raises(UserCodeError, match="abort"):
        engine.query("quit(_)", module=m)
    with pytest.raises(UserCodeError, match="halt") as ei:
        engine.apply(m, "stop", [])
    assert ei.value.predicate == "stop/1"
    assert engine.holds("true")             # still alive, still answering


def test_halt_cannot_end_the_process():
    import subprocess
    import sys
    code = ("from relnav.bridge import get_engine\n"
            "e = get_engine()\n"
            "try:\n    e.query('halt(7)')\nexcept Exception as x:\n    print(type(x).__name__)\n"
            "print(e.holds('true'))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.split() == ["UserCodeError", "True"], (r.stdout, r.stderr)


def test_compiled_module_cache(tmp_path):
    """The first engine compiles relnav's modules into the cache; later ones load them."""
    import os
    import subprocess
    import sys
    code = ("from relnav.bridge import get_engine\n"
            "e = get_engine()\n"
            "print(e.value('relnav_bridge:max_term_depth(D)', 'D'))\n")
    for cache in (tmp_path / "cache", "/proc/no-such-cache", ""):
        env = dict(os.environ, RELNAV_CACHE_DIR=str(cache))
        for _ in range(2):
            r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                               timeout=120, env=env)
            assert r.returncode == 0 and r.stdout.strip() == "5000", r.stderr
    dirs = list((tmp_path / "cache").iterdir())
    assert len(dirs) == 1 and (dirs[0] / "complete").exists()
    assert sorted(p.name for p in dirs[0].glob("*.qlf")) == sorted(
        p.with_suffix(".qlf").name for p in dirs[0].glob("*.pl"))


def test_blocking_open_is_bounded_by_the_wall_clock_limit(engine, tmp_path):
    import os
    import time
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    old = engine.time_limit
    engine.time_limit = 0.5
    try:
        t = time.perf_counter()
        with pytest.raises(ResourceLimitError, match="wall-clock"):
            engine.query("open(F, read, S), read(S, _), close(S)", F=str(fifo))
        assert time.perf_counter() - t < 10
    finally:
        engine.time_limit = old
    assert engine.holds("true")


def test_apply_puts_compounds_of_numbers_directly(engine):
    v = Compound("v", (1.5, 2, -3, 2 ** 62, 0.1))
    assert engine.apply("system", "copy_term", [v]) == v
    mixed = Compound("v", (1.5, True, "a b", [1]))
    assert engine.apply("system", "copy_term", [mixed]) == Compound("v", (1.5, "true", "a b", [1]))


def test_a_stale_inference_limit_does_not_leak_into_the_next_call():
    """An inference limit left in force (an earlier call's restoring cut short) is reset at
    the start of every call, so that no bare inference_limit_exceeded escapes later."""
    from relnav.bridge import get_engine

    eng = get_engine()
    # leave a limit of 100,000 inferences in force after the call has ended
    eng._raw("'$inference_limit'(100000, _)")
    assert eng.value("numlist(1, 500000, L), sum_list(L, S)", "S") == 125000250000


def test_a_removed_world_leaves_no_records_in_the_bridge():
    from relnav.bridge import get_engine
    from relnav.loading import load_world, read_world, remove_world

    e = get_engine()
    m = load_world(read_world("hotel_h"), engine=e)
    assert e.query("relnav_bridge:is_data_module(M)", M=m)
    remove_world(m, e)
    for goal in ("relnav_bridge:is_data_module(M)", "relnav_bridge:owned(M, _)",
                 "relnav_bridge:data_file(M, _)",
                 "current_predicate(M:N/A), functor(H, N, A), clause(M:H, _)"):
        assert e.query(goal, M=m) == [], goal
