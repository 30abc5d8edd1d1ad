"""The bulk grounding of token models (relnav.mdp.tokens) gives exactly ground_mdp/5's MDP.

Every comparison is array for array and text for text: states, actions, ids
and their order, transitions, probabilities, rewards, values, absorbing flags
and places.  Worlds and domains are drawn by hypothesis as well as taken from
the built-in worlds and the generator's families; the drawn domains use
constants, ``\\=`` constraints, three background rules called alike, several abstract actions
with one name, integer arguments, value rules, absorbing conditions and
integrity constraints with and without user code, and initial states that
leave part of the world to the breadth-first rounds.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from relnav.bridge import get_engine
from relnav.errors import ModelError
from relnav.loading import builtin_worlds, load_domain, load_world, read_world, remove_world
from relnav.mdp import tokens
from relnav.mdp.grounding import ground
from relnav.prolog_text import Compound
from relnav.world import World

FIELDS = ("src", "act", "dst", "prob", "reward", "absorbing", "value")


def assert_same(a, b):
    assert a.states == b.states
    assert a.actions == b.actions
    for f in FIELDS:
        x, y = getattr(a, f), getattr(b, f)
        assert x.dtype == y.dtype, f
        assert np.array_equal(x, y), f
    assert a.place == b.place


def bulk(world, domain=None, initial=None):
    """The bulk path alone (None when it does not apply)."""
    e = get_engine()
    domain = domain or load_domain(engine=e)
    wmod = load_world(world, engine=e, domain=domain)
    try:
        return tokens.ground_tokens(e, domain.module, wmod, initial)
    finally:
        remove_world(wmod, e)


@pytest.mark.parametrize("name", builtin_worlds())
def test_builtin_worlds(name):
    w = read_world(name)
    fast = ground(w, method="tokens")
    assert_same(fast, ground(w, method="general"))
    assert_same(ground(w), fast)


@pytest.mark.parametrize("family", ["hotel", "office_ring", "foyer", "atrium", "entrances",
                                    "l_corridor", "t_corridor", "stair_core", "campus"])
def test_families(family):
    from relnav.buildings.families import generate_family

    w = generate_family(family, places=300, seed=3)
    assert_same(ground(w, method="tokens"), ground(w, method="general"))


@pytest.mark.parametrize("n,seed,corridors", [(60, 1, "segments"), (800, 2, "junctions"),
                                              (3000, 3, "corridors")])
def test_generated_buildings(n, seed, corridors):
    from relnav.buildings.generator import generate_building

    w = generate_building(n, seed=seed, corridors=corridors)
    assert_same(ground(w, method="tokens"), ground(w, method="general"))


def test_names_prolog_must_quote_are_written_by_prolog():
    w = World("odd", {"it's": "ro", "a b": "hPass", "Ü": "vPass", "m": "main", "is": "eExit",
                      "Upper": "ro", "_x": "hPass", "é": "ro", "r1": "ro"},
              (("it's", "a b"), ("a b", "Ü"), ("Ü", "m"), ("a b", "is"), ("Upper", "a b"),
               ("_x", "Ü"), ("é", "_x"), ("r1", "_x")),
              floors={"Ü": (0, 1), "_x": (1,)}, success_probability=1.0)
    fast = bulk(w)
    assert fast is not None
    assert "[in('it''s')]" in fast.states or "[in('it\\'s')]" in fast.states
    assert_same(fast, ground(w, method="general"))


def test_an_atom_holding_a_tab_takes_the_general_path():
    w = World("tab", {"x\ty": "ro", "m": "main"}, (("x\ty", "m"),))
    assert bulk(w) is None
    assert_same(ground(w), ground(w, method="general"))
    with pytest.raises(ModelError, match="not a token model"):
        ground(w, method="tokens")


def test_given_initial_states_take_breadth_first_rounds():
    w = read_world("hotel_h")
    init = [[Compound("in", ("r5",))]]
    fast = bulk(w, initial=init)
    assert fast is not None and fast.n_states == 6
    assert_same(fast, ground(w, initial=init, method="general"))


def test_a_deep_search_gives_way_to_the_general_path():
    n = tokens.MAX_ROUNDS + 5
    labels = {f"c{i}": "hPass" for i in range(n)} | {"m": "main"}
    edges = tuple((f"c{i}", f"c{i + 1}") for i in range(n - 1)) + ((f"c{n - 1}", "m"),)
    w = World("corridor", labels, edges)
    init = [[Compound("in", ("c0",))]]
    assert bulk(w, initial=init) is None
    import gc
    assert gc.isenabled()               # restored after the grounder gave up
    assert bulk(w) is not None
    assert_same(ground(w, initial=init), ground(w, initial=init, method="general"))


def test_a_deep_search_with_a_wide_frontier_stays_in_bulk(tmp_path, monkeypatch):
    from relnav.buildings.generator import generate_building

    w = generate_building(800, seed=4)
    exits = [[Compound("in", (p,))] for p, lab in sorted(w.labels.items()) if lab == "eExit"]
    general = ground(w, initial=exits, method="general")
    monkeypatch.setattr(tokens, "MAX_ROUNDS", 2)
    monkeypatch.setattr(tokens, "MIN_STATES_PER_ROUND", 1)
    fast = bulk(w, initial=exits)
    assert fast is not None
    assert_same(fast, general)
    monkeypatch.setattr(tokens, "MIN_STATES_PER_ROUND", 10 ** 6)
    assert bulk(w, initial=exits) is None


@pytest.mark.parametrize("arity", [3, 30])
def test_actions_numbered_over_rounds_packed_or_not(tmp_path, monkeypatch, arity):
    """Ground actions are numbered by first occurrence over all rounds, whether their
    codes pack into one int64 key (few arguments) or not (30 arguments)."""
    monkeypatch.setattr(tokens, "MIN_STATES_PER_ROUND", 0)
    args = ", ".join(["R", "X"] + ["R" if i % 2 else "X" for i in range(arity - 2)])
    text = HEAD + f"""background(near/2).
