"""Warnings raised while importing or checking buildings.

Importers of real-world files (IndoorGML, graph files) repair what they can
and say so with a :class:`RelnavWarning`; what they cannot repair is an
:class:`~relnav.errors.InputError`.  Several problems of one kind are
reported as one warning (count plus the first examples).
"""
from __future__ import annotations

import warnings

from ..errors import InputError, RelnavWarning

__all__ = ["NO_GOAL_HINT", "RelnavWarning", "BuildingImportWarning", "WarningCollector"]

#: How a user names the goal of an import whose labels name none.
NO_GOAL_HINT = ("name the goal places with --goal ID[,ID...] (goal=), or map a label text to the "
                "goal label with --labels MAP.json (labels=)")


class BuildingImportWarning(RelnavWarning):
    """An imported building file had defects that were repaired or dropped."""


class WarningCollector:
    """Collects problems by kind and emits one warning per kind.

    :meth:`defect` is for what an importer repairs or drops: with ``strict=True`` it raises
    an :class:`~relnav.errors.InputError` (``file:line: message``) instead of collecting.
    """

    def __init__(self, source: str | None, category: type[Warning] = BuildingImportWarning,
                 strict: bool = False):
        self.source = source
        self.category = category
        self.strict = strict
        self.items: dict[str, list[str]] = {}

    def add(self, kind: str, detail: str) -> None:
        self.items.setdefault(kind, []).append(detail)

    def defect(self, kind: str, detail: str, line: int | None = None, error: str | None = None) -> None:
        """A repair or drop: an error when strict, else a warning of ``kind``.

        The error is ``error`` (a sentence saying what is wrong with the input, without the
        line: ``file:line:`` is put first once), else ``kind: detail``."""
        if self.strict:
            raise InputError(error or f"{kind}: {detail}", path=self.source, line=line)
        self.add(kind, detail)

    def emit(self, stacklevel: int = 3) -> None:
        where = f"{self.source}: " if self.source else ""
        for kind, details in self.items.items():
            more = f" (and {len(details) - 5} more)" if len(details) > 5 else ""
            warnings.warn(f"{where}{kind}: {len(details)}: " + "; ".join(details[:5]) + more,
                          self.category, stacklevel=stacklevel)
