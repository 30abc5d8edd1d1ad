"""Python values <-> Prolog terms, as text and as the bridge's JSON encoding.

This is the one place that writes Python data as Prolog source: :func:`term`
(and :func:`atom` for atoms).  Its output reads back, through ``read_term/2``,
as exactly the value given: atoms with quotes, spaces, capitals, backslashes or
any Unicode character round-trip unchanged.

Mapping (both directions):

============================  ==========================================
Python                        Prolog
============================  ==========================================
``str``                       atom
``int``, ``float``            integer, float (``inf``/``nan`` rejected)
``list`` / ``tuple``          list
:class:`Compound`             compound term ``name(args...)``
:class:`String`               string object ``"..."``
:class:`Var`                  variable (by name)
============================  ==========================================

Both directions work at any nesting depth: :func:`term` falls back to an
iterative writer when a term is nested deeper than Python's recursion allows,
and the bridge sends subterms nested deeper than the JSON decoder recurses as a
flat prefix list that :func:`json_term_hook` rebuilds without recursion.
:data:`MAX_TERM_DEPTH` is the depth relnav accepts from a data file.
"""
from __future__ import annotations

import math
import re
from typing import Any, NamedTuple

#: The nesting depth of terms relnav accepts from a data file, and that every walk
#: over terms must handle (proper lists count as one level, whatever their length).
#: The same constant is ``relnav_bridge:max_term_depth/1`` on the Prolog side.
MAX_TERM_DEPTH = 5_000

_PLAIN_ATOM = re.compile(r"[a-z][a-zA-Z0-9_]*\Z")
_VAR_NAME = re.compile(r"[A-Z_][a-zA-Z0-9_]*\Z")


class Compound(NamedTuple):
    """A compound term ``name(*args)``."""

    name: str
    args: tuple

    def __str__(self) -> str:
        return term(self)


class String(str):
    """A Prolog string object (as opposed to an atom)."""


class Var(NamedTuple):
    """A named Prolog variable."""

    name: str


def atom(text: str) -> str:
    """``text`` written as a Prolog atom, quoted when needed.

    >>> atom("r1"), atom("Room 1"), atom("it's")
    ('r1', "'Room 1'", "'it\\\\'s'")
    """
    if not isinstance(text, str):
        raise TypeError(f"atom() needs a str, got {type(text).__name__}")
    if _PLAIN_ATOM.match(text):
        return text
    return "'" + _escape(text, "'") + "'"


_SPECIAL = {"'": re.compile("[\\\\'\x00-\x1f\x7f\ud800-\udfff]"),
            '"': re.compile('[\\\\"\x00-\x1f\x7f\ud800-\udfff]')}


def _escape_char(m: re.Match) -> str:
    ch = m.group()
    if ch == "\\":
        return "\\\\"
    if ch in "'\"":
        return "\\" + ch
    if ch == "\n":
        return "\\n"
    if ch == "\t":
        return "\\t"
    return f"\\x{ord(ch):x}\\"


def _escape(text: str, quote: str) -> str:
    """``text`` escaped for a Prolog literal quoted by ``quote`` (``'`` or ``"``)."""
    return _SPECIAL[quote].sub(_escape_char, text)


def term(value: Any) -> str:
    """``value`` written as Prolog source text (see the module table), at any depth."""
    try:
        return _term(value)
    except RecursionError:
        return _term_iterative(value)


def _term(value: Any) -> str:
    # Fast paths for the exact types that make up nearly all terms; subclasses
    # (String is a str, bool an int) take the general chain below.
    t = type(value)
    if t is str:
        return value if _PLAIN_ATOM.match(value) else atom(value)
    if t is Compound:
        name, args = value
        head = name if _PLAIN_ATOM.match(name) else atom(name)
        if not args:
            return head
        return head + "(" + ", ".join([_term(a) for a in args]) + ")"
    if t is int:
        return str(value)
    if t is float:
        if value - value != 0.0:        # inf or nan (cheaper than math.isfinite + lookup)
            raise ValueError(f"cannot write {value!r} as a Prolog number")
        text = repr(value)
        return text if "." in text or "e" in text else text + ".0"
    if t is list:
        return "[" + ", ".join([_term(v) for v in value]) + "]"
    return _term_general(value)


