"""``dsm mutants PAPER``: mutation testing of the checker on a paper's printed claims (make mutants).

Generates mutants of every printed side the claims compare with a derived side, decides each
mutant's truth independently (exact evaluation at rational points; SymPy's inequality solver),
runs the claims' own decision code on it and reports the kill rate and the survivors.  The
claims are those of the paper's claims file, compiled as ``dsm check PAPER`` compiles it.  Exit 0
when every false mutant is refuted and every true one accepted, 1 otherwise.
"""

from __future__ import annotations

import sys


def register(sub):
    p = sub.add_parser("mutants", help="mutation testing of the checker (make mutants)",
                       description=__doc__.splitlines()[0])
    from ..outputs.paper import add_paper_arguments
    from ._output import IdList

    add_paper_arguments(p, required=False)
    p.add_argument("--sample", type=int, default=None, metavar="N",
                   help="check a deterministic random sample of N mutants (default: all)")
    p.add_argument("--seed", type=int, default=0, help="seed of the sample (default %(default)s)")
    p.add_argument("--max-per-claim", type=int, default=None, metavar="N",
                   help="at most N mutants per printed claim")
    p.add_argument("--claim", action=IdList, default=None, metavar="ID[,ID...]",
                   help="only the mutants of these claim ids (a comma-separated list, or the option repeated)")
    p.add_argument("--out", default="results/mutants.json",
                   help="where to write the JSON (default %(default)s)")
    p.set_defaults(func=run)
    return p


def run(args):
    import json
    import os
    from pathlib import Path

    from ..errors import DsmError
    from ..outputs.paper import resolve
    from ..verdicts.mutants import run as MU
    from ..verdicts.mutants.targets import paper_targets

    if args.sample is not None and args.sample < 1:
        raise DsmError(f"--sample={args.sample} must be positive")
    targets = paper_targets(*resolve(args, "mutants").registry_context())
    if args.claim:
        known = {t.claim_id for t in targets}
        unknown = [c for c in args.claim if c not in known]
        if unknown:
            raise DsmError(f"claim {unknown[0]!r} has no printed side to mutate "
                           f"(targets: {', '.join(sorted(known))})")
        targets = [t for t in targets if t.claim_id in set(args.claim)]

    progress = None
    if not (args.quiet or args.json or os.environ.get("CI")) and sys.stderr.isatty():
        def progress(i, n, m):
            sys.stderr.write(f"\r[{i:4d}/{n}] {m.target.claim_id[:50]:<50}")
            if i == n:
                sys.stderr.write("\r" + " " * 60 + "\r")
            sys.stderr.flush()

    rep = MU.run(targets, sample=args.sample, seed=args.seed, max_per_target=args.max_per_claim,
                 progress=progress)
    doc = json.dumps(rep, indent=2, sort_keys=True, default=str)
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(doc + "\n")
    if args.json:
        print(doc)
    elif not args.quiet:
        print(MU.render(rep))
    return 0 if rep["ok"] else 1
