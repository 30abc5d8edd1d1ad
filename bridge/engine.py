"""The one narrow door between Python and SWI-Prolog.

:class:`Engine` is the only code in relnav that talks to pyswip.  It loads
the package's core Prolog modules at start (the others when a call first names
them, compiled ``.qlf`` files from a cache when it can), and answers goals given as Prolog text with
Python values passed as *bindings* (written by :func:`relnav.prolog_text.term`,
never pasted into the goal); :meth:`Engine.apply` calls one predicate with
values put through the C interface, for calls made at every step of a run.
Every call:

* runs under an inference limit (``call_with_inference_limit/3``) and a
  wall-clock limit (sleeping costs no inferences; a watchdog thread signals a
  call past its deadline, see :func:`_watch`); exceeding either
  raises :class:`~relnav.errors.ResourceLimitError` naming the limit.  The
  defaults are :data:`DEFAULT_INFERENCE_LIMIT` and :data:`DEFAULT_TIME_LIMIT`
  seconds, overridden by the environment variables ``RELNAV_INFERENCE_LIMIT``
  and ``RELNAV_TIME_LIMIT`` (``0`` or ``inf``: no wall-clock limit) and by the
  :class:`Engine` arguments;
* is contained: nothing Prolog prints during the call reaches the process's
  output (current output is captured and dropped, ``user_output`` and
  ``user_error`` point to a null stream, messages are silenced), and
  ``halt/0,1`` cannot end the process;
* catches Prolog exceptions on the Prolog side and raises them by their kind:
  :class:`~relnav.errors.InputError` / :class:`~relnav.errors.UnsafeInputError`
  for relnav's own file errors (with file and line),
  :class:`~relnav.errors.UserCodeError` for an exception (or ``abort``,
  ``halt``) raised by the code of a user's file, naming that file and the
  predicate, :class:`~relnav.errors.PrologError` for anything else;
* returns plain Python values decoded from one JSON answer text (any nesting
  depth: deep subterms arrive flat and are rebuilt without recursion), and
  always closes its query (``finally``).

SWI-Prolog is embedded once per process, so there is one engine per process
(:func:`get_engine`); worker processes build their own.
"""
from __future__ import annotations

import importlib.resources
import itertools
import json
import math
import os
import signal
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

from relnav.errors import (InputError, PrologError, ResourceLimitError, UnsafeInputError,
                           UserCodeError)
from relnav.prolog_text import Compound, String, json_term_hook, term

#: The package's Prolog modules (package data of ``relnav.prolog``).
PROLOG_DIR = Path(str(importlib.resources.files("relnav.prolog")))

#: Prolog modules loaded at start-up, in dependency order; every other module
#: file in the prolog directory is loaded when a call first names it.
CORE_MODULES = ("relnav_bridge.pl", "relnav_read.pl", "relnav_data_lib.pl")

#: Inferences one bridge call may use (``RELNAV_INFERENCE_LIMIT`` overrides it).
DEFAULT_INFERENCE_LIMIT = 200_000_000
#: Seconds of wall-clock time one bridge call may take (``RELNAV_TIME_LIMIT``
#: overrides it; ``0`` or ``inf`` means no wall-clock limit).
DEFAULT_TIME_LIMIT = 300.0


def _env_number(name: str, default: float, cast):
    text = os.environ.get(name)
    if text is None or not text.strip():
        return default
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"environment variable {name}={text!r} is not a number") from None
    if value != value or value < 0:
        raise InputError(f"environment variable {name}={text!r} must be a number >= 0")
    return math.inf if value == math.inf else cast(value)


def default_limits() -> tuple[int, float | None]:
    """``(inferences, seconds)`` of a bridge call: the defaults, or the environment's."""
    inf = _env_number("RELNAV_INFERENCE_LIMIT", DEFAULT_INFERENCE_LIMIT, int)
    if inf == math.inf:
        raise InputError("RELNAV_INFERENCE_LIMIT must be finite")
    secs = _env_number("RELNAV_TIME_LIMIT", DEFAULT_TIME_LIMIT, float)
    return int(inf), (None if secs in (0, math.inf) else float(secs))


@dataclass(frozen=True)
class ReadTerm:
    """One clause of a data file: decoded ``term``, its ``line`` and its Prolog ``text``."""

    term: Any
    line: int
    text: str


_lock = threading.Lock()
_engine: "Engine | None" = None

