"""Generated buildings: connected, exactly n places, one entrance hall on floor 0, consistent geometry."""

import networkx as nx
import pytest
from hypothesis import given, settings, strategies as st

from relnav.buildings.generator import auto_floors, generate_building
from relnav.buildings.geometry import geometry_problems, overlap, touch
from relnav.errors import InputError
from relnav.world import LABELS


def check(w, n, floors):
    assert len(w.labels) == n
    assert set(w.labels.values()) <= set(LABELS)
    assert nx.is_connected(w.graph())
    goals = w.goals()
    assert len(goals) == 1 and w.floors[goals[0]] == (0,)
    assert set(w.floors) == set(w.labels) and set(w.rects) == set(w.labels)
    assert {f for fl in w.floors.values() for f in fl} == set(range(floors))
    for p, lab in w.labels.items():
        if lab == "vPass":
            assert len(w.floors[p]) >= 2
            fl = set(w.floors[p])
            assert {w.floors[q][0] for q in w.neighbours(p)} == fl   # joined on every floor it serves
        else:
            assert len(w.floors[p]) == 1
    for a, b in w.edges:   # doors join places on a common floor
        assert set(w.floors[a]) & set(w.floors[b])
    if floors > 1:
        assert "vPass" in w.labels.values()
    assert w.start in w.labels and w.labels[w.start] != "main"


@settings(max_examples=40, deadline=None)
@given(st.integers(12, 400), st.integers(0, 10 ** 6))
def test_generated_properties(n, seed):
    w = generate_building(n, seed=seed)
    check(w, n, auto_floors(n))
    assert geometry_problems(w, overlaps=True) == []


@settings(max_examples=30, deadline=None)
@given(st.integers(15, 30), st.integers(1, 3), st.integers(0, 1000))
def test_small_hotels_with_floors(n, floors, seed):
    w = generate_building(n, floors=floors, seed=seed)
    check(w, n, floors)
    assert geometry_problems(w, overlaps=True) == []


def test_seeded_determinism():
    a = generate_building(200, seed=5)
    b = generate_building(200, seed=5)
    c = generate_building(200, seed=6)
    assert a == b and a.to_prolog() == b.to_prolog()
    assert a != c


def test_minimal_and_errors():
    for n in range(4, 12):
        check(generate_building(n, seed=0), n, 1)
    with pytest.raises(InputError, match="too few"):
        generate_building(7, floors=3, seed=0)
    with pytest.raises(InputError):
        generate_building(3, seed=0)
    with pytest.raises(InputError):
        generate_building(20, floors=0, seed=0)
    with pytest.raises(InputError):
        generate_building(20, seed=0, start="nowhere")
    assert generate_building(20, seed=0, start=None).start is None


def test_large_building_is_consistent():
    # speed is measured by bench/bench_navigation.py, not asserted here
    w = generate_building(10 ** 4, seed=1)
    assert len(w.labels) == 10 ** 4 and nx.is_connected(w.graph())
    assert geometry_problems(w) == []


@pytest.mark.slow
def test_hundred_thousand_places():
    w = generate_building(10 ** 5, seed=2)
    assert len(w.labels) == 10 ** 5 and nx.is_connected(w.graph())


def test_touch_and_overlap():
    assert touch((0, 0, 1, 1), (1, 0, 2, 1))
    assert touch((0, 0, 1, 1), (0.5, 1, 3, 2))
    assert not touch((0, 0, 1, 1), (1, 1, 2, 2))        # corner only
    assert not touch((0, 0, 1, 1), (2, 0, 3, 1))
    assert overlap((0, 0, 2, 2), (1, 1, 3, 3)) and not overlap((0, 0, 1, 1), (1, 0, 2, 1))


@settings(max_examples=30, deadline=None)
@given(st.integers(12, 400), st.integers(0, 10 ** 6), st.sampled_from(["junctions", "corridors"]))
def test_coarser_corridor_cuts(n, seed, corridors):
    """Same guarantees with whole wings (and whole spines); the plan is the segmented one's."""
    w = generate_building(n, seed=seed, corridors=corridors)
    check(w, n, auto_floors(n))
    assert geometry_problems(w, overlaps=True) == []
    seg = generate_building(n, seed=seed)
    kinds = ("vPass", "main")
    assert sorted(p for p, lab in w.labels.items() if lab in kinds) == \
        sorted(p for p, lab in seg.labels.items() if lab in kinds)
    assert list(w.labels.values()).count("eExit") == list(seg.labels.values()).count("eExit")
    hpass = [p for p, lab in w.labels.items() if lab == "hPass"]
    wings = [p for p in hpass if "_w" in p]
    assert all(p.count("_") == 1 for p in wings)                      # f<F>_w<k>: whole wings
    spines = [p for p in hpass if "_s" in p]
    if corridors == "corridors":
        assert sorted(spines) == sorted(f"f{f}_s" for f in range(auto_floors(n)))
    else:
        assert sorted(spines) == sorted(p for p, lab in seg.labels.items() if "_s" in p and lab == "hPass")


def test_corridor_cut_is_checked():
    with pytest.raises(InputError, match="corridors"):
        generate_building(50, seed=0, corridors="rooms")