near(A, B) :- con(A, B), con(B, C), A \\== C.
action(go({args}), 1, [in(R), con(R, X)], [in(X)]).
action(go({args}), 0.5, [in(R), near(R, X)], [in(X)]).
action(back(X, R), 0.9, [in(R), con(X, R)], [in(X)]).
"""
    from relnav.buildings.generator import generate_building

    w = generate_building(120, seed=5)
    start = [[Compound("in", (sorted(w.labels)[0],))]]
    g = same_both_ways(tmp_path, text + "initial([in(P)]) :- place(P).\n", world=w, initial=start)
    assert g.n_states > 10


def test_a_domain_with_several_fluents_is_not_a_token_model(tmp_path):
    from test_grounding_identity import KEY_DOMAIN

    path = tmp_path / "key.pl"
    path.write_text(KEY_DOMAIN, encoding="utf-8")
    domain = load_domain(path, engine=get_engine())
    init = [[Compound("in", ("r5",)), "nokey"]]
    assert bulk(read_world("hotel_h"), domain, init) is None


def test_the_model_is_removed_after_the_bulk_path():
    w = read_world("hotel_h")
    bulk(w)
    e = get_engine()
    assert not e.holds("clause(relnav_rmdp:g_applicable(_, _, _, _), _)")
    assert not e.holds("clause(relnav_rmdp:g_value(_, _), _)")


# -- cases the bulk path once got wrong ------------------------------------------------------

HEAD = """fluent(in/1).
world_predicate(ro/1). world_predicate(hPass/1). world_predicate(vPass/1).
world_predicate(eExit/1). world_predicate(main/1).
world_predicate(con/2). world_predicate(floor/2). world_predicate(place/1).
value_rule(10, [in(R), main(R)]).
value_rule(0, []).
absorbing([in(R), main(R)]).
constraint([in(R), in(R1)]).
"""
ALL_PLACES = "initial([in(P)]) :- place(P).\n"
SMALL = World("w", {"a": "ro", "b": "hPass", "c": "ro", "m": "main"},
              (("a", "b"), ("b", "c"), ("c", "m")), floors={"a": (1,)})


def same_both_ways(tmp_path, text, world=SMALL, initial=None, expect_bulk=True):
    """The bulk path (if it applies, which ``expect_bulk`` asserts) gives the general MDP."""
    path = tmp_path / "d.pl"
    path.write_text(text, encoding="utf-8")
    e = get_engine()
    domain = load_domain(path, engine=e)
    fast = bulk(world, domain, initial)
    general = ground(world, domain=domain, engine=e, initial=initial, method="general")
    assert (fast is not None) == expect_bulk
    if fast is not None:
        assert_same(fast, general)
    assert_same(ground(world, domain=domain, engine=e, initial=initial), general)
    return general


def test_two_background_rules_called_alike_are_not_confused(tmp_path):
    g = same_both_ways(tmp_path, HEAD + ALL_PLACES + """background(near/2). background(far/2).
