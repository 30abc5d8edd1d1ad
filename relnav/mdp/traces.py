"""Optimal example paths as (local interpretation, ground action) sequences.

A trace starts at a place and follows optimal actions of the solved
navigation MDP until an absorbing (goal) state.  Ties are real: where several
ground actions are optimal, the trace *branches over all of them* (the paper's
policies are non-deterministic); ``max_per_start`` caps the number of traces
kept per start, sampling among the branches with the given seed when there
are more.

Each step records the **local interpretation** the learner may see: the
robot's place and its label, the doors of the place and the labels behind
them, and the floors of those places when the world declares floors::

    [in(r4), hPass(r4), con(r4, r2), vPass(r2), con(r4, r5), ro(r5), ...,
     floor(r4, 1), floor(r2, 0), floor(r2, 1), ...]

never the whole map.

Trace files are Prolog data (read back by the safe reader)::

    trace(1, hotel_h, r5).
    step(1, 0, [in(r5), ro(r5), con(r5, r4), hPass(r4), ...], gotoRHP(r5, r4)).
"""
from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from .. import progress
from ..errors import InputError, RelnavError
from ..files import write_atomic
from ..prolog_text import Compound, functor_args, term
from ..world import World


@dataclass(frozen=True)
class TraceStep:
    """One decision: the robot at ``place`` saw ``facts`` and took ``action``."""

    place: str
    facts: tuple
    action: Compound

    @property
    def action_name(self) -> str:
        return self.action.name


@dataclass
class Trace:
    """A path from ``start`` to the goal in world ``world``."""

    id: int
    world: str
    start: str
    steps: list[TraceStep] = field(default_factory=list)

    @property
    def places(self) -> list[str]:
        return [s.place for s in self.steps]


def local_interpretation(world: World, place: str) -> tuple:
    """The facts the robot perceives at ``place`` (see module docstring)."""
    facts: list = [Compound("in", (place,)), Compound(world.labels[place], (place,))]
    nbrs = world.neighbours(place)
    for n in nbrs:
        facts.append(Compound("con", (place, n)))
        facts.append(Compound(world.labels[n], (n,)))
    for p in [place] + nbrs:
        for f in world.floors.get(p, ()):
            facts.append(Compound("floor", (p, f)))
    return tuple(facts)


def optimal_traces(world: World, solution, *, starts: Sequence[str] | None = None,
                   max_per_start: int = 16, seed: int = 0, engine=None) -> list[Trace]:
    """Traces from every start (default: every place that can reach the goal) along optimal actions.

    Where several actions are optimal a trace branches; ``max_per_start``
    (default 16, the ``--max-per-start`` of ``relnav traces``) caps the traces
    kept per start, chosen by a depth-first walk over the branches in an order
    drawn from ``seed``.  The number of traces is at most ``max_per_start``
    times the number of starts (7,834 for a 2,000-place generated building).
    """
    if max_per_start < 1:
        raise InputError("max_per_start must be at least 1")
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    mdp = solution.mdp
    sid = mdp.state_of_place()
    actions = _parse_actions(engine, mdp.actions)
    if starts is None:
        unreachable = set(solution.unreachable)
        starts = [p for p in world.places
                  if p in sid and not mdp.absorbing[sid[p]] and sid[p] not in unreachable]
    rng = np.random.default_rng(seed)
    traces: list[Trace] = []
    # a (state, action) recurs in the traces of many starts: one (frozen) step object each,
    # so the interpretation is built once and the traces share it
    made: dict[tuple[int, int], TraceStep] = {}
    for start in progress.track(starts, desc="traces", unit="start"):
        if start not in sid:
            raise InputError(f"start {start!r} is not a place of world {world.name}")
        paths = _optimal_paths(solution, sid[start], max_per_start, rng)
        for path in paths:
            steps = []
            for s, a in path:
                st = made.get((s, a))
                if st is None:
                    st = made[(s, a)] = TraceStep(mdp.place[s], local_interpretation(world, mdp.place[s]),
                                                  actions[a])
                steps.append(st)
            traces.append(Trace(len(traces) + 1, world.name, start, steps))
    return traces


