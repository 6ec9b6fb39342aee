"""Printing a command's result: sorted JSON with ``--json``, else text (cheap to import)."""

from __future__ import annotations

import argparse
import sys


def emit(args, payload, text):
    """Print ``payload`` as sorted JSON with ``--json``, else ``text``; nothing with ``--quiet``."""
    from ..analysis.orbits._json import dumps

    if getattr(args, "quiet", False):
        return
    if getattr(args, "json", False):
        sys.stdout.write(dumps(payload) + "\n")
    else:
        sys.stdout.write(text.rstrip("\n") + "\n")


def fmt(v, spec=".6g"):
    """``v`` formatted with ``spec``, ``"n/a"`` for ``None``."""
    return "n/a" if v is None else format(v, spec)


class IdList(argparse.Action):
    """``--opt a,b --opt c``: the ids ``[a, b, c]``, each stripped; an empty one is an error
    naming the option (``--label``, ``--only``, ``--claim``)."""

    def __call__(self, parser, namespace, values, option_string=None):
        got = [v.strip() for v in values.split(",")]
        if not all(got):
            what = "label" if option_string == "--label" else "id"
            parser.error(f"argument {option_string}: an empty {what} in {values!r}")
        setattr(namespace, self.dest, (getattr(namespace, self.dest) or []) + got)
