"""Shared command-line pieces of ``dsm hb|cycle`` on the first paper's loop, and of ``dsm simulate`` (cheap to import).

The loop and its default parameters are the paper's: the ``loops`` piece of the client
(:mod:`dsm_symbolic.verdicts.client`), asked for only when a command runs, so ``dsm --help`` stays fast.
An option left out takes the paper's example value.
"""

from __future__ import annotations

import sys

#: the loop's parameters, as options (the dynamic manifold's f g h l are ignored for the static one)
PARAMETERS = ("tau", "K", "f", "g", "h", "l")


def add_loop_arguments(p):
    p.add_argument("--manifold", choices=("static", "dynamic"), default="dynamic",
                   help="sliding manifold (default: dynamic)")
    p.add_argument("--tau", type=float, default=None, help="actuator time constant (default: the paper's example)")
    p.add_argument("--K", type=float, default=None, help="reaching-law gain (default: the paper's example)")
    for name in ("f", "g", "h", "l"):
        p.add_argument(f"--{name}", type=float, default=None,
                       help=f"dynamic-manifold parameter {name} (default: the paper's example)")


def loops():
    """The client's ``loops`` piece (see :mod:`dsm_symbolic.verdicts.client`)."""
    from ..verdicts.client import default_client

    return default_client().need("loops")


def _fill(args):
    """Fill the options left out with the paper's example values (once)."""
    if getattr(args, "_filled", False):
        return
    example = loops().EXAMPLE
    for k in PARAMETERS:
        if getattr(args, k, None) is None and k in example:
            setattr(args, k, float(example[k]))
    args._filled = True


def parameters(args):
    """The parameters the chosen manifold uses, as a dict (for the output)."""
    _fill(args)
    keys = ("tau", "K") if args.manifold == "static" else PARAMETERS
    return {k: getattr(args, k) for k in keys}


def loop_arrays(args):
    """``(A, B, C, C_x)`` of the paper's loop at the command-line parameters."""
    import math

    from ..errors import ModelError

    params = parameters(args)
    for k, v in params.items():
        if not math.isfinite(v):
            raise ModelError(f"{k}={v!r} must be finite")
    return loops().paper_loop(args.manifold, **params)


def describe(args):
    return f"{args.manifold} manifold, " + ", ".join(f"{k}={v:g}" for k, v in parameters(args).items())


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
    return "n/a" if v is None else format(v, spec)
