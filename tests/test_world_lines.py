"""The bulk reader of plain world files (relnav.world_lines) against the Prolog reader.

The two readers must agree on every file: the same World, or, when the file
is not plain or fails a check, the bulk reader steps aside (None) and the
Prolog reader gives the error.
"""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from relnav.buildings.families import family_names, generate_family
from relnav.buildings.generator import generate_building
from relnav.errors import InputError
from relnav.loading import builtin_worlds, read_world, world_path
from relnav.world import LABELS, World
from relnav.world_lines import read_plain_world


def _both(path):
    """(plain result, Prolog result), each a World or the InputError's text."""
    out = []
    for plain in (True, False):
        try:
            out.append(read_world(path, plain=plain))
        except InputError as exc:
            out.append(("error", str(exc)))
    return out


def _same_world(a: World, b: World) -> None:
    assert a == b
    assert list(a.labels) == list(b.labels)          # sorted by place in both
    assert list(a.floors.items()) == list(b.floors.items())
    assert a.to_prolog() == b.to_prolog()            # numbers to the sign of a zero


@pytest.mark.parametrize("name", builtin_worlds())
def test_builtin_worlds_are_plain_and_read_alike(name):
    plain = read_plain_world(world_path(name))
    assert plain is not None
    _same_world(plain, read_world(name, plain=False))


def test_generated_buildings_are_plain_and_read_alike(tmp_path):
    worlds = [generate_building(400, seed=3)]
    worlds += [generate_family(f, seed=2) for f in family_names()[:4]]
    for i, w in enumerate(worlds):
        f = tmp_path / f"w{i}.pl"
        f.write_text(w.to_prolog(), encoding="utf-8")
        plain = read_plain_world(f)
        assert plain is not None, w.name
        _same_world(plain, read_world(f, plain=False))
        assert plain.labels == w.labels and plain.edges == w.edges


def test_an_error_is_the_prolog_readers(tmp_path):
    f = tmp_path / "bad.pl"
    f.write_text("ro(a).\nro(b).\ncon(a, c).\n", encoding="utf-8")
    assert read_plain_world(f) is None
    with pytest.raises(InputError, match="undeclared place c") as exc:
        read_world(f)
    assert exc.value.line == 3


# -- hypothesis: plain and nearly plain files --------------------------------------------------
_ATOMS = st.sampled_from(["a", "b", "r1", "c_2", "aB", "is", "dynamic", "mod", "table", "xor",
                          "'a'", "'a b'", "'%'", "'/*'", "'é'", "'7'", "''", "'it''s'", "'x\\ty'",
                          "'a\tb'", "A", "_", "7", "ü", "'\u2028'", "[]", "'[]'", "end_of_file"])
_INTS = st.sampled_from(["0", "1", "-3", "007", "-0", "1000000", "1000001", "-1000001",
                         "123456789012345", "1234567890123456", "1.0", "x", "0x1F", "1_000", "- 1"])
_NUMS = st.sampled_from(["0", "1", "-3", "2.5", "-0.0", "1e5", "1.5e+16", "1e-05", "1.0E5",
                         "0.1", "1.0e308", "1.5e308", "1.0e309", "-0", "-00", "1.0e-400", "1.5NaN", "1.0Inf", "inf", "x",
                         "12345678901234567890.5", "9" * 16, "1.", ".5", "0'a", "1r3"])
_SP = st.sampled_from(["", "", "", " ", "\t", "  "])
_TAIL = st.sampled_from(["", "", "", " ", "\r", " % note", "%x", " ro(z)."])


@st.composite
def plain_world(draw):
    lines = []
    for _ in range(draw(st.integers(0, 14))):
        kind = draw(st.integers(0, 11))
        sp = draw(_SP)
        if kind <= 3:
            fact = f"{draw(st.sampled_from(LABELS + ('kitchen',)))}({sp}{draw(_ATOMS)}{sp})"
        elif kind <= 5:
            fact = f"con({draw(_ATOMS)},{sp}{draw(_ATOMS)})"
        elif kind == 6:
            fact = f"floor({draw(_ATOMS)}, {draw(_INTS)})"
        elif kind == 7:
            fact = f"pos({draw(_ATOMS)}, {draw(_NUMS)},{sp}{draw(_NUMS)})"
        elif kind == 8:
            fact = f"rect({draw(_ATOMS)}, {', '.join(draw(_NUMS) for _ in range(4))})"
        elif kind == 9:
            name = draw(st.sampled_from(["start", "goal_label", "world", "success_probability"]))
            fact = f"{name}({draw(st.one_of(_ATOMS, _NUMS, st.sampled_from(LABELS)))})"
        elif kind == 10:
            lines.append(draw(st.sampled_from(["", "% comment", "  ", "/* block", "*/", "% ro(x).",
                                               " ro(a).", ":- halt.", "ro(a)", "ro (a)."])))
            continue
        else:
            fact = f"ro({draw(_ATOMS)}).\ncon({draw(_ATOMS)}, {draw(_ATOMS)})"
        lines.append(fact + draw(st.sampled_from([".", ".", ".", " ."])) + draw(_TAIL))
    return "\n".join(lines) + draw(st.sampled_from(["", "\n", "\r\n"]))


