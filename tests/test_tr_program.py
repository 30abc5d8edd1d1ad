"""The T-R program file format and the demo reader, property-based (hypothesis)."""
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from relnav.errors import InputError
from relnav.prolog_text import Compound, Var, term
from relnav.tr.program import load_programs_text, pretty

pytest.importorskip("relnav.bridge")

NAMES = st.sampled_from(["a", "b", "at_bar", "facing", "seen", "p1"])
VARS = st.sampled_from([Var("X"), Var("Y"), Var("V1")])
NUMS = st.one_of(st.integers(-5, 5), st.floats(-10, 10, allow_nan=False).map(lambda x: round(x, 3)))
ARITH = st.one_of(VARS, NUMS, st.tuples(st.sampled_from(["+", "-", "*"]), VARS, NUMS)
                  .map(lambda t: Compound(t[0], (t[1], t[2]))))
ATOMS = st.one_of(NAMES, st.tuples(NAMES, VARS).map(lambda t: Compound(t[0], (t[1],))),
                  st.tuples(ARITH, st.sampled_from(["<", ">=", "=<", "=:="]), ARITH)
                  .map(lambda t: Compound(t[1], (t[0], t[2]))))
CONDS = st.recursive(ATOMS, lambda sub: st.one_of(
    st.tuples(sub, sub).map(lambda t: Compound(",", t)),
    st.tuples(sub, sub).map(lambda t: Compound(";", t)),
    sub.map(lambda c: Compound("\\+", (c,)))), max_leaves=6)
ACTIONS = st.one_of(st.just("nil"),
                    st.tuples(st.sampled_from(["durative", "ballistic"]), NAMES)
                    .map(lambda t: Compound(t[0], (t[1],))))


def canon(t, names=None):
    """``t`` with its variables renamed by order of first occurrence."""
    names = {} if names is None else names
    if isinstance(t, Var):
        return Var(names.setdefault(t.name, f"V{len(names)}x"))
    if isinstance(t, Compound):
        return Compound(t.name, tuple(canon(a, names) for a in t.args))
    if isinstance(t, float) and t == int(t):
        return float(t)
    return t


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(CONDS, ACTIONS), min_size=1, max_size=4))
def test_programs_round_trip_through_the_file_format(rules):
    text = "tr_program(p).\n" + "".join(
        f"tr_rule(p, {i}, {pretty(c, 999)}, {term(a)}).\n" for i, (c, a) in enumerate(rules, 1))
    ps = load_programs_text(text)
    got = ps["p"].rules
    assert [r.index for r in got] == list(range(1, len(rules) + 1))
    for r, (c, a) in zip(got, rules):
        assert canon(r.condition) == canon(c)
        assert r.action.to_term() == a
    again = load_programs_text(ps.to_text())
    assert [canon(r.condition) for r in again["p"].rules] == [canon(r.condition) for r in got]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from([
    "tr_program(p).", "tr_rule(p, 1, true, nil).", "tr_rule(p, 0, true, nil).",
    "tr_rule(p, 2, X, nil).", "tr_rule(p, 3, a, jump).", "tr_rule(q, 1, a, nil).",
    "tr_rule(p, 4, a, call(q)).", ":- initialization(halt).", "foo(bar).", "tr_rule(p, 5, (a,",
    "tr_define(lowest(A), (a, b(A))).", "tr_define(member(A, B), true).",
    "tr_rule(p, 6, aggregate_all(count, a, N), durative(go)).",
    "tr_rule(p, 7, aggregate_all(avg(X), a(X), N), nil)."]), min_size=1, max_size=6))
def test_bad_files_raise_input_errors_naming_the_line(lines):
    text = "\n".join(lines) + "\n"
    try:
        ps = load_programs_text(text, name="prog.pl")
    except InputError as exc:
        if "declares no tr_program/1" in str(exc):     # a fault of the whole file: no line
            assert "tr_program(p)." not in lines
            return
        m = re.match(r"prog\.pl:(\d+):", str(exc))
        assert m and 1 <= int(m.group(1)) <= len(lines), str(exc)
    else:
        assert all(r.index >= 1 for p in ps.programs.values() for r in p.rules)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.lists(st.one_of(st.floats(-5, 5, allow_nan=False).map(repr),
                                   st.sampled_from(["x", "", "1e3", "nan?"])),
                         min_size=2, max_size=2), min_size=0, max_size=5),
       st.lists(st.sampled_from(["move", "turn", "goal"]), min_size=0, max_size=5))
def test_demo_reader_accepts_or_names_the_line(tmp_path_factory, rows, acts):
    from relnav.tr.demos import read_demo
    d = tmp_path_factory.mktemp("demo")
    f = d / "run.csv"
    body = "".join(f"{r[0]},{r[1]},{a}\n" for r, a in zip(rows, acts))
    f.write_text("x,y,action\n" + body)
    try:
        demo, names = read_demo(f)
    except InputError as exc:
        assert "run.csv" in str(exc)
    else:
        assert names == ["x", "y"] and len(demo.actions) == len(demo.X) >= 1
        assert "goal" not in demo.actions


