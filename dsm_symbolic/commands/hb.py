"""``dsm hb MODEL.toml``: harmonic balance of a model file's loop at its values."""

from __future__ import annotations


def register(subparsers):
    from ._model import add_model_parser

    p = add_model_parser(
        subparsers, "hb", help="harmonic balance (describing function) of a model file's loop",
        description="Every harmonic-balance solution of the loop MODEL.toml describes, at its "
                    "[values] (--set NAME=VALUE overrides one): frequency, amplitudes of sigma and "
                    "x, the stability indication, and the closed form where one is derived.")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    from ._model import run_model

    return run_model(args, "hb")
