"""Building families: exact size, consistent geometry, connected, a goal, deterministic per seed."""

import networkx as nx
import pytest
from hypothesis import given, settings, strategies as st

from relnav.buildings.families import FAMILIES, default_training_worlds, generate_family
from relnav.buildings.generator import generate_building
from relnav.buildings.geometry import geometry_problems
from relnav.errors import InputError
from relnav.world import LABELS

NAMES = sorted(FAMILIES)


def check(w, n):
    assert len(w.labels) == n
    assert set(w.labels.values()) <= set(LABELS)
    assert nx.is_connected(w.graph())
    assert w.goals()
    assert set(w.rects) == set(w.labels) and set(w.floors) == set(w.labels)
    assert geometry_problems(w, overlaps=True) == []
    for a, b in w.edges:                       # doors join places on a common floor
        assert set(w.floors[a]) & set(w.floors[b])
    for p, lab in w.labels.items():
        if lab == "vPass":
            assert {f for q in w.neighbours(p) for f in w.floors[q]} >= set(w.floors[p])
    for g in w.goals():
        assert w.floors[g] == (0,)
    assert w.start in w.labels and w.labels[w.start] != w.goal_label


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("n", [12, 20, 35, 90])
def test_family_sizes(name, n):
    for seed in range(3):
        check(generate_family(name, places=n, seed=seed), n)


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(NAMES), st.integers(14, 160), st.integers(1, 3), st.integers(0, 10 ** 6))
def test_family_properties(name, n, floors, seed):
    try:
        w = generate_family(name, places=n, floors=floors, seed=seed)
    except InputError as exc:                  # only allowed for too few places per floor
        assert n < 40 * floors, exc
        return
    check(w, n)
    fl = {f for ps in w.floors.values() for f in ps}
    if name == "campus":
        assert max(fl) == floors - 1
    else:
        assert fl == set(range(floors))


@pytest.mark.parametrize("name", NAMES)
def test_family_determinism(name):
    a = generate_family(name, places=30, seed=7)
    b = generate_family(name, places=30, seed=7)
    c = generate_family(name, places=30, seed=8)
    assert a == b and a.to_prolog() == b.to_prolog()
    assert a != c


def test_family_traits():
    # foyer: the entrance hall has rooms as its only neighbours
    for seed in range(10):
        w = generate_family("foyer", places=25, seed=seed)
        (g,) = w.goals()
        assert {w.labels[q] for q in w.neighbours(g)} == {"ro"}
    # entrances: two or three goals, and some building has three
    counts = {len(generate_family("entrances", places=30, seed=s).goals()) for s in range(12)}
    assert counts <= {2, 3} and 3 in counts
    # atrium: a hall cell with rooms on it
    w = generate_family("atrium", places=30, seed=1)
    assert any(w.labels[p] == "hPass" and sum(w.labels[q] == "ro" for q in w.neighbours(p)) >= 4
               for p in w.labels)
    # office ring: the corridor places contain a cycle
    w = generate_family("office_ring", places=30, seed=1)
    hp = w.graph().subgraph([p for p in w.labels if w.labels[p] == "hPass"])
    assert nx.cycle_basis(hp)
    # stair core: stairs off the landing, which is not at a corridor end
    w = generate_family("stair_core", places=40, seed=3)
    assert w.floors and max(max(f) for f in w.floors.values()) >= 1
    assert all(any(q.endswith("_l") for q in w.neighbours(p)) for p in w.labels if w.labels[p] == "vPass")
    # L and T: dead-end corridor places (one corridor neighbour)
    for name in ("l_corridor", "t_corridor"):
        w = generate_family(name, places=40, seed=2)
        ends = [p for p in w.labels if w.labels[p] == "hPass"
                and sum(w.labels[q] == "hPass" for q in w.neighbours(p)) == 1]
        assert len(ends) >= 3
    # campus: several buildings joined by walkways
    w = generate_family("campus", places=40, seed=0)
    assert sum(p.startswith("walk") for p in w.labels) >= 2


def test_hotel_family_is_generate_building():
    for n, fl, seed in ((20, None, 1), (45, 2, 3), (300, None, 0)):
        a = generate_family("hotel", places=n, floors=fl, seed=seed, world_name="x")
        b = generate_building(n, floors=fl, seed=seed, name="x")
        assert a.to_prolog() == b.to_prolog()
    a = generate_family("hotel", places=30, seed=1, corridors="junctions")
    assert a.to_prolog() == generate_building(30, seed=1, name="hotel_30", corridors="junctions").to_prolog()


def test_errors():
    with pytest.raises(InputError, match="unknown building family"):
        generate_family("castle", places=20, seed=0)
    with pytest.raises(InputError, match="too few"):
        generate_family("office_ring", places=8, seed=0)
    with pytest.raises(InputError, match="too few"):
        generate_family("atrium", places=10, floors=4, seed=0)
    with pytest.raises(InputError):
        generate_family("foyer", places=3, seed=0)
    with pytest.raises(InputError, match="hotel family only"):
        generate_family("foyer", places=20, seed=0, corridors="junctions")
    with pytest.raises(InputError):
        generate_family("foyer", places=20, seed=0, start="nowhere")
    assert generate_family("foyer", places=20, seed=0, start=None).start is None


def test_default_training_worlds():
    ws = default_training_worlds(seed=0)
    fams = {w.name.rsplit("_", 1)[0] for w in ws}
    assert fams == set(FAMILIES)
    assert [w.to_prolog() for w in ws] == [w.to_prolog() for w in default_training_worlds(seed=0)]
    assert len({w.name for w in ws}) == len(ws)


def test_cli_generate_family(tmp_path, capsys):
    from relnav.cli import main

    out = tmp_path / "w.pl"
    assert main(["generate", "--family", "atrium", "--places", "25", "--seed", "3", "--out", str(out)]) == 0
    from relnav.loading import read_world

    w = read_world(out)
    assert len(w.labels) == 25 and geometry_problems(w) == []
    assert w.to_prolog() == generate_family("atrium", places=25, seed=3).to_prolog()
    out3 = tmp_path / "w3.pl"
    assert main(["generate", "--family", "campus", "--seed", "0", "--out", str(out3)]) == 0
    assert len(read_world(out3).labels) == 20
    assert main(["generate", "--seed", "0", "--out", str(out3)]) == 2       # neither --places nor --family
    assert "--places" in capsys.readouterr().err
    assert main(["generate", "--family", "castle", "--seed", "0", "--out", str(out3)]) == 2
    out2 = tmp_path / "w2.pl"
    assert main(["generate", "--places", "25", "--seed", "3", "--out", str(out2)]) == 0
    assert read_world(out2).to_prolog() == generate_building(25, seed=3).to_prolog()