_READY = "complete"
_LOCK = "compiling.lock"


def _module_cache(files: list[Path], version: str) -> Path | None:
    """The cache directory of the compiled modules for these sources and this Prolog,
    or ``None`` when there is no usable cache."""
    import hashlib

    root = os.environ.get("RELNAV_CACHE_DIR")
    if root is None:
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        root = os.path.join(base, "relnav")
    if not root:
        return None
    h = hashlib.sha256(f"swipl {version}\n".encode())
    for f in files:
        h.update(f.name.encode() + b"\0" + f.read_bytes() + b"\0")
    path = Path(root) / f"prolog-{h.hexdigest()[:16]}"
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return path


def _lock_cache(cache: Path) -> int | None:
    """A lock on compiling into ``cache`` (a file descriptor), or ``None`` if another
    process holds it (one left behind for more than two minutes is broken)."""
    lock = cache / _LOCK
    for _ in range(2):
        try:
            return os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            try:
                if time.time() - lock.stat().st_mtime < 120:
                    return None
                lock.unlink()
            except OSError:
                return None
        except OSError:
            return None
    return None

#: Seconds between two looks of the watchdog at the running call's deadline (the
#: wall-clock limit is enforced to about this precision).
_WATCH_PERIOD = 0.05
_SIGUSR1 = 10          # the Prolog signal usr1 (relnav_bridge:time_up/1 handles it)


def _watch(engine: "Engine") -> None:
    """The watchdog thread: once the running call is past its deadline, raise the Prolog
    signal ``usr1`` in its thread (``PL_thread_raise``: Prolog then throws the limit
    error at its next check) and send that thread a SIGALRM, which interrupts a
    blocking wait such as ``sleep/1`` (pyswip starts Prolog without signal handling of
    its own, so nothing else would wake it).  Repeated while the call runs on."""
    raise_signal = engine._c.thread_raise
    while True:
        deadline = engine._deadline
        now = time.monotonic()
        if deadline and now >= deadline:
            raise_signal(engine._ptid, _SIGUSR1)
            if engine._kick and engine._caller:
                try:
                    signal.pthread_kill(engine._caller, signal.SIGALRM)
                except (ProcessLookupError, OSError):
                    pass
            time.sleep(_WATCH_PERIOD)
        else:
            time.sleep(_WATCH_PERIOD if not deadline else min(_WATCH_PERIOD, deadline - now))


def _kick_handler(signum, frame) -> None:
    """SIGALRM sent by the watchdog: nothing to do in Python (see :func:`_install_kick`)."""


def _install_kick() -> bool:
    """Whether calls can be woken from a blocking wait (``sleep/1``) at their wall-clock limit.

    A Prolog signal is only handled when Prolog next checks for interrupts, which a
    blocking wait never does; a SIGALRM delivered to the waiting thread interrupts the
    wait.  That needs a SIGALRM handler (a no-op) installed from the main thread, so
    it is used only when SIGALRM is free (no handler of the application's); without
    it a blocking wait ends the call when the wait returns.
    """
    if threading.current_thread() is not threading.main_thread():
        return False
    try:
        current = signal.getsignal(signal.SIGALRM)
        if current is _kick_handler:
            return True
        if current not in (signal.SIG_DFL, None):
            return False
        signal.signal(signal.SIGALRM, _kick_handler)
        signal.siginterrupt(signal.SIGALRM, True)
        return True
    except (ValueError, OSError, AttributeError):
        return False


def boot_prolog() -> None:
    """Start the embedded SWI-Prolog without loading relnav's modules: the floor that the
    start-up benchmark (``bench/bench_startup.py``) compares relnav's engine with."""
    import pyswip  # noqa: F401  (importing pyswip boots SWI-Prolog)


def get_engine() -> "Engine":
    """The process-wide engine (created on first use)."""
    global _engine
    with _lock:
        if _engine is None or _engine._pid != os.getpid():
            _engine = Engine()
        return _engine


