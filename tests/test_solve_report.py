"""The report of ``relnav solve`` names every place as the world does."""
import json

from hypothesis import given, settings, strategies as st

from relnav.loading import read_world
from relnav.mdp.grounding import ground
from relnav.mdp.report import solution_data
from relnav.mdp.solve import solve_world
from relnav.world import World


def test_report_of_hotel_h():
    data = solution_data("hotel_h", solve_world(read_world("hotel_h")))
    assert sorted(data["optimal"]["r4"]) == ["gotoHPVP(r4, r2)", "gotoHPVP(r4, r6)"]
    assert data["unreachable"] == [] and data["converged"]
    assert json.loads(json.dumps(data)) == data


def test_unreachable_places_with_odd_names():
    w = World("split", {"a": "ro", "b'\"": "hPass", "c": "main", "x\ty": "ro", "Ü": "ro"},
              (("a", "b'\""), ("b'\"", "c"), ("x\ty", "Ü")))
    data = solution_data(w.name, solve_world(w))
    assert data["unreachable"] == ["x\ty", "Ü"]
    assert data["optimal"]["b'\""] == ["gotoHPM('b\\'\"', c)"]


@settings(max_examples=30, deadline=None)
@given(st.lists(st.text(min_size=1, max_size=8), min_size=2, max_size=5, unique=True))
def test_states_map_back_to_any_place_name(names):
    """The place of each state is decoded from Prolog's quoted text, whatever the name."""
    labels = {n: ("main" if i == 0 else "hPass") for i, n in enumerate(names)}
    edges = tuple((names[i], names[i + 1]) for i in range(len(names) - 1))
    w = World("odd", labels, edges)
    assert sorted(ground(w).place) == sorted(names)
    assert set(solution_data("odd", solve_world(w))["value"]) == set(names)
