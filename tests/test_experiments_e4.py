"""E4's public pieces (configs, setup, policy, run_seed) are those its run uses."""
from __future__ import annotations

import json

from relnav.experiments import e4


def test_setup_gives_the_hotels_and_starts_of_run(tmp_path):
    res = e4.run(tmp_path, seed=3, quick=True)
    data = json.loads((tmp_path / "e4.json").read_text())
    cfg, e3cfg = e4.configs(quick=True)
    hotels, traces, starts = e4.setup(3, cfg, e3cfg)
    assert len(hotels) == len(traces) == cfg["pool"] and len(starts) == cfg["n_hotels"]
    assert [{"name": hotels[h].name, "places": len(hotels[h].labels), "starts": starts[h]}
            for h in range(cfg["n_hotels"])] == data["hotels"]
    assert data["config"] == cfg and res["curves"] == data["curves"]
    # the leave-one-out policy of hotel 0, learned again (the quick configuration caches nothing)
    pol, info = e4.policy(0, hotels, traces, e3cfg)
    assert info["kind"] == data["policy_kind"]
    assert e4.run_seed(3, 0, 1, 2) == e4.run_seed(3, 0, 1, 2) != e4.run_seed(3, 0, 1, 3)
