"""Bad world files get an InputError naming the file (and the line where the fault has one);
nothing a world file holds can crash the process, hang it or run code (issue 12)."""
from __future__ import annotations

import string
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from relnav.errors import InputError, UnsafeInputError
from relnav.loading import load_world, read_world, world_path
from relnav.world import LABELS, World


def write(tmp_path: Path, text: str, name: str = "w.pl") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


GOOD = "ro(a).\nmain(b).\ncon(a, b).\n"


def rejected(tmp_path, text, match, line=None):
    f = write(tmp_path, text)
    with pytest.raises(InputError, match=match) as ei:
        read_world(f)
    assert ei.value.path == str(f)
    if line is not None:
        assert ei.value.line == line, str(ei.value)
    return ei.value


# -- item 4: tracebacks -----------------------------------------------------------------
def test_a_variable_is_not_a_clause(tmp_path):
    rejected(tmp_path, GOOD + "X.\n", "a variable is not a clause", line=4)


def test_dollar_var_term_is_reserved(tmp_path):
    rejected(tmp_path, GOOD + "'$VAR'('X').\n", r"'\$VAR'/1 is reserved", line=4)


def test_dollar_var_inside_a_fact_is_not_a_variable(tmp_path):
    rejected(tmp_path, GOOD + "ro('$VAR'('X')).\n", r"'\$VAR'/1 is reserved", line=4)


@pytest.mark.parametrize("fact", ["floor(a, x).", "floor(a, 1.0Inf).", "floor(a, 1.0).",
                                  "floor(a, 10000000).", "floor(a, \"1\").", "floor(a, F)."])
def test_floor_must_be_a_small_integer(tmp_path, fact):
    e = rejected(tmp_path, GOOD + fact + "\n", "is not a floor", line=4)
    assert e.term and e.term.startswith("floor(")


@pytest.mark.parametrize("value", ["x", "0", "0.0", "-0.5", "1.5", "1.0Inf", "nan", "1.5NaN"])
def test_success_probability_must_be_in_the_unit_interval(tmp_path, value):
    rejected(tmp_path, GOOD + f"success_probability({value}).\n", "is not a probability", line=4)


def test_success_probability_one_and_integers_are_accepted(tmp_path):
    assert read_world(write(tmp_path, GOOD + "success_probability(1).\n")).success_probability == 1.0
    assert read_world(write(tmp_path, GOOD + "success_probability(0.25).\n")).success_probability == 0.25


@pytest.mark.parametrize("fact", ["pos(a, 1.0Inf, 0).", "pos(a, x, 0).", "rect(a, 0, 0, 1, nan).",
                                  "pos(a, 1.5NaN, 0)."])
def test_coordinates_must_be_finite_numbers(tmp_path, fact):
    rejected(tmp_path, GOOD + fact + "\n", "is not a finite number", line=4)


def test_integer_over_the_digit_bound(tmp_path):
    big = "9" * 5000
    rejected(tmp_path, GOOD + f"floor(a, {big}).\n", "more than 1,000 digits", line=4)
    rejected(tmp_path, GOOD + f"pos(a, -{big}, 0).\n", "more than 1,000 digits", line=4)


def test_large_integers_in_coordinates_are_converted_or_rejected(tmp_path):
    w = read_world(write(tmp_path, GOOD + "pos(a, 123456789012345678901234567890, 2).\n"))
    assert w.coords["a"] == (1.2345678901234568e29, 2.0)
    rejected(tmp_path, GOOD + "pos(a, 1" + "0" * 400 + ", 2).\n", "is not a finite number", line=4)


# -- item 5: unclear messages -------------------------------------------------------------
@pytest.mark.parametrize("text", ["", "% only a comment\n", "world(empty).\n", "\n\n"])
def test_a_world_without_places(tmp_path, text):
    e = rejected(tmp_path, text, "declares no place")
    assert e.line is None


def test_an_empty_world_object_loads_into_prolog(engine):
    module = load_world(World("nothing", {}, ()), engine=engine)
    assert engine.count("place(_)", module=module) == 0


