"""The exception tree.

Every error a user can cause (a missing file, an unknown label, malformed LaTeX, impossible
parameters) is a subclass of :class:`DsmError`, and also of the matching built-in, so callers can
catch either.  Messages name the thing and its value; the CLI prints them as one line and exits
with code 2.
"""


class DsmError(Exception):
    """Root of every error raised on purpose by dsm-symbolic."""


class ModelError(DsmError, ValueError):
    """A model is inconsistent: wrong shape, impossible parameter, missing value."""


class DomainError(ModelError):
    """A value lies outside the domain of what was asked (a describing function at an amplitude
    where it is undefined, a negative amplitude)."""


class ParseError(DsmError, ValueError):
    """Text (LaTeX, a model file) could not be read.  Carries file, label and position."""

    def __init__(self, message, *, file=None, label=None, line=None, column=None):
        self.file = file
        self.label = label
        self.line = line
        self.column = column
        where = []
        if file is not None:
            where.append(str(file) + (f":{line}" if line is not None else "")
                         + (f":{column}" if column is not None and line is not None else ""))
        if label is not None:
            where.append(f"label {label!r}")
        prefix = (", ".join(where) + ": ") if where else ""
        super().__init__(prefix + message)


class LabelNotFound(ParseError):
    """A ``\\label`` (or marker) is not in the file."""


class ProverError(DsmError, ValueError):
    """A statement is outside what the prover decides (unsupported function, too many variables)."""


class NumericError(DsmError, ValueError):
    """The numeric layer cannot do what was asked (no oscillation, orbit rejected)."""