def _optimal_paths(solution, start: int, limit: int, rng) -> list[list[tuple[int, int]]]:
    """Up to ``limit`` optimal (state, action) paths from ``start`` to an absorbing state."""
    mdp = solution.mdp
    out: list[list[tuple[int, int]]] = []
    # depth-first with branches visited in a seeded random order; optimal
    # successors strictly increase the value, so paths are acyclic.
    stack: list[tuple[int, list[tuple[int, int]]]] = [(start, [])]
    while stack and len(out) < limit:
        s, path = stack.pop()
        if mdp.absorbing[s]:
            out.append(path)
            continue
        acts = list(solution.optimal[s])
        if not acts or len(path) > mdp.n_states:
            continue
        order = rng.permutation(len(acts))
        for i in order[::-1]:
            a = acts[int(i)]
            nxt = solution.successors.get((s, a))
            if nxt is not None:
                stack.append((nxt, path + [(s, a)]))
    return out


def _parse_actions(engine, texts: Iterable[str]) -> list[Compound]:
    texts = list(texts)
    if not texts:
        return []
    rows = engine.read_text("\n".join(t + "." for t in texts), name="<ground actions>")
    return [r.term for r in rows]


def write_traces(path: str | Path, traces: Iterable[Trace]) -> None:
    """Write traces as a Prolog data file (atomically: a temporary file is renamed)."""
    path = Path(path)
    lines = ["% relnav traces: trace(Id, World, Start), step(TraceId, Index, Facts, Action)."]
    for tr in traces:
        lines.append(f"trace({tr.id}, {term(tr.world)}, {term(tr.start)}).")
        for i, st in enumerate(tr.steps):
            lines.append(f"step({tr.id}, {i}, {term(list(st.facts))}, {term(st.action)}).")
    write_atomic(path, "\n".join(lines) + "\n")


#: Characters that continue a symbol atom: a '.' after one of them is not an end.
_SYMBOL_CHARS = r"#$&*+\-./:<=>?@^~\\"
_CLAUSE_SCAN = re.compile(
    r"0'(?:''|\\[^\n]|[^\\\n])"            # character code: 0'a, 0''', 0'\n
    r"|'(?:[^'\\]|\\.|'')*'"               # quoted atom
    r'|"(?:[^"\\]|\\.|"")*"'               # string
    r"|`(?:[^`\\]|\\.|``)*`"               # back-quoted
    r"|%[^\n]*"                            # line comment
    r"|/\*.*?\*/"                          # block comment
    r"|(?<![" + _SYMBOL_CHARS + r"])\.(?=\s|%|\Z)",  # end of a clause
    re.S)

#: Text read per bridge call by :func:`iter_trace_terms` (about 10^3 steps: larger pieces make
#: the reader's stacks and answer larger, and are not faster).
CHUNK_CHARS = 1 << 18


def _clause_end(text: str, size: int, final: bool) -> int | None:
    """The end of the first clause of ``text`` that ends at or after ``size`` characters (by
    a scan from the start of ``text``, which is the start of a clause), or ``None`` when no
    clause ends there: ``len(text)`` if ``final`` (the text is the rest of the file).
    A full stop at the very end of a text that is not ``final`` is not taken (the next
    character decides whether it ends a clause)."""
    for m in _CLAUSE_SCAN.finditer(text):
        if m.group() == "." and m.end() >= size and (final or m.end() < len(text)):
            return m.end()
    return len(text) if final else None


def _needs_more(exc: RelnavError) -> bool:
    """True for an error a piece cut too early can cause (the text ends inside something)."""
    msg = exc.message or ""
    return "ends inside" in msg or "end of file" in msg


