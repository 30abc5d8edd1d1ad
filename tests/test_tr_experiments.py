"""N1 / N2 drivers in their quick configuration (smoke tests; numbers not meaningful)."""
import json

import pytest

pytest.importorskip("relnav.bridge")


@pytest.mark.slow
def test_n1_quick(tmp_path):
    from relnav.experiments import n1
    s = n1.run(tmp_path, seed=0, quick=True)
    assert s["results"]["hand-written"]["success"] == 1.0
    assert s["hand_written_check"] == {"regression_ok": True, "complete": True}
    for f in ("n1.md", "n1.json", "n1_trajectories.png", "n1_box.pl"):
        assert (tmp_path / f).exists()
    assert json.loads((tmp_path / "n1.json").read_text())["experiment"] == "N1"


@pytest.mark.slow
def test_n2_quick(tmp_path):
    from relnav.experiments import n2
    s = n2.run(tmp_path, seed=0, quick=True)
    assert s["results"]["hand-written / k=1"]["success"] == 1.0
    for f in ("n2.md", "n2.json", "n2_trajectories.png"):
        assert (tmp_path / f).exists()