def test_dicts_are_rejected(tmp_path):
    rejected(tmp_path, GOOD + "ro(_{a:1}).\n", "dicts are not allowed", line=4)


def test_missing_world_file_is_named_as_a_missing_file(tmp_path):
    missing = tmp_path / "nosuch.pl"
    with pytest.raises(InputError, match="file does not exist") as ei:
        world_path(missing)
    assert ei.value.path == str(missing)
    with pytest.raises(InputError, match="file does not exist"):
        read_world("nosuch.pl")
    with pytest.raises(InputError, match="no such world: nosuch .*built-in worlds"):
        read_world("nosuch")
    with pytest.raises(InputError, match="is a directory"):
        read_world(tmp_path)


def test_learn_on_a_missing_file_says_the_file_is_missing(tmp_path, capsys):
    from relnav.cli import main

    assert main(["learn", str(tmp_path / "nosuch.pl"), "--out", str(tmp_path / "p.pl")]) == 2
    err = capsys.readouterr().err
    assert "nosuch.pl: file does not exist" in err and "no such world" not in err


# -- item 6: silently accepted ------------------------------------------------------------
def test_goal_label_must_be_a_label(tmp_path):
    rejected(tmp_path, GOOD + "goal_label(foo).\n", "is not a label", line=4)
    assert read_world(write(tmp_path, GOOD + "eExit(c).\ncon(b, c).\ngoal_label(eExit).\n")).goals() == ["c"]


@pytest.mark.parametrize("fact", ["world(x).", "start(a).", "goal_label(main).", "success_probability(0.5)."])
def test_facts_stated_once(tmp_path, fact):
    rejected(tmp_path, GOOD + fact + "\n" + fact + "\n", r"second \w+/1 fact \(the first is on line 4\)", line=5)


def test_number_and_atom_place_names_are_not_merged(tmp_path):
    rejected(tmp_path, "ro(7).\nro('7').\nmain(b).\n", "is not a place name.*write '7'", line=1)
    w = read_world(write(tmp_path, "ro('7').\nmain(b).\ncon('7', b).\n"))
    assert w.labels == {"7": "ro", "b": "main"}


def test_repeated_facts_mean_nothing_more(tmp_path):
    w = read_world(write(tmp_path, GOOD + "ro(a).\ncon(b, a).\ncon(a, b).\nfloor(a, 1).\nfloor(a, 1).\n"))
    assert w.edges == (("a", "b"),) and w.floors == {"a": (1,)}


def test_two_labels_for_one_place(tmp_path):
    rejected(tmp_path, GOOD + "hPass(a).\n", r"place a has two labels: (ro \(line 1\) and hPass|hPass \(line 4\) and ro)")


@pytest.mark.parametrize("text, line, match", [
    (GOOD + "con(a, zz).\n", 4, "con/2 names undeclared place zz"),
    (GOOD + "floor(zz, 1).\n", 4, "floor/2 names undeclared place zz"),
    (GOOD + "start(zz).\n", 4, "start/1 names undeclared place zz"),
    (GOOD + "rect(zz, 0, 0, 1, 1).\n", 4, "rect/5 names undeclared place zz"),
    (GOOD + "con(a, a).\n", 4, "connects a place to itself"),
    (GOOD + "pos(a, 0, 0).\npos(a, 1, 1).\n", 5, r"second pos/3 fact for place a \(the first is on line 4\)"),
    (GOOD + "rect(a, 0, 0, 1, 1).\nrect(a, 0, 0, 2, 2).\n", 5, "second rect/5 fact"),
    (GOOD + "kitchen(c).\n", 4, "kitchen/1 is not part of the world vocabulary"),
    (GOOD + "con(a, b, c).\n", 4, "con/3 is not part of the world vocabulary"),
    (GOOD + "world(\"name\").\n", 4, "is not a name"),
    (GOOD + "ro(f(x)).\n", 4, "is not a place name"),
    (GOOD + "ro(\"s\").\n", 4, "is not a place name"),
    (GOOD + "ro([a]).\n", 4, "is not a place name"),
])
def test_fact_checks_name_the_line(tmp_path, text, line, match):
    e = rejected(tmp_path, text, match, line=line)
    assert e.term


