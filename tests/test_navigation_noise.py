"""Label noise (E4): flip statistics, inconsistency handling, Strategy 0 vs 1."""
import numpy as np
import pytest

from relnav.navigation import LabelPreferencePolicy, navigate
from relnav.navigation.noise import LabelSensor, flip_label, validate_noise
from relnav.errors import InputError
from relnav.world import LABELS, World


def test_flip_rate_and_uniformity():
    labels = {f"p{i}": LABELS[i % 5] for i in range(5)}
    s = LabelSensor(labels, 0.3, np.random.default_rng(0))
    counts = {lab: 0 for lab in LABELS}
    n = 20000
    wrong = 0
    for i in range(n):
        got = s.observe("p1")            # true label hPass
        counts[got] += 1
        wrong += got != "hPass"
    assert s.observations == n and s.flips == wrong
    assert abs(wrong / n - 0.3) < 0.015
    for lab in LABELS:
        if lab != "hPass":
            assert abs(counts[lab] / wrong - 0.25) < 0.03


def test_eps_extremes():
    rng = np.random.default_rng(1)
    assert all(flip_label("ro", 1.0, rng) != "ro" for _ in range(200))
    assert all(flip_label("ro", 0.0, rng) == "ro" for _ in range(200))
    s = LabelSensor({"a": "ro"}, 0.0, rng)
    assert s.observe("a") == "ro" and s.observations == 0


def test_validate_noise():
    assert validate_noise(0.5, 0) == (0.5, 0)
    for bad in [(-0.1, 1), (1.1, 1), ("x", 1), (0.1, 3), (0.1, True)]:
        with pytest.raises(InputError):
            validate_noise(*bad)


def corridor_world(n=12):
    labels = {"s": "ro", "g": "main"}
    edges = [("s", "c0")]
    for i in range(n):
        labels[f"c{i}"] = "hPass"
        labels[f"r{i}"] = "ro"
        edges.append((f"c{i}", f"r{i}"))
        if i:
            edges.append((f"c{i-1}", f"c{i}"))
    edges.append((f"c{n-1}", "g"))
    return World(name="corr", labels=labels, edges=tuple(edges), start="s")


W = corridor_world()


def test_zero_noise_equals_noise_free():
    a = navigate(W, LabelPreferencePolicy(), seed=3)
    b = navigate(W, LabelPreferencePolicy(), seed=3, noise=0.0, strategy=0)
    assert a.path == b.path and b.observations == 0 and b.inconsistencies == 0


def test_noisy_runs_terminate_and_count_inconsistencies():
    tot = {0: [], 1: []}
    for strategy in (0, 1):
        for seed in range(40):
            res = navigate(W, LabelPreferencePolicy(), seed=seed, noise=0.4, strategy=strategy, max_steps=500)
            assert res.reached
            assert res.observations > 0
            tot[strategy].append(res)
            backs = [d for d in res.trace if d.reason == "inconsistent-back"]
            if strategy == 1:
                assert not backs
            else:
                assert len(backs) <= res.inconsistencies
    assert sum(r.inconsistencies for r in tot[0]) > 0
    assert any(d.reason == "inconsistent-back" for r in tot[0] for d in r.trace)
    # observed flip rate inside the executor
    obs = sum(r.observations for r in tot[1]); fl = sum(r.flips for r in tot[1])
    assert abs(fl / obs - 0.4) < 0.05


def test_strategy1_not_worse_than_strategy0_on_average():
    mean = {}
    for strategy in (0, 1):
        mean[strategy] = np.mean([navigate(W, LabelPreferencePolicy(), seed=s, noise=0.3,
                                           strategy=strategy, max_steps=500).steps for s in range(60)])
    assert mean[1] <= mean[0]


def test_noise_determinism():
    a = navigate(W, LabelPreferencePolicy(), seed=11, noise=0.5, strategy=0)
    b = navigate(W, LabelPreferencePolicy(), seed=11, noise=0.5, strategy=0)
    assert a.path == b.path and a.flips == b.flips