class Engine:
    """An embedded SWI-Prolog with relnav's modules loaded.

    ``inference_limit`` bounds every call unless a call passes its own
    ``limit``; ``time_limit`` (seconds; ``0`` or ``math.inf`` for no limit)
    bounds the wall-clock time of every call.  Both default (``None``) to
    :func:`default_limits`.
    """

    _counter = itertools.count()

    def __init__(self, inference_limit: int | None = None, time_limit: Any = None):
        from pyswip import Prolog  # the only pyswip import in relnav

        inf0, secs0 = default_limits()
        self._prolog = Prolog()
        self._pid = os.getpid()
        self._cwd = os.getcwd()
        self._c = _CCall()
        self.inference_limit = inf0 if inference_limit is None else int(inference_limit)
        self.time_limit = secs0 if time_limit is None else time_limit
        self._kick = _install_kick()
        self._deadline = 0.0                  # monotonic deadline of the running call, or 0
        self._caller = 0                      # Python thread ident of the running call
        self._ptid = 1                        # and its Prolog thread id
        self._watchdog: threading.Thread | None = None
        self._raw("set_prolog_flag(verbose_load, silent)")
        self._lazy: dict[str, Path] = {}      # module name -> file, loaded on first use
        files = [PROLOG_DIR / f for f in CORE_MODULES]
        files += sorted(p for p in PROLOG_DIR.glob("*.pl") if p.name not in CORE_MODULES)
        self._load_modules(files)

    def _load_modules(self, files: list[Path]) -> None:
        """Load relnav's Prolog modules, compiled (``.qlf``) from the cache when possible.

        The compiled modules live in ``$RELNAV_CACHE_DIR`` (default
        ``~/.cache/relnav``; empty: no cache) under a key of the module sources and
        the SWI-Prolog version, so a changed source or Prolog is compiled afresh.
        The first process to need a key compiles the modules there while loading
        them (``qcompile/1``); a process that finds another one compiling, or no
        writable cache, loads the sources.  Loading compiled modules skips
        compiling relnav's clauses, about a third of consulting them.
        """
        version = str(self._raw("current_prolog_flag(version, V)")[0]["V"])
        cache = _module_cache(files, version)
        if cache is not None and (cache / _READY).exists():
            self._load_lazily([cache / f.stem for f in files])
            return
        lock = _lock_cache(cache) if cache is not None else None
        if lock is None:
            self._load_lazily(files)
            return
        try:
            for f in files:
                (cache / f.name).write_bytes(f.read_bytes())
        except OSError:
            os.close(lock)
            self._load_lazily(files)
            return
        try:
            compiled = True
            for f in files:
                if compiled:
                    try:
                        self._raw(f"qcompile({term(str(cache / f.name))})")
                        continue
                    except PrologError:          # e.g. the cache filled up: go on from source
                        compiled = False
                self._raw(f"use_module({term(str(cache / f.name))})")
            if compiled:
                (cache / _READY).write_text(version + "\n")
        finally:
            os.close(lock)
            try:
                os.unlink(cache / _LOCK)
            except OSError:
                pass

    def _load_lazily(self, paths: list[Path]) -> None:
        """Load the core modules now and every other one when a call first names it.

        A call names a module by writing ``relnav_x:`` in its goal text or by
        :meth:`apply` on it; relnav's Prolog modules refer to each other only
        through the core modules, so that is the only way to reach them.
        """
        core = {Path(c).stem for c in CORE_MODULES}
        for path in paths:
            if path.stem in core:
                self._raw(f"use_module({term(str(path))})")
            else:
                self._lazy[path.stem] = path

    def _need(self, text: str) -> None:
        """Load the lazily loaded modules ``text`` names (see :meth:`_load_lazily`)."""
        for name in [n for n in self._lazy if n in text]:
            self._raw(f"use_module({term(str(self._lazy.pop(name)))})")

    # -- low level -------------------------------------------------------------
    def _raw(self, text: str) -> list[dict]:
        """Run trusted, constant goal text directly through pyswip (start-up only)."""
        q = self._prolog.query(text, catcherrors=True)
        try:
            return list(q)
        except Exception as exc:  # pyswip raises PrologError of its own
            raise PrologError(f"Prolog start-up goal failed: {text}: {exc}") from None
        finally:
            q.close()

    @property
    def time_limit(self) -> float | None:
        """Wall-clock seconds one call may take (``None``: no limit)."""
        return self._secs or None

    @time_limit.setter
    def time_limit(self, seconds: float | None) -> None:
        if seconds is None or seconds == math.inf or seconds == 0:
            self._secs = 0.0
            return
        seconds = float(seconds)
        if not seconds > 0:
            raise ValueError(f"time_limit must be > 0 seconds or None, not {seconds!r}")
        self._secs = seconds

    def _arm(self, seconds: float) -> None:
        """Set the deadline of the call about to run (the watchdog enforces it)."""
        if self._watchdog is None:
            self._watchdog = threading.Thread(target=_watch, args=(self,),
                                              name="relnav-bridge-watchdog", daemon=True)
            self._watchdog.start()
        self._caller = threading.get_ident()
        self._ptid = self._c.prolog_thread()
        self._deadline = time.monotonic() + seconds

    def _call(self, pred: str, module: str, goal: str, bindings: Mapping[str, Any],
              extra: str, limit: int | None) -> Any:
        lim = self.inference_limit if limit is None else int(limit)
        cwd = os.getcwd()
        if cwd != self._cwd:
            # SWI-Prolog keeps a working directory of its own: follow Python's, so that the
            # relative file names a caller passes mean what they mean to the caller.
            self._raw(f"working_directory(_, {term(cwd)})")
            self._cwd = cwd
        pairs = "[" + ", ".join(f"bind({term(k)}, {term(v)})" for k, v in bindings.items()) + "]"
        text = f"{pred}({term(module)}, {term(String(goal))}, {pairs}, {extra}limits({lim}, {self._secs!r}))"
        if self._lazy:
            self._need(module + ":" + goal)
        if self._secs:
            self._arm(self._secs)
            try:
                raw = self._c.call_text(text)
            finally:
                self._deadline = 0.0
        else:
            raw = self._c.call_text(text)
        return _answer(raw, goal)

    # -- queries -----------------------------------------------------------------
    def query(self, goal: str, *, module: str = "user", limit: int | None = None,
              max_answers: int | None = None, **bindings: Any) -> list[dict[str, Any]]:
        """All answers of ``module:goal`` as dicts of the goal's free named variables.

        Variables named in ``bindings`` are bound to the given Python values
        before the call; variables whose names start with ``_`` are not reported.
        """
        extra = ("inf" if max_answers is None else str(int(max_answers))) + ", "
        rows = self._call("bridge_solve", module, goal, bindings, extra, limit)
        return rows

    def once(self, goal: str, *, module: str = "user", limit: int | None = None,
             **bindings: Any) -> dict[str, Any] | None:
        """The first answer of the goal, or ``None`` when it fails."""
        rows = self.query(goal, module=module, limit=limit, max_answers=1, **bindings)
        return rows[0] if rows else None

    def holds(self, goal: str, *, module: str = "user", limit: int | None = None,
              **bindings: Any) -> bool:
        """Whether the goal has a solution."""
        return self.once(goal, module=module, limit=limit, **bindings) is not None

    def count(self, goal: str, *, module: str = "user", limit: int | None = None,
              **bindings: Any) -> int:
        """The number of solutions of the goal (``aggregate_all(count, ...)``)."""
        return int(self._call("bridge_count", module, goal, bindings, "", limit))

    def ids(self, goal: str, var: str, *, module: str = "user", limit: int | None = None,
            **bindings: Any):
        """The integer bindings of ``var`` over all answers, as a numpy int64 array, in one call."""
        import numpy as np

        row = self.once(f"findall({var}, ({goal}), Ids__)", module=module, limit=limit, **bindings)
        ids = row["Ids__"] if row else []
        if not all(isinstance(i, int) for i in ids):
            raise PrologError(f"ids(): {var} is not always bound to an integer in {goal}")
        return np.asarray(ids, dtype=np.int64)

    def value(self, goal: str, var: str, *, module: str = "user", limit: int | None = None,
              **bindings: Any) -> Any:
        """The binding of ``var`` in the first answer; :class:`PrologError` if the goal fails."""
        row = self.once(goal, module=module, limit=limit, **bindings)
        if row is None:
            raise PrologError(f"goal failed: {goal}")
        return row[var]

    def apply(self, module: str, name: str, args: Iterable[Any] = (), *,
              limit: int | None = None, memo: dict | None = None) -> Any:
        """``Out`` of one call ``module:name(Arg1, ..., ArgN, Out)``, without a goal text to parse.

        Each argument is an atom (``str``), a string (:class:`String`), an
        ``int``, a finite ``float``, a list of such values, or a
        :class:`Compound` (put from its quoted text, so only compounds are
        parsed), put into Prolog through the C interface; the call runs once
        under the limits, and its failure raises :class:`PrologError`.
        This is the path for calls repeated thousands of times per run: it
        costs about half of :meth:`once`.

        ``memo`` (a dict the caller keeps) maps answer texts to their decoded
        values, for a call whose answers repeat (an interpreter tick): an answer
        seen before is not decoded again, and the caller gets the *same* object,
        which it must not change.
        """
        lim = self.inference_limit if limit is None else int(limit)
        if module in self._lazy:
            self._need(module)
        secs = self._secs
        if secs:
            self._arm(secs)
            try:
                raw = self._c.call_apply(module, name, list(args), lim, secs)
            finally:
                self._deadline = 0.0
        else:
            raw = self._c.call_apply(module, name, list(args), lim, secs)
        if memo is None:
            return _answer(raw, f"{module}:{name}")
        hit = memo.get(raw)
        if hit is None:
            hit = _answer(raw, f"{module}:{name}")
            if len(memo) >= 10_000:
                memo.clear()
            memo[raw] = hit
        return hit

    def pyswip_round_trip(self) -> None:
        """One trivial query (``X = 1``) through pyswip's own ``Prolog.query``: the baseline the
        benchmarks compare relnav's calls with."""
        q = self._prolog.query("X = 1")
        try:
            list(q)
        finally:
            q.close()

    # -- modules and facts -------------------------------------------------------------
    def new_module(self, prefix: str = "m") -> str:
        """A fresh, empty data module that sees only ``system`` (never ``user``)."""
        name = f"relnav_{prefix}_{os.getpid()}_{next(self._counter)}"
        self.once("relnav_bridge:data_module(M)", M=name)
        return name

    def add_facts(self, module: str, facts: Iterable[Any]) -> None:
        """Add facts (Compound terms or atoms as ``str``) to ``module`` in one call."""
        self.once("relnav_bridge:add_module_facts(M, Fs)", M=module, Fs=list(facts))

    def set_facts(self, module: str, facts: Iterable[Any]) -> None:
        """Replace every fact the bridge added to ``module`` by ``facts``, in one call."""
        self.once("relnav_bridge:set_module_facts(M, Fs)", M=module, Fs=list(facts))

    def clear_module(self, module: str) -> None:
        """Remove every fact or clause the bridge added to ``module``."""
        self.once("relnav_bridge:clear_module_facts(M)", M=module)

    # -- safe reading ------------------------------------------------------------------
    def read_file(self, path: str | os.PathLike, *, allow_clauses: bool = False,
                  allowed: Iterable[tuple[str, int]] = (), check_bodies: bool = True,
                  policy_module: bool = False, max_depth: int | None = None,
                  max_size: int | None = None,
                  max_integer_digits: int | None = None) -> list[ReadTerm]:
        """Read a data file term by term without running anything in it.

        Directives and code-changing clauses raise :class:`UnsafeInputError`;
        syntax errors :class:`InputError`; both name file and line.  With
        ``allow_clauses``, rule bodies may call the ``allowed`` predicates
        (name, arity) and safe built-ins only (unless ``check_bodies`` is
        false, for a first pass that only collects declarations).  With
        ``policy_module`` (policy files only), the first term may be the file's
        ``:- module(Name, [Name/Arity, ...])`` directive: it is checked (every
        export defined in the file) and left out of the terms; a module
        directive anywhere else is still rejected.

        ``max_depth``, ``max_size`` and ``max_integer_digits`` override the reader's
        bounds on a clause (nesting depth, size in cells, digits of an integer; the
        defaults are ``relnav_read:read_limit/2``'s, 1,000, 1,000,000 and 1,000); a
        clause over a bound is an :class:`InputError` naming file and line.  Python's
        decoding handles depths up to :data:`relnav.prolog_text.MAX_TERM_DEPTH`, so
        ``max_depth`` may not exceed it.
        """
        opts = self._read_options(allow_clauses, allowed, check_bodies, policy_module,
                                  _bounds(max_depth, max_size, max_integer_digits))
        rows = self.query("relnav_read:read_data_file(F, Os, _Ts), member(t(T, L, X), _Ts)",
                          F=str(Path(path)), Os=opts)
        return [ReadTerm(r["T"], int(r["L"]), str(r["X"])) for r in rows]

    def read_text(self, text: str, *, name: str = "<text>", allow_clauses: bool = False,
                  allowed: Iterable[tuple[str, int]] = (),
                  policy_module: bool = False, max_depth: int | None = None,
                  max_size: int | None = None,
                  max_integer_digits: int | None = None) -> list[ReadTerm]:
        """As :meth:`read_file` on the string ``text`` (``name`` appears in errors)."""
        opts = self._read_options(allow_clauses, allowed, policy_module=policy_module,
                                  bounds=_bounds(max_depth, max_size, max_integer_digits))
        rows = self.query("relnav_read:read_data_text(S, N, Os, _Ts), member(t(T, L, X), _Ts)",
                          S=String(text), N=name, Os=opts)
        return [ReadTerm(r["T"], int(r["L"]), str(r["X"])) for r in rows]

    def load_clauses(self, module: str, path: str | os.PathLike, *, allow_clauses: bool = True,
                     allowed: Iterable[tuple[str, int]] = (),
                     vocabulary: Iterable[tuple[str, int]] | None = None,
                     policy_module: bool = False, max_depth: int | None = None,
                     max_size: int | None = None,
                     max_integer_digits: int | None = None) -> None:
        """Check a data file as :meth:`read_file` does and add its clauses to ``module``.

        All or nothing: on any error nothing of the file is added.  ``policy_module``
        and the bounds as for :meth:`read_file` (the directive's module name is
        ignored: the clauses go into ``module``).
        """
        opts = self._read_options(allow_clauses, allowed, policy_module=policy_module,
                                  bounds=_bounds(max_depth, max_size, max_integer_digits))
        if vocabulary is not None:
            opts.append(Compound("vocabulary", ([Compound("/", (n, a)) for n, a in vocabulary],)))
        self.once("relnav_read:load_data_file(F, M, Os), relnav_bridge:note_data_file(M, F)",
                  F=str(Path(path)), M=module, Os=opts)

    def note_file(self, module: str, path: str | os.PathLike) -> None:
        """Record that the clauses of data module ``module`` come from ``path``, so that an
        exception raised by that code names the file (:meth:`load_clauses` does it itself)."""
        self.once("relnav_bridge:note_data_file(M, F)", M=module, F=str(Path(path)))

    @staticmethod
    def _read_options(allow_clauses: bool, allowed: Iterable[tuple[str, int]],
                      check_bodies: bool = True, policy_module: bool = False,
                      bounds: list | None = None) -> list:
        return [Compound("facts_only", ("false" if allow_clauses else "true",)),
                Compound("check_bodies", ("true" if check_bodies else "false",)),
                Compound("allowed", ([Compound("/", (n, int(a))) for n, a in allowed],)),
                Compound("policy_module", ("true" if policy_module else "false",))] + (bounds or [])


