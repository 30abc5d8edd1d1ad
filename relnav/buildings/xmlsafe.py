"""Parsing untrusted XML with expat: no DTDs, no entity declarations, errors with file and line.

Both XML importers (IndoorGML, OpenStreetMap) read user files through :func:`parse`, so a
file that declares a DTD or an entity (the vector of entity-expansion and external-entity
attacks) is refused with an :class:`~relnav.errors.InputError` naming the file and the line,
and a file that is not well-formed XML is reported the same way.
"""
from __future__ import annotations

import xml.parsers.expat

from ..errors import InputError


def parse(parser, data: bytes | str, *, source: str, what: str) -> None:
    """Feed ``data`` to the expat ``parser`` (its element handlers already set), refusing DTDs
    and entity declarations; ``what`` names the format in the messages (``"OSM"``)."""
    def refuse(*_a):
        raise InputError(f"DTDs and entity declarations are not accepted in {what} input",
                         path=source, line=parser.CurrentLineNumber)

    parser.StartDoctypeDeclHandler = refuse
    parser.EntityDeclHandler = refuse
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        raise InputError(f"not well-formed XML: {xml.parsers.expat.ErrorString(exc.code)}",
                         path=source, line=exc.lineno) from None
    except (LookupError, ValueError, UnicodeError) as exc:   # e.g. encoding="nan" in the declaration
        raise InputError(f"unreadable XML: {exc}", path=source,
                         line=parser.CurrentLineNumber or None) from None
