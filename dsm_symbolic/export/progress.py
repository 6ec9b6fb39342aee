"""A progress bar for long runs: on a terminal only.

Silent when ``--quiet`` or ``--json`` is given, when the environment variable ``CI`` is set, or
when standard error is not a terminal (a pipe, a file, a test runner).  The bar is drawn on
standard error with ``\\r`` and erased at the end, so standard output stays clean.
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
