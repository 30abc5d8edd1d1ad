"""The child side of the fuzz harness: run ``relnav.cli.main(argv)`` in-process.

File descriptors 1 and 2 are redirected to files for the duration of a case, so
output written by SWI-Prolog (which bypasses ``sys.stdout``) is captured as well.
The pipe to the parent uses other descriptors.
"""
from __future__ import annotations

import io
import os
import sys
import tempfile
import traceback


def _run(argv: list[str], cwd: str) -> dict:
    from relnav import cli

    out = tempfile.TemporaryFile()
    err = tempfile.TemporaryFile()
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    os.dup2(out.fileno(), 1)
    os.dup2(err.fileno(), 2)
    old_cwd = os.getcwd()
    result: dict = {"status": "returned", "code": None, "traceback": None}
    try:
        os.chdir(cwd)
        try:
            result["code"] = cli.main(argv)
        except SystemExit as exc:          # argparse
            result["code"] = exc.code if isinstance(exc.code, int) else 2
        except BaseException as exc:       # noqa: BLE001 - every escape is a finding
            result["status"] = "exception"
            result["traceback"] = "".join(traceback.format_exception(exc))[-4000:]
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        except Exception:                  # noqa: BLE001 - a closed stream is reported below
            pass
        os.chdir(old_cwd)
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(saved[0])
        os.close(saved[1])
    for key, fh in (("stdout", out), ("stderr", err)):
        fh.seek(0)
        result[key] = fh.read(200_000).decode("utf-8", "replace")
        fh.close()
    return result


def serve(conn, bridge_seconds: float | None = None) -> None:
    """Answer cases from ``conn`` until it sends ``None``.

    ``bridge_seconds`` sets the bridge's wall-clock limit per Prolog call
    (``RELNAV_TIME_LIMIT``) for this worker, so that a case that sleeps ends as an error
    well within the harness's own time limit instead of counting as a hang."""
    if bridge_seconds is not None:
        os.environ["RELNAV_TIME_LIMIT"] = f"{bridge_seconds:g}"
    import relnav.cli  # noqa: F401 - warm start: import once, not per case
    conn.send("ready")
    while True:
        msg = conn.recv()
        if msg is None:
            return
        argv, cwd = msg
        # fresh wrappers on fd 1/2 for every case: one that closes or replaces
        # the streams cannot break the next
        sys.stdout = io.TextIOWrapper(io.FileIO(1, "w", closefd=False), line_buffering=True)
        sys.stderr = io.TextIOWrapper(io.FileIO(2, "w", closefd=False), line_buffering=True)
        conn.send(_run(argv, cwd))
