"""``dsm explain PAPER.tex CLAIM_ID``: which small change of the stated setup reproduces a printed
number.

The cells, their stated setups and the hypothesis space (``[(cells, scenarios, space)]``) come
from the simulated table cells of the paper's claims file (``--claims FILE``, else the file
beside the paper as ``dsm check`` finds it) and its ``forensics`` declarations
(:mod:`dsm_symbolic.reading.claimsfile.forensics`); the search is
:func:`dsm_symbolic.analysis.orbits.explain.explain`.
"""

from __future__ import annotations

import sys


def register(sub):
    p = sub.add_parser("explain", help="search the setups that reproduce a printed simulated value",
                       description="Ranks the hypotheses (parameter readings, integrators and steps, "
                                   "amplitude measures, windows, signals, model variants) whose value "
                                   "rounds to the printed digits, fewest changes first.")
    p.add_argument("paper", metavar="PAPER.tex", help="a paper with a claims file whose tables hold simulated cells")
    p.add_argument("claim_ids", nargs="*", metavar="CLAIM_ID", help="a numeric table cell, e.g. a Sim cell")
    p.add_argument("--all", action="store_true", help="every simulated cell the claims file declares")
    p.add_argument("--limit", type=int, default=10, help="hypotheses listed per cell (default 10)")
    p.add_argument("--out", default=None, metavar="FILE", help="also write the JSON here (the report reads it)")
    p.add_argument("--claims", default=None, metavar="FILE.toml",
                   help="the paper's claims file (default: <stem>.claims.toml or claims.toml beside it)")
    p.set_defaults(func=run)
    return p


def paper_setups(pc):
    """``[(cells, scenarios, space)]`` of the tables of a paper's claims file
    (:class:`~dsm_symbolic.reading.claimsfile.paper.PaperClaims`), compiled against the paper; a
    claim stated in Python is external here (a forensics setup rests on table cells only)."""
    return paper_search(pc)[0]


def paper_search(pc):
    """``(setups, not_searched)``: :func:`paper_setups` and :func:`not_searched` of one
    compilation of the claims file."""
    from ..reading.claimsfile.build import compile_file
    from ..reading.claimsfile.forensics import setups

    external = pc.spec.python_claims if pc.spec.python else ()
    _, ctx = compile_file(pc.tex, pc.claims, external=external)
    return setups(ctx), not_searched(ctx)


#: why a cell of an orbit column is not searched although its row's loop is
FREQUENCY_CELL = "an orbit_frequency cell: the search explains amplitudes (orbit_amplitude) only"


def not_searched(ctx):
    """``{cell id: reason}``: every cell of an orbit column (``orbit_amplitude``,
    ``orbit_frequency``) of the claims file's tables that the search leaves out, with why.  The
    search simulates the loops of ``[smc]`` models with the unit relay only (a table with one row
    of another model is left out whole), and amplitude cells only."""
    out = {}
    for c in ctx.spec.claims:
        if c["kind"] != "table":
            continue
        cols = [col for col in c["columns"] if str(col.get("quantity", "")).startswith("orbit_")]
        if not cols:
            continue
        rows = [(r.get("name", f"r{r['row']}"), r) for r in c["rows"]]
        table_why = next((w for w in (_row_not_searched(ctx, c, r) for _, r in rows) if w), None)
        for rname, _ in rows:
            for col in cols:
                cid = f"{c.get('prefix', c['id'])}:{rname}:{col.get('name', 'c' + str(col['column']))}"
                why = table_why or (FREQUENCY_CELL if col["quantity"] != "orbit_amplitude" else None)
                if why:
                    out[cid] = why
    return out