def iter_trace_terms(path: str | Path, engine=None, *, chunk_chars: int = CHUNK_CHARS):
    """The clauses of a trace file, read safely a piece at a time from the disk (bounded memory).

    Yields :class:`ReadTerm` with line numbers of the whole file.  A piece is
    about ``chunk_chars`` characters and ends at a clause end found by a scan
    that knows Prolog's quotes and comments (the traces relnav writes have one
    clause per line); at most a few pieces of the file are in memory at once.
    If a piece fails to read, the piece is read again doubled (and doubled
    again) until the same error comes twice, at the same line, from an error
    that a text cut too early cannot cause, or the piece reaches the end of
    the file: a real error is then reported exactly as reading the whole file
    reports it (the reader stops at the first bad clause), and a piece cut in
    the wrong place costs a larger read, never a wrong term.  A file that
    cannot be decoded as UTF-8 is left to the reader, which names it.
    """
    from relnav.bridge import ReadTerm, get_engine

    engine = engine or get_engine()
    path = Path(path)
    size = max(1, int(chunk_chars))
    try:
        fh = open(path, encoding="utf-8")
    except OSError:
        yield from engine.read_file(path)      # the reader names the file
        return
    done = 0                                   # terms yielded
    with fh:
        try:
            buf = fh.read(size + 1)
            eof = len(buf) <= size
        except UnicodeDecodeError:
            buf, eof = None, True
        if buf is None or eof:
            yield from engine.read_file(path)
            return
        line = 1                               # the file's line of buf[0]

        def fill(n):
            """Read until ``buf`` has ``n`` characters or the file ends."""
            nonlocal buf, eof
            parts = [buf]
            have = len(buf)
            while have < n and not eof:
                more = fh.read(max(size, n - have))
                if not more:
                    eof = True
                else:
                    parts.append(more)
                    have += len(more)
            buf = "".join(parts)

        def piece(n):
            """The end of the piece of ``buf`` of about ``n`` characters (reading as needed)."""
            while True:
                fill(2 * n + size)            # look ahead past the cut: a quote must close in buf
                cut = _clause_end(buf, n, eof)
                if cut is not None:
                    return cut
                fill(len(buf) + size)

        def shifted(exc):
            if exc.line is None:
                return exc
            return type(exc)(exc.message, path=exc.path, line=exc.line + line - 1, term=exc.term)

        try:
            while buf:
                cut = piece(size)
                try:
                    rows = engine.read_text(buf[:cut], name=str(path))
                except RelnavError as exc:
                    prev = exc
                    while True:
                        if eof and cut == len(buf):
                            raise shifted(prev) from None
                        cut = piece(2 * cut)
                        try:
                            rows = engine.read_text(buf[:cut], name=str(path))
                            break
                        except RelnavError as again:
                            if ((again.message, again.line, again.term) ==
                                    (prev.message, prev.line, prev.term) and not _needs_more(again)):
                                raise shifted(again) from None
                            prev = again
                for rt in rows:
                    yield ReadTerm(rt.term, rt.line + line - 1, rt.text)
                done += len(rows)
                if buf.find("end_of_file", 0, cut) >= 0 and _stopped(engine, buf[:cut], str(path)):
                    return
                line += buf.count("\n", 0, cut)
                buf = buf[cut:]
            return
        except UnicodeDecodeError:
            pass
    # a byte that is not UTF-8 after the first piece: the reader reports it as for the whole file
    for i, rt in enumerate(engine.read_file(path)):
        if i >= done:
            yield rt


def _stopped(engine, text: str, name: str) -> bool:
    """True when reading ``text`` stopped at the clause ``end_of_file.`` (as consult/1 does,
    the reader reads nothing after it): a clause put after the text is not read."""
    try:
        rows = engine.read_text(text + "\n'$relnav_after'.\n", name=name)
    except RelnavError:
        return False
    return not rows or rows[-1].term != "$relnav_after"