action(go(R, X), 1, [in(R), near(R, X)], [in(X)]).
action(jump(R, X), 1, [in(R), far(R, X)], [in(X)]).
near(A, B) :- con(A, B).
far(A, B) :- con(A, C), con(C, B), A \\== B.
""")
    assert "jump(a, c)" in g.actions and "jump(a, b)" not in g.actions


@pytest.mark.parametrize("static", ["daytime.", "daytime :- true.", "daytime :- con(_, _)."])
def test_a_zero_arity_background_predicate_holds(tmp_path, static):
    g = same_both_ways(tmp_path, HEAD + ALL_PLACES + f"""background(daytime/0).
{static}
action(go(R, X), 1, [in(R), daytime, con(R, X)], [in(X)]).
""")
    assert g.n_actions == 5


def test_a_zero_arity_fact_in_a_value_rule(tmp_path):
    g = same_both_ways(tmp_path, HEAD + ALL_PLACES + """background(ok/0). ok.
action(go(R, X), 1, [in(R), con(R, X)], [in(X)]).
value_rule(4, [ok]).
""")
    assert 4.0 in g.value


def test_a_facts_only_constraint_with_a_float_and_initial_states_a_subset(tmp_path):
    same_both_ways(tmp_path, HEAD + """initial([in(P)]) :- ro(P).
constraint([in(R), floor(R, 1.5)]).
action(go(R, X), 1, [in(R), con(R, X)], [in(X)]).
""")


@pytest.mark.parametrize("goal", ["!", "(!, true)", "(true ; !)", "(true -> !)", "\\+ !"])
def test_a_cut_in_an_action_body_takes_the_general_path(tmp_path, goal):
    g = same_both_ways(tmp_path, HEAD + ALL_PLACES
                       + f"action(go(R, X), 1, [in(R), con(R, X), {goal}], [in(X)]).\n",
                       expect_bulk=False)
    if goal == "!":
        assert g.n_actions == 3         # one door per state: the cut stops the search


@pytest.mark.parametrize("budget", [1, 7, 50, 10 ** 9])
def test_a_join_wider_than_the_row_budget_is_done_in_slices(tmp_path, monkeypatch, budget):
    from relnav.buildings.generator import generate_building

    monkeypatch.setattr(tokens, "ROW_BUDGET", budget)
    text = HEAD + ALL_PLACES + """background(near/2).
near(A, B) :- con(A, B).
action(go(R, X), 1, [in(R), place(X), con(R, X), ro(X)], [in(X)]).
action(hop(R, X), 0.5, [in(R), ro(Y), near(R, X), Y \\= X], [in(X)]).
action(any(R, X), 0.9, [in(R), near(R, Y), place(X), con(X, Y), X \\= R], [in(X)]).
"""
    same_both_ways(tmp_path, text, world=generate_building(40, seed=2))


@pytest.mark.parametrize("fact", ["w(a, 1.5). w(b, 2).", "w(a, x). w(b, 1.0e3)."])
def test_a_float_in_a_fact_the_body_joins_takes_the_general_path(tmp_path, fact):
    same_both_ways(tmp_path, HEAD + "initial([in(P)]) :- ro(P).\n" + f"""background(w/2). {fact}
