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
"""
from __future__ import annotations

import math
import re
from typing import Any, NamedTuple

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
    """``value`` written as Prolog source text (see the module table)."""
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
        return head + "(" + ", ".join([term(a) for a in args]) + ")"
    if t is int:
        return str(value)
    if t is float:
        if value - value != 0.0:        # inf or nan (cheaper than math.isfinite + lookup)
            raise ValueError(f"cannot write {value!r} as a Prolog number")
        text = repr(value)
        return text if "." in text or "e" in text else text + ".0"
    if t is list:
        return "[" + ", ".join([term(v) for v in value]) + "]"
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
        return atom(value.name) + "(" + ", ".join(term(a) for a in value.args) + ")"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(term(v) for v in value) + "]"
    raise TypeError(f"cannot write a {type(value).__name__} as a Prolog term")


def json_term_hook(obj: dict) -> Any:
    """``object_hook`` for :func:`json.loads` that decodes the bridge's term encodings while
    the JSON is parsed (see ``relnav_bridge.pl``): ``{"f": Name, "a": Args}`` a
    :class:`Compound`, ``{"a": Atom}`` the atoms true/false/null, ``{"s": Text}`` a
    :class:`String`, ``{"v": Name}`` a :class:`Var`; objects that encode no term (answer
    rows, whose keys are variable names) pass unchanged."""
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
    return obj


def functor_args(value: Any) -> tuple[str, tuple]:
    """``(name, args)`` of an atom or compound term."""
    if isinstance(value, Compound):
        return value.name, value.args
    if isinstance(value, str):
        return value, ()
    raise TypeError(f"not a callable term: {value!r}")