def looks_like_traces(path: str | Path) -> bool:
    """True when a line of the file's first 64 KiB starts a ``trace/3`` or ``step/4`` fact
    (a cheap test on the text: a world file has neither, so a trace file with a bad
    fact is reported as a bad trace file, not as a world with foreign facts)."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(65536).decode("utf-8", "replace")
    except OSError:
        return False
    return re.search(r"^\s*(trace|step)\s*\(", head, flags=re.M) is not None


@dataclass(frozen=True)
class TraceFact:
    """A checked ``trace(Id, World, Start)`` fact of a trace file, at ``line``."""

    id: int
    world: str
    start: str
    line: int
    text: str


@dataclass(frozen=True)
class StepFact:
    """A checked ``step(TraceId, Index, Facts, Action)`` fact of a trace file, at ``line``."""

    trace: int
    index: int
    place: str
    facts: tuple
    action: Compound
    line: int
    text: str


class _StepLines:
    """The line of every (trace id, index) seen, kept as runs: a trace whose steps come in
    order on consecutive lines (as :func:`write_traces` writes them) is one run
    ``[first index, last index, line of the first]``, whatever its length."""

    def __init__(self):
        self._runs: dict[int, list[list[int]]] = {}

    def line_of(self, tid: int, idx: int) -> int | None:
        runs = self._runs.get(tid)
        if not runs:
            return None
        i = bisect.bisect_right(runs, idx, key=lambda r: r[0]) - 1
        if i >= 0 and runs[i][1] >= idx:
            return runs[i][2] + idx - runs[i][0]
        return None

    def add(self, tid: int, idx: int, line: int) -> None:
        runs = self._runs.setdefault(tid, [])
        i = bisect.bisect_right(runs, idx, key=lambda r: r[0]) - 1
        if i >= 0:
            r = runs[i]
            if r[1] + 1 == idx and r[2] + idx - r[0] == line:
                r[1] = idx
                return
        runs.insert(i + 1, [idx, idx, line])


def iter_trace_facts(path: str | Path, engine=None, *, actions: dict[str, int] | None = None,
                     chunk_chars: int = CHUNK_CHARS):
    """The facts of a trace file, each checked, in the file's order: :class:`TraceFact` and
    :class:`StepFact` records (the checks of :func:`read_traces`, which see one fact and
    the ids and (trace, index) pairs before it; a bad fact is an :class:`InputError`
    naming file, line and fact when it is reached).

    Memory is bounded by the pieces being read (:func:`iter_trace_terms`) and the
    trace ids seen (with the runs of their step indices), not by the steps: the
    file's steps are never kept.  Checks that need the whole file (every step's
    trace declared, at least one trace) are the caller's.
    """
    path = Path(path)
    declared: set[int] = set()
    seen = _StepLines()

    def err(msg, rt):
        return InputError(msg, path=str(path), line=rt.line, term=_cut(rt.text))

    for rt in iter_trace_terms(path, engine, chunk_chars=chunk_chars):
        name, args = functor_args(rt.term) if isinstance(rt.term, (str, Compound)) else (None, ())
        if (name, len(args)) == ("trace", 3):
            tid, world, start = args
            if not _is_id(tid):
                raise err("the trace id must be a positive integer", rt)
            if not (isinstance(world, str) and isinstance(start, str)):
                raise err("trace(Id, World, Start): World and Start must be atoms", rt)
            if tid in declared:
                raise err(f"trace {tid} is declared twice", rt)
            declared.add(tid)
            yield TraceFact(tid, world, start, rt.line, rt.text)
        elif (name, len(args)) == ("step", 4):
            tid, idx, facts, action = args
            if not _is_id(tid):
                raise err("the trace id of a step must be a positive integer", rt)
            if not (isinstance(idx, int) and not isinstance(idx, bool) and idx >= 0):
                raise err("the step index must be an integer >= 0", rt)
            other = seen.line_of(tid, idx)
            if other is not None:
                raise err(f"trace {tid} has two steps with index {idx} (the other on line "
                          f"{other})", rt)
            seen.add(tid, idx, rt.line)
            if not isinstance(facts, list):
                raise err("the facts of a step must be a list", rt)
            bad = next((f for f in facts if not _ground_fact(f)), _NONE)
            if bad is not _NONE:
                raise err(f"step facts must be ground atoms or compounds of constants and finite "
                          f"numbers, not {_cut(_text(bad))}", rt)
            if not isinstance(action, Compound) or not _ground_fact(action):
                raise err("the step action must be a ground compound term", rt)
            if actions is not None and actions.get(action.name) != len(action.args):
                known = ", ".join(f"{a}/{n}" for a, n in actions.items())
                raise err(f"{action.name}/{len(action.args)} is not an action of the domain "
                          f"(actions: {known})", rt)
            place = next((f.args[0] for f in facts if isinstance(f, Compound) and f.name == "in"
                          and len(f.args) == 1), None)
            if not isinstance(place, str):
                raise err("step facts lack in(Place) with an atom Place", rt)
            yield StepFact(tid, idx, place, tuple(facts), action, rt.line, rt.text)
        else:
            raise err("expected trace(Id, World, Start) or step(TraceId, Index, Facts, Action)", rt)


def undeclared_step_error(path: str | Path, step) -> InputError:
    """The error of a step (a :class:`StepFact`) whose trace no ``trace/3`` fact declares."""
    return InputError(f"step of undeclared trace {step.trace} (no trace({step.trace}, World, Start) "
                      f"fact)", path=str(path), line=step.line, term=_cut(step.text))


def no_traces_error(path: str | Path) -> InputError:
    """The error of a trace file without a ``trace/3`` fact."""
    return InputError("no trace(Id, World, Start) fact: not a trace file", path=str(path))


def read_traces(path: str | Path, engine=None, *, actions: dict[str, int] | None = None) -> list[Trace]:
    """Read a trace file written by :func:`write_traces` (safely; errors name file:line).

    Every fact must be ``trace(Id, World, Start)`` (``Id`` a positive integer, ``World`` and
    ``Start`` atoms) or ``step(TraceId, Index, Facts, Action)`` (``Index`` an integer >= 0,
    ``Facts`` a list of ground atomic facts with ``in/1`` among them, ``Action`` a ground
    compound); ids and (trace, index) pairs are unique.  With ``actions`` (name -> arity,
    e.g. a domain's abstract actions) every step's action must be one of them.
    The facts are checked in the file's order, the first bad one raising; then every step's
    trace must be declared (the first undeclared step by (trace id, index) raising), and a
    file without any trace is an error too.  Steps may come in any order; they are
    sorted by (trace id, index).  The file is read a piece at a time
    (:func:`iter_trace_facts`), but the traces returned are all in memory: to learn from
    a large file, :func:`relnav.policies.learning.add_trace_file_examples` keeps only its
    distinct examples.
    """
    traces: dict[int, Trace] = {}
    steps: list[StepFact] = []
    for rec in iter_trace_facts(path, engine, actions=actions):
        if isinstance(rec, TraceFact):
            traces[rec.id] = Trace(rec.id, rec.world, rec.start)
        else:
            steps.append(rec)
    steps.sort(key=lambda s: (s.trace, s.index))
    for st in steps:
        if st.trace not in traces:
            raise undeclared_step_error(path, st)
        traces[st.trace].steps.append(TraceStep(st.place, st.facts, st.action))
    if not traces:
        raise no_traces_error(path)
    return [traces[k] for k in sorted(traces)]

_NONE = object()


def _is_id(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool) and v >= 1


def _ground_fact(f) -> bool:
    """An atom, or a compound whose arguments are atoms, integers, finite floats or such
    compounds (iterative: any depth the reader allows)."""
    import math

    if isinstance(f, str):
        return True
    if not isinstance(f, Compound):
        return False
    stack = list(f.args)
    while stack:
        a = stack.pop()
        if isinstance(a, Compound):
            stack.extend(a.args)
        elif isinstance(a, bool) or a is None:
            return False
        elif isinstance(a, float):
            if not math.isfinite(a):
                return False
        elif not isinstance(a, (str, int)):
            return False
    return True


def _text(t) -> str:
    try:
        return term(t)
    except (TypeError, ValueError, RecursionError):
        return repr(t)[:200]


def _cut(text: str | None, n: int = 300) -> str | None:
    return text if text is None or len(text) <= n else text[:n] + "..."


def traces_from_paths(world: World, paths: Iterable[Sequence[str]], *, domain=None,
                      engine=None, first_id: int = 1) -> list[Trace]:
    """Traces of demonstrated paths (hand-drawn, sub-optimal, ...) as place sequences.

    Each move ``p -> q`` becomes the ground abstract action of the domain that
    is applicable in ``[in(p)]`` with success outcome ``[in(q)]`` (the first in
    the domain's order when several are, e.g. gotoVPLC and gotoVPHP for the
    same door).  A move no action explains raises :class:`InputError`.  Paths
    need not end at a goal; they stop where they stop.
    """
    from relnav.bridge import get_engine
    from ..loading import load_domain, load_world, remove_world

    engine = engine or get_engine()
    domain = domain or load_domain(engine=engine)
    paths = [list(p) for p in paths]
    moves = sorted({(a, b) for p in paths for a, b in zip(p, p[1:])})
    wmod = load_world(world, engine=engine, domain=domain)
    try:
        rows = engine.query(
            "member(P-Q, Moves), once(relnav_rmdp:applicable(D, W, [in(P)], A, [in(Q)]))",
            Moves=[Compound("-", m) for m in moves], D=domain.module, W=wmod)
    finally:
        remove_world(wmod, engine)
    action = {(r["P"], r["Q"]): r["A"] for r in rows}
    traces: list[Trace] = []
    for path in paths:
        if not path:
            continue
        tr = Trace(first_id + len(traces), world.name, path[0])
        for a, b in zip(path, path[1:]):
            if (a, b) not in action:
                raise InputError(f"no abstract action of the domain moves from {a} to {b} "
                                 f"in world {world.name}")
            tr.steps.append(TraceStep(a, local_interpretation(world, a), action[(a, b)]))
        traces.append(tr)
    return traces