def test_vocabulary_message_lists_the_one_vocabulary(tmp_path):
    from relnav.world import WORLD_FACTS
    e = rejected(tmp_path, GOOD + "kitchen(c).\n", "kitchen/1")
    for name, kinds in WORLD_FACTS.items():
        assert name in str(e)


# -- item 1 and 2: bounds and blocking built-ins -----------------------------------------------
@pytest.mark.parametrize("open_, close", [("f(", ")"), ("[", "]"), ("{", "}"), ("g([", "])")])
def test_deep_terms_are_rejected_without_crashing(tmp_path, open_, close):
    n = 15_000
    text = GOOD + "ro(" + open_ * n + "x" + close * n + ").\n"
    rejected(tmp_path, text, "nested deeper than 1,000 levels", line=4)


def test_very_deep_terms_are_rejected(tmp_path):
    n = 100_000
    rejected(tmp_path, GOOD + "ro(" + "f(" * n + "x" + ")" * n + ").\n", "brackets|nested deeper", line=4)


def test_deep_operator_terms_are_rejected(tmp_path):
    rejected(tmp_path, GOOD + "ro(" + "- " * 20_000 + "a).\n", "nested deeper", line=4)


def test_redundant_brackets_are_not_depth(tmp_path):
    w = read_world(write(tmp_path, GOOD + "hPass(" + "(" * 20_000 + "c" + ")" * 20_000 + ").\ncon(b, c).\n"))
    assert w.labels["c"] == "hPass" and ("b", "c") in w.edges


@pytest.mark.parametrize("n", [300, 998])
def test_terms_within_the_bound_are_read(engine, tmp_path, n):
    """Up to the bound (max_depth 1,000: p/1 around n f/1 is n + 1 levels) a term reads back
    whole through the bridge; one level more is an error naming the line."""
    f = write(tmp_path, "p(" + "f(" * n + "x" + ")" * n + ").\n", "d.pl")
    (rt,) = engine.read_file(f)
    t, depth = rt.term, 0
    while not isinstance(t, str):
        t = t.args[0]
        depth += 1
    assert depth == n + 1
    f = write(tmp_path, "ok.\np(" + "f(" * 1000 + "x" + ")" * 1000 + ").\n", "d.pl")
    with pytest.raises(InputError, match="deeper than 1,000") as ei:
        engine.read_file(f)
    assert ei.value.line == 2


def test_bounds_are_options_of_the_reader(engine, tmp_path):
    f = write(tmp_path, "p(f(f(f(x)))).\n", "d.pl")
    assert engine.holds("relnav_read:read_data_file(F, [max_depth(4)], _)", F=str(f))
    with pytest.raises(InputError, match="deeper than 3"):
        engine.once("relnav_read:read_data_file(F, [max_depth(3)], _)", F=str(f))
    assert {r["N"]: r["D"] for r in engine.query("relnav_read:read_limit(N, D)")} == {
        "max_depth": 1000, "max_size": 1_000_000, "max_integer_digits": 1000}


def test_large_terms_are_rejected(engine, tmp_path):
    f = write(tmp_path, "p([" + ", ".join(["a"] * 600_000) + "]).\n", "big.pl")
    with pytest.raises(InputError, match="too large") as ei:
        engine.read_file(f)
    assert ei.value.line == 1


def test_a_rule_of_20000_conjuncts_is_rejected(engine, tmp_path):
    f = write(tmp_path, "ok.\np :- " + ", ".join(["true"] * 20_000) + ".\n", "conj.pl")
    with pytest.raises(InputError, match="nested deeper") as ei:
        engine.read_file(f, allow_clauses=True)
    assert ei.value.line == 2 and ei.value.path == str(f)


@pytest.mark.parametrize("goal", ["sleep(100000)", "thread_create(true, _, [])", "thread_get_message(_)",
                                  "wait_for_input([user_input], _, 1)", "read(_)", "read_term(user_input, _, [])",
                                  "get_char(_)", "tmp_file(x, _)", "abort", "mutex_lock(m)",
                                  "message_queue_create(_)", "abolish_all_tables"])
