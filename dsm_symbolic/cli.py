"""The ``dsm`` command line.

Each sub-command lives in its own module under :mod:`dsm_symbolic.commands` and exposes
``register(subparsers)`` (adds its parser, sets ``func``) and ``run(args) -> int``.  Command
modules import heavy libraries inside ``run`` so that ``dsm --help`` stays fast.

Exit codes: 0 success (VERIFIED / all claims as expected), 1 a claim is refuted or differs from
its expectation, 2 bad input (one line on stderr, no traceback), 3 undecided.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .errors import DsmError

#: sub-command name -> module; the order is the order of ``dsm --help``.
COMMANDS = {
    "check": "dsm_symbolic.commands.check",
    "init": "dsm_symbolic.commands.init",
    "prove": "dsm_symbolic.commands.prove",
    "hb": "dsm_symbolic.commands.hb",
    "cycle": "dsm_symbolic.commands.cycle",
    "simulate": "dsm_symbolic.commands.simulate",
    "table": "dsm_symbolic.commands.table",
    "region": "dsm_symbolic.commands.region",
    "latex": "dsm_symbolic.commands.latex",
    "figures": "dsm_symbolic.commands.figures",
    "report": "dsm_symbolic.commands.report",
    "coq": "dsm_symbolic.commands.coq",
    "analyze": "dsm_symbolic.commands.analyze",
    "mutants": "dsm_symbolic.commands.mutants",
    "lint": "dsm_symbolic.commands.lint",
    "explain": "dsm_symbolic.commands.explain",
}


class _Parser(argparse.ArgumentParser):
    """argparse that reports usage errors as one line with exit code 2.  A command's parser
    made with ``example="dsm hb FILE ..."`` ends that line with the example, and refuses an
    argument it does not know itself (so that the line is the command's, with the example)."""

    def __init__(self, *args, example=None, **kwargs):
        super().__init__(*args, **kwargs)
        self.example = example

    def parse_known_args(self, args=None, namespace=None):
        namespace, extras = super().parse_known_args(args, namespace)
        if self.example and extras:
            self.error(f"unrecognized arguments: {' '.join(extras)}")
        return namespace, extras

    def error(self, message):  # pragma: no cover - exercised through the CLI tests
        tail = f" (e.g. {self.example})" if self.example else ""
        sys.stderr.write(f"{self.prog}: error: {message}{tail}\n")
        raise SystemExit(2)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="dsm", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, modname in COMMANDS.items():
        try:
            mod = importlib.import_module(modname)
        except ModuleNotFoundError as exc:
            if exc.name == modname:
                continue  # command not installed in this build
            raise
        p = mod.register(sub)
        p.add_argument("--json", action="store_true", help="print machine-readable JSON")
        p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except DsmError as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        lines = getattr(exc, "messages", None) or [msg]  # every refusal of a claims file
        if getattr(exc, "paper", None) is not None:  # as a compiler does: the file, then the error
            lines = [f"{exc.paper}: {line}" for line in lines]
        for line in lines:
            sys.stderr.write(f"dsm {args.command}: error: {line}\n")
        if len(lines) > 1:
            sys.stderr.write(f"dsm {args.command}: {len(lines)} refusals\n")
        return 2
    except KeyboardInterrupt:  # pragma: no cover
        sys.stderr.write("dsm: interrupted\n")
        return 130
    except BrokenPipeError:
        # the reader stopped early (``dsm check PAPER --json | head``): no traceback, and the exit
        # status of a process ended by SIGPIPE; what is left unwritten goes to /dev/null
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141


def entry():
    """The ``dsm`` program: :func:`main`, then exit without tearing the interpreter down.

    A run leaves about a million SymPy objects (expressions, caches) behind; freeing them one
    by one at exit takes a tenth of a second or more and serves nothing, since every file has
    been written and closed by then.  Standard streams are flushed first.

    One BLAS thread unless the environment says otherwise: the matrices here are a loop's
    state matrices (a few rows), where OpenBLAS's threads only compete for the cores with the
    processes that decide the claims (``dsm check`` on two cores: a tenth of a second of CPU).
    SymPy's cache is made 10x its default size (``SYMPY_CACHE_SIZE``), unless set.
    """
    import os

    for var in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")  # read when NumPy loads, which no module here does yet
    # SymPy's cache of each cached function holds 1000 results by default; a run re-derives
    # the same subexpressions across claims (3% of make proofs' decisions, for about 1 MB)
    os.environ.setdefault("SYMPY_CACHE_SIZE", "10000")  # read when SymPy loads, likewise
    code = main()
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (OSError, ValueError):  # a closed pipe: the exit code still stands
        code = code or 1
    os._exit(code)


if __name__ == "__main__":
    entry()