action(go(R, X, N), 1, [in(R), w(R, N), con(R, X)], [in(X)]).
action(go(R, X), 1, [in(R), con(R, X)], [in(X)]).
""", expect_bulk=False)


@pytest.mark.parametrize("odd", ["a\r", "\rb", "q\0z", "a\\r", "x\\", "\n"])
def test_place_names_with_line_ends_and_nul_keep_their_text(tmp_path, odd):
    w = World("odd", {odd: "ro", "b": "hPass", "m": "main"}, ((odd, "b"), ("b", "m")))
    fast = bulk(w)
    assert fast is not None and odd in fast.place
    assert_same(fast, ground(w, method="general"))
    same_both_ways(tmp_path, HEAD + ALL_PLACES + """background(near/2).
near(A, B) :- con(A, B).
action(go(R, X), 1, [in(R), near(R, X)], [in(X)]).
""", world=w)


@settings(max_examples=200, deadline=None)
@given(text=st.text())
def test_one_field_escape_on_both_sides(text):
    from relnav.loading import escape_field, unescape_field

    field = escape_field(text)
    assert not set("\t\n\r\0") & set(field)
    assert unescape_field(field) == text
    e = get_engine()
    row = e.once("relnav_world:field_escape(T, F), relnav_world:field_unescape(P, A)",
                 T=text, P=field)
    assert row["F"] == field            # Prolog writes what Python writes
    assert row["A"] == text             # and reads it back
    assert tokens._unfield(tokens._field(text)) == text


# -- drawn worlds and domains ----------------------------------------------------------------

LABELS = ("ro", "hPass", "vPass", "eExit", "main")
NAMES = ("r1", "r2", "r3", "a_b", "x9", "it's", "Ü", "is", "Big", "k")


@st.composite
def worlds(draw):
    n = draw(st.integers(3, 9))
    places = draw(st.lists(st.sampled_from(NAMES), min_size=n, max_size=n, unique=True))
    labels = {p: draw(st.sampled_from(LABELS)) for p in places}
    pairs = [(a, b) for i, a in enumerate(places) for b in places[i + 1:]]
    edges = draw(st.lists(st.sampled_from(pairs), min_size=n - 1, max_size=2 * n, unique=True))
    floors = {p: tuple(sorted(draw(st.sets(st.integers(0, 2), max_size=2))))
              for p in places if draw(st.booleans())}
    floors = {p: f for p, f in floors.items() if f}
    prob = draw(st.sampled_from([None, 1.0, 0.5]))
    return World("drawn", labels, tuple(edges), floors=floors, success_probability=prob)


VARS = ("R", "X", "Y")


def _quoted(atom: str) -> str:
    return "'" + atom.replace("\\", "\\\\").replace("'", "\\'") + "'"


def _term(draw, bound, new=True):
    """A variable (bound before, or new if ``new``) or a constant."""
    kind = draw(st.sampled_from(["bound", "bound", "bound", "new", "new", "place", "int"]))
    if kind == "new" and new and len(bound) < len(VARS):
        v = [v for v in VARS if v not in bound][0]
        bound.add(v)
        return v
    if kind == "place":
        return _quoted(draw(st.sampled_from(NAMES))) if draw(st.booleans()) else "r1"
    if kind == "int":
        return str(draw(st.integers(0, 2)))
    return draw(st.sampled_from(sorted(bound)))


@st.composite
def actions(draw, name):
    bound = {"R", "X"}
    body = ["in(R)", draw(st.sampled_from(["con(R, X)", "near(R, X)", "far(R, X)", "step(R, X)",
                                           "con(X, R)"]))]
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["label", "con", "con", "con", "floor", "near", "far", "step",
                                     "ne"]))
        if kind == "label":
            body.append(f"{draw(st.sampled_from(LABELS))}({_term(draw, bound, new=False)})")
        elif kind == "con":
            body.append(f"con({draw(st.sampled_from(sorted(bound)))}, {_term(draw, bound)})")
        elif kind == "floor":
            body.append(f"floor({_term(draw, bound)}, {_term(draw, bound)})")
        elif kind in ("near", "far", "step"):
            body.append(f"{kind}({draw(st.sampled_from(sorted(bound)))}, {_term(draw, bound)})")
        else:
            body.append(f"{_term(draw, bound, new=False)} \\= {_term(draw, set(bound))}")
    others = sorted(bound - {"R"})
    head_args = ["R", "X"][:draw(st.integers(0, 2))]
    head_args += [draw(st.sampled_from(["R"] + others + ["r2", "1"]))
                  for _ in range(draw(st.integers(0, 2)))]
    u = draw(st.sampled_from(others + ["r2"]))
    p = draw(st.sampled_from(["0.9", "1", "0.5", "1.0"]))
    head = f"{name}({', '.join(head_args)})" if head_args else name
    return f"action({head}, {p}, [{', '.join(body)}], [in({u})])."


@st.composite
def conditions(draw):
    """The body of a value rule or an absorbing condition."""
    lab = draw(st.sampled_from(LABELS))
    return draw(st.sampled_from([
        f"[in(R), {lab}(R)]", f"[in(R), con(R, X), {lab}(X)]", f"[in(R), near(R, X), {lab}(X)]",
        "[in(r1)]", f"[{lab}(r2)]", f"[in(R), {lab}(R), R \\= r1]", "[in(R), in(X)]",
        "[in(R), floor(R, 1)]", "[]"]))


@st.composite
def domains(draw):
    names = draw(st.lists(st.sampled_from(["go", "step", "zap", "is"]), min_size=1, max_size=4))
    acts = [draw(actions(n)) for n in names]
    values = [f"value_rule({draw(st.sampled_from(['10', '1', '2.5', '10.0']))}, "
              f"{draw(conditions())})." for _ in range(draw(st.integers(0, 3)))]
    cons = ["constraint([in(R), in(R1)])."]
    extra = draw(st.sampled_from(["", "constraint([in(R), eExit(R), ro(R)]).",
                                  "constraint([in(R), near(R, R)])."]))
    initial = draw(st.sampled_from(["place(P)", "ro(P)", "hPass(P)"]))
    return "\n".join([
        "fluent(in/1).",
        *[f"world_predicate({lab}/1)." for lab in LABELS],
        "world_predicate(con/2).", "world_predicate(floor/2).", "world_predicate(place/1).",
        "background(near/2). background(far/2). background(step/2).",
        *acts, *values, "value_rule(0, []).",
        f"absorbing({draw(conditions())}).",
        *cons, extra,
        f"initial([in(P)]) :- {initial}.",
        "near(A, B) :- con(A, C), con(C, B), A \\== B.",
        # far/2 and step/2 are called with near/2's argument pattern: answers must not mix
        "far(A, B) :- con(A, C), con(C, D), con(D, B), A \\== B.",
        "step(A, B) :- con(A, B), ro(B).",
        "step(A, B) :- con(A, B), main(B).",
    ]) + "\n"


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(w=worlds(), text=domains())
def test_drawn_domains_and_worlds(tmp_path, w, text):
    path = tmp_path / "d.pl"
    path.write_text(text, encoding="utf-8")
    e = get_engine()
    domain = load_domain(path, engine=e)
    fast = bulk(w, domain)
    general = ground(w, domain=domain, engine=e, method="general")
    if fast is not None:
        assert_same(fast, general)
    assert_same(ground(w, domain=domain, engine=e), general)


@settings(max_examples=40, deadline=None)
@given(w=worlds())
def test_drawn_worlds_navigation(w):
    fast = bulk(w)
    assert fast is not None
    assert_same(fast, ground(w, method="general"))
