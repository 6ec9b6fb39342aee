"""Within one ``dsm lint`` run, a statement under the same sign facts goes to the prover once:
two steps that reduce to the same relation get the same verdict from one decision, and the next
run decides it again."""

import sympy as sp

from dsm_symbolic.decision.prover import core

from _lint import lint_text, show

BODY = (r"Let $a > 0$, $b > 0$ and $c > 0$." "\n"
        r"Then $a^2 + b^2 + c^2 \ge a b + b c + c a$, and again $a^2 + b^2 + c^2 \ge a b + b c + c a$.")


def test_a_repeated_statement_is_proved_once_per_run(tmp_path, monkeypatch):
    calls = []
    real = core.prove

    def counted(statement, assumptions=(), **kw):
        calls.append((statement, tuple(assumptions)))
        return real(statement, assumptions, **kw)

    monkeypatch.setattr(core, "prove", counted)
    rep = lint_text(tmp_path, BODY)
    steps = [s for s in rep.steps if r"\ge" in s.latex]
    assert len(steps) == 2 and steps[0].verdict == steps[1].verdict == "VERIFIED", show(rep)
    assert steps[0].method == steps[1].method
    assert len(calls) == len(set(calls)) >= 1, calls
    first = len(calls)
    lint_text(tmp_path, BODY)
    assert len(calls) == 2 * first  # a new run proves it again
    assert all(isinstance(s, sp.Basic) for s, _ in calls)
