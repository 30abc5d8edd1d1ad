"""The parent side of the fuzz harness: cases, workers, time limits, classification.

A :class:`Case` is the files it needs (relative paths under a fresh directory), the
``relnav`` arguments (``{d}`` stands for that directory) and what a *clear* error
must name.  A :class:`Pool` keeps long-lived worker processes (:mod:`.worker`), each
running cases in-process through ``relnav.cli.main``; a worker that dies is a
crash, one that does not answer within the time limit is a hang, and both are
replaced.  :func:`classify` turns a worker's answer into one of :data:`OUTCOMES`.
"""
from __future__ import annotations

import atexit
import multiprocessing as mp
import os
import re
import shutil
import signal
import tempfile
import time
from dataclasses import dataclass, field

OUTCOMES = ("success", "clear", "traceback", "crash", "hang", "unclear", "foreign", "wrong")
#: ``foreign``: user code's output reached stdout; ``wrong``: the command succeeded but
#: broke a promise about its output (left a temporary file, replaced a symlink).
BAD = ("traceback", "crash", "hang", "unclear", "foreign", "wrong")

#: Text that user code under test prints; seeing it on stdout means user output
#: reached relnav's output.
MARK = "ZQXJ"

#: Fragments of relnav's or Prolog's internals that a message to a user must not show.
INTERNALS = ("Traceback (most recent call last)", "nb_getval", "functor/3", "world_tsv_line",
             "without an answer", "n_places", "Domain error: `", "Type error: `",
             "Unknown procedure", "relnav_tr:", "pyswip", "StopIteration", "KeyError",
             "ValueError", "TypeError", "AttributeError", "RecursionError")


@dataclass(frozen=True)
class Link:
    """A symbolic link to ``target`` (``{d}`` allowed)."""

    target: str


@dataclass
class Case:
    """One invocation of the CLI on generated files.

    ``files`` maps relative paths to bytes (a file), ``None`` (a directory) or a
    :class:`Link`.  ``subject`` is the path (``{d}/...``) or option (``--x``) a clear
    error must name; ``line`` says the fault has a line, so the error must give
    ``FILE:LINE``; ``forbid`` lists message fragments that would mislead for this case.
    """

    kind: str
    argv: list[str]
    files: dict = field(default_factory=dict)
    subject: str | None = None
    line: bool = False
    forbid: tuple = ()
    note: str = ""
    post: str | None = None   # "symlink": the output path is a link that must survive
    expect: str | None = None  # "error": success means the input was accepted silently

    @property
    def commands(self) -> list[list[str]]:
        """The invocations, run in order while they succeed (``argv`` may be a list of them)."""
        return self.argv if self.argv and isinstance(self.argv[0], list) else [self.argv]

    def describe(self) -> str:
        return f"[{self.kind}] {self.note}: " + " && ".join("relnav " + " ".join(c) for c in self.commands)


@dataclass
class Result:
    case: Case
    outcome: str
    detail: str
    seconds: float


def materialize(case: Case, root: str) -> str:
    d = tempfile.mkdtemp(prefix="case-", dir=root)
    for rel, content in case.files.items():
        p = os.path.join(d, rel)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        if content is None:
            os.makedirs(p, exist_ok=True)
        elif isinstance(content, Link):
            os.symlink(content.target.replace("{d}", d), p)
        else:
            with open(p, "wb") as fh:
                fh.write(content if isinstance(content, bytes) else content.encode("utf-8"))
    return d


def _first_error_line(stderr: str) -> str | None:
    for ln in stderr.splitlines():
        if ln.startswith("relnav: error: ") or re.match(r"^relnav( \S+)*: error: ", ln):
            return ln
    return None


def classify(case: Case, answer: dict, d: str) -> tuple[str, str]:
    """The outcome of ``case`` from the worker's answer (see :data:`OUTCOMES`)."""
    if answer["status"] == "exception":
        return "traceback", answer["traceback"].strip().splitlines()[-1][:300]
    out, err, code = answer["stdout"], answer["stderr"], answer["code"]
    if MARK in out:
        return "foreign", "user output on stdout: " + out[out.index(MARK) - 40 if out.index(MARK) > 40 else 0:][:120]
    if code in (0, 1):
        return "success", f"exit {code}"
    if code != 2:
        return "unclear", f"exit {code}: {err.strip()[-200:]}"
    line = _first_error_line(err)
    if line is None:
        return "unclear", "exit 2 without an error line: " + err.strip()[-200:]
    # "FILE: the code of PRED raised TERM" shows the user's own term, internals and all
    shown = err if " the code of " not in line else err.replace(line, line.split(" raised ", 1)[0])
    for frag in INTERNALS + tuple(case.forbid):
        if frag in shown:
            return "unclear", f"shows {frag!r}: {line[:300]}"
    if case.subject is not None:
        subject = case.subject.replace("{d}", d)
        if subject not in line:
            return "unclear", f"does not name {subject}: {line[:300]}"
        if case.line and not re.search(re.escape(subject) + r":\d+", line):
            return "unclear", f"does not name the line of {subject}: {line[:300]}"
    return "clear", line[:300]


_LIVE: set = set()


