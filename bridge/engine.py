"""The one narrow door between Python and SWI-Prolog.

:class:`Engine` is the only code in relnav that talks to pyswip.  It consults
the package's Prolog modules once, and answers goals given as Prolog text with
Python values passed as *bindings* (written by :func:`relnav.prolog_text.term`,
never pasted into the goal); :meth:`Engine.apply` calls one predicate with
values put through the C interface, for calls made at every step of a run.
Every call:

* runs under an inference limit (``call_with_inference_limit/3``); exceeding it
  raises :class:`~relnav.errors.ResourceLimitError`;
* catches Prolog exceptions on the Prolog side and raises them as
  :class:`~relnav.errors.PrologError` (or :class:`~relnav.errors.InputError`
  for relnav's own file errors, with file and line);
* returns plain Python values decoded from one JSON answer text, and always
  closes its pyswip query (``finally``).

SWI-Prolog is embedded once per process, so there is one engine per process
(:func:`get_engine`); worker processes build their own.
"""
from __future__ import annotations

import itertools
import json
import os
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

from relnav.errors import InputError, PrologError, ResourceLimitError, UnsafeInputError
from relnav.prolog_text import Compound, String, json_term_hook, term

PROLOG_DIR = Path(__file__).resolve().parent.parent / "prolog"

#: Prolog modules consulted at start-up, in dependency order; every other
#: module file in the prolog directory is consulted after them.
CORE_MODULES = ("relnav_bridge.pl", "relnav_read.pl")

DEFAULT_INFERENCE_LIMIT = 200_000_000


@dataclass(frozen=True)
class ReadTerm:
    """One clause of a data file: decoded ``term``, its ``line`` and its Prolog ``text``."""

    term: Any
    line: int
    text: str


