"""The fast baselines give exactly the runs of the step-by-step reference implementations."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from relnav.buildings import generate_building
from relnav.loading import builtin_worlds, read_world
from relnav.navigation import baselines, reference
from relnav.navigation.percept import world_cache
from relnav.world import World


def same(a, b):
    assert (a.steps, a.path, a.reached, a.method) == (b.steps, b.path, b.reached, b.method)
    assert a.trace == b.trace


@pytest.fixture(scope="module")
def worlds():
    out = [read_world(n) for n in builtin_worlds()]
    out += [generate_building(n, seed=k, corridors=c) for n, k in ((30, 1), (120, 2))
            for c in ("segments", "junctions", "corridors")]
    out.append(generate_building(300, seed=3))
    # several goals, an unreachable part, a place without doors
    out.append(World(name="odd", labels={"s": "ro", "x": "hPass", "g1": "main", "g2": "main", "y": "hPass",
                                         "z": "ro", "lone": "ro"},
                     edges=(("s", "x"), ("x", "g1"), ("x", "y"), ("y", "g2"), ("z", "y")), start="s"))
    return out


def test_lrta_and_random_walk_match_the_reference(worlds):
    for w in worlds:
        starts = w.places[:: max(1, len(w.places) // 8)]
        for s in starts:
            for seed in (0, 1, 2, 17):
                same(baselines.lrta_star(w, s, seed=seed), reference.lrta_star(w, s, seed=seed))
                same(baselines.random_walk(w, s, seed=seed), reference.random_walk(w, s, seed=seed))
            for limit in (0, 1, 5):
                same(baselines.lrta_star(w, s, seed=3, max_steps=limit),
                     reference.lrta_star(w, s, seed=3, max_steps=limit))
                same(baselines.random_walk(w, s, seed=3, max_steps=limit),
                     reference.random_walk(w, s, seed=3, max_steps=limit))


def test_optimal_matches_the_reference(worlds):
    for w in worlds:
        for s in w.places[::3]:
            same(baselines.optimal_path(w, s), reference.optimal_path(w, s))


@given(st.integers(0, 2 ** 32), st.integers(8, 200), st.integers(0, 2 ** 20))
@settings(max_examples=40, deadline=None)
def test_random_buildings_and_seeds(bseed, n, seed):
    w = generate_building(n, seed=bseed)
    s = w.places[seed % len(w.places)]
    same(baselines.lrta_star(w, s, seed=seed), reference.lrta_star(w, s, seed=seed))
    same(baselines.random_walk(w, s, seed=seed), reference.random_walk(w, s, seed=seed))
    same(baselines.optimal_path(w, s), reference.optimal_path(w, s))


def test_on_enter_and_generator_seeds():
    w = generate_building(60, seed=4)
    a, b = [], []
    ra = baselines.lrta_star(w, seed=np.random.default_rng(5), on_enter=lambda x, y: a.append((x, y)))
    rb = reference.lrta_star(w, seed=np.random.default_rng(5), on_enter=lambda x, y: b.append((x, y)))
    same(ra, rb)
    assert a == b == list(zip(ra.path, ra.path[1:]))


def test_world_cache_lives_with_the_world():
    import gc

    from relnav.navigation import percept

    w = generate_building(20, seed=1)
    world_cache(w)["x"] = 1
    assert world_cache(w)["x"] == 1
    key = id(w)
    del w
    gc.collect()
    assert key not in percept._CACHE


def test_navigate_matches_its_reference_preparation(worlds):
    from relnav.navigation import AllNeighboursPolicy, LabelPreferencePolicy, navigate

    for w in worlds[:6]:
        for s in w.places[:5]:
            for pol in (AllNeighboursPolicy(), LabelPreferencePolicy()):
                same(navigate(w, pol, s, seed=4), reference.navigate(w, pol, s, seed=4))


def test_lazy_trace_reads_like_a_list():
    import pickle

    w = generate_building(40, seed=2)
    a, b = baselines.lrta_star(w, seed=1), reference.lrta_star(w, seed=1)
    assert a.trace == b.trace and b.trace == a.trace and len(a.trace) == len(b.trace)
    assert a.trace[-1] == b.trace[-1] and list(a.trace) == b.trace
    assert pickle.loads(pickle.dumps(a)).trace == b.trace
    assert a.trace != b.trace[:-1]