def test_blocking_builtins_are_rejected_in_bodies(engine, tmp_path, goal):
    f = write(tmp_path, f"ok.\np(X) :- X = 1, {goal}.\n", "bg.pl")
    with pytest.raises(UnsafeInputError, match="calls") as ei:
        engine.load_clauses(engine.new_module("bg"), f)
    assert ei.value.line == 2 and ei.value.path == str(f)


def test_dcg_rules_are_rejected(engine, tmp_path):
    f = write(tmp_path, "ok.\nx --> [a].\n", "bg.pl")
    with pytest.raises(UnsafeInputError, match="DCG rule rejected") as ei:
        engine.read_file(f, allow_clauses=True)
    assert ei.value.line == 2


# -- the windowed reader reads what one read_term/3 pass reads -------------------------------------
def test_long_files_keep_their_line_numbers(tmp_path):
    lines = [f"ro(p{i})." for i in range(30_000)] + ["main(g).", "con(p29999, g).", "floor(p7, x)."]
    rejected(tmp_path, "\n".join(lines) + "\n", "is not a floor", line=30_003)


def test_clauses_across_lines_and_windows(tmp_path):
    parts, n = [], 3000
    for i in range(n):
        parts.append(f"ro(\n  p{i}\n).  % place {i}\n/* a (\n block [ comment {{ */\ncon(p{i},\n g).")
    w = read_world(write(tmp_path, "main(g).\n" + "\n".join(parts) + "\n"))
    assert len(w.labels) == n + 1 and len(w.edges) == n


def test_long_clauses_and_quoted_atoms(tmp_path):
    long = "x" * 9000 + "(((" + "\\n"
    text = f"ro('{long}').\nmain(g).\ncon('{long}', g).\nro('a\\tb').\ncon('a\\tb', g).\nro('c\\\\d').\n"
    w = read_world(write(tmp_path, text))
    assert w.labels[long.replace("\\n", "\n")] == "ro"
    assert w.labels["a\tb"] == "ro" and w.labels["c\\d"] == "ro"
    assert ("a\tb", "g") in w.edges


def test_syntax_error_after_many_windows(tmp_path):
    text = "".join(f"ro(p{i}).\n" for i in range(5000)) + "con(p1 p2).\nmain(g).\n"
    e = rejected(tmp_path, text, "syntax error", line=5001)
    assert isinstance(e, InputError)


def test_code_never_runs(tmp_path):
    """Directives and rules are rejected also where a clause is longer than a reading window
    (and is parsed in a thread of its own)."""
    marker = tmp_path / "pwned"
    pad = "'" + "x" * 3000 + "'"
    for trick in [f":- shell('touch {marker}')", f"?- shell('touch {marker}')",
                  f":- initialization(shell('touch {marker}'))",
                  f"term_expansion(_, _) :- shell('touch {marker}')",
                  f"ro(a) :- shell('touch {marker}')"]:
        for text in (GOOD + trick + ".\n", f"ro({pad}).\n" + trick + f", atom({pad}).\n" + GOOD):
            with pytest.raises(UnsafeInputError) as ei:
                read_world(write(tmp_path, text))
            assert ei.value.line in (2, 4)
    assert not marker.exists()


def test_neighbours_from_the_index_match_a_scan():
    from relnav.buildings.generator import generate_building

    w = generate_building(300, seed=4)
    for p in w.places:
        assert w.neighbours(p) == sorted([b for a, b in w.edges if a == p] + [a for a, b in w.edges if b == p])
    assert w.neighbours("no such place") == []


# -- hypothesis: any world text gives a World or an InputError naming the file ---------------------
_NAMES = st.sampled_from(["a", "b", "r1", "'7'", "'a b'", "'x\\ty'", "'it''s'", "'\\\\'", "'$VAR'('X')",
                          "7", "-1", "1.5", "X", "_", "\"s\"", "f(a)", "[a]", "_{a:1}", "'é'", "''"])
_NUMS = st.sampled_from(["0", "1", "-3", "2.5", "1.0Inf", "nan", "1.5NaN", "x", "9" * 1200, "1.0e308",
                         "0.5", "1", "10000000", "0'a", "0x1F", "1r3"])
