"""Grounding a *token model* in bulk: the relation of its actions as a join of fact columns.

A token model is an RMDP whose states are single fluents ``F(X)`` over one fluent
predicate (navigation: ``[in(r5)]``), whose abstract actions each replace the body
fluent ``F(V)`` by the head fluent ``F(U)``, and whose every argument is a variable,
an atom or an integer (``relnav_rmdp:token_begin/5`` decides; it answers ``none``
for any other model, and :func:`ground_tokens` then returns ``None``).  For such a
model the ground actions of state ``[F(x)]`` are the solutions of the action body
with ``V = x``: a conjunctive query over the world's facts, computed here for a
whole frontier of states at once on integer-coded columns (sort-merge joins in
numpy), with exactly the semantics of ``ground_mdp/5``:

* body atoms are joined left to right; an atom of a predicate the world defines by
  facts only is joined with its columns (fetched from the world module once); any
  other atom (a background rule, a built-in) is called in Prolog, as
  ``ground_mdp/5`` calls it, once per distinct tuple of the variables bound before
  it (``token_call/6``);
* then object identity (bound variables pairwise distinct, none a constant of the
  body), the ``\\=`` constraints, a ground action, an outcome other than the state,
  and no integrity constraint violated by the outcome (checked in Prolog);
* each state's (action, probability, outcome) triples are deduplicated and taken in
  Prolog's standard order of terms (integers before atoms, atoms by code point,
  compounds by arity, name, arguments); states and actions are numbered in order of
  discovery, breadth first, round by round;
* the value, absorbing flag and violation flag of a state are those of the compiled
  clauses ``ground_mdp/5`` uses: computed here with the same joins when every value
  rule (absorbing condition, constraint) of the model matches the fluent and facts only
  (``py`` in ``token_begin/5``'s spec), else in Prolog, for the initial states when the
  model is installed and for each new outcome by ``token_info/3``.

So the :class:`~relnav.mdp.grounding.GroundMDP` is the one ``ground_mdp/5`` gives,
array for array and text for text (``tests/test_grounding_tokens.py`` checks both
on generated worlds and domains).  Texts of states and actions are written here
when every name and value in them is a plain atom (``[a-z][A-Za-z0-9_]*``, not an
operator) or a non-negative integer, and by Prolog's ``write_term/3`` otherwise.
More than :data:`MAX_ROUNDS` breadth-first rounds with fewer than
:data:`MIN_STATES_PER_ROUND` states a round on average (a deep, thin search, where
one numpy pass per round costs more than it saves) also answers ``None``: the
general grounding takes over.
"""
from __future__ import annotations

import gc
import itertools
import os
import re
import tempfile
from pathlib import Path

import numpy as np

from ..loading import escape_field, unescape_field
from ..prolog_text import Compound

#: Breadth-first rounds after which the bulk grounding gives way to the general one,
#: unless the rounds so far numbered at least :data:`MIN_STATES_PER_ROUND` states each
#: on average (a round costs about what ``ground_mdp/5`` spends on 20-30 states, plus
#: less than it per state of the frontier: a deep search with a wide frontier, as from
#: the exits of a large building, is still faster in bulk; a thin one is not).
MAX_ROUNDS = 16
MIN_STATES_PER_ROUND = 100

#: Rows a join of an action body may build at once before its frontier is split into
#: slices (an atom none of whose variables is bound yet joins every frontier row with
#: every fact: ``[in(R), place(R1), con(R, R1)]`` over 6000 places is 3.6x10^7 rows).
ROW_BUDGET = 1 << 21

_LONG_INT = re.compile(r"\d{19}")
_PLAIN = re.compile(r"[a-z][A-Za-z0-9_]*")
_EMPTY = np.zeros(0, dtype=np.int64)


class NotTokenModel(Exception):
    """The model, or a value met while grounding it, is outside the bulk path."""


class _TooWide(Exception):
    """A join over the whole frontier would build more than :data:`ROW_BUDGET` rows."""

    def __init__(self, rows: int):
        super().__init__(rows)
        self.rows = rows


# -- reading the column files of relnav_rmdp -------------------------------------------------

class _Columns:
    """A file of columns written by ``relnav_rmdp`` (see ``token_begin/5``)."""

    def __init__(self, path: Path):
        with open(path, encoding="utf-8", newline="") as fh:
            self.text = fh.read()
        self.i = 0

    def _line(self) -> str:
        j = self.text.index("\n", self.i)
        line = self.text[self.i:j]
        self.i = j + 1
        return line

    def column(self) -> list | np.ndarray:
        """The next column: a list of values (str for atoms, int), or a float array for ``n``."""
        kind, k, n = self._line().split(" ")
        k, n = int(k), int(n)
        flags = np.fromstring(self._line(), dtype=np.int64, sep=" ") if kind == "m" else None
        body = self.text[self.i:self.i + n]
        self.i += n
        if self.text[self.i:self.i + 1] != "\n":
            raise NotTokenModel("column file out of step")
        self.i += 1
        if k == 0:
            return np.zeros(0) if kind == "n" else []
        if kind == "n":
            return np.fromstring(body, dtype=float, sep=" ")
        if kind == "i":
            return _ints(body, " ", k)
        vals = body.split("\t")
        if len(vals) != k:              # an atom holds a tab
            raise NotTokenModel("an atom holds a tab")
        if kind == "a":
            return vals
        if flags is None or len(flags) != k:
            raise NotTokenModel("column file out of step")
        return [int(v) if f else v for v, f in zip(vals, flags.tolist())]


