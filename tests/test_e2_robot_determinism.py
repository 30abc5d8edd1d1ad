"""E2's simulated-robot part gives the same figures for the same seed whatever runs it: the
calling process after any prior use of the global random generators, local processes with
one or two jobs, or a Dask cluster."""
import random

import numpy as np
import pytest

from relnav.experiments import e2
from relnav.experiments.common import use_scheduler
from relnav.navigation import LabelPreferencePolicy
from relnav.sim import drivers

pytest.importorskip("pyrobosim")

WORLD = "office_fig3"
STARTS = ["s", "library", "o", "kitchen"]   # 4 starts x 3 methods: small, and 2 chunks of 2
SEED = 5


def _summary(rows):
    topo = [(m, s, 0, st, ok) for m, s, st, _, _, ok in rows]
    out = e2._robot_summary(rows, 0.0, topo)
    out.pop("seconds")
    return out


def test_robot_rows_do_not_depend_on_prior_global_random_state():
    pol = LabelPreferencePolicy()
    drivers._SIM_CACHE.clear()
    np.random.seed(1)
    random.seed(1)
    a = e2.robot_rows(WORLD, pol, STARTS, SEED, jobs=1)
    np.random.seed(12345)
    np.random.random(1000)
    random.seed(99)
    random.random()
    b = e2.robot_rows(WORLD, pol, STARTS, SEED, jobs=1)          # reuses the cached building
    drivers._SIM_CACHE.clear()
    c = e2.robot_rows(WORLD, pol, STARTS[::-1], SEED, jobs=1)    # another history, built afresh
    assert a == b
    assert [(r[1], r[0]) for r in a] == [(s, m) for s in STARTS for m in e2.ROBOT_METHODS]
    assert sorted(c) == sorted(a)
    assert all(r[5] for r in a)


@pytest.mark.slow
def test_robot_figures_are_the_same_with_one_and_two_jobs_and_on_dask():
    from distributed import LocalCluster

    pol = LabelPreferencePolicy()
    one = e2.robot_rows(WORLD, pol, STARTS, SEED, jobs=1)
    two = e2.robot_rows(WORLD, pol, STARTS, SEED, jobs=2)
    assert two == one                            # the same rows in the same order
    assert _summary(two) == _summary(one)        # hence the same means, to the last bit
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        with use_scheduler(cl.scheduler_address):
            on_dask = e2.robot_rows(WORLD, pol, STARTS, SEED, jobs=2)
    assert on_dask == one
