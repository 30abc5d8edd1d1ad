"""Built-in T-R programs and action models, found by name from any folder (as worlds are).

:data:`PROGRAMS` maps a name to the program file shipped in the package's ``domains``
folder, the world it is written for and a line of description; :data:`MODELS` does the
same for action models (``relnav tr check --model NAME``).  :func:`program_path` and
:func:`model_path` resolve a name or a path; :func:`check_actions` tells before a run
whether a program's primitive actions are actions of the world it is asked to drive.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from importlib.resources import files
from pathlib import Path
from typing import Iterable

from relnav.errors import InputError
from relnav.prolog_text import functor_args


@dataclass(frozen=True)
class Builtin:
    """A built-in file: ``name``, its ``file`` in ``relnav/domains``, the ``world`` it is for."""

    name: str
    file: str
    world: str
    doc: str

    @property
    def path(self) -> Path:
        return Path(str(files("relnav") / "domains" / self.file))


PROGRAMS = {b.name: b for b in (
    Builtin("botworld_tr", "botworld_tr.pl", "botworld",
            "Nilsson's hand-written bar-grabbing T-R tree (N1)"),
    Builtin("corner_tr", "corner_tr.pl", "corner",
            "hand-written corner finding with 16 range sensors (N2)"),
)}

MODELS = {b.name: b for b in (
    Builtin("botworld", "botworld_model.pl", "botworld",
            "propositional action model of Botworld (regression and completeness checks)"),
)}


def _resolve(spec: str | os.PathLike, table: dict, what: str) -> Path:
    s = str(spec)
    if s in table:
        return table[s].path
    p = Path(s)
    if p.exists():
        if p.is_dir():
            raise InputError(f"{what} is a directory, not a file", path=s)
        return p
    known = ", ".join(sorted(table))
    raise InputError(f"no such {what} file, and not a built-in {what} (built-in: {known})", path=s)


def program_path(spec: str | os.PathLike) -> Path:
    """The file of built-in program ``spec`` (e.g. ``botworld_tr``), or ``spec`` as a path."""
    return _resolve(spec, PROGRAMS, "T-R program")


def model_path(spec: str | os.PathLike) -> Path:
    """The file of built-in model ``spec`` (e.g. ``botworld``), or ``spec`` as a path."""
    return _resolve(spec, MODELS, "action model")


def primitive_actions(programs) -> set[str]:
    """Names of the durative and ballistic actions a :class:`~relnav.tr.program.ProgramSet` uses."""
    out = set()
    for prog in programs.programs.values():
        for rule in prog.rules:
            if rule.action.kind in ("durative", "ballistic"):
                out.add(functor_args(rule.action.term)[0])
    return out


def check_actions(programs, actions: Iterable[str], world: str) -> None:
    """Raise :class:`InputError` (naming the file and rule) when ``programs`` uses an action
    that is not one of ``actions``, the actions of ``world``."""
    allowed = set(actions)
    for prog in programs.programs.values():
        for rule in prog.rules:
            if rule.action.kind not in ("durative", "ballistic"):
                continue
            name = functor_args(rule.action.term)[0]
            if name not in allowed:
                raise InputError(
                    f"action {name!r} of rule {rule.index} is not an action of world {world!r} "
                    f"(its actions: {', '.join(sorted(allowed))}); is the program written for "
                    f"another world?", path=programs.path, line=rule.line, term=rule.text)