_GOOD_PLACES = ["a", "b", "c_2", "is", "dynamic", "'a b'", "'é'", "'%'", "''", "end_of_file"]
_GOOD_NUMS = st.sampled_from(["0", "1", "-3", "2.5", "-0.0", "1e5", "1.5e+16", "1e-05", "1.0E5",
                              "0.1", "007", "-0", "-00", "1.0e-400", "123456789012345", "3.141592653589793"])


@st.composite
def valid_world(draw):
    """Mostly a valid world; now and then one line from :func:`plain_world`."""
    places = draw(st.lists(st.sampled_from(_GOOD_PLACES), min_size=1, max_size=6, unique=True))
    place = st.sampled_from(places)
    sp = _SP
    lines = [f"{draw(st.sampled_from(LABELS))}({draw(sp)}{p}{draw(sp)})." for p in places]
    for _ in range(draw(st.integers(0, 10))):
        kind = draw(st.integers(0, 5))
        if kind <= 1:
            a, b = draw(st.lists(place, min_size=2, max_size=2, unique=True)) if len(places) > 1 \
                else (places[0], places[0])
            if a != b:
                lines.append(f"con({a},{draw(sp)}{b}).")
        elif kind == 2:
            lines.append(f"floor({draw(place)}, {draw(st.sampled_from(['0', '1', '-2', '12']))}).")
        elif kind == 3:
            lines.append(f"rect({draw(place)}, {', '.join(draw(_GOOD_NUMS) for _ in range(4))}).")
        elif kind == 4:
            lines.append(f"pos({draw(place)}, {draw(_GOOD_NUMS)}, {draw(_GOOD_NUMS)}).")
        else:
            lines.append(draw(st.sampled_from(["", "% c", "world(w).", "start(a).", "goal_label(ro).",
                                               "success_probability(0.5).", "success_probability(1)."])))
    if draw(st.integers(0, 2)) == 0:
        lines.insert(draw(st.integers(0, len(lines))), draw(plain_world()).rstrip("\n"))
    lines = draw(st.permutations(lines))
    return "\n".join(lines) + draw(st.sampled_from(["", "\n", "\r\n"]))


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.one_of(plain_world(), valid_world(), valid_world()))
def test_the_bulk_reader_agrees_with_the_prolog_reader(tmp_path, text):
    f = tmp_path / "w.pl"
    f.write_text(text, encoding="utf-8", newline="")
    plain, prolog = _both(f)
    if isinstance(prolog, World):
        assert isinstance(plain, World)
        _same_world(plain, prolog)
        assert plain.coords == prolog.coords and plain.rects == prolog.rects
        assert (plain.name, plain.start, plain.goal_label, plain.success_probability) == \
            (prolog.name, prolog.start, prolog.goal_label, prolog.success_probability)
    else:
        assert plain == prolog
        assert read_plain_world(f) is None


def test_a_plain_file_of_every_fact_kind(tmp_path):
    f = tmp_path / "all.pl"
    f.write_text("% every fact\nworld(w1).\nro(a).\nhPass( b ).\nvPass(v).\neExit(e).\nmain(m).\n"
                 "con(a, b).\ncon(b,a).\ncon(v, b).\ncon(b, m).\ncon(e, b).\nfloor(v, 2).\n"
                 "floor(v, -1).\nfloor(v, 2).\npos(a, 1, 2.5).\nrect(a, 0, 0, 2, 2).\n"
                 "rect(b, 0.0, 2, 4, 1e1).\nstart(a).\ngoal_label(eExit).\n"
                 "success_probability(1).\n", encoding="utf-8")
    w = read_plain_world(f)
    assert w is not None
    _same_world(w, read_world(f, plain=False))
    assert w.floors == {"v": (-1, 2)} and w.coords == {"a": (1.0, 2.5), "b": (2.0, 6.0)}
    assert (w.name, w.start, w.goal_label, w.success_probability) == ("w1", "a", "eExit", 1.0)


def test_to_prolog_round_trips_positions_and_rectangles(tmp_path):
    w = World("geo", {"a": "ro", "b": "hPass", "c": "main", "d": "ro"}, (("a", "b"), ("b", "c"), ("b", "d")),
              rects={"a": (0.0, 0.0, 2.0, 2.0), "b": (0, 0, 1, 3)},
              coords={"a": (1.0, 1.0), "b": (0.25, 1.5), "c": (7.5, -1.0)})
    text = w.to_prolog()
    assert "pos(a," not in text and "pos(b, 0.25, 1.5)." in text and "pos(c, 7.5, -1.0)." in text
    f = tmp_path / "geo.pl"
    f.write_text(text, encoding="utf-8")
    for plain in (True, False):
        r = read_world(f, plain=plain)
        assert r.coords == {"a": (1.0, 1.0), "b": (0.25, 1.5), "c": (7.5, -1.0)}
        assert r.rects == {"a": (0.0, 0.0, 2.0, 2.0), "b": (0.0, 0.0, 1.0, 3.0)}
