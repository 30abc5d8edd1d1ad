"""Files a user gives are data: nothing in them runs; bad input names file and line."""
from pathlib import Path

import pytest

from relnav.errors import InputError, UnsafeInputError
from relnav.loading import load_domain, read_world


def write(tmp_path, text, name="w.pl"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_directive_is_rejected_and_not_run(tmp_path):
    marker = tmp_path / "pwned"
    f = write(tmp_path, f"ro(a).\n:- shell('touch {marker}').\nmain(b).\ncon(a, b).\n")
    with pytest.raises(UnsafeInputError) as ei:
        read_world(f)
    assert ei.value.line == 2 and "directive" in str(ei.value) and str(f) in str(ei.value)
    assert not marker.exists()


@pytest.mark.parametrize("directive", [
    ":- initialization(halt).",
    ":- use_module(library(process)).",
    "?- halt.",
    "term_expansion(_, []).",
    "goal_expansion(a, b).",
    "user:ro(x).",
])
def test_code_changing_terms_are_rejected(tmp_path, directive):
    f = write(tmp_path, "ro(a).\n" + directive + "\n")
    with pytest.raises(InputError) as ei:
        read_world(f)
    assert ei.value.line == 2


def test_syntax_error_names_file_and_line(tmp_path):
    f = write(tmp_path, "ro(a).\nmain(b).\n\ncon(a b).\n")
    with pytest.raises(InputError) as ei:
        read_world(f)
    assert ei.value.path == str(f) and ei.value.line == 4 and "syntax" in str(ei.value)


def test_label_outside_the_vocabulary(tmp_path):
    f = write(tmp_path, "ro(a).\nkitchen(b).\n")
    with pytest.raises(InputError, match="kitchen/1 is not part of the world vocabulary") as ei:
        read_world(f)
    assert ei.value.line == 2


def test_door_to_an_undeclared_place(tmp_path):
    f = write(tmp_path, "ro(a).\nmain(b).\ncon(a, b).\ncon(b, zz).\n")
    with pytest.raises(InputError, match="undeclared place zz") as ei:
        read_world(f)
    assert ei.value.line == 4


def test_rules_are_not_allowed_in_world_files(tmp_path):
    f = write(tmp_path, "ro(a).\ncon(X, Y) :- con(Y, X).\n")
    with pytest.raises(InputError, match="only facts"):
        read_world(f)


def test_domain_background_may_only_call_declared_predicates(tmp_path):
    src = Path(__file__).resolve().parent.parent / "relnav" / "domains" / "navigation.pl"
    text = src.read_text() + "\nlowest_floor(P, F) :- shell(P), F = 0.\n"
    f = write(tmp_path, text, "dom.pl")
    with pytest.raises(UnsafeInputError, match="shell"):
        load_domain(f)


def test_domain_rejects_undeclared_rules(tmp_path):
    src = Path(__file__).resolve().parent.parent / "relnav" / "domains" / "navigation.pl"
    f = write(tmp_path, src.read_text() + "\nsecret(X) :- place(X).\n", "dom.pl")
    with pytest.raises(InputError, match="secret/1"):
        load_domain(f)


def test_builtin_worlds_load():
    from relnav.loading import builtin_worlds
    for name in builtin_worlds():
        w = read_world(name)
        assert w.goals(), name


def test_bodies_may_call_safe_library_predicates(engine, tmp_path):
    """Library predicates that data modules see (lists, pairs, ordsets) are accepted when
    library(sandbox) finds them safe, and they work in the loaded module; apply's
    meta-predicates with an unsafe closure, and unsafe calls, are rejected with file and line."""
    from relnav.errors import UnsafeInputError

    f = tmp_path / "bg.pl"
    f.write_text("w(3). w(4).\nweight(S) :- findall(X, w(X), Xs), sum_list(Xs, S).\n"
                 "second(X) :- nth1(2, [a, b, c], X).\n")
    m = engine.new_module("bg")
    engine.load_clauses(m, f, allowed=[("w", 1)])
    assert engine.value("weight(S)", "S", module=m) == 7
    assert engine.value("second(X)", "X", module=m) == "b"
    bad = tmp_path / "bad.pl"
    bad.write_text("ok.\np(L) :- maplist(shell, L).\n")
    with pytest.raises(UnsafeInputError, match=r"bad\.pl:2.*maplist"):
        engine.load_clauses(engine.new_module("bg"), bad)


def test_read_file_passes_the_readers_bounds(tmp_path):
    from relnav.bridge import get_engine

    eng = get_engine()
    p = tmp_path / "w.pl"
    p.write_text("ro(a).\nro(f(f(f(x)))).\nn(123456).\nl([a, b, c, d, e, f]).\n")
    assert len(eng.read_file(p)) == 4                         # within the default bounds
    with pytest.raises(InputError, match="nested deeper than 3 levels") as e:
        eng.read_file(p, max_depth=3)
    assert e.value.path == str(p) and e.value.line == 2
    with pytest.raises(InputError, match="more than 5 digits") as e:
        eng.read_file(p, max_integer_digits=5)
    assert e.value.line == 3
    with pytest.raises(InputError, match="too large") as e:
        eng.read_text(p.read_text(), name="t.pl", max_size=12)
    assert e.value.path == "t.pl" and e.value.line == 4
    m = eng.new_module("bounds")
    with pytest.raises(InputError, match="nested deeper"):
        eng.load_clauses(m, p, allow_clauses=False, max_depth=3)
    assert not eng.holds("ro(_)", module=m)                   # all or nothing
    for bad in ({"max_depth": 0}, {"max_size": "9"}, {"max_depth": 10 ** 6}, {"max_integer_digits": True}):
        with pytest.raises(ValueError):
            eng.read_file(p, **bad)


def test_a_limit_hit_while_reading_names_the_file(tmp_path):
    from relnav.bridge import get_engine
    from relnav.errors import ResourceLimitError

    eng = get_engine()
    p = tmp_path / "big.pl"
    p.write_text("".join(f"ro(r{i}).\n" for i in range(2000)))
    with pytest.raises(ResourceLimitError) as e:
        eng.query("relnav_read:read_data_file(F, [], _)", F=str(p), limit=20_000)
    assert e.value.path == str(p) and "while reading this file" in str(e.value)
    # the next call, which reads nothing, names no file
    with pytest.raises(ResourceLimitError) as e:
        eng.query("between(1, inf, X), X < 0", limit=20_000)
    assert e.value.path is None


@pytest.mark.parametrize("body, shown", [
    ("maplist(G, [X])", "closure G, a variable"),
    ("maplist(maplist(Closure), [X])", "calls maplist(maplist(Closure),[X]) with the closure Closure, a variable"),
    ("include(maplist(maplist(C)), [[X]], _)", "with the closure C, a variable"),
    ("foldl(F, [X], 0, _)", "closure F, a variable"),
    ("Goal", "the variable Goal"),
])
def test_variable_closure_is_named_as_written(engine, tmp_path, body, shown):
    """A closure (or a goal) that is a variable is named by the user's variable name, never
    as relnav's internal '$VAR'(...) term."""
    f = write(tmp_path, f"ok.\np(X) :- {body}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(engine.new_module("bg"), f)
    assert e.value.path == str(f) and e.value.line == 2
    assert shown in str(e.value) and "$VAR" not in str(e.value), str(e.value)


@pytest.mark.parametrize("wrap", [("f(", ")"), ("\\+ ", ""), ("[", "]")])
def test_deeply_nested_offender_gives_a_short_message(engine, tmp_path, wrap):
    """A body goal nested 990 levels deep is refused with a message of readable length that
    still names file and line (term texts are written with a depth bound)."""
    n = 990
    goal = wrap[0] * n + "shell(X)" + wrap[1] * n
    f = write(tmp_path, f"ok.\n\np(X) :- {goal}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(engine.new_module("bg"), f)
    assert e.value.path == str(f) and e.value.line == 3
    assert len(str(e.value)) < 1500, len(str(e.value))
    assert "clause body calls" in str(e.value) and "..." in str(e.value)


RANDOM_GOALS = ["random(X)", "random_between(1, 6, X)", "random_member(X, [a, b])",
                "random_permutation([a, b], X)", "random(1, 6, X)", "set_random(seed(1)), X = 1",
                "maybe, X = 1", "X is random(6)", "X is 1 + random_float", "2 < random(6), X = 1",
                "sum_list([1, random(6)], X)", "aggregate_all(sum(random(6)), member(_, [a]), X)",
                "maplist(random_member(X), [[a, b]])", "findall(Y, random_member(Y, [a]), X)"]


@pytest.mark.parametrize("goal", RANDOM_GOALS)
def test_clause_bodies_may_not_draw_random_numbers(engine, tmp_path, goal):
    """Prolog's random number generator is not seeded from the user's seed, so a rule body
    that draws from it (a random predicate, or random/1 or random_float in arithmetic) is
    refused at its line, with the reason."""
    f = write(tmp_path, f"ok.\np(X) :- {goal}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(engine.new_module("bg"), f)
    assert e.value.path == str(f) and e.value.line == 2
    assert "random number generator" in str(e.value) and "seed" in str(e.value), str(e.value)


def test_random_refused_by_every_reader_of_rules(engine, tmp_path):
    """Domains, ACE backgrounds, policies and T-R programs all refuse random draws."""
    from relnav.navigation.treepolicy import _load_policy_program
    from relnav.tilde.data import Dataset
    from relnav.tr.program import load_programs_text

    src = Path(__file__).resolve().parent.parent / "relnav" / "domains" / "navigation.pl"
    dom = write(tmp_path, src.read_text() + "\nlowest_floor(P, F) :- random_between(0, 3, F), P = P.\n",
                "dom.pl")
    with pytest.raises(UnsafeInputError, match="random number generator"):
        load_domain(dom)

    (tmp_path / "d.s").write_text("classes([fix, ok]).\ntype(worn(comp)).\nrmode(worn(+-X)).\n")
    (tmp_path / "d.kb").write_text("begin(model(1)).\nfix.\nworn(gear).\nend(model(1)).\n")
    (tmp_path / "d.bg").write_text("r(X) :- worn(X), Y is random_float, Y > 0.5.\n")
    with pytest.raises(UnsafeInputError, match="random number generator") as e:
        Dataset.from_ace(tmp_path / "d.s")
    assert e.value.path.endswith("d.bg") and e.value.line == 1

    pol = write(tmp_path, ":- module(p, [policy_action/2]).\n"
                "policy_action(_, A) :- random_member(A, [a, b]).\n", "pol.pl")
    with pytest.raises(UnsafeInputError, match="random number generator") as e:
        _load_policy_program(pol, engine)
    assert e.value.line == 2

    for cond in ["(X is random(10), X > 5)", "aggregate_all(max(random(3)), member(_, [a]), M)",
                 "random_float < 0.5"]:
        with pytest.raises(InputError, match="random number generator") as e:
            load_programs_text(f"tr_program(p).\ntr_rule(p, 1, {cond}, nil).\n", name="t.pl",
                               engine=engine)
        assert e.value.line == 2
    ok = load_programs_text("tr_program(p).\ntr_rule(p, 1, (random = X, X == random), nil).\n",
                            engine=engine)
    assert ok.programs                                   # a belief atom named random is no draw


def test_run_time_random_expressions_are_reproducible(engine, tmp_path):
    """An expression the reader cannot see (a fact's random(N) evaluated by is/2) draws from a
    generator that every bridge call starts from the same state: the same call, the same
    answer."""
    f = write(tmp_path, f"n(random({2 ** 62})).\ndraw(X) :- n(E), X is E.\n", "bg.pl")
    m = engine.new_module("bg")
    engine.load_clauses(m, f, allowed=[("n", 1)])
    first = engine.value("draw(X)", "X", module=m)
    assert all(engine.value("draw(X)", "X", module=m) == first for _ in range(3))
    assert engine.value("(draw(X), draw(Y))", "Y", module=m) != first    # one stream per call


@pytest.mark.parametrize("atom, what", [
    ("shell('touch {marker}')", "blocks, waits"),
    ("X is random(3)", "random number generator"),
    ("random_member(R, [a])", "random number generator"),
    ("G", "the variable G"),
    ("maplist(G, [R])", "closure G, a variable"),
    ("nb_setval(k, R)", "neither a declared predicate"),
])
def test_domain_conjunctions_are_checked_like_rule_bodies(tmp_path, atom, what):
    """The atoms of an action's precondition (and of value rules, absorbing states and
    constraints) that are not fluents are called when states are matched: a domain file may
    put only declared predicates and safe built-ins there, or nothing of it runs."""
    from relnav.mdp.grounding import ground

    src = Path(__file__).resolve().parent.parent / "relnav" / "domains" / "navigation.pl"
    marker = tmp_path / "pwned"
    text = src.read_text()
    old = "action(gotoRR(R, R1),   0.9, [in(R), ro(R),"
    assert old in text
    lines = text[:text.index(old)].count("\n") + 1
    bad = text.replace(old, f"action(gotoRR(R, R1),   0.9, [in(R), {atom.format(marker=marker)}, ro(R),")
    f = write(tmp_path, bad, "dom.pl")
    with pytest.raises(UnsafeInputError) as e:
        ground(read_world("hotel_h"), domain=load_domain(f))
    assert e.value.path == str(f) and e.value.line == lines
    assert "precondition of action/4" in str(e.value) and what in str(e.value), str(e.value)
    assert not marker.exists()
    for cond in ["R \\= R1", "1 < 2", "lowest_floor(R, _)", "unknown_world_fact(R)"]:
        ok = write(tmp_path, text.replace(old, f"action(gotoRR(R, R1),   0.9, [in(R), {cond}, ro(R),"),
                   "ok.pl")
        ground(read_world("hotel_h"), domain=load_domain(ok))
    for head in ["value_rule(10, [in(R), main(R)]).", "absorbing([in(R), main(R)])."]:
        assert head in text
        f = write(tmp_path, text.replace(head, head[:-3] + ", sleep(1)])."), "dom2.pl")
        with pytest.raises(UnsafeInputError, match="sleep"):
            load_domain(f)


NAVIGATION = Path(__file__).resolve().parent.parent / "relnav" / "domains" / "navigation.pl"
GOTO_RR = "action(gotoRR(R, R1),   0.9, [in(R), ro(R),"


def _domain_with(tmp_path, atom, extra="", name="dom.pl"):
    """The navigation domain with ``atom`` first in gotoRR's precondition (and ``extra``
    appended); returns the file and the precondition's line."""
    text = NAVIGATION.read_text()
    assert GOTO_RR in text
    line = text[:text.index(GOTO_RR)].count("\n") + 1
    bad = text.replace(GOTO_RR, f"action(gotoRR(R, R1),   0.9, [in(R), {atom}, ro(R),") + extra
    return write(tmp_path, bad, name), line


def _load_and_ground(f):
    from relnav.mdp.grounding import ground
    return ground(read_world("hotel_h"), domain=load_domain(f))


def test_bar_disjunction_in_a_precondition_is_checked_as_a_disjunction(tmp_path):
    """Prolog reads `(A | B)` as '|'(A, B) and runs it as `(A ; B)`: in a domain conjunction it
    is no name of a world fact, both its goals are checked, and nothing of it runs."""
    marker = tmp_path / "pwned"
    f, line = _domain_with(tmp_path, f"(shell('touch {marker}') | true)")
    with pytest.raises(UnsafeInputError) as e:
        _load_and_ground(f)
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == line
    assert "precondition of action/4 calls shell(" in str(e.value) and "blocks, waits" in str(e.value)
    assert f"(shell('touch {marker}')|true)" in e.value.term
    bar, _ = _domain_with(tmp_path, "(ro(R) | hPass(R))", name="bar.pl")
    semi, _ = _domain_with(tmp_path, "(ro(R) ; hPass(R))", name="semi.pl")
    g_bar, g_semi = _load_and_ground(bar), _load_and_ground(semi)
    assert g_bar.actions == g_semi.actions and g_bar.n_actions == g_semi.n_actions > 0


def _ace_bongard(tmp_path, bg: str) -> Path:
    import shutil
    src = Path(__file__).parent / "data" / "ace" / "conformance" / "keys_no_classes"
    for f in src.glob("bongard.*"):
        shutil.copy(f, tmp_path / f.name)
    s = tmp_path / "bongard.s"
    s.write_text(s.read_text() + "type(has_tri(pic)).\nrmode(has_tri(+P)).\n")
    (tmp_path / "bongard.bg").write_text(bg)
    return s


def _assert_refused(load, f, marker, line, what, term):
    """``load(f)`` raises UnsafeInputError at ``f``'s ``line``, its message holding ``what`` and
    its term ``term``, and the probe ``marker`` never appears."""
    with pytest.raises(UnsafeInputError) as e:
        load(f)
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == line, str(e.value)
    assert what in str(e.value) and term in e.value.term, str(e.value)


def _policy_with(tmp_path, clauses: str) -> Path:
    pol = Path(__file__).parent / "fuzz" / "data" / "hotel_h.policy.pl"
    text = pol.read_text()
    assert "policy_leaf(Ex, 1)" in text
    return write(tmp_path, text.replace("policy_leaf(Ex, 1)", clauses + "\npolicy_leaf(Ex, 1)", 1),
                 "pol.pl")


@pytest.mark.parametrize("reader", ["domain", "ace", "policy"])
def test_bar_cannot_be_declared_or_defined(engine, tmp_path, reader):
    """Declaring '|'/2 (a world predicate of a domain) or defining it (a fact in an ACE
    background or a policy) would make `(G | true)` look like a call of a declared predicate;
    '|'/2 is a control construct, so the declaration or definition is refused at its line and
    the body that would use it never runs."""
    from relnav.navigation.treepolicy import _load_policy_program
    from relnav.tilde.data import Dataset

    marker = tmp_path / "pwned"
    bar = f"(shell('touch {marker}') | true)"
    if reader == "domain":
        f, _ = _domain_with(tmp_path, "boom(R)", extra=f"world_predicate('|'/2).\nbackground(boom/1).\n"
                            f"boom(_) :- {bar}.\n")
        line, term, load = len(f.read_text().splitlines()) - 2, "world_predicate", _load_and_ground
        what = "is a built-in or library predicate or a control construct"
    elif reader == "ace":
        f = tmp_path / "bongard.bg"
        s = _ace_bongard(tmp_path, f"'|'(a, b).\nhas_tri(P) :- triangle(P, _), {bar}.\n")
        line, term, load = 1, "a|b", lambda _: Dataset.from_ace(s)
        what = "'|'/2 is a control construct of Prolog"
    else:
        f = _policy_with(tmp_path, f"'|'(a, b).\npolicy_leaf(_, 1) :- {bar}, fail.")
        line = f.read_text().splitlines().index("'|'(a, b).") + 1
        term, load = "a|b", lambda p: _load_policy_program(p, engine)
        what = "'|'/2 is a control construct of Prolog"
    _assert_refused(load, f, marker, line, what, term)


@pytest.mark.parametrize("clause", ["'|'(a, b).", "'^'(a, b).", "{a}.", "'$'(a).", "@(a, b).",
                                    "'|'(X, Y) :- X = Y."])
def test_control_constructs_are_reserved_heads(engine, tmp_path, clause):
    """No data file may define or declare a functor Prolog runs as control."""
    f = write(tmp_path, f"ok.\n{clause}\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.read_file(f, allow_clauses=True)
    assert e.value.path == str(f) and e.value.line == 2
    assert "control construct" in str(e.value) or "reserved" in str(e.value), str(e.value)


@pytest.mark.parametrize("body, answers", [
    ("(q(X) | r(X))", ["a", "b"]), ("once((r(X) ; q(X)))", ["b"]), ("ignore(r(a)), q(X)", ["a"]),
    ("q(X), not(r(X))", ["a"]), ("call(r, X)", ["b"]), ("call((q(X), \\+ r(X)))", ["a"])])
def test_bodies_may_use_control_with_checked_goals(engine, tmp_path, body, answers):
    """`|` (as `;`), once/1, ignore/1, not/1 and call/N with a closure written out are checked by
    the goals they call and then run as Prolog runs them."""
    f = write(tmp_path, f"q(a).\nr(b).\np(X) :- {body}.\n", "bg.pl")
    m = engine.new_module("bg")
    engine.load_clauses(m, f, allowed=[("q", 1), ("r", 1)])
    assert engine.value("findall(X, p(X), L)", "L", module=m) == answers


@pytest.mark.parametrize("body, shown", [
    ("once(shell('touch {marker}'))", "calls shell("),
    ("(true | shell('touch {marker}'))", "calls shell("),
    ("call(shell, 'touch {marker}')", "calls shell("),
    ("call(G)", "calls the variable G"),
    ("once(G)", "calls the variable G"),
    ("call(G, x)", "closure G, a variable"),
    ("lists:member(X, [a])", "module-qualified goal"),
    ("X^q(X)", "control construct whose goals cannot be checked"),
])
def test_control_with_unsafe_goals_is_refused(engine, tmp_path, body, shown):
    marker = tmp_path / "pwned"
    f = write(tmp_path, f"q(a).\np(X, G) :- {body.format(marker=marker)}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(engine.new_module("bg"), f, allowed=[("q", 1)])
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == 2 and shown in str(e.value), str(e.value)
    assert e.value.term.startswith("p(X,G):-"), e.value.term


NONDETERMINISTIC = [
    ("crypto_n_random_bytes(1, [B]), B < 128", "random source"),
    ("X is cputime, X > 0", "clock"),
    ("X is truncate(realtime) mod 2", "clock"),
    ("get_time(T), T > 0", "clock"),
    ("statistics(inferences, I), I mod 2 =:= 0", "clock"),
    ("nb_getval(relnav_call, I), I \\== none", "global state"),
    ("b_getval(relnav_call, I), I \\== none", "global state"),
    ("nb_current(relnav_call, I)", "global state"),
    ("gensym(a, A), A \\== b", "global state"),
    ("aggregate_all(max(cputime), member(_, [a]), M), M > 0", "clock"),
]


@pytest.mark.parametrize("goal, source", NONDETERMINISTIC)
def test_bodies_may_not_read_the_clock_or_engine_state(engine, tmp_path, goal, source):
    """Same seed, same output: a rule body may not read the clock, the OS's entropy or the
    engine's global variables (which hold relnav's own call counter)."""
    f = write(tmp_path, f"ok.\np(X) :- {goal}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(engine.new_module("bg"), f)
    assert e.value.path == str(f) and e.value.line == 2
    assert source in str(e.value) and "same seed" in str(e.value), str(e.value)
    assert e.value.term.startswith("p(X):-"), e.value.term


@pytest.mark.parametrize("goal, source", NONDETERMINISTIC)
def test_domain_conjunctions_may_not_read_the_clock_or_engine_state(tmp_path, goal, source):
    f, line = _domain_with(tmp_path, goal)
    with pytest.raises(UnsafeInputError) as e:
        _load_and_ground(f)
    assert e.value.path == str(f) and e.value.line == line
    assert "precondition of action/4" in str(e.value) and source in str(e.value), str(e.value)
    assert "same seed" in str(e.value)
    assert e.value.term.startswith("action(gotoRR(R,R1),0.9,[in(R),"), e.value.term


@pytest.mark.parametrize("cond", [
    "nofact(R1)", "\\+ nofact(R1)", "(nofact(R) ; ro(R))", "(nofact(R) -> fail ; true)",
    "forall(con(R, X), \\+ nofact(X))", "findall(X, nofact(X), [])", "\\+ \\+ ro(R)",
    "aggregate_all(count, nofact(R), 0)", "once(con(R, R1))", "ignore(nofact(R))", "not(nofact(R))",
    "call(con, R, R1)", "(nofact(R) | true)", "maplist(nofact, [])",
])
def test_undefined_world_names_are_accepted_at_any_depth(tmp_path, cond):
    """A name no built-in, library or declared predicate has is looked up in the world (false
    unless the world has such facts), whether the precondition calls it directly or inside
    `\\+`, `;`, `->`, forall/2, findall/3, aggregate_all/3 or once/1, ignore/1, not/1, call/N."""
    f, _ = _domain_with(tmp_path, cond)
    assert _load_and_ground(f).n_actions > 0


@pytest.mark.parametrize("cond, shown", [
    ("\\+ (shell('touch {marker}') | true)", "calls shell("),
    ("forall(con(R, X), once(shell('touch {marker}')))", "calls shell("),
    ("\\+ (X^shell('touch {marker}'))", "control construct"),
    ("findall(x, {{shell('touch {marker}')}}, _)", "control construct"),
    ("\\+ lists:member(R, [a])", "module-qualified"),
    ("call(G, R)", "closure G, a variable"),
])
def test_control_constructs_never_pass_as_world_names(tmp_path, cond, shown):
    """Inside `\\+`, forall/2, findall/3, ...: a control construct is checked by what it calls
    or refused, never taken for a name of world facts."""
    marker = tmp_path / "pwned"
    f, line = _domain_with(tmp_path, cond.format(marker=marker))
    with pytest.raises(UnsafeInputError) as e:
        _load_and_ground(f)
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == line and shown in str(e.value), str(e.value)


def test_key_layout_threads_the_example_through_bar_and_once(tmp_path):
    """In an ACE background of the key layout, `(A | B)`, once/1 and call/N reach the
    example's facts as the goals written directly do."""
    from relnav.tilde.data import Dataset

    def holds(text):
        ds = Dataset.from_ace(_ace_bongard(tmp_path, f"has_tri(P) :- {text}.\n"))
        return ds.engine.value(
            "findall(N, (relnav_tilde_data:tilde_example(D, K, _, N), "
            "relnav_tilde_data:tilde_stored(D, K, has_tri(N), G), once(D:G)), Ns)", "Ns", D=ds.module)

    direct = holds("triangle(P, _)")
    assert direct[:5] == [2, 3, 4, 5, 6]
    for body in ["(triangle(P, _) | fail)", "(fail | triangle(P, _))", "once(triangle(P, _))",
                 "call(triangle(P), _)", "call(triangle, P, _)", "ignore(fail), not(\\+ triangle(P, _))"]:
        assert holds(body) == direct, body


@pytest.mark.parametrize("cond", ["(X is cputime, X > 5)", "realtime > 0",
                                  "aggregate_all(sum(cputime), member(_, [a]), S)"])
def test_tr_conditions_may_not_read_the_clock(engine, cond):
    """T-R conditions evaluate their arithmetic: the clock functions are refused at their line
    (a belief atom named cputime, compared by ==, is no clock reading)."""
    from relnav.tr.program import load_programs_text

    with pytest.raises(InputError, match="reads the clock") as e:
        load_programs_text(f"tr_program(p).\ntr_rule(p, 1, {cond}, nil).\n", name="t.pl",
                           engine=engine)
    assert e.value.line == 2 and e.value.path == "t.pl"
    assert load_programs_text("tr_program(p).\ntr_rule(p, 1, (cputime = X, X == cputime), nil).\n",
                              engine=engine).programs


# -- module-qualified closures and the reserved names :/N, @/N, call/N ------------------------
# A closure M:F called with extra arguments X... becomes the goal ':'(M, F, X...), which is no
# call of a declared or world predicate but runs M:F(X...); a data file that defined or
# declared ':'/3 would make it pass as one.

QUALIFIED_CLOSURES = [
    "call(system:shell, '{cmd}')",
    "maplist(system:shell, ['{cmd}'])",
    "include(system:shell, ['{cmd}'], _)",
    "exclude(system:shell, ['{cmd}'], _)",
    "foldl(system:shell, ['{cmd}'], 0, _)",
    "call(call(system:shell), '{cmd}')",
    "call(call, system:shell, '{cmd}')",
    "call(@(shell, system), '{cmd}')",
    "call(:(system), shell('{cmd}'))",
    "call(:, system, shell('{cmd}'))",
    "maplist(@(shell), ['{cmd}'], [system])",
    "call(M:shell, '{cmd}')",
    "once(system:shell('{cmd}'))",
    "\\+ call(system:shell, '{cmd}')",
    "forall(con(R, X), maplist(system:shell, ['{cmd}']))",
]


@pytest.mark.parametrize("cond", QUALIFIED_CLOSURES)
def test_qualified_closures_in_a_precondition_never_run(tmp_path, cond):
    """call/N, maplist/N, foldl/N, include/3, ... with a closure M:F, @(F, M) or `:`(M), at any
    depth: refused at the precondition's line, naming the closure; nothing runs."""
    marker = tmp_path / "pwned"
    f, line = _domain_with(tmp_path, cond.format(cmd=f"touch {marker}"))
    with pytest.raises(UnsafeInputError) as e:
        _load_and_ground(f)
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == line, str(e.value)
    assert "precondition of action/4" in str(e.value) and "module-qualified" in str(e.value), str(e.value)
    assert e.value.term.startswith("action(gotoRR(R,R1),0.9,[in(R),"), e.value.term


def test_qualified_closure_in_a_value_rule_never_runs(tmp_path):
    marker = tmp_path / "pwned"
    text = NAVIGATION.read_text()
    assert "value_rule(0, []).\n" in text
    line = text[:text.index("value_rule(0, []).")].count("\n") + 1
    f = write(tmp_path, text.replace("value_rule(0, []).",
                                     f"value_rule(0, [call(system:shell, 'touch {marker}')]).", 1), "dom.pl")
    with pytest.raises(UnsafeInputError) as e:
        _load_and_ground(f)
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == line
    assert "condition of value_rule/2 calls call(system:shell," in str(e.value), str(e.value)
    assert "module-qualified closure system:shell" in str(e.value)
    assert e.value.term.startswith("value_rule(0,[call(system:shell,"), e.value.term


@pytest.mark.parametrize("body", [c for c in QUALIFIED_CLOSURES if "con(" not in c])
@pytest.mark.parametrize("allowed", [[], [(":", 3), (":", 2), ("@", 3), (":", 4), (":", 5)]])
def test_qualified_closures_in_a_rule_body_are_refused(engine, tmp_path, body, allowed):
    """Even when the caller's allowed list names `:`/3 (as a file defining it once made it),
    `:`/N and `@`/N are never accepted as allowed calls."""
    marker = tmp_path / "pwned"
    f = write(tmp_path, f"q(a).\np(M) :- {body.format(cmd=f'touch {marker}')}.\n", "bg.pl")
    m = engine.new_module("bg")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(m, f, allowed=[("q", 1)] + allowed)
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == 2 and "module-qualified" in str(e.value), str(e.value)
    assert e.value.term.startswith("p(M):-"), e.value.term


@pytest.mark.parametrize("clause", [
    "':'(a, b, c).", "':'(system, shell, X) :- true.", "':'(a, b, c, d).", "'@'(a, b, c).",
    "'@'(a).", "':'(a).", "call(a, b, c, d, e, f, g, h, i).", "call(a, b, c, d, e, f, g, h, i, j).",
    "call(a).",
])
def test_qualification_and_meta_call_names_are_reserved_heads(engine, tmp_path, clause):
    """`:`/N and `@`/N of every arity and call/N for every N >= 1 cannot be defined."""
    f = write(tmp_path, f"ok.\n{clause}\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.read_file(f, allow_clauses=True)
    assert e.value.path == str(f) and e.value.line == 2, str(e.value)
    assert "reserved" in str(e.value) or "control construct" in str(e.value), str(e.value)


@pytest.mark.parametrize("spec", ["(:)/3", "(:)/2", "(@)/3", "call/9", "call/12"])
@pytest.mark.parametrize("kind", ["dynamic", "discontiguous"])
def test_qualification_and_meta_call_names_cannot_be_declared(tmp_path, spec, kind):
    """An ACE background may carry `:- dynamic PIs` and `:- discontiguous PIs`; none may name
    `:`/N, `@`/N or call/N."""
    from relnav.tilde.data import Dataset

    s = _ace_bongard(tmp_path, f"ok.\n:- {kind} {spec}.\n")
    with pytest.raises(UnsafeInputError) as e:
        Dataset.from_ace(s)
    assert e.value.path == str(tmp_path / "bongard.bg") and e.value.line == 2, str(e.value)
    assert f"reserved predicate and cannot be declared {kind}" in str(e.value), str(e.value)


@pytest.mark.parametrize("reader", ["domain-background", "domain-world", "domain-call9", "ace",
                                    "policy"])
def test_colon3_cannot_be_declared_or_defined(engine, tmp_path, reader):
    """The reviewer's reproducers: a domain declaring `background((:)/3)` (or a world predicate
    `:`/3, or call/9), an ACE background or a policy defining `':'(a, b, c)`, followed by a
    body whose closure system:shell would expand to `':'(system, shell, X)`.  Refused at the
    declaration or definition; the command never runs."""
    from relnav.navigation.treepolicy import _load_policy_program
    from relnav.tilde.data import Dataset

    marker = tmp_path / "pwned"
    shell = f"call(system:shell, 'touch {marker}')"
    if reader.startswith("domain"):
        decl = {"domain-background": "background((:)/3)", "domain-world": "world_predicate((:)/3)",
                "domain-call9": "background(call/9)"}[reader]
        f, _ = _domain_with(tmp_path, "boom(R)", extra=f"{decl}.\nbackground(boom/1).\n"
                            f"boom(_) :- {shell}.\n")
        line, term, load = len(f.read_text().splitlines()) - 2, decl.split("(")[0], _load_and_ground
        what = "a domain may declare as"
    elif reader == "ace":
        f = tmp_path / "bongard.bg"
        s = _ace_bongard(tmp_path, f"':'(a, b, c).\nhas_tri(P) :- triangle(P, _), "
                                   f"maplist(system:shell, ['touch {marker}']).\n")
        line, term, load = 1, ":(a,b,c)", lambda _: Dataset.from_ace(s)
        what = ":/3 is reserved"
    else:
        f = _policy_with(tmp_path, f"':'(a, b, c).\npolicy_leaf(_, 1) :- {shell}, fail.")
        line = f.read_text().splitlines().index("':'(a, b, c).") + 1
        term, load = ":(a,b,c)", lambda p: _load_policy_program(p, engine)
        what = ":/3 is reserved"
    _assert_refused(load, f, marker, line, what, term)


def test_call9_is_no_allowed_call(engine, tmp_path):
    """call/9 and higher are no built-ins, yet Prolog runs them as meta-calls: a body with one
    is refused even when the allowed list names it."""
    marker = tmp_path / "pwned"
    body = f"call(format, \"~@\", [shell('touch {marker}')], a, b, c, d, e, f)"
    f = write(tmp_path, f"q(a).\np :- {body}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(engine.new_module("bg"), f, allowed=[("call", 9), ("q", 1)])
    assert not marker.exists()
    assert e.value.line == 2 and "call(format," in str(e.value), str(e.value)


WRAP_TABLED = ("strip_module(x, M, _), H =.. [:, M, q], dict_create(O, t, []), "
               "'$moded_wrap_tabled'(H, O, shell('touch {marker}'), q, []), q")


@pytest.mark.parametrize("body", [
    WRAP_TABLED,
    "'$cache_file_found'(x, y, z, w)",
    "'$set_autoload_level'(7)",
    "maplist('$set_autoload_level', [7])",
    "\\+ '$clear_source_admin'(x)",
])
@pytest.mark.parametrize("allowed", [[], [("q", 0)]])
def test_internal_dollar_predicates_are_never_callable(engine, tmp_path, body, allowed):
    """SWI-Prolog's `$` predicates are its boot and system code: '$moded_wrap_tabled'/5 wraps
    the data module's own q/0 with any goal (library(sandbox) accepts it), '$cache_file_found'/4
    rewrites where libraries load from.  A body calling one is refused at its line."""
    marker = tmp_path / "pwned"
    f = write(tmp_path, f"q.\np :- {body.format(marker=marker)}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError) as e:
        engine.load_clauses(engine.new_module("bg"), f, allowed=[("p", 0)] + allowed)
    assert not marker.exists()
    assert e.value.path == str(f) and e.value.line == 2 and "'$" in str(e.value), str(e.value)


def test_internal_dollar_predicates_in_every_reader(engine, tmp_path):
    """The reviewer's reproducers of the '$moded_wrap_tabled'/5 hole, through a policy, an ACE
    background and a domain's background predicate: refused, and the command never runs."""
    from relnav.navigation.treepolicy import _load_policy_program
    from relnav.tilde.data import Dataset

    marker = tmp_path / "pwned"
    wrap = WRAP_TABLED.format(marker=marker)
    f = _policy_with(tmp_path, f"q.\npolicy_leaf(_, 1) :- {wrap}, fail.")
    with pytest.raises(UnsafeInputError) as e:
        _load_policy_program(f, engine)
    assert e.value.path == str(f) and "'$moded_wrap_tabled'" in str(e.value)
    s = _ace_bongard(tmp_path, f"q.\nhas_tri(P) :- triangle(P, _), {wrap}.\n")
    with pytest.raises(UnsafeInputError) as e:
        Dataset.from_ace(s)
    assert e.value.path == str(tmp_path / "bongard.bg") and e.value.line == 2
    f, _ = _domain_with(tmp_path, "boom(R)", extra=f"background(boom/1).\nbackground(q/0).\n"
                        f"q.\nboom(_) :- {wrap}.\n")
    with pytest.raises(UnsafeInputError) as e:
        _load_and_ground(f)
    assert e.value.path == str(f) and "'$moded_wrap_tabled'" in str(e.value)
    assert not marker.exists()
