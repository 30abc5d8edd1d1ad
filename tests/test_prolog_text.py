"""The one quoting function: Python values written as Prolog text read back exactly."""
from hypothesis import given, settings, strategies as st

from relnav.prolog_text import Compound, String, atom, term

ATOMS = ["r1", "Room 1", "it's", "a\\b", "", "ünïcödé", "𝄞 clef", "[]", "a\nb", "X", "_x", "end_of_file", "'"]


def test_plain_atoms_are_not_quoted():
    assert atom("r1") == "r1" and atom("gotoRHP") == "gotoRHP"


def test_special_atoms_round_trip(engine):
    rows = engine.query("member(X, L)", L=ATOMS)
    assert [r["X"] for r in rows] == ATOMS


def test_quoted_text_parses_back(engine):
    text = "\n".join(f"p({atom(a)})." for a in ATOMS)
    terms = [rt.term for rt in engine.read_text(text)]
    assert terms == [Compound("p", (a,)) for a in ATOMS]


@settings(max_examples=60, deadline=None)
@given(st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=12))
def test_any_text_round_trips_as_atom(engine, text):
    assert engine.value("X = A", "X", A=text) == text


@settings(max_examples=40, deadline=None)
@given(st.recursive(st.one_of(st.text(max_size=5), st.integers(-10**12, 10**12),
                              st.floats(allow_nan=False, allow_infinity=False)),
                    lambda kids: st.lists(kids, max_size=3), max_leaves=8))
def test_nested_values_round_trip(engine, value):
    assert engine.value("X = V", "X", V=value) == value


def test_strings_and_compounds(engine):
    v = [String("a \"q\""), Compound("f", ("A b", 1, [2.5]))]
    assert engine.value("X = V", "X", V=v) == v
    assert term(Compound("f", ("x",))) == "f(x)"


def _encode(v):
    """The bridge's JSON encoding of a decoded value (as relnav_bridge.pl writes it)."""
    from relnav.prolog_text import Var
    if isinstance(v, Compound):
        return {"f": v.name, "a": [_encode(a) for a in v.args]}
    if isinstance(v, String):
        return {"s": str(v)}
    if isinstance(v, Var):
        return {"v": v.name}
    if isinstance(v, str) and v in ("true", "false", "null"):
        return {"a": v}
    if isinstance(v, list):
        return [_encode(a) for a in v]
    return v


_terms = st.recursive(
    st.one_of(st.text(max_size=4), st.integers(-10, 10), st.sampled_from(["true", "null", "a", "f"]),
              st.text(max_size=3).map(String)),
    lambda kids: st.one_of(st.lists(kids, max_size=3),
                           st.builds(lambda n, a: Compound(n, tuple(a)), st.sampled_from(["f", "a", "g"]),
                                     st.lists(kids, max_size=3))),
    max_leaves=10)


@settings(max_examples=200, deadline=None)
@given(_terms)
def test_json_hook_decodes_every_encoding(value):
    import json

    from relnav.prolog_text import json_term_hook
    text = json.dumps({"ok": [{"X": _encode(value), "Y": 1}]})
    by_hook = json.loads(text, object_hook=json_term_hook)["ok"]
    assert list(by_hook[0]) == ["X", "Y"] and by_hook[0]["Y"] == 1   # answer rows pass unchanged
    assert _typed(by_hook[0]["X"]) == _typed(value)          # String stays String, atoms str


def _typed(v):
    if isinstance(v, Compound):
        return ("compound", v.name, tuple(_typed(a) for a in v.args))
    if isinstance(v, list):
        return ("list", tuple(_typed(a) for a in v))
    return (type(v).__name__, v)