def _bounds(max_depth, max_size, max_integer_digits) -> list:
    """The reader's bound options (``relnav_read``'s ``max_depth(D)``, ...) that are set."""
    from relnav.prolog_text import MAX_TERM_DEPTH

    out = []
    for name, value in (("max_depth", max_depth), ("max_size", max_size),
                        ("max_integer_digits", max_integer_digits)):
        if value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"{name} must be a positive integer, not {value!r}")
        if name == "max_depth" and value > MAX_TERM_DEPTH:
            raise ValueError(f"max_depth may be at most {MAX_TERM_DEPTH} (what Python decodes), not {value}")
        out.append(Compound(name, (value,)))
    return out


class _CCall:
    """Calls ``relnav_bridge:bridge_text/2`` and ``bridge_apply/5`` through SWI-Prolog's C interface.

    The call goes in as one string (or, for ``apply``, as values put
    directly) and the JSON answer comes out as one string: no pyswip term
    conversion on the way, which is most of the cost of a pyswip query with
    bindings.
    """

    def __init__(self):
        import ctypes
        from pyswip import core

        self._ct = ctypes
        self._core = core
        lib = core._lib
        self._get = lib.PL_get_nchars
        self._get.argtypes = [core.term_t, ctypes.POINTER(ctypes.c_size_t),
                              ctypes.POINTER(ctypes.c_char_p), ctypes.c_uint]
        self._get.restype = ctypes.c_int
        self._pred = core.PL_predicate("bridge_text", 2, "relnav_bridge")
        self._apply = core.PL_predicate("bridge_apply", 5, "relnav_bridge")
        self._aborted = core.PL_predicate("take_aborted", 1, "relnav_bridge")
        self.thread_raise = lib.PL_thread_raise
        self.thread_raise.argtypes = [ctypes.c_int, ctypes.c_int]
        self.thread_raise.restype = ctypes.c_int
        self._thread_self = lib.PL_thread_self
        self._thread_self.restype = ctypes.c_int
        self._put_int64 = lib.PL_put_int64
        self._put_int64.argtypes = [core.term_t, ctypes.c_int64]
        self._put_int64.restype = ctypes.c_int
        self._put_float = lib.PL_put_float
        self._put_float.argtypes = [core.term_t, ctypes.c_double]
        self._put_float.restype = ctypes.c_int
        self._put_parsed = lib.PL_put_term_from_chars
        self._put_parsed.argtypes = [core.term_t, ctypes.c_int, ctypes.c_size_t, ctypes.c_char_p]
        self._put_parsed.restype = ctypes.c_int
        self._limits = core.PL_new_functor(core.PL_new_atom(b"limits"), 2)
        self._functors: dict = {}
        self._cons_v = lib.PL_cons_functor_v
        self._exception = core.PL_exception
        self._atom = core.PL_ATOM | core.REP_UTF8
        self._string = core.PL_STRING | core.REP_UTF8
        self._flags = core.PL_Q_CATCH_EXCEPTION
        self._cvt = 0x2 | 0x00100000  # CVT_STRING | REP_UTF8 (BUF_DISCARDABLE = 0)
        # own prototypes (buf_mark_t is uintptr_t): pyswip declares these two differently
        self._mark = ctypes.CFUNCTYPE(None, ctypes.POINTER(ctypes.c_size_t))(("PL_mark_string_buffers", lib))
        self._release = ctypes.CFUNCTYPE(None, ctypes.c_size_t)(("PL_release_string_buffers_from_mark", lib))

    def prolog_thread(self) -> int:
        """The Prolog thread id of the calling thread."""
        return self._thread_self()

    def call_text(self, text: str) -> str | None:
        core = self._core
        fid = core.PL_open_foreign_frame()
        try:
            args = core.PL_new_term_refs(2)
            data = text.encode("utf-8")
            core.PL_put_chars(args, self._string, len(data), data)
            return self._run(self._pred, args, args + 1)
        finally:
            core.PL_discard_foreign_frame(fid)

    def call_apply(self, module: str, name: str, values: list, limit: int,
                   seconds: float) -> str | None:
        core = self._core
        fid = core.PL_open_foreign_frame()
        try:
            args = core.PL_new_term_refs(5)
            self._put(args, module)
            self._put(args + 1, name)
            head = core.PL_new_term_ref()
            core.PL_put_nil(args + 2)
            for v in reversed(values):
                self._put(head, v)
                core.PL_cons_list(args + 2, head, args + 2)
            lims = core.PL_new_term_refs(2)
            self._put_int64(lims, limit)
            self._put_float(lims + 1, seconds)
            self._cons_v(args + 3, self._limits, lims)
            return self._run(self._apply, args, args + 4)
        finally:
            core.PL_discard_foreign_frame(fid)

    def _put(self, t, value: Any) -> None:
        tp = type(value)
        if tp is str or tp is String:
            data = value.encode("utf-8")
            kind = self._string if tp is String else self._atom
            if not self._core.PL_put_chars(t, kind, len(data), data):
                raise PrologError(f"apply(): cannot pass {value!r} to Prolog")
        elif tp is int:
            if not -2 ** 63 <= value < 2 ** 63 or not self._put_int64(t, value):
                raise OverflowError(f"apply(): {value} does not fit in a 64-bit integer")
        elif tp is float:
            if value - value != 0.0:
                raise ValueError(f"apply(): cannot pass {value!r} as a Prolog number")
            self._put_float(t, value)
        elif tp is list:
            core = self._core
            head = core.PL_new_term_ref()
            core.PL_put_nil(t)
            cons, put, put_float = core.PL_cons_list, self._put, self._put_float
            for v in reversed(value):
                if type(v) is float and v - v == 0.0:      # the common bulk case, inlined
                    put_float(head, v)
                else:
                    put(head, v)
                cons(t, head, t)
        elif tp is Compound:
            name, cargs = value
            if cargs and all((type(a) is float and a - a == 0.0)
                             or (type(a) is int and -2 ** 63 <= a < 2 ** 63) for a in cargs):
                # a compound of numbers (a tick's values): put argument by argument,
                # nothing parsed and no list cells
                core = self._core
                refs = core.PL_new_term_refs(len(cargs))
                put_float, put_int = self._put_float, self._put_int64
                for i, a in enumerate(cargs):
                    if type(a) is float:
                        put_float(refs + i, a)
                    else:
                        put_int(refs + i, a)
                f = self._functors.get((name, len(cargs)))
                if f is None:
                    f = self._functors[(name, len(cargs))] = core.PL_new_functor(
                        core.PL_new_atom(name.encode("utf-8")), len(cargs))
                self._cons_v(t, f, refs)
                return
            data = term(value).encode("utf-8")
            if not self._put_parsed(t, self._core.REP_UTF8, len(data), data):
                raise PrologError(f"apply(): cannot pass {value!r} to Prolog")
        else:
            raise TypeError("apply() takes atoms (str), strings (String), int, float, lists and "
                            f"Compound, not {value!r}")

    def _run(self, pred, args, answer) -> str | None:
        # PL_STRINGS_MARK()/PL_STRINGS_RELEASE(): the text PL_get_nchars converts stays in
        # SWI-Prolog's string buffers until they are released, and outside a foreign predicate
        # nothing releases them (the process grew by twice the size of every answer)
        mark = self._ct.c_size_t()
        self._mark(self._ct.byref(mark))
        try:
            return self._run_query(pred, args, answer)
        finally:
            self._release(mark.value)

    def _run_query(self, pred, args, answer) -> str | None:
        core, ct = self._core, self._ct
        qid = core.PL_open_query(None, self._flags, pred, args)
        try:
            if core.PL_next_solution(qid):
                n = ct.c_size_t()
                s = ct.c_char_p()
                if not self._get(answer, ct.byref(n), ct.byref(s), self._cvt):
                    return None
                return ct.string_at(s, n.value).decode("utf-8")
            ex = self._exception(qid)
            if not ex:
                return None
            text = self._text(ex)
        finally:
            core.PL_cut_query(qid)
        if text not in ("$aborted", "'$aborted'", "unwind(abort)"):
            raise PrologError("the bridge could not answer: " + text)
        # abort/0 in user code: SWI-Prolog throws '$aborted' again past every catch/3;
        # the bridge kept the error answer of the call.
        fid = core.PL_open_foreign_frame()
        try:
            out = core.PL_new_term_refs(1)
            return self._run(self._aborted, out, out)
        finally:
            core.PL_discard_foreign_frame(fid)

    def _text(self, t) -> str:
        """A term (an exception outside the bridge's own handling) as text, shortened."""
        ct = self._ct
        n, s = ct.c_size_t(), ct.c_char_p()
        if not self._get(t, ct.byref(n), ct.byref(s), 0x00C0 | 0x00100000):  # CVT_WRITEQ | REP_UTF8
            return "an exception that cannot be shown"
        text = ct.string_at(s, n.value).decode("utf-8", "replace")
        if text.startswith("error(resource_error("):
            return "Prolog ran out of memory (" + text[len("error(resource_error("):].split(")")[0] + ")"
        return text if len(text) <= 300 else text[:300] + "..."


def _answer(raw: str | None, what: str) -> Any:
    """The ``ok`` value of a bridge answer text, decoded; its error raised."""
    if raw is None:
        raise PrologError(f"the bridge call gave no answer: {what}")
    try:
        result = json.loads(raw, object_hook=json_term_hook)
    except RecursionError:
        raise PrologError(f"the answer is nested too deeply to decode: {what}") from None
    if "error" in result:
        raise _error(result["error"])
    return result["ok"]


def _error(err: Mapping[str, Any]) -> Exception:
    """The exception of a bridge error, chosen by its ``kind`` (never by its message)."""
    kind = err.get("kind")
    msg = str(err.get("message", "Prolog error"))
    if kind == "resource":
        return ResourceLimitError(msg, limit=err.get("limit"), path=err.get("file"))
    if kind == "user":
        return UserCodeError(msg, path=err.get("file"), term=None,
                             predicate=err.get("predicate"), raised=err.get("term"))
    if kind in ("input", "syntax", "unsafe"):
        text = err.get("term") or None
        cls = UnsafeInputError if kind == "unsafe" else InputError
        line = err.get("line")
        return cls(msg, path=err.get("file"), line=int(line) if line else None, term=text)
    return PrologError(msg, term=err.get("term"))