def _term_general(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Var):
        if not _VAR_NAME.match(value.name):
            raise ValueError(f"not a Prolog variable name: {value.name!r}")
        return value.name
    if isinstance(value, String):
        return '"' + _escape(str(value), '"') + '"'
    if isinstance(value, str):
        return atom(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value) or math.isinf(value):
            raise ValueError(f"cannot write {value!r} as a Prolog number")
        text = repr(value)
        return text if any(c in text for c in ".e") else text + ".0"
    if isinstance(value, Compound):
        if not value.args:
            return atom(value.name)
        return atom(value.name) + "(" + ", ".join(_term(a) for a in value.args) + ")"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_term(v) for v in value) + "]"
    raise TypeError(f"cannot write a {type(value).__name__} as a Prolog term")


class _Text(str):
    """A piece of finished text on the stack of :func:`_term_iterative`."""


def _term_iterative(value: Any) -> str:
    """:func:`term` without recursion (for terms nested deeper than Python recurses)."""
    out: list[str] = []
    stack: list[Any] = [value]
    while stack:
        v = stack.pop()
        if type(v) is _Text:
            out.append(v)
            continue
        if isinstance(v, Compound):
            name, args = v
            if not args:
                out.append(atom(name))
                continue
            out.append(atom(name) + "(")
            items, end = args, ")"
        elif isinstance(v, (list, tuple)) and not isinstance(v, Var):
            out.append("[")
            items, end = v, "]"
        else:
            out.append(_term(v))        # atomic: no recursion
            continue
        stack.append(_Text(end))
        for i in range(len(items) - 1, -1, -1):
            stack.append(items[i])
            if i:
                stack.append(_Text(", "))
    return "".join(out)


def _unflatten(nodes: list) -> Any:
    """The term of the bridge's flat prefix encoding (``{"p": [...]}``), rebuilt without
    recursion: ``{"c": Name, "n": N}`` is a compound of the N terms that follow,
    ``{"l": N}`` a list of the N terms that follow; every other node is a term
    already decoded."""
    values: list[Any] = []
    for node in reversed(nodes):
        if type(node) is dict:
            if "c" in node:
                n = node["n"]
                args = values[-n:][::-1]
                del values[-n:]
                values.append(Compound(node["c"], tuple(args)))
                continue
            if "l" in node:
                n = node["l"]
                items = values[-n:][::-1] if n else []
                if n:
                    del values[-n:]
                values.append(items)
                continue
        values.append(node)
    if len(values) != 1:
        raise ValueError("malformed flat term encoding")
    return values[0]


def json_term_hook(obj: dict) -> Any:
    """``object_hook`` for :func:`json.loads` that decodes the bridge's term encodings while
    the JSON is parsed (see ``relnav_bridge.pl``): ``{"f": Name, "a": Args}`` a
    :class:`Compound`, ``{"a": Atom}`` the atoms true/false/null, ``{"s": Text}`` a
    :class:`String`, ``{"v": Name}`` a :class:`Var`; objects that encode no term (answer
    rows, whose keys are variable names) pass unchanged; ``{"p": Nodes}``, a subterm too
    deep for the JSON nesting, is rebuilt from its flat prefix nodes."""
    n = len(obj)
    if n == 2 and "f" in obj and "a" in obj:
        return Compound(obj["f"], tuple(obj["a"]))
    if n == 1:
        if "a" in obj:
            return obj["a"]
        if "s" in obj:
            return String(obj["s"])
        if "v" in obj:
            return Var(obj["v"])
        if "p" in obj:
            return _unflatten(obj["p"])
    return obj


def functor_args(value: Any) -> tuple[str, tuple]:
    """``(name, args)`` of an atom or compound term."""
    if isinstance(value, Compound):
        return value.name, value.args
    if isinstance(value, str):
        return value, ()
    raise TypeError(f"not a callable term: {value!r}")
