"""The atomic file writer: whole files or nothing, with ordinary permissions."""
import os
import stat

import pytest

from relnav.errors import InputError
from relnav.files import write_atomic


def test_write_atomic_replaces_whole_file_with_umask_permissions(tmp_path):
    old = os.umask(0o022)
    try:
        p = write_atomic(tmp_path / "w.pl", "a.\n")
        assert p.read_text() == "a.\n"
        assert stat.S_IMODE(p.stat().st_mode) == 0o644
        write_atomic(p, b"b.\n")
        assert p.read_text() == "b.\n"
    finally:
        os.umask(old)
    assert [q.name for q in tmp_path.iterdir()] == ["w.pl"]      # no temporary file left


def test_write_atomic_failure_leaves_nothing(tmp_path):
    (tmp_path / "d").mkdir()
    with pytest.raises(InputError, match="is a directory"):
        write_atomic(tmp_path / "d", "x")
    assert [q.name for q in tmp_path.iterdir()] == ["d"] and not list((tmp_path / "d").iterdir())