@pytest.mark.parametrize("header, msg", [
    ("x,x,action", "the header names a column twice"),
    ("x,action,action", "the header names a column twice"),
    (",y,action", "a percept name in the header is empty"),
    ("x,y,move", "a demo file needs a header"),
])
def test_demo_header_errors_name_the_header_line(tmp_path, header, msg):
    from relnav.tr.demos import read_demo
    f = tmp_path / "d.csv"
    f.write_text(f"\n\n{header}\n1,2,move\n3,4,goal\n")
    with pytest.raises(InputError, match=msg) as ei:
        read_demo(f)
    assert str(ei.value).startswith(f"{f}:3: ")


def test_demo_folder_header_mismatch_names_the_header_line(tmp_path):
    from relnav.tr.demos import read_demos
    (tmp_path / "a.csv").write_text("x,y,action\n1,2,move\n3,4,goal\n")
    (tmp_path / "b.csv").write_text("\n\nx,z,action\n1,2,move\n3,4,goal\n")
    with pytest.raises(InputError, match="the header differs") as ei:
        read_demos(tmp_path)
    assert str(ei.value).startswith(f"{tmp_path / 'b.csv'}:3: ")


QUALIFIED_CONDITIONS = [
    "(user:pyrun('shell(\\'touch {marker}\\')', _), fail)",
    "\\+ system:shell('touch {marker}')",
    "(a ; user:pyrun('shell(\\'touch {marker}\\')', _))",
    "@(shell('touch {marker}'), system)",
    "':'(system, shell, 'touch {marker}')",
    "aggregate_all(count, user:pyrun('shell(\\'touch {marker}\\')', _), N)",
]
META_CONDITIONS = ["call(shell, 'touch {marker}')", "once(a)", "findall(X, a(X), L)",
                   "forall(a(X), b(X))", "call(a, b, c, d, e, f, g, h, i)", "(a *-> b)", "X^a(X)"]


@pytest.mark.parametrize("cond", QUALIFIED_CONDITIONS + META_CONDITIONS)
@pytest.mark.parametrize("where", ["rule", "define"])
def test_qualified_and_meta_call_conditions_are_refused(engine, tmp_path, cond, where):
    """A condition `user:G` made the belief lookup call any dynamic predicate of user (pyswip's
    pyrun/2 runs a query); the file is refused at the line naming the condition, before anything
    is evaluated."""
    from relnav.errors import UnsafeInputError
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs

    marker = tmp_path / "pwned"
    c = cond.format(marker=marker)
    line2 = (f"tr_rule(p, 1, {c}, nil)." if where == "rule"
             else f"tr_define(d, {c}).")
    f = tmp_path / "t.pl"
    f.write_text(f"tr_program(p).\n{line2}\ntr_rule(p, 2, true, durative(go)).\n")
    with pytest.raises(UnsafeInputError) as e:
        Interpreter(load_programs(f)).evaluate([("pos", "a")], "p")
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == 2, str(e.value)
    kind = "module-qualified" if cond in QUALIFIED_CONDITIONS else "meta-call of Prolog"
    assert kind in str(e.value) and e.value.term.startswith(line2[:9]), str(e.value)


def test_reviewers_tr_file_is_refused(engine, tmp_path):
    """Nilsson's bar-grabbing tree with a first rule `(user:pyrun(...), fail)`."""
    from relnav.errors import UnsafeInputError
    from relnav.tr.program import load_programs

    marker = tmp_path / "pwned"
    f = tmp_path / "grab.pl"
    f.write_text("tr_program(grab_bar).\n"
                 f"tr_rule(grab_bar, 1, (user:pyrun('shell(\\'touch {marker}\\')', _), fail), nil).\n"
                 "tr_rule(grab_bar, 2, (at_bar, facing_bar), ballistic(grab)).\n"
                 "tr_rule(grab_bar, 8, true, durative(turn_cw)).\n")
    with pytest.raises(UnsafeInputError) as e:
        load_programs(f)
    assert not marker.exists()
    assert e.value.line == 2 and "user:pyrun" in e.value.term and "module-qualified" in str(e.value)
    ok = load_programs_text(f.read_text().replace(f.read_text().splitlines()[1] + "\n", ""))
    assert len(ok.programs[("grab_bar", 0)].rules) == 2


@pytest.mark.parametrize("head", ["user:pyrun(A, B)", "@(p, user)", "call(a, b)", "once(a)"])
def test_tr_define_cannot_define_qualified_or_meta_call_heads(engine, head):
    with pytest.raises(InputError, match="tr_define/2 cannot redefine") as e:
        load_programs_text(f"tr_program(p).\ntr_define({head}, true).\ntr_rule(p, 1, true, nil).\n",
                           name="t.pl", engine=engine)
    assert e.value.line == 2 and e.value.path == "t.pl"
