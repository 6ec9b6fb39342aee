"""Shared command-line pieces of ``dsm hb|cycle|simulate|table`` (cheap to import)."""

from __future__ import annotations

import sys

#: defaults: the paper's example (Section V), dynamic manifold
DEFAULTS = {"manifold": "dynamic", "tau": 0.01, "K": 1.0, "f": -40.0, "g": 39.6, "h": -1.0, "l": 1.0}


def add_loop_arguments(p):
    p.add_argument("--manifold", choices=("static", "dynamic"), default=DEFAULTS["manifold"],
                   help="sliding manifold (default: dynamic)")
    p.add_argument("--tau", type=float, default=DEFAULTS["tau"], help="actuator time constant (default 0.01)")
    p.add_argument("--K", type=float, default=DEFAULTS["K"], help="reaching-law gain (default 1)")
    p.add_argument("--f", type=float, default=DEFAULTS["f"], help="DSM parameter f (default -40)")
    p.add_argument("--g", type=float, default=DEFAULTS["g"], help="DSM parameter g (default 39.6)")
    p.add_argument("--h", type=float, default=DEFAULTS["h"], help="DSM parameter h (default -1)")
    p.add_argument("--l", type=float, default=DEFAULTS["l"], help="DSM parameter l (default 1)")


def parameters(args):
    """The parameters the chosen manifold uses, as a dict (for the output)."""
    keys = ("tau", "K") if args.manifold == "static" else ("tau", "K", "f", "g", "h", "l")
    return {k: getattr(args, k) for k in keys}


def loop_arrays(args):
    """``(A, B, C, C_x)`` of the paper's loop at the command-line parameters."""
    import math

    from ..errors import ModelError
    from .paper import paper_loop

    params = parameters(args)
    for k, v in params.items():
        if not math.isfinite(v):
            raise ModelError(f"{k}={v!r} must be finite")
    return paper_loop(args.manifold, **params)


def describe(args):
    return f"{args.manifold} manifold, " + ", ".join(f"{k}={v:g}" for k, v in parameters(args).items())


def emit(args, payload, text):
    """Print ``payload`` as sorted JSON with ``--json``, else ``text``; nothing with ``--quiet``."""
    from ._json import dumps

    if getattr(args, "quiet", False):
        return
    if getattr(args, "json", False):
        sys.stdout.write(dumps(payload) + "\n")
    else:
        sys.stdout.write(text.rstrip("\n") + "\n")


def fmt(v, spec=".6g"):
    return "n/a" if v is None else format(v, spec)
