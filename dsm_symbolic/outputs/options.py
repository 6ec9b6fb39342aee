"""Command-line options the export commands share (kept free of heavy imports for ``--help``)."""

DEFAULT_RESULTS = "results/proofs.json"


def add_source_arguments(p):
    """``--results`` and ``--run`` of the export commands."""
    p.add_argument("--results", default=None, metavar="FILE",
                   help=f"JSON of `dsm proofs` to export (default: {DEFAULT_RESULTS} if it exists, "
                        "else the claims are decided in process)")
    p.add_argument("--run", action="store_true", help="decide the claims in process, ignoring any results file")
