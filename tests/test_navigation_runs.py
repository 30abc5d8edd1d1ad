"""The navigation run library: the method registry, and the CLI's choices agreeing with it."""
import pytest

from relnav.errors import InputError
from relnav.loading import read_world
from relnav.navigation import cli as nav_cli
from relnav.navigation import runs
from relnav.sim import robot


def test_cli_choices_are_the_registry():
    assert set(nav_cli.METHODS) == set(runs.RUNNERS) == set(runs.METHODS)
    assert set(nav_cli.DRIVE_METHODS) == set(robot.METHODS) <= set(runs.RUNNERS)


@pytest.mark.parametrize("method", runs.METHODS)
def test_every_runner_reports_each_place_entered(method):
    w = read_world("hotel_h")
    entered = []
    res = runs.run_method(w, method, "r1", policy=runs.load_policy_file("builtin:label-preference"),
                          seed=3, on_enter=lambda a, b: entered.append((a, b)))
    assert [a for a, _ in entered] == res.path[:-1]
    assert [b for _, b in entered] == res.path[1:]


def test_unknown_method_and_missing_policy():
    w = read_world("hotel_h")
    with pytest.raises(InputError, match="unknown method"):
        runs.run_method(w, "astar", "r1")
    with pytest.raises(InputError, match="needs a policy"):
        runs.run_method(w, "policy", "r1")


def test_compare_runs_the_batched_methods_as_one_run_at_a_time(monkeypatch):
    from relnav.buildings import generate_building
    from relnav.navigation import LabelPreferencePolicy

    w = generate_building(150, seed=4)
    starts = runs.select_starts(w, "all")
    pol = LabelPreferencePolicy()
    fast = runs.compare(w, pol, starts, runs=3, seed=11, max_steps=400)
    monkeypatch.setattr(runs, "BATCH_RUNNERS", {})
    slow = runs.compare(w, pol, starts, runs=3, seed=11, max_steps=400)
    assert fast == slow
    assert fast["lrta"]["runs"] == 3 * len(starts) and fast["random"]["reached"] > 0
