"""``dsm table``: Table I of the paper recomputed (HB, exact orbit, simulation, deviations)."""

from __future__ import annotations

from ..numeric._cli import emit


def register(subparsers):
    p = subparsers.add_parser(
        "table", help="Table I (tab:compare_magnitudes) recomputed cell by cell",
        description="The paper's HB and Sim values beside the limit formulas, the harmonic balance at "
                    "finite g, the exact orbit and the event-driven simulation; the readings of g; what "
                    "explains each value the exact orbit does not reproduce.  The scenarios are the "
                    "paper's (K=1, f=-40, h=-1, l=1, tau in {0.01, 0.1}).")
    p.add_argument("--x0", type=float, default=0.1, help="initial x = z of the simulation column (default 0.1)")
    p.add_argument("--no-search", action="store_true",
                   help="skip the search for explanations (fixed steps, finite runs)")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    import math

    from ..errors import NumericError
    from ..numeric.table import compute_table

    if not (math.isfinite(args.x0) and args.x0 != 0):
        raise NumericError(f"x0={args.x0!r} must be finite and non-zero")
    table = compute_table(args.x0, search=not args.no_search)
    emit(args, table.to_json(), table.render_text())
    return 0