def _row_not_searched(ctx, c, r):
    """Why the search cannot simulate the loop of row ``r`` of table claim ``c`` (else None)."""
    mname = r.get("model", c.get("model"))
    row = f"row {r.get('name', r['row'])} of table {c['table']}"
    if mname not in ctx.models:
        return f"{row}: its model {mname} was not built"
    m = ctx.model_at(mname, r.get("values", {}), f"claim {c['id']}.rows").model
    nl = m.nonlinearity
    if m.form != "smc":
        return (f"{row} is of model {mname}, a [loop] model: the search simulates the loops of "
                "[smc] models with the unit relay only")
    if nl.kind != "relay" or getattr(nl, "amplitude", 1) != 1:
        what = f"kind {nl.kind}" if nl.kind != "relay" else f"a relay of amplitude {nl.amplitude}"
        return (f"{row} is of model {mname}, an [smc] model with {what}: the search simulates "
                "[smc] loops with the unit relay only")
    return None


def unsearched_note(left, refuted):
    """What a report's line adds about the refuted cells the search left out (``""`` if none):
    how many, and the first one's reason."""
    mine = sorted(cid for cid in refuted if cid in left)
    if not mine:
        return ""
    more = f" (and {len(mine) - 1} more)" if len(mine) > 1 else ""
    return (f"; {len(mine)} refuted orbit cell(s) not searched: {mine[0]}{more}: {left[mine[0]]}")


def setups_for(args):
    """The setups of ``args.paper`` (and ``--claims``) and the cells they leave out
    (:func:`paper_search`): no Python code a claims file names is imported (a forensics setup
    rests on table cells only)."""
    from ..reading.claimsfile import schema
    from ..reading.claimsfile.paper import PaperClaims, claims_path

    tex, path = claims_path(args.paper, args.claims)
    return paper_search(PaperClaims(tex, path, schema.load(path)))


def run(args) -> int:
    from pathlib import Path

    from ..errors import DsmError
    from ..analysis.orbits._json import dumps
    from ..analysis.orbits.explain import explain

    if args.limit < 1:
        raise DsmError(f"--limit={args.limit!r} must be at least 1")
    setups, left = setups_for(args)
    known = {c.claim_id: k for k, (cells, _, _) in enumerate(setups) for c in cells}
    ids = sorted(known) if args.all else list(args.claim_ids)
    if args.all and not ids:
        why = f": {next(iter(left.values()))}" if left else ""
        raise DsmError(f"{args.paper}: its claims file has no simulated table cell (a table column "
                       f"of quantity orbit_amplitude) the search can explain{why}")
    if not ids:
        raise DsmError("give a CLAIM_ID or --all")
    for cid in ids:
        if cid in left:
            raise DsmError(f"claim {cid!r} is not searched: {left[cid]}")
        if cid not in known:
            raise DsmError(f"claim {cid!r} is not a simulated table cell of {args.paper}'s claims file "
                           f"(known: {len(known)} cells, those of orbit_amplitude columns of tables "
                           f"whose rows are [smc] models with the unit relay)")
    results = {}
    for k, (cells, scenarios, space) in enumerate(setups):
        mine = [c for c in ids if known[c] == k]
        if mine:
            results.update(explain(cells, scenarios, space, claim_ids=mine, limit=args.limit))
    doc = {"command": "explain", "explain": results}
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(dumps(doc) + "\n")
    if args.quiet:
        return 0
    if args.json:
        sys.stdout.write(dumps(doc) + "\n")
        return 0
    sys.stdout.write(render_text(results) + "\n")
    return 0


def render_text(results):
    lines = []
    for cid, r in results.items():
        st = r["stated"]["value"]
        lines.append(f"{cid}: printed {r['printed']} ({r['signal']}, {r['measure']}); stated setup gives "
                     + ("n/a" if st is None else f"{st:.6g}") + f"; {r['verdict']}")
        for i, h in enumerate(r["hypotheses"], 1):
            also = [c for c in h["reproduces"] if c != cid]
            lines.append(f"  {i:>2}. {h['value']:.6g}  " + "; ".join(h["changes"] or ["(no change)"])
                         + (f"  [also: {', '.join(also)}]" if also else ""))
        if r["reproducing"] > len(r["hypotheses"]):
            lines.append(f"      ... {r['reproducing'] - len(r['hypotheses'])} more ({r['searched']} evaluated)")
        lines.append("")
    return "\n".join(lines).rstrip()
