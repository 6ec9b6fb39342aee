"""``dsm cycle MODEL.toml``: the periodic orbit of a model file's loop and its stability."""

from __future__ import annotations


def register(subparsers):
    from ._model import add_model_parser

    p = add_model_parser(
        subparsers, "cycle", help="periodic orbit of a model file's loop and its orbital stability",
        description="The periodic orbit in the time domain of the loop MODEL.toml describes, at its "
                    "[values] (--set NAME=VALUE overrides one): for the ideal relay the exact "
                    "symmetric orbit (half period from the switching condition, multipliers of the "
                    "half-period map with the saltation matrix), for the other kinds the exact or "
                    "shooting orbit of dsm analyze (none for the kinds without one).")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    from ._model import run_model

    return run_model(args, "cycle")
