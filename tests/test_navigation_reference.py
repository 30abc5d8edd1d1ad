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


def test_runs_at_once_match_the_runs_one_at_a_time(worlds, monkeypatch):
    # (the runs one at a time match the step-by-step reference: the tests above.)  Tail 0:
    # every run stays in the numpy steps to its end; 24 (the default): the last runs finish one
    # by one from the state the numpy steps left them in; several batches on the larger worlds
    monkeypatch.setattr(baselines, "_BATCH_CELLS", 4000)
    for w in worlds:
        starts = (w.places * 3)[: max(30, min(len(w.places), 150))]   # goals too, repeated
        seeds = [1000 * i + 7 for i in range(len(starts))]
        for limit in (None, 0, 37):
            for many, one in ((baselines.lrta_star_runs, baselines.lrta_star),
                              (baselines.random_walk_runs, baselines.random_walk)):
                want = [one(w, s, seed=k, max_steps=limit) for s, k in zip(starts, seeds)]
                want = [(r.steps, bool(r.reached)) for r in want]
                for tail in (0, 24):
                    monkeypatch.setattr(baselines, "_TAIL", tail)
                    steps, reached = many(w, starts, seeds, max_steps=limit)
                    assert list(zip(steps.tolist(), reached.tolist())) == want, (w.name, limit, tail)


@given(st.integers(0, 2 ** 32), st.integers(8, 400), st.integers(0, 2 ** 20), st.sampled_from([0, 24]))
@settings(max_examples=15, deadline=None)
def test_runs_at_once_on_random_buildings(bseed, n, seed, tail):
    w = generate_building(n, seed=bseed)
    starts = [w.places[(seed + 7 * i) % len(w.places)] for i in range(40)]
    seeds = [seed + i for i in range(40)]
    saved = baselines._TAIL
    baselines._TAIL = tail
    try:
        for many, one in ((baselines.lrta_star_runs, baselines.lrta_star),
                          (baselines.random_walk_runs, baselines.random_walk)):
            steps, reached = many(w, starts, seeds)
            want = [one(w, s, seed=k) for s, k in zip(starts, seeds)]
            assert list(zip(steps.tolist(), reached.tolist())) == [(r.steps, bool(r.reached)) for r in want]
    finally:
        baselines._TAIL = saved


def test_runs_at_once_check_their_arguments(worlds):
    w = worlds[0]
    with pytest.raises(ValueError):
        baselines.lrta_star_runs(w, w.places[:2], [1])
    with pytest.raises(Exception, match="not a place"):
        baselines.random_walk_runs(w, ["no-such-place"], [1])
    steps, reached = baselines.lrta_star_runs(w, [], [])
    assert steps.tolist() == [] and reached.tolist() == []
