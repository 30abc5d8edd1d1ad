"""The shipped default policy: it loads, navigates unseen buildings, and is what its build learns."""

import pytest

from relnav.buildings.families import FAMILIES, generate_family
from relnav.navigation import lrta_star, navigate, optimal_steps
from relnav.policies import default_policy_path


def _load():
    from relnav.navigation.runs import load_policy_file

    return load_policy_file(default_policy_path())


def test_default_policy_is_package_data():
    p = default_policy_path()
    assert p.is_file() and p.suffix == ".pl"
    assert "policy_action" in p.read_text(encoding="utf-8")


def test_default_policy_navigates_every_family():
    pol = _load()
    total_pol = total_lrta = 0
    for k, name in enumerate(FAMILIES):
        w = generate_family(name, places=22, seed=100 + k)     # not a training building
        res = navigate(w, pol, w.start, seed=k)
        assert res.reached, name
        assert res.steps >= optimal_steps(w)[w.start]
        total_pol += res.steps
        total_lrta += lrta_star(w, w.start, seed=k).steps
    assert total_pol < total_lrta


@pytest.mark.slow
def test_default_policy_is_what_the_build_learns(tmp_path):
    from relnav.navigation.runs import load_policy_file
    from relnav.policies.build import build

    fresh = load_policy_file(build(tmp_path / "default.pl"))
    shipped = _load()
    assert sorted(fresh.rules.values()) == sorted(shipped.rules.values()), \
        "the shipped default policy is stale: run python -m relnav.policies.build"
