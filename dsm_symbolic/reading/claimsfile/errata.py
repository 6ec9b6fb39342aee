"""The ``corrected`` field of a claim: an erratum with its corrected form.

``corrected = 'LaTeX'`` says what the paper should have printed at the claim's location.  The
corrected LaTeX is read with the paper's notation when the file is compiled and decided by the
same kind, in place of the printed math (the same model, options and assumptions).  The verdict:

* the printed form VERIFIED: VERIFIED (the correction is not needed, and not used);
* the printed form REFUTED and the corrected form VERIFIED: ERRATUM, with the corrected form on
  the outcome (``Outcome.corrected``, read by the LaTeX export and the report) and the printed
  form's counterexample kept;
* otherwise the printed form's verdict, with what the corrected form gave in ``why``.

So an erratum is never taken on trust: a correction that does not check leaves the claim
REFUTED, and a printed form that checks is VERIFIED whatever the correction says.
"""

from __future__ import annotations

from ...verdicts.registry import ERRATUM, REFUTED, VERIFIED
from .compiled import Compiled
from .locate import Located


def with_correction(c, ctx, loc, where, assume, kind_fn, compiled):
    """``compiled`` (the claim's decision) extended by its ``corrected`` form, if it has one."""
    if "corrected" not in c:
        return compiled
    text = c["corrected"]
    ch = ctx.notation.chain(text, f"{where}.corrected")
    fixed_loc = Located([ch], text, loc.where, loc.line)
    spec = {k: v for k, v in c.items() if k != "corrected"}
    fixed = kind_fn(spec, ctx, fixed_loc, f"{where}.corrected", assume)
    statement = ch.statement() if ch.relations else None

    def decide(ctx_):
        out = compiled.decide(ctx_)
        if out.verdict is not REFUTED:
            return out
        fix = fixed.decide(ctx_)
        if fix.verdict is not VERIFIED:
            out.why = (f"{out.why}; the corrected form is {fix.verdict}: {fix.why}").strip("; ")
            out.extra = dict(out.extra, corrected_verdict=str(fix.verdict))
            return out
        out.verdict = ERRATUM
        # the corrected math as the kind read it (definitions substituted); a kind whose
        # printed side is a constant of an equation (hb_equation) shows the equation itself
        shown = fix.paper
        if statement is not None and (shown is None or getattr(shown, "is_number", False)):
            shown = statement
        out.corrected = shown
        out.corrected_outcome = fix  # the corrected decision itself, for the Coq export
        out.why = (f"{out.why}; the corrected form {text[:60]} is VERIFIED ({fix.method})").strip("; ")
        return out

    return Compiled(decide, compiled.statement, compiled.derived, compiled.variable)

