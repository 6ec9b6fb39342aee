"""Printing a command's result: sorted JSON with ``--json``, else text (cheap to import)."""

from __future__ import annotations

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
