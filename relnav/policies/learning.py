"""Learning a navigation policy from worlds and trace files, in memory bounded by the building.

``relnav learn`` learns from the *distinct* (local interpretation, ground
action) examples of its sources' traces (:func:`relnav.navigation.treepolicy.
trace_examples`), and a building has few of them: at most one per (state,
optimal action).  Its traces are many more (up to ``max_per_start`` per
start, each as long as the way out).  So the traces are never kept:

* a world's optimal traces are walked start by start, exactly as
  :func:`relnav.mdp.traces.optimal_traces` walks them (same starts, same
  depth-first order drawn from ``seed``), and each (state, action) met for
  the first time becomes an example at once: its interpretation is built
  once and written into the learner's example store
  (:class:`~relnav.tilde.data.ExampleStore`), which sends it to Prolog a
  batch at a time; the world and its solution are freed before the next
  source is read;
* a trace file is read a piece at a time (:func:`add_trace_file_examples`:
  the checks and errors of :func:`relnav.mdp.traces.read_traces`) and its
  steps are never kept either: each distinct example is kept once, with the
  first place the sorted traces show it, and the examples go into the store
  in that order when the file is read.

The examples, their order and so the learned policy are those of
``learn_policy(traces=...)`` on the same traces: byte-identical policy files
for the same sources and seed.
"""
from __future__ import annotations

import gc
import re
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from .. import progress
from ..errors import InputError

#: Traces kept per start when none is given (``relnav traces --max-per-start``'s default).
MAX_PER_START = 16


def _first_steps(start: int, limit: int, rng, absorbing, optimal, successor, n_states: int,
                 made: set, emit) -> int:
    """Walk the optimal paths from ``start`` as :func:`relnav.mdp.traces._optimal_paths` does
    (depth first, up to ``limit`` paths, each state's branches in an order drawn from
    ``rng``, the same draws); call ``emit((s, a))`` for every step of the paths, in order,
    that is not in ``made`` yet, and add it there (steps of a prefix an earlier path of
    this start had are not looked at again).  Returns the number of paths.

    The paths share their prefixes as a tree of nodes ``[s, a, parent, emitted]``, so
    no path is copied; a state with one optimal action draws nothing (a permutation of
    one element consumes no random numbers), so it is not asked for one.
    """
    out = 0
    stack: list = [(start, None, 0)]
    pop, push = stack.pop, stack.append
    while stack and out < limit:
        s, node, depth = pop()
        if absorbing[s]:
            out += 1
            new = []
            while node is not None and not node[3]:
                node[3] = True
                new.append(node)
                node = node[2]
            for n in reversed(new):
                sa = (n[0], n[1])
                if sa not in made:
                    made.add(sa)
                    emit(sa)
            continue
        acts = optimal[s]
        if not acts or depth > n_states:
            continue
        if len(acts) == 1:
            nxt = successor((s, acts[0]))
            if nxt is not None:
                push((nxt, [s, acts[0], node, False], depth + 1))
            continue
        order = rng.permutation(len(acts))
        for i in order[::-1]:
            a = acts[int(i)]
            nxt = successor((s, a))
            if nxt is not None:
                push((nxt, [s, a, node, False], depth + 1))
    return out


class _Memo(dict):
    """``fn(key)``, computed once per key (the walk asks for the same states start after start)."""

    def __init__(self, fn):
        super().__init__()
        self._fn = fn

    def __missing__(self, key):
        v = self[key] = self._fn(key)
        return v


#: Steps whose actions are parsed (one bridge call) and whose examples are stored together.
_BATCH = 4096


def add_optimal_examples(store, world, solution, *, max_per_start: int = MAX_PER_START,
                         seed: int = 0, engine=None) -> int:
    """Add the distinct examples of ``world``'s optimal traces to ``store``; the number of traces.

    The traces are those of :func:`relnav.mdp.traces.optimal_traces` with the
    same arguments, walked in the same order (:func:`_first_steps`) and never
    kept: each (state, action) met for the first time becomes the example
    (its local interpretation, the action's name, the ground action), in the
    world's group of ``store`` (an :class:`~relnav.tilde.data.ExampleStore`
    with ``distinct=True``).  Only the ground actions of examples are parsed
    from the MDP's text, a batch at a time.
    """
    from relnav.bridge import get_engine
    from relnav.mdp.traces import local_interpretation
    from relnav.prolog_text import String

    if max_per_start < 1:
        raise InputError("max_per_start must be at least 1")
    engine = engine or get_engine()
    mdp = solution.mdp
    sid = mdp.state_of_place()
    unreachable = set(solution.unreachable)
    absorbing = np.asarray(mdp.absorbing, dtype=bool).tolist()
    starts = [p for p in world.places
              if p in sid and not absorbing[sid[p]] and sid[p] not in unreachable]
    opt, succ = solution.optimal, solution.successors
    optimal = _Memo(lambda s: list(opt[s]))
    successor = _Memo(succ.get).__getitem__
    rng = np.random.default_rng(seed)
    made: set[tuple[int, int]] = set()
    pending: list[tuple[int, int]] = []
    place, name, texts = mdp.place, world.name, mdp.actions

    def store_pending():
        acts = engine.value("maplist(term_string, Ts, Ss)", "Ts",
                            Ss=[String(texts[a]) for _, a in pending])
        for (s, _), act in zip(pending, acts):
            store.add(local_interpretation(world, place[s]), act.name, act, group=name)
        pending.clear()

    def emit(sa):
        pending.append(sa)
        if len(pending) >= _BATCH:
            store_pending()

    n_traces = 0
    for start in progress.track(starts, desc="traces", unit="start"):
        n_traces += _first_steps(sid[start], max_per_start, rng, absorbing, optimal, successor,
                                 mdp.n_states, made, emit)
    if pending:
        store_pending()
    return n_traces


