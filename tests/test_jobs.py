"""Experiment jobs through one interface (``pool_map``): the calling process, local processes
and a Dask cluster give the same results for the same seeds."""

import pytest

from relnav.buildings.families import generate_family
from relnav.experiments.common import pool_map, use_scheduler
from relnav.experiments.e5 import trace_task


def _tasks():
    ws = [generate_family(f, places=13, seed=i) for i, f in enumerate(("hotel", "foyer", "atrium", "campus"))]
    return [(w, 7 + i, 3) for i, w in enumerate(ws)]


def test_processes_match_the_calling_process():
    tasks = _tasks()
    here = pool_map(trace_task, tasks, jobs=1, progress=False)
    procs = pool_map(trace_task, tasks, jobs=2, progress=False)
    assert here == procs
    assert [t[0].world for t in here] == [t[0].name for t in tasks]   # task order kept
    assert all(len(ts) > 0 for ts in here)


def test_no_tasks_need_no_cluster():
    assert pool_map(trace_task, [], jobs=2, scheduler="tcp://127.0.0.1:9") == []


@pytest.mark.slow
def test_dask_local_cluster_matches_local_processes():
    from distributed import LocalCluster

    tasks = _tasks()
    here = pool_map(trace_task, tasks, jobs=1, progress=False)
    # two threads per worker: relnav tasks must still run one at a time on one thread per process
    with LocalCluster(n_workers=2, threads_per_worker=2, processes=True, dashboard_address=None) as cl:
        on_dask = pool_map(trace_task, tasks, scheduler=cl.scheduler_address, progress=False)
        with use_scheduler(cl.scheduler_address):
            ambient = pool_map(trace_task, tasks, jobs=1, progress=False)
    assert on_dask == here
    assert ambient == here