_lock = threading.Lock()
_engine: "Engine | None" = None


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
    ``limit``.
    """

    _counter = itertools.count()

    def __init__(self, inference_limit: int = DEFAULT_INFERENCE_LIMIT):
        from pyswip import Prolog  # the only pyswip import in relnav

        self._prolog = Prolog()
        self._pid = os.getpid()
        self._c = _CCall()
        self.inference_limit = int(inference_limit)
        self._raw("set_prolog_flag(verbose_load, silent)")
        files = [PROLOG_DIR / f for f in CORE_MODULES]
        files += sorted(p for p in PROLOG_DIR.glob("*.pl") if p.name not in CORE_MODULES)
        for path in files:
            self._raw(f"use_module({term(str(path))})")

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

    def _call(self, pred: str, module: str, goal: str, bindings: Mapping[str, Any],
              extra: str, limit: int | None) -> Any:
        lim = self.inference_limit if limit is None else int(limit)
        pairs = "[" + ", ".join(f"bind({term(k)}, {term(v)})" for k, v in bindings.items()) + "]"
        text = f"{pred}({term(module)}, {term(String(goal))}, {pairs}, {extra}{lim})"
        return _answer(self._c.call_text(text), goal)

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
              limit: int | None = None) -> Any:
        """``Out`` of one call ``module:name(Arg1, ..., ArgN, Out)``, without a goal text to parse.

        Each argument is an atom (``str``), a string (:class:`String`), an
        ``int``, a finite ``float``, a list of such values, or a
        :class:`Compound` (put from its quoted text, so only compounds are
        parsed), put into Prolog through the C interface; the call runs once
        under the inference limit, and its failure raises :class:`PrologError`.
        This is the path for calls repeated thousands of times per run: it
        costs about half of :meth:`once`.
        """
        lim = self.inference_limit if limit is None else int(limit)
        return _answer(self._c.call_apply(module, name, list(args), lim), f"{module}:{name}")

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
                  allowed: Iterable[tuple[str, int]] = (), check_bodies: bool = True) -> list[ReadTerm]:
        """Read a data file term by term without running anything in it.

        Directives and code-changing clauses raise :class:`UnsafeInputError`;
        syntax errors :class:`InputError`; both name file and line.  With
        ``allow_clauses``, rule bodies may call the ``allowed`` predicates
        (name, arity) and safe built-ins only (unless ``check_bodies`` is
        false, for a first pass that only collects declarations).
        """
        opts = self._read_options(allow_clauses, allowed, check_bodies)
        rows = self.query("relnav_read:read_data_file(F, Os, _Ts), member(t(T, L, X), _Ts)",
                          F=str(Path(path)), Os=opts)
        return [ReadTerm(r["T"], int(r["L"]), str(r["X"])) for r in rows]

    def read_text(self, text: str, *, name: str = "<text>", allow_clauses: bool = False,
                  allowed: Iterable[tuple[str, int]] = ()) -> list[ReadTerm]:
        """As :meth:`read_file` on the string ``text`` (``name`` appears in errors)."""
        opts = self._read_options(allow_clauses, allowed)
        rows = self.query("relnav_read:read_data_text(S, N, Os, _Ts), member(t(T, L, X), _Ts)",
                          S=String(text), N=name, Os=opts)
        return [ReadTerm(r["T"], int(r["L"]), str(r["X"])) for r in rows]

    def load_clauses(self, module: str, path: str | os.PathLike, *, allow_clauses: bool = True,
                     allowed: Iterable[tuple[str, int]] = (),
                     vocabulary: Iterable[tuple[str, int]] | None = None) -> None:
        """Check a data file as :meth:`read_file` does and add its clauses to ``module``.

        All or nothing: on any error nothing of the file is added.
        """
        opts = self._read_options(allow_clauses, allowed)
        if vocabulary is not None:
            opts.append(Compound("vocabulary", ([Compound("/", (n, a)) for n, a in vocabulary],)))
        self.once("relnav_read:load_data_file(F, M, Os)", F=str(Path(path)), M=module, Os=opts)

    @staticmethod
    def _read_options(allow_clauses: bool, allowed: Iterable[tuple[str, int]],
                      check_bodies: bool = True) -> list:
        return [Compound("facts_only", ("false" if allow_clauses else "true",)),
                Compound("check_bodies", ("true" if check_bodies else "false",)),
                Compound("allowed", ([Compound("/", (n, int(a))) for n, a in allowed],))]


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
        self._put_int64 = lib.PL_put_int64
        self._put_int64.argtypes = [core.term_t, ctypes.c_int64]
        self._put_int64.restype = ctypes.c_int
        self._put_float = lib.PL_put_float
        self._put_float.argtypes = [core.term_t, ctypes.c_double]
        self._put_float.restype = ctypes.c_int
        self._put_parsed = lib.PL_put_term_from_chars
        self._put_parsed.argtypes = [core.term_t, ctypes.c_int, ctypes.c_size_t, ctypes.c_char_p]
        self._put_parsed.restype = ctypes.c_int
        self._atom = core.PL_ATOM | core.REP_UTF8
        self._string = core.PL_STRING | core.REP_UTF8
        self._flags = core.PL_Q_NODEBUG | core.PL_Q_CATCH_EXCEPTION
        self._cvt = 0x2 | 0x00100000  # CVT_STRING | REP_UTF8 (BUF_DISCARDABLE = 0)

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

    def call_apply(self, module: str, name: str, values: list, limit: int) -> str | None:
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
            self._put(args + 3, limit)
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
            data = term(value).encode("utf-8")
            if not self._put_parsed(t, self._core.REP_UTF8, len(data), data):
                raise PrologError(f"apply(): cannot pass {value!r} to Prolog")
        else:
            raise TypeError("apply() takes atoms (str), strings (String), int, float, lists and "
                            f"Compound, not {value!r}")

    def _run(self, pred, args, answer) -> str | None:
        core, ct = self._core, self._ct
        qid = core.PL_open_query(None, self._flags, pred, args)
        try:
            if not core.PL_next_solution(qid):
                return None
            n = ct.c_size_t()
            s = ct.c_char_p()
            if not self._get(answer, ct.byref(n), ct.byref(s), self._cvt):
                return None
            return ct.string_at(s, n.value).decode("utf-8")
        finally:
            core.PL_cut_query(qid)


def _answer(raw: str | None, what: str) -> Any:
    """The ``ok`` value of a bridge answer text, decoded; its error raised."""
    if raw is None:
        raise PrologError(f"bridge call failed without an answer: {what}")
    result = json.loads(raw, object_hook=json_term_hook)
    if "error" in result:
        raise _error(result["error"])
    return result["ok"]


def _error(err: Mapping[str, Any]) -> Exception:
    kind = err.get("kind")
    msg = str(err.get("message", "Prolog error"))
    if kind == "resource":
        return ResourceLimitError(msg)
    if kind in ("input", "syntax"):
        text = err.get("term") or None
        cls = UnsafeInputError if "rejected" in msg or "not allowed" in msg or "calls" in msg else InputError
        line = err.get("line")
        return cls(msg, path=err.get("file"), line=int(line) if line else None, term=text)
    return PrologError(msg, term=err.get("term"))