def add_trace_examples(store, traces: Iterable) -> int:
    """Add the distinct examples of ``traces`` (each step: its facts, its action's name and
    the action, in the trace's world's group) to ``store``; the number of traces."""
    n = 0
    for tr in traces:
        n += 1
        group = getattr(tr, "world", None)
        for st in tr.steps:
            store.add(st.facts, st.action.name, st.action, group=group)
    return n


class _Undeclared(tuple):
    """The example group of steps whose trace is not declared yet (by trace id)."""


def add_trace_file_examples(store, path, *, actions: dict[str, int] | None = None,
                            engine=None, chunk_chars: int | None = None) -> int:
    """Add the distinct examples of a trace file's traces to ``store``; the number of traces.

    The examples and their order are those of ``add_trace_examples(store,
    read_traces(path, ...))``, and so are the errors (the same file, line and
    fact, checked in the same order), but the file is read a piece at a time
    (:func:`relnav.mdp.traces.iter_trace_facts`) and its steps are never kept:
    only each distinct example (group, facts, action) is, with the least
    (trace id, index) of the steps that show it, which is where the sorted
    traces of :func:`~relnav.mdp.traces.read_traces` meet it first.  When the
    file is read, the examples go into the store in that order (the store sends
    them to Prolog a batch at a time).  Memory is bounded by the distinct examples
    and the trace ids, not by the file: a building's trace file has one example per
    (state, optimal action) however many traces it has.
    """
    from relnav.mdp.traces import (CHUNK_CHARS, TraceFact, iter_trace_facts,
                                   no_traces_error, undeclared_step_error)
    from relnav.prolog_text import term

    worlds: dict[int, str] = {}
    # (group, facts text, action text) -> [(trace id, index), facts, action]
    first: dict[tuple, list] = {}
    undeclared: dict[int, Any] = {}            # trace id -> its least step before a trace/3 fact
    for rec in iter_trace_facts(path, engine, actions=actions,
                                chunk_chars=chunk_chars or CHUNK_CHARS):
        if isinstance(rec, TraceFact):
            worlds[rec.id] = rec.world
            undeclared.pop(rec.id, None)
            continue
        tid, at = rec.trace, (rec.trace, rec.index)
        group = worlds.get(tid)
        if group is None:
            group = _Undeclared((tid,))
            u = undeclared.get(tid)
            if u is None or rec.index < u.index:
                undeclared[tid] = rec
        key = (group, term(list(rec.facts)), term(rec.action))
        e = first.get(key)
        if e is None:
            first[key] = [at, rec.facts, rec.action]
        elif at < e[0]:
            e[:] = [at, rec.facts, rec.action]
    # read_traces reports the first step, by (trace id, index), whose trace no trace/3 fact
    # declares; a trace's least step seen before its trace/3 fact is kept until that fact
    if undeclared:
        tid = min(undeclared)
        raise undeclared_step_error(path, undeclared[tid])
    if not worlds:
        raise no_traces_error(path)
    rows = []
    for (group, _, _), (at, facts, action) in first.items():
        if isinstance(group, _Undeclared):
            group = worlds[group[0]]
        rows.append((at, group, facts, action))
    first.clear()
    rows.sort(key=lambda r: r[0])
    for _, group, facts, action in rows:
        store.add(facts, action.name, action, group=group)
    return len(worlds)


