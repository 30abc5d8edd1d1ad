"""GraphML conformance of ``relnav import graph`` (relnav.buildings.graphml), construct by
construct from the GraphML primer and schema and yEd's GraphML extension."""
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import pytest

from relnav.buildings import BuildingImportWarning
from relnav.buildings.graphio import import_graphml
from relnav.errors import InputError

DATA = Path(__file__).parent / "data" / "graphml"
HEAD = ('<?xml version="1.0" encoding="UTF-8"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns" '
        'xmlns:y="http://www.yworks.com/xml/graphml">\n')


def _file(tmp_path, body, name="g.graphml"):
    f = tmp_path / name
    f.write_text(HEAD + textwrap.dedent(body) + "</graphml>\n")
    return f


def _read(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)
        return import_graphml(path)


def test_the_cli_prints_foreign_warnings_once_and_ends():
    """A non-relnav warning raised during an import is shown once; showing it while the
    warnings are still recorded would record it again, without end."""
    code = ("import warnings, sys\n"
            "from relnav.buildings.cli import _report_warnings\n"
            "with _report_warnings():\n"
            "    warnings.warn('from a library', UserWarning)\n"
            "print('done')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout == "done\n"
    assert r.stderr.count("UserWarning: from a library") == 1
