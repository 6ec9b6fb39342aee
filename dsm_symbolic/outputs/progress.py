"""A progress bar for long runs: on a terminal only.

Silent when ``--quiet`` or ``--json`` is given, when the environment variable ``CI`` is set, or
when standard error is not a terminal (a pipe, a file, a test runner).  The bar is drawn on
standard error with ``\\r`` and erased at the end, so standard output stays clean.

:func:`claims` is the progress of deciding claims (``dsm check``, ``dsm proofs``): the bar on a
terminal, and with ``--progress`` one line per claim decided, its time included, wherever
standard error goes (a log), whatever else is asked; never on standard output.
"""

from __future__ import annotations

import os
import sys


def enabled(args=None, stream=None):
    """Whether a bar should be shown for these command-line ``args``."""
    stream = stream if stream is not None else sys.stderr
    if args is not None and (getattr(args, "quiet", False) or getattr(args, "json", False)):
        return False
    if os.environ.get("CI"):
        return False
    isatty = getattr(stream, "isatty", None)
    return bool(isatty and isatty())


def bar(args=None, *, label="", stream=None, width=28):
    """A callable ``progress(i, n, item)`` drawing a bar, or ``None`` when it must stay quiet."""
    stream = stream if stream is not None else sys.stderr
    if not enabled(args, stream):
        return None

    def show(i, n, item=""):
        n = max(int(n), 1)
        done = int(width * i / n)
        text = f"\r{label}[{'#' * done}{'.' * (width - done)}] {i:3d}/{n} {str(item)[:40]:<40}"
        stream.write(text)
        if i >= n:
            stream.write("\r" + " " * len(text) + "\r")
        stream.flush()

    return show


def claims(args=None, stream=None):
    """A callable ``progress(i, n, claim_id, seconds)`` for the runner
    (:func:`dsm_symbolic.verdicts.registry.report`), or ``None``: with ``args.progress`` a line per claim,
    else on a terminal (:func:`enabled`) one line redrawn with ``\\r`` and erased at the end."""
    stream = stream if stream is not None else sys.stderr
    asked = bool(getattr(args, "progress", False))
    if not asked and not enabled(args, stream):
        return None
    width = [0]

    def show(i, n, cid, seconds=None):
        took = "" if seconds is None else f"  {seconds:.2f} s"
        if asked:  # one write per line: the processes deciding claims share the stream
            stream.write(f"[{i:3d}/{n}] {cid}{took}\n")
        else:
            text = f"\r[{i:3d}/{n}] {str(cid)[:60]:<60}{took:>10}"
            width[0] = max(width[0], len(text))
            stream.write(text + ("\r" + " " * width[0] + "\r" if i >= n else ""))
        stream.flush()

    show.takes_seconds = True
    return show