def _ints(body: str, sep: str, k: int) -> list[int]:
    if _LONG_INT.search(body):          # beyond int64: not for numpy
        raise NotTokenModel("an integer beyond 64 bits")
    arr = np.fromstring(body, dtype=np.int64, sep=sep)
    if len(arr) != k:
        raise NotTokenModel("column file out of step")
    return arr.tolist()


def _field(v) -> str:
    """A typed field of the token files: ``i`` and an integer, ``a`` and an escaped atom."""
    return f"i{v}" if isinstance(v, int) else "a" + escape_field(v)


def _unfield(f: str):
    if f[0] == "i":
        return int(f[1:])
    if f[0] != "a":
        raise NotTokenModel(f"bad field {f!r}")
    return unescape_field(f[1:])


def _write_fields(path: str, rows) -> None:
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write("".join("\t".join(map(_field, r)) + "\n" for r in rows))


def _read_lines(path: str) -> list[str]:
    with open(path, encoding="utf-8", newline="") as fh:
        text = fh.read()
    return text.split("\n")[:-1] if text else []


# -- values as integer codes -----------------------------------------------------------------

class _Codes:
    """Atoms (str) and integers (int) as int64 codes: equal codes, equal terms."""

    def __init__(self):
        self.of: dict = {}
        self.rev: list = []             # rev[code] is the value of a code
        self._array = None

    @property
    def next(self) -> int:
        return len(self.rev)

    def encode(self, vals) -> np.ndarray:
        if len(vals) == 0:
            return _EMPTY
        of = self.of
        if not of:                      # the first column: every value is new
            n0 = len(self.rev)
            of.update(zip(vals, range(n0, n0 + len(vals))))
            self.rev.extend(vals)
            self._array = None
            return np.fromiter(map(of.__getitem__, vals), dtype=np.int64, count=len(vals))
        out = np.fromiter(map(of.get, vals, itertools.repeat(-1)), dtype=np.int64, count=len(vals))
        missing = np.flatnonzero(out < 0)
        if len(missing):
            self._array = None
            for i in missing.tolist():
                v = vals[i]
                c = of.get(v)
                if c is None:
                    c = of[v] = len(self.rev)
                    self.rev.append(v)
                out[i] = c
        return out

    def code(self, v) -> int | None:
        return self.of.get(v)

    def values(self) -> np.ndarray:
        """``values()[code]`` is the value of a code (an object array)."""
        if self._array is None or len(self._array) != len(self.rev):
            self._array = np.empty(len(self.rev), dtype=object)
            self._array[:] = self.rev
        return self._array


def _std_rank(vals: list) -> np.ndarray:
    """Rank of each value in Prolog's standard order (integers by value, then atoms by code
    point: the order of Python's ``str`` comparison, and of numpy's when no text holds a NUL)."""
    ints = [i for i, v in enumerate(vals) if isinstance(v, int)]
    strs = [i for i, v in enumerate(vals) if not isinstance(v, int)]
    ints.sort(key=vals.__getitem__)
    texts = [vals[i] for i in strs]
    if texts and max(map(len, texts)) <= 64 and "\0" not in "".join(texts):
        order = np.asarray(strs, dtype=np.int64)[np.argsort(np.array(texts), kind="stable")]
    else:
        strs.sort(key=vals.__getitem__)
        order = np.asarray(strs, dtype=np.int64)
    rank = np.empty(len(vals), dtype=np.int64)
    rank[np.concatenate([np.asarray(ints, dtype=np.int64), order])] = np.arange(len(vals))
    return rank


def _dense(cols: list[np.ndarray], compact: bool = False) -> np.ndarray:
    """One int64 key per row of several code columns: equal rows, equal keys (with
    ``compact``, keys ``0..distinct-1``)."""
    k = cols[0]
    for c in cols[1:]:
        _, k = np.unique(k, return_inverse=True)
        lo = int(c.min()) if len(c) else 0
        k = k.astype(np.int64) * (int(c.max()) - lo + 1 if len(c) else 1) + (c - lo)
    if compact:
        _, k = np.unique(k, return_inverse=True)
    return k.astype(np.int64).ravel()


def _join(left: np.ndarray, right: np.ndarray, order: np.ndarray | None = None):
    """Row pairs (i, j) with ``left[i] == right[j]``, i ascending, j in ``right``'s order."""
    if order is None:
        order = np.argsort(right, kind="stable")
    rs = right[order]
    lo = np.searchsorted(rs, left, "left")
    hi = np.searchsorted(rs, left, "right")
    cnt = hi - lo
    li = np.repeat(np.arange(len(left)), cnt)
    starts = np.repeat(lo - np.concatenate([[0], np.cumsum(cnt)[:-1]]), cnt)
    return li, order[starts + np.arange(len(li))]


# -- the grounding ---------------------------------------------------------------------------

