"""``dsm lint PAPER.tex``: decide every relation the paper prints, with no claims file.

Each step of each relation chain in the paper's displays and inline math is VERIFIED,
REFUTED (with the step and an exact counterexample) or NOT-CHECKABLE (with the reason); see
:mod:`dsm_symbolic.verdicts.lint`.  Exit codes: 0 nothing REFUTED, 1 a step is REFUTED, 2 bad input (a
missing or malformed file: one line on stderr).
"""

from __future__ import annotations

#: widths of the terminal table's columns
_WIDTHS = (6, 22, 52, 14)


def register(sub):
    p = sub.add_parser(
        "lint", help="decide every relation a paper prints, with no claims file",
        description="Read every display and inline math of a LaTeX paper, split relation chains, "
                    "collect the paper's definitions and decide each step: VERIFIED, REFUTED "
                    "(with a counterexample) or NOT-CHECKABLE (with the reason). "
                    "Exit 0 nothing REFUTED, 1 something REFUTED, 2 bad input.")
    p.add_argument("paper", metavar="PAPER.tex", help="the paper's LaTeX source")
    p.add_argument("--only", choices=("VERIFIED", "REFUTED", "NOT-CHECKABLE"), default=None,
                   help="print only the steps with this verdict (the summary counts all)")
    p.set_defaults(func=run)
    return p


def _cut(text, width):
    text = " ".join(str(text).split())
    return text if len(text) <= width else text[:width - 1] + "…"


def table(report, only=None) -> str:
    """The terminal table: location, label, step, verdict, reason."""
    w_line, w_label, w_step, w_verdict = _WIDTHS
    head = f"{'line':<{w_line}} {'label':<{w_label}} {'step':<{w_step}} {'verdict':<{w_verdict}} reason"
    lines = [head, "-" * (len(head) + 40)]
    for s in report.steps:
        if only and s.verdict != only:
            continue
        reason = s.reason + (f" [given {'; '.join(s.definitions)}]" if s.definitions and
                             s.verdict != "NOT-CHECKABLE" else "")
        lines.append(f"{s.line:<{w_line}} {_cut(s.label or '-', w_label):<{w_label}} "
                     f"{_cut(s.latex, w_step):<{w_step}} {s.verdict:<{w_verdict}} {reason}")
    c = report.counts
    lines.append("")
    lines.append(f"{report.file}: {len(report.steps)} steps: {c['VERIFIED']} VERIFIED, "
                 f"{c['REFUTED']} REFUTED, {c['NOT-CHECKABLE']} NOT-CHECKABLE")
    return "\n".join(lines)


def run(args) -> int:
    import json

    from ..verdicts.lint import lint_file

    report = lint_file(args.paper)
    if args.json:
        print(json.dumps(report.to_json(), indent=1, sort_keys=True))
    elif not args.quiet:
        print(table(report, args.only))
    return 1 if report.counts["REFUTED"] else 0
