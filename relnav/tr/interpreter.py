"""The T-R interpreter: tick-based execution, conditions answered by Prolog.

Semantics (Nilsson 2000, §IV-A):

* Each tick the world's percepts are written into the robot's belief module
  (replacing the previous tick's, see :func:`relnav.tr.program.percept_facts`)
  and the program is evaluated **from the root call down**, in ONE Prolog query
  (``relnav_tr:tr_step/5``): in each program the first rule whose condition
  holds is active; when its action is ``call(Sub)`` the evaluation continues in
  ``Sub`` with the bindings of the condition.  Re-deriving the whole call stack
  every tick is exactly "the conditions of every program on the stack are
  re-evaluated and the highest true condition in the highest program wins": a
  caller whose active rule changes takes control back at once.
* The leaf action is executed for one tick.  A ``durative`` action therefore runs
  while its rule stays active.  A ``ballistic`` action, once started, runs to
  completion: the interpreter keeps executing it, without evaluating, until the
  world reports it done.
* The run ends with status ``goal`` when the root program's active rule has
  action ``nil``.  A ``nil`` leaf in a called program idles the robot for the
  tick.  No true rule (``no_rule``), a call cycle (``cycle``), a too deep call
  chain (``too_deep``) raise :class:`~relnav.errors.ModelError`; the tick limit
  raises :class:`~relnav.errors.RunLimitError`.  Both carry the partial
  :class:`Run` as ``exc.run``; with ``raise_on_error=False`` the run is returned
  with that status instead.
* ``confirm=k`` (Willeke's remedy against noisy readings): a newly evaluated
  active path replaces the current one only after it has been the evaluation
  result for ``k`` consecutive ticks (``k=1``: plain T-R semantics); reaching
  the root goal is accepted at once.

Worlds implement :class:`TRWorld`: ``percepts()`` (a dict or facts) and
``execute(action) -> bool`` (one tick of a primitive action; ``True`` when the
action is complete, which matters for ballistic actions).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

from relnav.errors import InputError, ModelError, RunLimitError
from relnav.prolog_text import Compound, term
from relnav.tr.program import ProgramSet, percept_facts

STEP_GOAL = ("relnav_bridge:set_module_facts(BM, Fs), "
             "relnav_tr:tr_step(PM, BM, Root, D, Path)")


class TRWorld(Protocol):
    def percepts(self) -> Any: ...

    def execute(self, action: Any) -> bool: ...


@dataclass(frozen=True)
class Tick:
    """One tick: the active ``(program call, rule index)`` path, the action executed."""

    t: int
    path: tuple
    action: str
    kind: str
    evaluated: bool

    @property
    def rule(self) -> int:
        """Index of the active rule of the innermost program."""
        return self.path[-1][1]


@dataclass
class Run:
    ticks: list = field(default_factory=list)
    status: str = "running"
    detail: str = ""

    @property
    def rules(self) -> list:
        """The active leaf rule index at every tick."""
        return [t.rule for t in self.ticks]

    @property
    def paths(self) -> list:
        return [t.path for t in self.ticks]

    def switches(self) -> int:
        """How often the active path changed."""
        return sum(1 for a, b in zip(self.ticks, self.ticks[1:]) if a.path != b.path)


class Interpreter:
    """Runs the programs of a :class:`ProgramSet` against a :class:`TRWorld`."""

    def __init__(self, programs: ProgramSet, *, engine=None, max_depth: int = 32,
                 confirm: int = 1):
        if confirm < 1:
            raise InputError(f"confirm must be >= 1, got {confirm}")
        if engine is None:
            from relnav.bridge import get_engine
            engine = get_engine()
        self.eng = engine
        self.programs = programs
        self.max_depth = max_depth
        self.confirm = confirm
        self.pm = engine.new_module("trprog")
        engine.set_facts(self.pm, programs.facts())
        self.bm = engine.new_module("trbel")
        self._names: tuple | None = None
        self._slow = False
        self._paths: dict = {}              # answer text -> decoded path (ticks repeat)
        self._texts: dict = {}              # term -> its text (path keys, actions)
        obs = engine.value("relnav_tr:tr_observed(PM, O)", "O", PM=self.pm)
        #: ``(val names, atom names)`` the programs can observe, or ``None`` for all.
        self._observed = None if obs == "all" else (tuple(obs.args[0]), tuple(obs.args[1]))

    def close(self) -> None:
        """Remove the program and belief facts from Prolog."""
        self.eng.once("relnav_tr:tr_clear_beliefs(BM)", BM=self.bm)
        self.eng.clear_module(self.pm)
        self.eng.clear_module(self.bm)

    def evaluate(self, percepts: Any, root: Any) -> list:
        """One evaluation: the decoded path ``[("step", call, index, action) | end]``.

        Percepts given as a dict of numbers/booleans take a fast path (only the
        values cross the bridge when the names are unchanged); anything else is
        written with :func:`relnav.tr.program.percept_facts`.  Both give the same
        beliefs.  When the programs can observe only some percepts (see
        ``relnav_tr:tr_observed/2``: every condition reads ``val(Name, _)`` with a
        fixed name, or atoms), only those cross the bridge, from any dict: the
        others cannot change which rules are active.
        """
        fast = _numeric(percepts) if self._observed is None else _observed(percepts, self._observed)
        if fast is not None:
            names, values, atoms = fast
            if self._slow:
                self.eng.clear_module(self.bm)
                self._slow = False
            same = names == self._names
            self._names = names
            vals = Compound("v", tuple(values)) if values else []
            return list(self.eng.apply("relnav_tr", "tr_tick",
                                       [self.pm, self.bm, "same" if same else list(names), vals,
                                        atoms, root, self.max_depth], memo=self._paths))
        if not self._slow:
            self.eng.once("relnav_tr:tr_clear_beliefs(BM)", BM=self.bm)
            self._names, self._slow = None, True
        row = self.eng.once(STEP_GOAL, BM=self.bm, Fs=percept_facts(percepts), PM=self.pm,
                            Root=root, D=self.max_depth)
        if row is None:
            raise ModelError("tr_step/5 failed")
        return row["Path"]

    def run(self, world: TRWorld, root: Any, *, max_ticks: int = 1000,
            raise_on_error: bool = True) -> Run:
        """Execute ``root`` (a program head, e.g. ``"grab_bar"`` or ``Compound("goto", ("b",))``)."""
        run = Run()
        current = None          # (path, leaf action, kind)
        pending, pending_n = None, 0
        t = 0
        while True:
            if t >= max_ticks:
                return self._end(run, "step_limit", f"no goal after {max_ticks} ticks",
                                 RunLimitError, raise_on_error)
            path = self.evaluate(world.percepts(), root)
            steps, end = _split(path)
            if end is not None:
                kind, call = end
                msg = {"no_rule": "no rule of {} has a true condition",
                       "cycle": "call cycle: {} calls itself",
                       "too_deep": "call chain deeper than the limit at {}"}[kind].format(term(call))
                return self._end(run, kind, msg, ModelError, raise_on_error)
            key = tuple((self._text(c), i) for c, i, _ in steps)
            action = steps[-1][2]
            new = (key, action)
            if action == "nil" and len(key) == 1:   # the goal is accepted at once
                run.status = "goal"
                return run
            if current is None or new[0] == current[0] or self.confirm == 1:
                current, pending, pending_n = new, None, 0
            else:
                pending_n = pending_n + 1 if pending == new else 1
                pending = new
                if pending_n >= self.confirm:
                    current, pending, pending_n = new, None, 0
            key, action = current
            kind = "nil" if action == "nil" else action.name
            if kind == "nil" and len(key) == 1:
                run.status = "goal"
                return run
            prim = None if kind == "nil" else action.args[0]
            run.ticks.append(Tick(t, key, self._text(action), kind, True))
            done = world.execute("nil" if prim is None else prim)
            t += 1
            if kind == "ballistic":
                while not done:
                    if t >= max_ticks:
                        return self._end(run, "step_limit", f"no goal after {max_ticks} ticks",
                                         RunLimitError, raise_on_error)
                    run.ticks.append(Tick(t, key, self._text(action), kind, False))
                    done = world.execute(prim)
                    t += 1

    def _text(self, value: Any) -> str:
        """``term(value)``, remembered (the same calls and actions recur every tick)."""
        text = self._texts.get(value)
        if text is None:
            if len(self._texts) >= 10_000:
                self._texts.clear()
            text = self._texts[value] = term(value)
        return text

    @staticmethod
    def _end(run: Run, status: str, msg: str, exc, raise_on_error: bool) -> Run:
        run.status, run.detail = status, msg
        if raise_on_error:
            e = exc(msg)
            e.run = run
            raise e
        return run

    def __enter__(self) -> "Interpreter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _numeric(percepts: Any):
    """``(names, values, true_atoms)`` for a dict of numbers/booleans, else ``None``."""
    if not isinstance(percepts, dict):
        return None
    values, atoms = [], []
    for k, v in percepts.items():
        if hasattr(v, "item"):
            v = v.item()
        if isinstance(v, bool):
            values.append(1 if v else 0)
            if v:
                atoms.append(k)
        elif isinstance(v, (int, float)) and isinstance(k, str):
            values.append(float(v))
        else:
            return None
    return tuple(percepts), values, atoms


_MISSING = object()


def _observed(percepts: Any, observed: tuple):
    """``(names, values, true_atoms)`` of the observed percepts of a dict (see
    :meth:`Interpreter.evaluate`), else ``None``: exactly the ``val/2`` facts and
    atoms :func:`relnav.tr.program.percept_facts` would write for those names."""
    if not isinstance(percepts, dict):
        return None
    val_names, atom_names = observed
    names, values = [], []
    get = percepts.get
    for k in val_names:
        v = get(k, _MISSING)
        t = type(v)
        if t is float:
            names.append(k)
            values.append(v)
            continue
        if v is _MISSING:
            continue
        if hasattr(v, "item"):
            v = v.item()
            t = type(v)
        if t is bool:
            names.append(k)
            values.append(1 if v else 0)
        elif t is int or t is float:
            names.append(k)
            values.append(float(v))
    atoms = []
    for a in atom_names:
        v = get(a)
        if hasattr(v, "item"):
            v = v.item()
        if v is True:
            atoms.append(a)
    return tuple(names), values, atoms


def _split(path: list):
    steps, end = [], None
    for item in path:
        if isinstance(item, Compound) and item.name == "step":
            steps.append(item.args)
        elif isinstance(item, Compound):
            end = (item.name, item.args[0])
    return steps, end