def _tag(t):
    """A tagged spec argument: ('v', index) or ('c', value)."""
    if isinstance(t, Compound) and len(t.args) == 1:
        if t.name == "v":
            return ("v", int(t.args[0]))
        if t.name == "a" and isinstance(t.args[0], str):
            return ("c", t.args[0])
        if t.name == "i" and isinstance(t.args[0], int) and not isinstance(t.args[0], bool):
            return ("c", int(t.args[0]))
    raise NotTokenModel(f"unexpected spec argument {t!r}")


class _Action:
    """One abstract action of a token model, decoded from ``token_begin/5``'s spec.

    ``fluent`` is the body fluent's argument, ``head`` the action's arguments and ``u``
    the outcome's, each ``('v', var)`` or ``('c', value)``; ``statics`` the other body
    atoms in join order (see :func:`_join_order`): ``('fact', pred_index, args)``, joined
    on the fact columns, or ``('call', (name, arity), args)``, called in Prolog;
    ``consts`` the constants of the body (object identity), ``cons`` its ``\\=`` pairs;
    ``prob``/``ptext`` the success probability as a float and as Prolog wrote it.
    """

    def __init__(self, index: int, t: Compound):
        name, arity, ptext, fl, statics, head, u, nvars, consts, cons = t.args
        self.index = index
        self.name = str(name)
        self.arity = int(arity)
        self.ptext = str(ptext)
        self.prob = _number(self.ptext)
        self.p_is_int = isinstance(ptext, int) and not isinstance(ptext, bool)
        self.fluent = _tag(fl)
        self.statics = []
        for s in statics:
            if s.name == "fact":
                self.statics.append(("fact", int(s.args[0]), tuple(_tag(a) for a in s.args[1])))
            else:
                pred = s.args[0]        # Name/Arity: part of the within-round cache key
                self.statics.append(("call", (str(pred.args[0]), int(pred.args[1])),
                                     tuple(_tag(a) for a in s.args[1])))
        self.statics = _join_order(self.statics, {self.fluent[1]} if self.fluent[0] == "v" else set())
        self.head = tuple(_tag(a) for a in head)
        self.u = _tag(u)
        self.nvars = int(nvars)
        self.consts = [_tag(c)[1] for c in consts]
        self.cons = [(_tag(c.args[0]), _tag(c.args[1])) for c in cons]


def _join_order(statics: list, bound: set) -> list:
    """The statics with each run of fact atoms between calls reordered: next the first atom
    that shares a variable with those bound before it, else the first left.  A run of
    facts has the same solutions in any order (and the rows are deduplicated and sorted
    afterwards), and a call still sees the bindings it saw; but joining on a bound
    variable first never builds the product of the frontier with a whole table."""
    out, run = [], []

    def flush():
        while run:
            pick = next((st for st in run if any(k == "v" and x in bound for k, x in st[2])), run[0])
            run.remove(pick)
            out.append(pick)
            bound.update(x for k, x in pick[2] if k == "v")

    for st in statics:
        if st[0] == "fact":
            run.append(st)
        else:
            flush()
            out.append(st)
            bound.update(x for k, x in st[2] if k == "v")
    flush()
    return out


def _cond(t: Compound) -> tuple:
    fl, statics, nvars, consts, cons = t.args
    return (tuple(dict.fromkeys(_tag(a) for a in fl)),
            tuple(("fact", int(s.args[0]), tuple(_tag(a) for a in s.args[1])) for s in statics),
            int(nvars), [_tag(c)[1] for c in consts],
            [(_tag(c.args[0]), _tag(c.args[1])) for c in cons])


def _kind(t):
    """``("py", conditions)`` or ``"pl"`` / ``"lazy"`` (see ``token_begin/5``)."""
    if isinstance(t, Compound) and t.name == "py":
        return ("py", list(t.args[0]))
    return str(t)


def _number(text) -> float:
    """A number as Prolog wrote it, decoded as the general path decodes it."""
    arr = np.fromstring(str(text), dtype=float, sep=" ")
    if len(arr) != 1:
        raise NotTokenModel(f"not a number: {text!r}")
    return float(arr[0])