@atexit.register
def _kill_live_workers() -> None:
    """Workers never outlive the harness (also when it is stopped by a signal)."""
    for w in list(_LIVE):
        w.kill()


class _Worker:
    def __init__(self, ctx, bridge_seconds: float | None):
        from . import worker

        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=worker.serve, args=(child, bridge_seconds), daemon=True)
        self.proc.start()
        _LIVE.add(self)
        child.close()
        if not self.conn.poll(120) or self.conn.recv() != "ready":
            raise RuntimeError("fuzz worker did not start")
        self.cases = 0

    def kill(self) -> None:
        _LIVE.discard(self)
        if self.proc.is_alive():
            os.kill(self.proc.pid, signal.SIGKILL)
        self.proc.join(5)
        self.conn.close()

    def stop(self) -> None:
        try:
            self.conn.send(None)
            self.proc.join(5)
        except (OSError, EOFError, BrokenPipeError):
            pass
        self.kill()


class Pool:
    """Long-lived workers that run cases under a wall-clock limit.

    ``recycle``: a worker is replaced after that many cases, so state a case leaves
    in the Prolog engine cannot pile up.  ``bridge_seconds``: the bridge's wall-clock
    limit per Prolog call in the workers (well below ``timeout``, so that a bounded
    call is told apart from a hang).
    """

    def __init__(self, timeout: float = 30.0, recycle: int = 300, bridge_seconds: float | None = 8.0):
        self.timeout = timeout
        self.bridge_seconds = bridge_seconds
        self.recycle = recycle
        self.ctx = mp.get_context("spawn")
        self.root = tempfile.mkdtemp(prefix="relnav-fuzz-")
        self._worker: _Worker | None = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        if self._worker is not None:
            self._worker.stop()
            self._worker = None
        shutil.rmtree(self.root, ignore_errors=True)

    def run(self, case: Case) -> Result:
        """Run every command of ``case`` (while they succeed) and classify the outcome."""
        d = materialize(case, self.root)
        before = _listing(d)
        t0 = time.monotonic()
        try:
            for cmd in case.commands:
                res = self._one(case, [a.replace("{d}", d) for a in cmd], d, t0)
                if res.outcome != "success":
                    break
            return _post(case, res, d, before)
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def _one(self, case: Case, argv: list[str], d: str, t0: float) -> Result:
        if self._worker is not None and self._worker.cases >= self.recycle:
            self._worker.stop()
            self._worker = None
        if self._worker is None:
            self._worker = _Worker(self.ctx, self.bridge_seconds)
        w = self._worker
        w.conn.send((argv, d))
        w.cases += 1
        if not w.conn.poll(self.timeout):
            w.kill()
            self._worker = None
            return Result(case, "hang", f"no answer within {self.timeout:g} s", time.monotonic() - t0)
        try:
            answer = w.conn.recv()
        except (EOFError, OSError):
            w.proc.join(5)
            code = w.proc.exitcode
            w.kill()
            self._worker = None
            sig = -code if code is not None and code < 0 else None
            what = f"signal {signal.Signals(sig).name}" if sig else f"exit {code}"
            return Result(case, "crash", f"worker died ({what})", time.monotonic() - t0)
        outcome, detail = classify(case, answer, d)
        return Result(case, outcome, detail, time.monotonic() - t0)


def _listing(d: str) -> set[str]:
    return {os.path.join(r, f) for r, _, fs in os.walk(d) for f in fs}


def _post(case: Case, res: Result, d: str, before: set[str]) -> Result:
    """Promises about the output: no temporary file left behind; a linked output keeps its link."""
    if res.outcome in ("crash", "hang"):
        return res
    left = sorted(p for p in _listing(d) - before if p.endswith(".tmp"))
    if left:
        return Result(case, "wrong", f"left {os.path.relpath(left[0], d)} behind", res.seconds)
    if case.expect == "error" and res.outcome == "success":
        return Result(case, "wrong", "accepted silently (must be rejected)", res.seconds)
    if case.post == "symlink" and res.outcome == "success":
        link = os.path.join(d, "link.pl")
        if not os.path.islink(link):
            return Result(case, "wrong", "replaced the symlink by a regular file", res.seconds)
        with open(os.path.join(d, "real.pl"), "rb") as fh:
            if fh.read() == b"old\n":
                return Result(case, "wrong", "did not write the link's target", res.seconds)
    return res


def run_parallel(cases: list[Case], *, jobs: int = 2, timeout: float = 30.0,
                 bridge_seconds: float | None = 8.0, progress=None) -> list[Result]:
    """Run ``cases`` on ``jobs`` pools in threads (each pool drives one worker process)."""
    import threading

    results: list[Result | None] = [None] * len(cases)
    lock = threading.Lock()
    nxt = [0]

    def loop():
        with Pool(timeout=timeout, bridge_seconds=bridge_seconds) as pool:
            while True:
                with lock:
                    i = nxt[0]
                    nxt[0] += 1
                if i >= len(cases):
                    return
                results[i] = pool.run(cases[i])
                if progress is not None:
                    with lock:
                        progress(results[i])

    threads = [threading.Thread(target=loop, daemon=True) for _ in range(max(1, jobs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results  # type: ignore[return-value]
