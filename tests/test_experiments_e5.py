"""E5 (leave-one-family-out): the quick configuration end to end, its JSON layout, the targets
as computed from the runs, determinism across local processes and a Dask LocalCluster."""

import json

import numpy as np
import pytest

from relnav.buildings.families import FAMILIES
from relnav.experiments import e5
from relnav.experiments.common import strip_timing

METHODS = ("optimal", "policy", "policy_paper", "lrta")


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("e5")
    res = e5.run(out, seed=0, jobs=1, quick=True)
    return out, res, json.loads((out / "e5.json").read_text(encoding="utf-8"))


def test_outputs_and_layout(quick):
    out, res, data = quick
    for f in ("e5.md", "e5.png", "e5_run.png"):
        assert (out / f).stat().st_size > 0
    assert list(data["families"]) == list(FAMILIES)
    for fam, st in data["families"].items():
        for m in METHODS:
            assert set(st[m]) >= {"mean", "sd"}
            assert st[m]["runs"] == e5.QUICK["n_test"] * e5.QUICK["restarts"] * e5.QUICK["runs"]
        assert st["optimal"]["mean"] <= min(st[m]["mean"] for m in METHODS)
        assert st["optimal"]["reached"] == st["optimal"]["runs"]
    md = (out / "e5.md").read_text(encoding="utf-8")
    assert md.count("PASS") + md.count("FAIL") >= 3
    assert res["headline"]


def test_statistics_are_those_of_the_runs(quick):
    _, _, data = quick
    for fam, rows in data["runs"].items():
        for m in METHODS:
            steps = [r[4] for r in rows if r[0] == m]
            assert data["families"][fam][m]["mean"] == pytest.approx(np.mean(steps))
        # every method ran from the same starts
        starts = {m: [r[3] for r in rows if r[0] == m] for m in METHODS}
        assert all(s == starts["optimal"] for s in starts.values())
        assert sorted(set(starts["optimal"])) == sorted({s for ss in data["starts"][fam] for s in ss})
    ratios = [v["policy"]["mean"] / v["lrta"]["mean"] for v in data["families"].values()]
    t = data["targets"]
    assert t["median_policy_over_lrta"]["value"] == pytest.approx(float(np.median(ratios)))
    assert t["median_policy_over_lrta"]["pass"] == (float(np.median(ratios)) <= 0.5)
    ok = [f for f, v in data["families"].items() if v["policy"]["mean"] <= v["lrta"]["mean"]]
    assert t["policy_le_lrta_every_family"]["families_ok"] == len(ok)


def test_held_out_family_is_not_trained_on(quick):
    _, _, data = quick
    total = sum(len(b["train"]) for b in data["buildings"].values())
    assert total == len(FAMILIES) * e5.QUICK["n_train"]
    # each fold's examples come from the other families' buildings only: the folds differ
    assert len(set(data["examples"].values())) > 1


@pytest.mark.slow
def test_same_json_on_processes_and_on_a_dask_cluster(tmp_path, quick):
    from distributed import LocalCluster

    _, _, here = quick
    e5.run(tmp_path / "procs", seed=0, jobs=2, quick=True)
    procs = json.loads((tmp_path / "procs" / "e5.json").read_text(encoding="utf-8"))
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        e5.run(tmp_path / "dask", seed=0, jobs=1, quick=True, scheduler=cl.scheduler_address)
    on_dask = json.loads((tmp_path / "dask" / "e5.json").read_text(encoding="utf-8"))
    assert strip_timing(procs) == strip_timing(here)
    assert strip_timing(on_dask) == strip_timing(here)


def test_measure_repeats_the_protocol_in_process(quick):
    """e5.measure (for trying an executor on a few families) runs exactly run()'s protocol."""
    _, _, data = quick
    fams = ["foyer", "hotel"]
    for name, method in (("bounded", "policy"), ("paper", "policy_paper")):
        got = e5.measure(e5.executor(name), seed=0, held_out=fams, quick=True)
        assert list(got["families"]) == fams
        for f in fams:
            want = data["families"][f]
            assert got["families"][f]["policy"] == pytest.approx(want[method]["mean"])
            assert got["families"][f]["lrta"] == pytest.approx(want["lrta"]["mean"])
            assert got["families"][f]["optimal"] == pytest.approx(want["optimal"]["mean"])
        assert got["median_policy_over_lrta"] == pytest.approx(
            float(np.median([data["families"][f][method]["mean"] / data["families"][f]["lrta"]["mean"]
                             for f in fams])))


def test_measure_names_an_unknown_family():
    from relnav.errors import InputError

    with pytest.raises(InputError, match="no_such_family"):
        e5.measure(held_out=["no_such_family"], quick=True)
