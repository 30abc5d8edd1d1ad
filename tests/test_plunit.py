"""Run the plunit suites of prolog/tests/ in a plain swipl process."""
import shutil
import subprocess
from pathlib import Path

import pytest

PLT = sorted((Path(__file__).resolve().parent.parent / "prolog" / "tests").glob("*.plt"))


@pytest.mark.skipif(shutil.which("swipl") is None, reason="swipl not installed")
@pytest.mark.parametrize("suite", PLT, ids=[p.stem for p in PLT])
def test_plunit_suite(suite):
    proc = subprocess.run(["swipl", "-g", "run_tests", "-t", "halt", suite.name],
                          cwd=suite.parent, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
