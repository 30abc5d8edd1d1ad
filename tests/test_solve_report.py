"""The JSON of ``relnav solve`` is exactly json.dumps(indent=2) of its report."""
import json

from hypothesis import given, settings, strategies as st

from relnav.loading import read_world
from relnav.mdp.report import dumps_indented, solution_data
from relnav.mdp.solve import solve_world
from relnav.world import World

scalars = (st.none() | st.booleans() | st.integers() | st.floats(allow_nan=True)
           | st.text(max_size=6))
values = st.recursive(scalars, lambda c: st.lists(c, max_size=4)
                      | st.dictionaries(st.text(max_size=4), c, max_size=4), max_leaves=30)


@settings(max_examples=200, deadline=None)
@given(values)
def test_dumps_indented_is_json_dumps(obj):
    assert dumps_indented(obj) == json.dumps(obj, indent=2, ensure_ascii=False)


def test_solution_report_text_is_json_dumps():
    for w in [read_world("hotel_h"),
              World("split", {"a": "ro", "b'\"": "hPass", "c": "main", "x\ty": "ro", "Ü": "ro"},
                    (("a", "b'\""), ("b'\"", "c"), ("x\ty", "Ü")))]:
        data = solution_data(w.name, solve_world(w))
        text = dumps_indented(data)
        assert text == json.dumps(data, indent=2, ensure_ascii=False)
        assert json.loads(text) == data
    assert data["unreachable"] == ["x\ty", "Ü"]


@settings(max_examples=30, deadline=None)
@given(st.lists(st.text(min_size=1, max_size=8), min_size=2, max_size=5, unique=True))
def test_states_map_back_to_any_place_name(names):
    """The place of each state is decoded from Prolog's quoted text, whatever the name."""
    from relnav.mdp.grounding import ground

    labels = {n: ("main" if i == 0 else "hPass") for i, n in enumerate(names)}
    edges = tuple((names[i], names[i + 1]) for i in range(len(names) - 1))
    mdp = ground(World("odd", labels, edges))
    assert sorted(mdp.place) == sorted(names)
    assert set(solution_data("odd", solve_world(World("odd", labels, edges)))["value"]) == set(names)