def _looks_like_sketches(path: Path) -> bool:
    """True when the file starts like a sketch file: a ``world:`` header line before any fact,
    or a first line that is a path (no bracket, no closing full stop: no Prolog clause)."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(4096).decode("utf-8", "replace")
    except OSError:
        return False
    for line in head.splitlines():
        s = line.strip()
        if not s or s.startswith(("#", "%")):
            continue
        return (re.match(r"world\s*:", s) is not None
                or re.fullmatch(r"[A-Za-z0-9_]+(?:\s*(?:->|,|\s)\s*[A-Za-z0-9_]+)+", s) is not None)
    return False


def _sketch_traces(path: Path, world_src, engine=None) -> list:
    """The traces of a sketch file's paths, in ``world_src`` or the built-in world its
    ``world:`` header names."""
    from relnav.buildings.sketch import parse_sketch_file, validate_sketch
    from relnav.catalog import builtin_names
    from relnav.files import read_text
    from relnav.loading import read_world
    from relnav.mdp.traces import traces_from_paths

    text, source = read_text(path, "sketch file"), str(path)
    if world_src is None:
        name, line, sketches = parse_sketch_file(text, source=source)
        if name is None:
            raise InputError("a sketch file without a 'world:' header: name its world with "
                             "--sketch-world WORLD", path=source,
                             line=sketches[0].line if sketches else None)
        if name not in builtin_names():
            raise InputError(f"the sketch file is for world {name!r}, which is not built in: "
                             f"give its world file with --sketch-world FILE", path=source, line=line)
        world = read_world(name, engine)
        for sk in sketches:
            validate_sketch(world, sk.places, source=source, line=sk.line)
    else:
        world = read_world(world_src, engine)
        sketches = parse_sketch_file(text, source=source, world=world).sketches
    return traces_from_paths(world, [s.places for s in sketches])


def add_source_examples(store, source: Any, *, seed: int = 0, max_per_start: int = MAX_PER_START,
                        domain=None, engine=None, sketch_world=None) -> None:
    """Add the examples of one source: a :class:`~relnav.world.World`, a trace file (one
    with a ``trace/3`` or ``step/4`` fact), a sketch file (hand-drawn paths, in
    ``sketch_world`` or the built-in world its ``world:`` header names), or a world
    (built-in name or file), whose optimal traces are walked.  A world from which no place
    reaches the goal is an error."""
    from relnav.loading import load_domain, read_world
    from relnav.mdp.solve import solve_world
    from relnav.mdp.traces import looks_like_traces

    if hasattr(source, "labels"):
        world = source
    else:
        p = Path(source)
        if p.is_file() and looks_like_traces(p):
            domain = domain or load_domain(engine=engine)
            add_trace_file_examples(store, p, actions=domain.action_arity, engine=engine)
            return
        if not p.exists() and (p.suffix or len(p.parts) > 1):
            raise InputError("file does not exist", path=str(source))
        if p.is_file() and _looks_like_sketches(p):
            add_trace_examples(store, _sketch_traces(p, sketch_world, engine))
            return
        world = read_world(source, engine)
    solution = solve_world(world, engine=engine)
    n = add_optimal_examples(store, world, solution, max_per_start=max_per_start, seed=seed,
                             engine=engine)
    if not n:
        raise InputError(f"world {world.name} gives no traces: no place can reach the goal "
                         f"(a place labelled {world.goal_label})", path=world.source)


def learn_from_sources(sources: Sequence[Any], *, bias=None, seed: int = 0,
                       max_per_start: int = MAX_PER_START, domain=None, engine=None,
                       sketch_world=None, **params):
    """A :class:`~relnav.navigation.treepolicy.TreePolicy` learned from ``sources`` (see
    :func:`add_source_examples`), one source at a time, each freed before the next.

    The same policy as ``learn_policy(traces=...)`` on the traces of the same
    sources (``seed`` and ``max_per_start`` as for
    :func:`relnav.mdp.traces.optimal_traces`); ``bias`` defaults to the bundled
    ``navigation.s``, ``params`` go to the learner.
    """
    from relnav.bridge import get_engine
    from relnav.loading import load_domain
    from relnav.navigation.treepolicy import (NAVIGATION_BIAS, PolicyLearner, TreePolicy,
                                              background_clauses, class_order,
                                              policy_text)
    from relnav.tilde.data import ExampleStore
    from relnav.tilde.settings import Settings, read_settings

    sources = list(sources)
    if sketch_world is not None and not any(
            not hasattr(s, "labels") and Path(s).is_file() and _looks_like_sketches(Path(s))
            for s in sources):
        raise InputError("--sketch-world (sketch_world=) names the world of sketch files, but no "
                         "source is a sketch file")
    engine = engine or get_engine()
    settings = bias if isinstance(bias, Settings) else read_settings(bias or NAVIGATION_BIAS, engine)
    domain = domain or load_domain(engine=engine)
    with ExampleStore(settings, engine=engine, distinct=True) as store:
        for src in progress.track(sources, desc="sources", unit="source"):
            add_source_examples(store, src, seed=seed, max_per_start=max_per_start, domain=domain,
                                engine=engine, sketch_world=sketch_world)
            gc.collect()            # the source's world, solution and traces, before the next
        if not len(store):
            raise InputError("no examples: the traces are empty")
        ds = store.dataset(background_clauses(domain, engine),
                           classes=settings.classes or class_order(domain, store.classes))
    learner = PolicyLearner(domain=domain, **params).fit(ds)
    return TreePolicy.from_text(policy_text(learner), learner=learner, engine=engine)
