"""The one exception hierarchy of relnav.

Every error a user can cause derives from :class:`RelnavError`.  Errors about a
file carry ``path`` and ``line`` and put ``file:line: message`` first in their
text, so editors and terminals can jump to the offending term.  Only the CLI
turns these into exit codes.
"""
from __future__ import annotations


class RelnavError(Exception):
    """Base class of all relnav errors.

    ``path`` and ``line`` name the offending input when known; ``term`` is the
    offending term as Prolog text.
    """

    def __init__(self, message: str, *, path: str | None = None,
                 line: int | None = None, term: str | None = None):
        self.message = message
        self.path = None if path is None else str(path)
        self.line = line
        self.term = term
        super().__init__(self._render())

    def _render(self) -> str:
        where = ""
        if self.path is not None:
            where = self.path + (f":{self.line}" if self.line is not None else "") + ": "
        text = where + self.message
        if self.term is not None and self.term not in self.message:
            text += f" (term: {self.term})"
        return text


class InputError(RelnavError):
    """A user-supplied file or value is malformed or outside the vocabulary."""


class UnsafeInputError(InputError):
    """A data file contains a directive or a clause that could run code."""


class UserCodeError(InputError):
    """The code of a user's file (a clause of a policy, background or domain file) raised
    an exception, or called ``abort`` or ``halt``, while relnav was calling it.

    The message reads ``FILE: the code of PRED raised TERM``; ``predicate`` is
    ``PRED`` (``name/arity``) and ``raised`` is ``TERM`` as Prolog text.  Whatever
    the term, it is reported as this error, never as one of relnav's own.
    """

    def __init__(self, message: str, *, predicate: str | None = None, raised: str | None = None,
                 **kw):
        self.predicate = predicate
        self.raised = raised
        super().__init__(message, **kw)


class PrologError(RelnavError):
    """SWI-Prolog raised an exception while answering a query."""


class ResourceLimitError(PrologError):
    """A Prolog call exceeded its inference or wall-clock bound.

    ``limit`` names the bound: ``"inferences"`` or ``"seconds"``.
    """

    def __init__(self, message: str, *, limit: str | None = None, **kw):
        self.limit = limit
        super().__init__(message, **kw)


class ModelError(RelnavError):
    """A model (MDP, tree, T-R program) is inconsistent or cannot be used as asked."""


class RunLimitError(RelnavError):
    """A run (navigation, T-R execution, learning loop) hit its step limit."""


class RelnavWarning(UserWarning):
    """Base class of relnav warnings: an input was repaired or looks suspicious."""