class _Grounder:
    """The breadth-first grounding of one token model over one world (:meth:`run`).

    Values (atoms as ``str``, integers as ``int``) are coded as int64 by ``codes``;
    ``facts[i]`` holds the code columns of the spec's i-th fact predicate.  Per round,
    every action's body is joined over the whole frontier (``_prefix_cache`` shares the
    joins of equal body prefixes between the actions of a round); outcomes get their
    violation flag, absorbing flag and value once (``viol_of``, ``info``), and states and
    actions are numbered as ``ground_mdp/5`` numbers them.  Anything outside the bulk
    path raises :class:`NotTokenModel`.
    """

    def __init__(self, engine, domain_module: str, world_module: str, spec: Compound,
                 cols: _Columns, tmpdir: str):
        self.engine = engine
        self.dmod, self.wmod = domain_module, world_module
        fluent, acts, preds, states, ops = spec.args
        self.fluent = str(fluent)
        self.actions = [_Action(i, a) for i, a in enumerate(acts)]
        self.ops = set(map(str, ops))
        self.tmpdir = tmpdir
        self.codes = _Codes()
        values, absorbing, violations = (_kind(k) for k in states.args)
        self.values = (values[0], [(_number(c.args[0]), _cond(c.args[1])) for c in values[1]]) \
            if values != "pl" else "pl"
        self.absorbing = ("py", [_cond(c) for c in absorbing[1]]) if absorbing != "pl" else "pl"
        self.violations = ("py", [_cond(c) for c in violations[1]]) \
            if isinstance(violations, tuple) else violations
        init = cols.column()
        self.init_codes = self.codes.encode(init)
        init_abs = np.asarray(cols.column(), dtype=np.int64) if self.absorbing == "pl" else None
        init_val = cols.column() if self.values == "pl" else None
        init_viol = np.asarray(cols.column(), dtype=np.int64) if self.violations == "pl" else None
        self.facts = []
        for p in preds:
            arity = int(p.args[1])
            self.facts.append([self.codes.encode(cols.column()) for _ in range(arity)])
        self._order_cache: dict = {}
        self._prefix_cache: dict = {}
        self._split_ok = False          # may a join raise _TooWide (see _rows)
        self.init_abs = init_abs if init_abs is not None else self._any(self.absorbing[1], self.init_codes)
        self.init_val = init_val if init_val is not None else self._value(self.init_codes)
        self.viol_of = np.full(self.codes.next, -1, dtype=np.int64)  # code -> violates (-1: not known)
        self.info = {}                  # code -> (absorbing, value) of a state not yet numbered
        if init_viol is not None:
            self.viol_of[self.init_codes] = init_viol
        elif self.violations != "lazy":
            self.viol_of[self.init_codes] = self._any(self.violations[1], self.init_codes)

    # conjunctions of fluents and facts over states (value rules, absorbing, constraints)
    def _matches(self, cond, states: np.ndarray) -> np.ndarray:
        fluents, statics, nvars, consts, cons = cond
        n = len(states)
        out = np.zeros(n, dtype=bool)
        if len(fluents) > 1:            # F(a), F(b) on a single fluent: a = b, against OI
            return out
        cols: dict[int, np.ndarray] = {}
        if not fluents:                 # the same for every state: matched once
            if not statics:
                return ~out
            pos = np.zeros(1, dtype=np.int64)
        else:
            kind, x = fluents[0]
            pos = np.arange(n)
            if kind == "v":
                cols[x] = states
            else:
                c = self.codes.code(x)
                pos = pos[states == (-1 if c is None else c)]
        for st in statics:
            pos, cols = self._fact(st[1], st[2], pos, cols)
            if not len(pos):
                return out
        keep = self._identity(nvars, consts, cons, pos, cols)
        if keep is None:
            return out
        if not fluents:
            return out | bool(keep.any())
        out[pos[keep]] = True
        return out

    def _any(self, conds, states: np.ndarray) -> np.ndarray:
        out = np.zeros(len(states), dtype=bool)
        for cond in conds:
            out |= self._matches(cond, states)
        return out.astype(np.int64)

    def _value(self, states: np.ndarray) -> np.ndarray:
        """The value rules' maximum over the states (0 where none matches)."""
        best = np.full(len(states), -np.inf)
        hit = np.zeros(len(states), dtype=bool)
        for c, cond in self.values[1]:
            m = self._matches(cond, states)
            best[m] = np.maximum(best[m], c)
            hit |= m
        best[~hit] = 0.0
        return best

    def _tmp(self, name: str) -> str:
        return os.path.join(self.tmpdir, name)

    # one action over a frontier of state codes
    def _bind(self, act: _Action, frontier: np.ndarray, cache: bool = True):
        pos = np.arange(len(frontier))
        cols: dict[int, np.ndarray] = {}
        kind, x = act.fluent
        if kind == "v":
            cols[x] = frontier
        else:
            c = self.codes.code(x)
            keep = frontier == (-1 if c is None else c)
            pos = pos[keep]
        prefix: tuple = (act.fluent,)
        for si, st in enumerate(act.statics):
            prefix = prefix + (st,)
            hit = self._prefix_cache.get(prefix) if cache else None
            if hit is not None:
                pos, cols = hit
                continue
            if st[0] == "fact":
                pos, cols = self._fact(st[1], st[2], pos, cols)
            else:
                pos, cols = self._call(act, si, st[2], pos, cols)
            if len(pos) == 0:
                return pos, cols
            if cache:
                self._prefix_cache[prefix] = (pos, cols)
        return pos, cols

    def _fact(self, pi: int, args, pos, cols):
        table = self.facts[pi]
        n = len(table[0]) if table else 0
        mask = np.ones(n, dtype=bool)
        first: dict[int, int] = {}
        bound, free = [], []
        for j, (kind, x) in enumerate(args):
            if kind == "c":
                c = self.codes.code(x)
                mask &= table[j] == (-1 if c is None else c)
            elif x in cols:
                bound.append((j, x))
            elif x in first:
                mask &= table[j] == table[first[x]]
            else:
                first[x] = j
                free.append((j, x))
        tix = np.flatnonzero(mask) if not mask.all() else None
        if bound:
            if len(bound) == 1 and tix is None:
                j, v = bound[0]
                key = (pi, j)
                order = self._order_cache.get(key)
                if order is None:
                    order = self._order_cache[key] = np.argsort(table[j], kind="stable")
                li, tj = _join(cols[v], table[j], order)
            else:
                sel = np.arange(n) if tix is None else tix
                lk = [cols[v] for _, v in bound]
                rk = [table[j][sel] for j, _ in bound]
                k = _dense([np.concatenate([a, b]) for a, b in zip(lk, rk)])
                li, tj = _join(k[:len(pos)], k[len(pos):])
                tj = sel[tj]
        else:
            sel = np.arange(n) if tix is None else tix
            if self._split_ok and len(pos) * len(sel) > ROW_BUDGET:
                raise _TooWide(len(pos) * len(sel))
            li = np.repeat(np.arange(len(pos)), len(sel))
            tj = np.tile(sel, len(pos))
        out = {v: c[li] for v, c in cols.items()}
        for j, v in free:
            out[v] = table[j][tj]
        return pos[li], out

    def _call(self, act: _Action, si: int, args, pos, cols):
        bound = [x for kind, x in args if kind == "v" and x in cols]
        bound = list(dict.fromkeys(bound))
        free = list(dict.fromkeys(x for kind, x in args if kind == "v" and x not in cols))
        if bound:
            key = _dense([cols[b] for b in bound])
            uniq, first, inv = np.unique(key, return_index=True, return_inverse=True)
        else:
            first, inv = np.zeros(1 if len(pos) else 0, dtype=np.int64), np.zeros(len(pos), dtype=np.int64)
        if len(first) == 0:
            return pos, cols
        rev = self.codes.values()
        tuples = [[rev[cols[b][i]] for b in bound] for i in first.tolist()]
        src, dst = self._tmp("call-in.txt"), self._tmp("call-out.txt")
        _write_fields(src, tuples)
        ok = self.engine.once("relnav_rmdp:token_call(D, W, at(A, S), B, I, O)", D=self.dmod,
                              W=self.wmod, A=act.index, S=si, B=bound, I=src, O=dst)
        if ok is None:
            raise NotTokenModel("a call answered a value other than an atom or an integer")
        lines = [ln.split("\t") for ln in _read_lines(dst)]
        if any(len(ln) != len(free) + 1 for ln in lines):
            raise NotTokenModel("call answers out of step")
        idx = np.asarray([_unfield(ln[0]) for ln in lines], dtype=np.int64)
        if self._split_ok and len(idx) and len(pos) > ROW_BUDGET // max(1, len(idx)):
            rows = int(np.bincount(idx, minlength=len(first))[inv].sum())
            if rows > ROW_BUDGET:
                raise _TooWide(rows)
        li, rj = _join(inv.astype(np.int64), idx)
        out = {v: c[li] for v, c in cols.items()}
        for k, v in enumerate(free):
            vals = self.codes.encode([_unfield(ln[k + 1]) for ln in lines])
            out[v] = vals[rj]
        return pos[li], out

    def _rows(self, act: _Action, frontier: np.ndarray, cache: bool = True):
        """(pos, head arg codes, outcome codes) of the action's solutions over the frontier.

        A join that would build more than :data:`ROW_BUDGET` rows is done again on slices
        of the frontier (without the within-round cache, which holds whole frontiers);
        a single state's join is built whatever its size, as ``ground_mdp/5`` builds it."""
        self._split_ok = len(frontier) > 1
        try:
            pos, cols = self._bind(act, frontier, cache)
        except _TooWide as wide:
            return self._sliced(act, frontier, wide.rows)
        finally:
            self._split_ok = False
        if len(pos) == 0:
            return None
        keep = self._identity(act.nvars, act.consts, act.cons, pos, cols)
        if keep is None:
            return None
        if any(k == "v" and x not in cols for k, x in act.head):
            return None                 # never ground
        if act.u[0] == "v" and act.u[1] not in cols:
            raise NotTokenModel("an outcome left unbound")
        head = [self._column(h, cols, len(pos)) for h in act.head]
        u = self._column(act.u, cols, len(pos))
        keep &= u != frontier[pos]
        if not keep.all():
            pos, u = pos[keep], u[keep]
            head = [h[keep] for h in head]
        return pos, head, u

    def _sliced(self, act: _Action, frontier: np.ndarray, rows: int):
        """:meth:`_rows` over slices of the frontier, each about :data:`ROW_BUDGET` rows
        wide (the rows of the frontier's first too wide join are spread evenly)."""
        k = min(len(frontier), -(-2 * rows // ROW_BUDGET))
        step = -(-len(frontier) // k)
        parts = []
        for s in range(0, len(frontier), step):
            r = self._rows(act, frontier[s:s + step], cache=False)
            if r is not None and len(r[0]):
                parts.append((r[0] + s, r[1], r[2]))
        if not parts:
            return None
        return (np.concatenate([p[0] for p in parts]),
                [np.concatenate([p[1][j] for p in parts]) for j in range(len(act.head))],
                np.concatenate([p[2] for p in parts]))

    def _identity(self, nvars, consts, cons, pos, cols):
        """Object identity and the ``\\=`` constraints over the rows: a mask, or None if no
        row can pass."""
        keep = np.ones(len(pos), dtype=bool)
        bound_vars = [v for v in range(nvars) if v in cols]
        for a, b in itertools.combinations(bound_vars, 2):
            keep &= cols[a] != cols[b]
        cc = [c for c in (self.codes.code(v) for v in consts) if c is not None]
        if cc:
            for v in bound_vars:
                keep &= ~np.isin(cols[v], cc)
        for x, y in cons:
            if x == y:
                return None
            if (x[0] == "v" and x[1] not in cols) or (y[0] == "v" and y[1] not in cols):
                continue
            if x[0] == "c" and y[0] == "c":
                continue
            keep &= self._column(x, cols, len(pos)) != self._column(y, cols, len(pos))
        return keep

    def _column(self, t, cols, n: int) -> np.ndarray:
        kind, x = t
        if kind == "v":
            return cols[x]
        c = self.codes.code(x)
        if c is None:
            c = int(self.codes.encode([x])[0])
        return np.full(n, c, dtype=np.int64)

    def _state_info(self, codes: np.ndarray) -> None:
        """Violation flags (and absorbing flag, value) of outcome codes not yet known."""
        self.viol_of = _grow(self.viol_of, self.codes.next, -1)
        unknown = self.viol_of[codes] < 0
        if not unknown.any():
            return
        todo = np.unique(codes[unknown])
        if "pl" not in (self.values, self.absorbing) and isinstance(self.violations, tuple):
            viol = self._any(self.violations[1], todo)
            self.viol_of[todo] = viol
            ok = todo[viol == 0]
            self.info.update(zip(ok.tolist(), zip(self._any(self.absorbing[1], ok).tolist(),
                                                  self._value(ok).tolist())))
            return
        todo = todo.tolist()
        rev = self.codes.values()
        src, dst = self._tmp("info-in.txt"), self._tmp("info-out.txt")
        _write_fields(src, [[rev[c]] for c in todo])
        self.engine.once("relnav_rmdp:token_info(F, I, O)", F=self.fluent, I=src, O=dst)
        lines = _read_lines(dst)
        if len(lines) != len(todo):
            raise NotTokenModel("state answers out of step")
        for c, ln in zip(todo, lines):
            f = ln.split(" ")
            self.viol_of[c] = int(f[0])
            if f[0] == "0":
                self.info[c] = (int(f[1]), _number(f[2]))

    def run(self):
        """The ground MDP (see :func:`relnav.mdp.grounding.assemble`)."""
        from .grounding import assemble

        codes = self.codes
        # the initial states, numbered in order, duplicates dropped
        if len(_present([self.init_codes], codes.next)) == len(self.init_codes):
            first = np.arange(len(self.init_codes))
        else:
            _, first = np.unique(self.init_codes, return_index=True)
            first.sort()
        st_codes = [self.init_codes[first]]
        st_abs = [self.init_abs[first]]
        st_val = [np.asarray(self.init_val, dtype=float)[first]]
        sid = _grow(np.zeros(0, dtype=np.int64), codes.next, -1)
        sid[st_codes[0]] = np.arange(len(first))
        n_states = len(first)
        frontier_ids = np.flatnonzero(st_abs[0] == 0)
        frontier = st_codes[0][frontier_ids]

        names = sorted({(a.arity > 0, a.arity, a.name) for a in self.actions})
        name_rank = {k: i for i, k in enumerate(names)}
        ps = sorted({(a.prob, a.p_is_int, a.ptext) for a in self.actions})
        p_rank = {k[2]: i for i, k in enumerate(ps)}
        width = max((a.arity for a in self.actions), default=0)

        act_ids = _ActionIds(len(names))  # (name rank, argument codes...) of the numbered actions
        trans = []
        rounds = 0
        while len(frontier):
            rounds += 1
            if rounds > MAX_ROUNDS and n_states < MIN_STATES_PER_ROUND * rounds:
                raise NotTokenModel("too many breadth-first rounds for their states")
            self._prefix_cache.clear()
            parts = []
            for act in self.actions:
                r = self._rows(act, frontier)
                if r is not None and len(r[0]):
                    parts.append((act, *r))
            if not parts:
                break
            u = np.concatenate([p[3] for p in parts])
            self._state_info(u)
            ok = self.viol_of[u] == 0
            n = [len(p[1]) for p in parts]
            pos = np.concatenate([p[1] for p in parts])[ok]
            aidx = np.repeat([p[0].index for p in parts], n)[ok]
            nrank = np.repeat([name_rank[(p[0].arity > 0, p[0].arity, p[0].name)] for p in parts], n)[ok]
            prank = np.repeat([p_rank[p[0].ptext] for p in parts], n)[ok]
            args = [np.concatenate([p[2][k] if k < len(p[2]) else np.full(len(p[1]), -1, dtype=np.int64)
                                    for p in parts])[ok] for k in range(width)]
            u = u[ok]
            if len(pos) == 0:
                break
            # each state's triples A-(P-O) in standard order, deduplicated; states in frontier order
            used = _present([u] + args, codes.next)
            rank_of = np.full(codes.next, -1, dtype=np.int64)
            rank_of[used] = _std_rank(codes.values()[used].tolist())
            keys = ([rank_of[u], prank] + [np.where(a >= 0, rank_of[a], -1) for a in reversed(args)]
                    + [nrank, pos])
            order = np.lexsort(keys)
            sk = np.stack([k[order] for k in keys])
            keep = np.ones(len(order), dtype=bool)
            keep[1:] = (sk[:, 1:] != sk[:, :-1]).any(axis=0)
            order = order[keep]
            pos, aidx, nrank, u = pos[order], aidx[order], nrank[order], u[order]
            args = [a[order] for a in args]
            # actions, numbered by first occurrence
            rows = np.stack([nrank] + args, axis=1)
            aid = act_ids.ids(rows, codes.next)
            # states, numbered by first occurrence of the outcome
            sid = _grow(sid, codes.next, -1)
            fresh = u[sid[u] < 0]
            _, f_first = np.unique(fresh, return_index=True)
            new = fresh[np.sort(f_first)]
            sid[new] = n_states + np.arange(len(new))
            trans.append((frontier_ids[pos], aid, sid[u], aidx))
            if len(new):
                ab = np.asarray([self.info[c][0] for c in new.tolist()], dtype=np.int64)
                st_codes.append(new)
                st_abs.append(ab)
                st_val.append(np.asarray([self.info[c][1] for c in new.tolist()], dtype=float))
                frontier_ids = n_states + np.flatnonzero(ab == 0)
                frontier = new[ab == 0]
                n_states += len(new)
            else:
                frontier = _EMPTY

        state_codes = np.concatenate(st_codes)
        probs = np.array([a.prob for a in self.actions] + [0.0])
        src = np.concatenate([t[0] for t in trans]) if trans else _EMPTY
        act = np.concatenate([t[1] for t in trans]) if trans else _EMPTY
        dst = np.concatenate([t[2] for t in trans]) if trans else _EMPTY
        prob = probs[np.concatenate([t[3] for t in trans])] if trans else np.zeros(0)
        keys = np.concatenate(act_ids.rows) if act_ids.rows else np.zeros((0, width + 1), dtype=np.int64)
        states, actions, place = self._texts(state_codes, keys, names)
        return assemble(states, actions, src, act, dst, prob, np.concatenate(st_val),
                        np.concatenate(st_abs), place=place)

    def _texts(self, state_codes, keys, names):
        """The texts of the states and actions as ``ground_mdp/5`` writes them (``write_term/3``,
        quoted), and the place of each state (see :func:`relnav.mdp.grounding.place_of`)."""
        from .grounding import place_of

        rev = self.codes.values()
        text = np.empty(len(rev), dtype=object)
        plain = np.zeros(len(rev), dtype=bool)
        used = _present([state_codes, keys[:, 1:].ravel()], len(rev))
        vals = rev[used].tolist()
        ops = self.ops
        match = _PLAIN.fullmatch
        plain[used] = [(v >= 0) if isinstance(v, int) else (match(v) is not None and v not in ops)
                       for v in vals]
        text[used] = [str(v) if isinstance(v, int) else v for v in vals]
        ask = []
        f = self.fluent
        toks = text[state_codes].tolist()
        ok = plain[state_codes] if _plain(f, ops) else np.zeros(len(state_codes), dtype=bool)
        states = [f"[{f}({t})]" for t in toks]
        ask += [(("s", f, rev[state_codes[i]]), 0, i) for i in np.flatnonzero(~ok).tolist()]
        actions = np.empty(len(keys), dtype=object)
        for r, (_, arity, name) in enumerate(names):
            idx = np.flatnonzero(keys[:, 0] == r)
            if not len(idx):
                continue
            cols = [keys[idx, 1 + j] for j in range(arity)]
            if not arity:
                actions[idx] = name
            elif arity == 2:
                a, b = (text[c].tolist() for c in cols)
                actions[idx] = [f"{name}({x}, {y})" for x, y in zip(a, b)]
            else:
                ts = [text[c].tolist() for c in cols]
                actions[idx] = [f"{name}({', '.join(t)})" for t in zip(*ts)]
            good = np.ones(len(idx), dtype=bool) if _plain(name, ops) else np.zeros(len(idx), dtype=bool)
            for c in cols:
                good &= plain[c]
            ask += [(("c", name, *[rev[c[k]] for c in cols]), 1, int(idx[k]))
                    for k in np.flatnonzero(~good).tolist()]
        actions = actions.tolist()
        if ask:
            src, dst = self._tmp("texts-in.txt"), self._tmp("texts-out.txt")
            _write_fields(src, [q for q, _, _ in ask])
            self.engine.once("relnav_rmdp:token_texts(I, O)", I=src, O=dst)
            lines = _read_lines(dst)
            if len(lines) != len(ask):
                raise NotTokenModel("texts out of step")
            for (_, kind, i), line in zip(ask, lines):
                (actions if kind else states)[i] = line
        if f == "in":                   # the place of [in(t)] with t plain is t's text
            place = toks
            for i in np.flatnonzero(~ok).tolist():
                place[i] = place_of(states[i])
        else:
            place = [place_of(s) for s in states]
        return states, actions, place


class _ActionIds:
    """Ids of ground actions, given as rows (name rank, argument codes, -1 for padding),
    numbered by first occurrence over all the rounds; ``rows`` holds them in id order.

    Where a row fits 63 bits (the codes packed side by side) the numbered actions are
    kept as sorted packed keys, so a round costs a search of its own rows; else all the
    rows so far are ranked again each round."""

    def __init__(self, n_names: int):
        self.rows: list[np.ndarray] = []
        self.n = 0
        self.name_bits = max(1, int(n_names).bit_length())
        self.bits = 0                   # bits per argument code in the packed keys (0: none yet)
        self.keys = _EMPTY              # packed keys of the numbered actions, ascending
        self.kid = _EMPTY               # their ids

    def _pack(self, rows: np.ndarray) -> np.ndarray:
        k = rows[:, 0].copy()
        for j in range(1, rows.shape[1]):
            k = (k << self.bits) | (rows[:, j] + 1)
        return k

    def ids(self, rows: np.ndarray, n_codes: int) -> np.ndarray:
        need = max(1, int(n_codes + 1).bit_length())
        width = rows.shape[1] - 1
        if self.name_bits + width * need > 62:
            return self._ranked(rows)
        if need > self.bits:            # codes outgrew the packing: pack everything again
            self.bits = need + 2 if self.name_bits + width * (need + 2) <= 62 else need
            if self.rows:
                allk = self._pack(np.concatenate(self.rows))
                order = np.argsort(allk, kind="stable")
                self.keys, self.kid = allk[order], order.astype(np.int64)
        k = self._pack(rows)
        i = np.searchsorted(self.keys, k)
        found = np.zeros(len(k), dtype=bool)
        if len(self.keys):
            ic = np.minimum(i, len(self.keys) - 1)
            found = self.keys[ic] == k
        out = np.empty(len(k), dtype=np.int64)
        out[found] = self.kid[ic[found]] if len(self.keys) else _EMPTY
        miss = np.flatnonzero(~found)
        uk, first, inv = np.unique(k[miss], return_index=True, return_inverse=True)
        rank = np.empty(len(uk), dtype=np.int64)
        rank[np.argsort(first, kind="stable")] = np.arange(len(uk))
        new_id = self.n + rank
        out[miss] = new_id[inv.ravel()]
        self.rows.append(rows[miss[np.sort(first)]])
        self.n += len(uk)
        at = np.searchsorted(self.keys, uk)
        self.keys = np.insert(self.keys, at, uk)
        self.kid = np.insert(self.kid, at, new_id)
        return out

    def _ranked(self, rows: np.ndarray) -> np.ndarray:
        n_old = self.n
        allk = np.concatenate(self.rows + [rows])
        dense = _dense([allk[:, j] for j in range(allk.shape[1])], compact=True)
        ids_of = np.full(int(dense.max()) + 1, -1, dtype=np.int64)
        ids_of[dense[:n_old]] = np.arange(n_old)
        nd = dense[n_old:]
        _, firsts = np.unique(nd, return_index=True)
        firsts = np.sort(firsts[ids_of[nd[firsts]] < 0])
        ids_of[nd[firsts]] = n_old + np.arange(len(firsts))
        self.rows.append(rows[firsts])
        self.n += len(firsts)           # (codes only grow: the packed keys are not used again)
        return ids_of[nd]


def _plain(v: str, ops) -> bool:
    """``write_term/3`` writes the atom ``v`` as it is: ``[a-z][A-Za-z0-9_]*``, not an operator."""
    return _PLAIN.fullmatch(v) is not None and v not in ops


def _present(arrs: list[np.ndarray], n: int) -> np.ndarray:
    """The distinct codes (``0 <= code < n``; -1 is padding) of the arrays, ascending."""
    seen = np.zeros(n + 1, dtype=bool)
    for a in arrs:
        seen[a] = True                  # -1 marks the extra last slot
    return np.flatnonzero(seen[:n])


def _grow(arr: np.ndarray, n: int, fill) -> np.ndarray:
    if len(arr) >= n:
        return arr
    out = np.full(n, fill, dtype=arr.dtype)
    out[:len(arr)] = arr
    return out


def ground_tokens(engine, domain_module: str, world_module: str, initial=None):
    """The ground MDP of a token model by the bulk path, or ``None`` when it does not apply.

    ``initial`` lists the initial states (lists of fluent terms); ``None`` takes
    the domain's ``initial/1`` rule, as :func:`relnav.mdp.grounding.ground` does.
    The compiled model is removed again in every case.
    """
    with tempfile.TemporaryDirectory(prefix="relnav-tokens-") as tmpdir:
        path = os.path.join(tmpdir, "begin.txt")
        if initial is None:
            row = engine.once("findall(S, relnav_bridge:user_call(W:initial(S)), _Init), "
                              "relnav_rmdp:token_begin(D, W, _Init, F, Spec)",
                              D=domain_module, W=world_module, F=path)
        else:
            row = engine.once("relnav_rmdp:token_begin(D, W, Init, F, Spec)",
                              D=domain_module, W=world_module, Init=initial, F=path)
        spec = row["Spec"] if row else None
        if not isinstance(spec, Compound):
            return None
        # The cyclic collector would walk the growing heap of small objects (the values'
        # lists and dicts) again and again, a tenth of the time; nothing here makes a
        # cycle, so it is off while grounding and always restored (finally) as it was.
        enabled = gc.isenabled()
        gc.disable()
        try:
            g = _Grounder(engine, domain_module, world_module, spec, _Columns(Path(path)), tmpdir)
            return g.run()
        except NotTokenModel:
            return None
        finally:
            if enabled:
                gc.enable()
            engine.once("relnav_rmdp:token_end")