_JUNK = st.sampled_from([":- halt.", "?- true.", "X.", "'$VAR'('X').", "foo :- bar.", "x --> [a].",
                         "ro(a", "ro(a)).", "ro(a) ro(b).", "% comment", "/* block */", "/* open",
                         "'unterminated", "ro(" + "f(" * 3000 + "x" + ")" * 3000 + ").",
                         "ro(" + "(" * 3000 + "a" + ")" * 3000 + ").", "user:ro(a).", "\"str\".",
                         "con(a, b) :- sleep(1).", "0'", "[].", "{}.", "1.", "ro(a)"])


@st.composite
def world_text(draw):
    facts = []
    for _ in range(draw(st.integers(0, 12))):
        kind = draw(st.integers(0, 9))
        if kind <= 2:
            facts.append(f"{draw(st.sampled_from(LABELS + ('kitchen',)))}({draw(_NAMES)}).")
        elif kind == 3:
            facts.append(f"con({draw(_NAMES)}, {draw(_NAMES)}).")
        elif kind == 4:
            facts.append(f"floor({draw(_NAMES)}, {draw(_NUMS)}).")
        elif kind == 5:
            facts.append(f"pos({draw(_NAMES)}, {draw(_NUMS)}, {draw(_NUMS)}).")
        elif kind == 6:
            facts.append(draw(st.sampled_from(["start", "goal_label", "world", "success_probability"]))
                         + f"({draw(st.one_of(_NAMES, _NUMS, st.sampled_from(LABELS)))}).")
        elif kind == 7:
            facts.append(draw(_JUNK))
        else:
            facts.append(draw(st.text(string.printable, max_size=20)))
    sep = draw(st.sampled_from(["\n", " ", "\n\n", "\t"]))
    return sep.join(facts) + draw(st.sampled_from(["", "\n"]))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=world_text())
def test_any_world_text_gives_a_world_or_an_input_error(tmp_path, text):
    f = write(tmp_path, text, "fuzz.pl")
    try:
        w = read_world(f)
    except InputError as exc:
        assert exc.path == str(f), exc
        if exc.line is not None:
            assert 1 <= exc.line <= text.count("\n") + 1, exc
    else:
        assert w.labels and w.source == str(f)
        assert set(w.labels.values()) <= set(LABELS)
        assert all(a in w.labels and b in w.labels and a < b for a, b in w.edges)


@pytest.mark.parametrize("odd", ["a\tb", "a\nb", "back\\slash", "nul\0x", "it's", "", "é ü", "l", "d"])
def test_load_world_keeps_every_place_name(engine, odd):
    w = World("odd", {odd: "ro", "g": "main"}, ((odd, "g"),), floors={odd: (0, 2)})
    module = load_world(w, engine=engine)
    got = engine.value("findall([P, L], label(P, L), Ls)", "Ls", module=module)
    assert sorted(map(tuple, got)) == sorted([(odd, "ro"), ("g", "main")])
    assert engine.holds("con(A, g), floor(A, 2)", module=module, A=odd)


def test_compounds_without_arguments_are_rejected(engine, tmp_path):
    rejected(tmp_path, GOOD + "ro(a()).\n", r"a\(\) is a compound without arguments", line=4)
    f = write(tmp_path, "ok.\ntestnr().\n", "x.kb")
    with pytest.raises(InputError, match="testnr") as ei:
        engine.read_file(f)
    assert ei.value.line == 2


@pytest.mark.parametrize("tail, words, line", [
    ("con(a, b)\n", r"the file ends inside a clause \(is a full stop missing\?\)", 4),
    ("con(a, 'b).\n", r"the file ends inside a quoted text opened by ' \(is a closing ' missing\?\)", 4),
    ('con(a, "b).\n', r'the file ends inside a quoted text opened by " \(is a closing " missing\?\)', 4),
    ("con(a b).\n", r"syntax error: operator expected$", 4),
])
def test_syntax_errors_in_words(tmp_path, tail, words, line):
    """SWI-Prolog's error terms (end_of_file, operator_expected, ...) are said in words."""
    rejected(tmp_path, GOOD + tail, words, line=line)
