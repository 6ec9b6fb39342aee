"""``dsm table``: the paper's printed table recomputed (HB, exact orbit, simulation, deviations)."""

from __future__ import annotations

from ..numeric._cli import emit


def register(subparsers):
    p = subparsers.add_parser(
        "table", help="the paper's table of amplitudes recomputed cell by cell",
        description="The paper's printed table of HB and simulated values, cell by cell, beside the "
                    "closed forms, the harmonic balance, the exact orbit and the event-driven "
                    "simulation, and what explains each value the exact orbit does not reproduce.  "
                    "Scenarios and printed values are the paper's (its client's table).")
    p.add_argument("--x0", type=float, default=None,
                   help="initial x = z of the simulation column (default: the paper's)")
    p.add_argument("--no-search", action="store_true",
                   help="skip the search for explanations (fixed steps, finite runs)")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    import math

    from ..client import default_client
    from ..errors import NumericError

    if args.x0 is not None and not (math.isfinite(args.x0) and args.x0 != 0):
        raise NumericError(f"x0={args.x0!r} must be finite and non-zero")
    table = default_client().need("table")(args.x0, search=not args.no_search)
    emit(args, table.to_json(), table.render_text())
    return 0
