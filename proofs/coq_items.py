"""The first paper's claims as Coq export items (``dsm coq``).

:func:`coq_items` decides every claim (the same decisions as ``make proofs``) and turns each into
an export item through the generic bridge (:func:`dsm_symbolic.outputs.coq.bridge.item_from_outcome`):
the paper's side (read by the LaTeX reader), the derived side and the assumptions of each
decision become the Coq statement and its hypotheses.  Three groups need more than the bridge:

* claims whose decision SymPy evaluated to ``True`` at numbers (``example:f``, the Hurwitz
  checks at the example's parameters, ``hb:convention``): the same relations rebuilt from the
  same derived expressions with ``evaluate=False``, so Coq re-checks the arithmetic;
* ERRATUM claims: two items, ``<id>#corrected`` (the documented correction, proved) and
  ``<id>#printed`` (the printed form, refuted at an exact point or shown to fail);
* the two theorems (:mod:`.coq_theorems`), each with its finite witness ``<id>#witness``
  (f~ = -4, alpha = 49/50, the example at tau = 0.1), and the finite-alpha witnesses of
  Remark 2 (``interval``).

Limits g~ -> -f~ are Coquelicot ``is_lim`` lemmas (``<id>#limit``, :func:`limit_items`).
A claim that gets no lemma is a :class:`~dsm_symbolic.outputs.coq.items.NoLemma` with the reason.
The items of :mod:`proofs.coq` (transfer functions by the resolvent, Re/Im split,
reduction chains) come first; a claim they cover is not exported twice.
"""

from __future__ import annotations

import sympy as sp

from proofs import symbols as S
from dsm_symbolic.outputs.coq.bridge import item_from_outcome, item_from_record
from dsm_symbolic.outputs.coq.digest import digests
from dsm_symbolic.outputs.coq.items import CoqCounterexample, CoqItem, NoLemma
from dsm_symbolic.outputs.coq.limits import CoqLimit, limit_hypotheses
from dsm_symbolic.outputs.coq.numbers import CoqNumeric
from dsm_symbolic.outputs.coq.printer import NotExportable

#: separator of the parts of an ERRATUM claim (``<id>#corrected``, ``<id>#printed``)
PART = "#"


def _lt(a, b):
    return sp.StrictLessThan(a, b, evaluate=False)


def _and(*xs):
    return xs[0] if len(xs) == 1 else sp.And(*xs, evaluate=False)


def _hurwitz3(coeffs):
    """Hurwitz conditions of a cubic with positive leading coefficient: every coefficient
    positive and ``a2 a1 > a3 a0`` (the Routh table's one extra condition)."""
    a3, a2, a1, a0 = coeffs
    return [_lt(0, a3), _lt(0, a2), _lt(0, a1), _lt(0, a0), _lt(a3 * a0, a2 * a1)]


def _amplitudes_S(ctx):
    """The SSM HB amplitude in both conventions, from the derived Re G_S(i w_pS)."""
    from dsm_symbolic.analysis.hb import derive as hb
    from dsm_symbolic.decision.exact.ratfunc import cancel

    re_wp = cancel(ctx.G_S_iw[0].subs(S.omega, ctx.omega_pS[0]))
    return (hb.hb_amplitude(re_wp, "positive", ctx.N_relay),
            hb.hb_amplitude(re_wp, "negative", ctx.N_relay))


def _special(ctx, cid, outcome):
    """Items for the claims the bridge alone cannot export, or None."""
    from proofs import section4 as s4
    from proofs import section5 as s5

    if cid == "hb:convention":
        a_pos, a_neg = _amplitudes_S(ctx)
        return [CoqItem(id=cid, statement=_and(_lt(0, a_pos), _lt(a_neg, 0)), kind="inequality",
                        note="G(i w_p) = 1/N(a) gives a = 4 Re G/pi > 0; the form -1/N(a) gives a < 0")]
    if cid == "eq:HB_intersection":
        a_pos, a_neg = _amplitudes_S(ctx)
        return [CoqItem(id=cid + PART + "corrected", statement=_lt(0, a_pos), kind="inequality",
                        note="the corrected HB equation G_S(i w_p) = 1/N(sigma) has the positive "
                             "amplitude sigma = 4 Re G_S(i w_p)/pi"),
                CoqItem(id=cid + PART + "printed", statement=_lt(a_neg, 0), kind="inequality",
                        note="the printed -1/N(sigma) = G_S(i w_p) has only the solution "
                             "sigma = -4 Re G_S(i w_p)/pi < 0: no positive amplitude, for all K, tau > 0")]
    if cid == "dsm:manifold-stable":
        pole = sp.expand(S.s - ctx.dynamic.A[0, 0])
        c1, c0 = sp.Poly(pole, S.s).all_coeffs()
        stmt = sp.Equivalent(_and(_lt(0, c1), _lt(0, c0)), _lt(S.f, 0), evaluate=False)
        return [CoqItem(id=cid, statement=stmt, kind="inequality",
                        note=f"the DSM's characteristic polynomial {pole} is Hurwitz iff f < 0")]
    if cid == "example:f":
        f0 = ctx.paper.chain("example:f").parts[-1]
        stmt = _and(_lt(f0, 0), sp.Unequality(s5.example(ctx)["l"], 0, evaluate=False))
        return [CoqItem(id=cid, statement=stmt, kind="inequality", note="f < 0 and l <> 0 as printed")]
    if cid == "example:stability":
        f0 = ctx.paper.chain("example:f").parts[-1]
        ex = s5.example(ctx)
        conds = []
        for g0 in s5.g_readings(ctx).values():
            for tau0 in ex["taus"]:
                pt = {S.f: f0, S.g: g0, S.h: ex["h"], S.l: ex["l"], S.tau: tau0}
                cub = sp.Poly(sp.expand(s4._cubic(ctx).subs(pt)), S.s).all_coeffs()
                conds += [_lt(f0, 0), _lt(f0 - g0 * ex["h"] / ex["l"], 0)] + _hurwitz3(cub)
        return [CoqItem(id=cid, statement=_and(*conds), kind="inequality",
                        note="f < 0, (16) and the Routh-Hurwitz conditions of the cubic at every "
                             "reading of g and both tau, in exact rationals")]
    if cid == "example:ssm-amplitude-grows-with-tau":
        d = sp.diff(s4._sigma_S(ctx), S.tau)
        return [CoqItem(id=cid, statement=_lt(0, d), kind="inequality",
                        note="d/dtau of the SSM amplitude is positive")]
    if cid == "example:dsm-amplitude-lower-for-larger-tau:pair":
        s_tau, _ = s5._sigma_D_of_tau(ctx)
        lo, hi = s5.example(ctx)["taus"]
        return [CoqNumeric(id=cid, statement=_lt(s_tau.subs(S.tau, hi), s_tau.subs(S.tau, lo)),
                           note="the limit amplitude at tau = 0.1 is below that at tau = 0.01 (f = -40)")]
    if cid == "example:dsm-amplitude-lower-for-larger-tau":
        vals = {S.tau: sp.Rational(outcome.counterexample["tau"])}
        return [CoqCounterexample(id=cid, statement=outcome.derived, values=vals,
                                  note="the derivative of the limit amplitude in tau is positive here")]
    if cid == "example:g":
        f0, ch = s5._example_values(ctx)
        # the claims file's corrected chain g = -0.98 f = 39.2: its last equation, at f = f0
        last = [e for e in sp.And.make_args(outcome.corrected) if isinstance(e, sp.Eq)
                and e.rhs.is_number and not e.lhs.is_Symbol][-1]
        fixed = sp.Eq(last.lhs.xreplace({x: f0 for x in last.lhs.free_symbols if x.name == "f"}),
                      last.rhs, evaluate=False)
        printed = sp.Unequality(ch.parts[1].subs(S.f, f0), ch.parts[-1], evaluate=False)
        return [CoqItem(id=cid + PART + "printed", statement=printed, kind="inequality",
                        note=f"with f = {f0} the printed 0.98 f is not the printed {ch.parts[-1]}"),
                CoqItem(id=cid + PART + "corrected", statement=fixed, kind="identity",
                        note=f"with f = {f0} the corrected {sp.sstr(last.lhs)} is {last.rhs}")]
    if cid == "dsm:hurwitz-polynomial":
        names = {v.name: v for v in outcome.paper.free_symbols | outcome.derived.free_symbols}
        vals = {names[k]: sp.Rational(v) for k, v in outcome.counterexample.items()}
        return [item_from_record({"id": cid + PART + "corrected", "kind": "identity",
                                  "paper": outcome.corrected, "derived": outcome.derived,
                                  "note": "the corrected polynomial is the cubic of eq. (18)"}),
                CoqCounterexample(id=cid + PART + "printed",
                                  statement=sp.Eq(outcome.paper, outcome.derived, evaluate=False),
                                  values=vals, note="the printed polynomial differs from the cubic")]
    if cid == "remark2:hb-polynomial":
        d = ctx.finite_alpha
        P = sp.Poly(d["P"], d["W"])
        # the remark's conditions in its own variables (the claims-file claim decides them in the
        # unscaled f, tau, alpha)
        return [CoqItem(id=cid, statement=_and(_lt(0, P.LC()), _lt(P.eval(0), 0)), kind="inequality",
                        hypotheses=[S.ftilde < 0, S.alpha > 0, S.alpha < 1],
                        note=f"P(W) = {d['P']} is monic with P(0) < 0: one root of each sign")]
    if cid in ("remark2:alpha", "thm2:sigma-vs-x"):
        pt = (sp.Integer(-4), sp.Rational(49, 50)) if cid == "remark2:alpha" else \
            (sp.Integer(-50), sp.Rational(1, 2))
        return [witness_item(ctx, cid, pt, "both" if cid == "remark2:alpha" else "sigma-not-x")]
    return None


def witness_item(ctx, cid, pt, which):
    """The exact amplitude ratios (DSM over SSM) at the finite point (f~, alpha) = ``pt``
    (g~ = -alpha f~, no limit) against 1, with the Routh-Hurwitz conditions of the loop there:
    ``which`` is ``"sigma"``, ``"x"``, ``"both"`` (both below 1) or ``"sigma-not-x"``."""
    from proofs import section4 as s4

    s_ratio, x_ratio, _ = s4._finite_alpha_at(ctx, *pt)
    scaled, _ = s4._scaled_cubic_conditions(ctx)
    cub = sp.Poly(sp.expand(scaled.subs({S.ftilde: pt[0], s4.qt: pt[1] * pt[0]})), S.stilde)
    rel = {"sigma": [_lt(s_ratio, 1)], "x": [_lt(x_ratio, 1)],
           "both": [_lt(s_ratio, 1), _lt(x_ratio, 1)],
           "sigma-not-x": [_lt(s_ratio, 1), _lt(1, x_ratio)]}[which]
    return CoqNumeric(id=cid, statement=_and(*rel, *_hurwitz3(cub.all_coeffs())),
                      note=f"at f~ = {pt[0]}, alpha = {pt[1]}: the exact amplitude ratios (D over S) "
                           "and the Routh-Hurwitz conditions of the loop")


def limit_items(ctx):
    """The limits g~ -> -f~ of the scaled transfer functions (eqs. (20), (26)) as Coquelicot
    ``is_lim`` lemmas: parts ``<id>#limit`` beside the value identities of
    :mod:`proofs.coq`."""
    out = []
    for cid, F, lim in (("eq:DSM_SOL_transfer_function_lim", ctx.G_D_scaled, ctx.G_D_lim),
                        ("eq:DSM_SOL_transfer_function_x", ctx.G_Dx_scaled, ctx.G_Dx_lim)):
        hyps = limit_hypotheses(F, S.gtilde, -S.ftilde)
        out.append(CoqLimit(id=cid + PART + "limit", function=F, var=S.gtilde, point=-S.ftilde,
                            value=lim[0], hypotheses=hyps,
                            note="the scaled transfer function (h = -1, l = 1) tends to its value"
                                 " at g~ = -f~: it is continuous there off the poles"))
    return out


#: verdict and method of every claim decided by the last :func:`coq_items` call
DECIDED = {}
#: claim id -> digest of its decision in the last :func:`coq_items` (see dsm_symbolic.outputs.coq.digest)
DIGESTS = {}


def coq_items(ids=None):
    """Every claim as an export item (or a NoLemma with the reason), in registry order.

    ``ids`` restricts the export to these claims (and their parts); only they are decided."""
    from dsm_symbolic.verdicts import registry as C
    from .context import PaperContext
    from .coq import paper_items

    from . import load
    from .coq_theorems import THEOREM_IDS, theorem_items

    def wanted(cid):
        return not ids or cid in ids or cid.split(PART)[0] in ids

    registry = load()
    ctx = PaperContext()
    base = [i for i in paper_items() if wanted(i.id)]
    theorems = theorem_items(ctx) if any(wanted(t) for t in THEOREM_IDS) else []
    theorems = [t for t in theorems if wanted(t.id)]
    decide = [c.id for c in registry if wanted(c.id)]
    results = C.run(registry, ctx, ids=decide)
    DECIDED.clear()
    DECIDED.update({r.claim.id: (str(r.verdict), r.outcome.method or "") for r in results})
    DIGESTS.clear()
    DIGESTS.update(digests(results))
    have = {i.id for i in base} | {i.id for i in theorems}
    out = list(base) + list(theorems) + [i for i in limit_items(ctx) if wanted(i.id)]
    # the theorems' finite witnesses (the limit itself is not admissible): f~ = -4, alpha = 49/50
    for t, which in (("lemma:mag_sigma", "sigma"), ("theorem:magnitude_x", "x")):
        if wanted(t):
            out.append(witness_item(ctx, t + PART + "witness", (sp.Integer(-4), sp.Rational(49, 50)), which))
    for r in results:
        cid, o = r.claim.id, r.outcome
        if cid in have:
            continue
        try:
            special = _special(ctx, cid, o)
            if special is not None:
                out.extend(special)
                continue
            if _numeric_orbit(o):
                out.append(NoLemma(cid, _reason(o, "")))
                continue
            out.append(item_from_outcome(cid, o))
        except NotExportable as exc:
            out.append(NoLemma(cid, _reason(o, str(exc))))
    return out


def coverage(results):
    """Kernel coverage of the decided claims, from ``check``'s results (``{id: result}``).

    Counted: VERIFIED claims not decided by the exact orbit or the simulation (those are
    floating-point numerics), with a lemma (all its parts) accepted; and REFUTED/ERRATUM claims
    with their counterexample or correction accepted."""
    from dsm_symbolic.commands.proofs import kernel_entry

    rows = {"verified": [], "verified_accepted": [], "refuted": [], "refuted_accepted": [],
            "without": {}}
    for cid, (verdict, method) in DECIDED.items():
        if method.startswith("exact symmetric orbit"):
            continue
        k = kernel_entry(cid, results)
        ok = k.get("kernel") == "coq" and k.get("accepted")
        group = "verified" if verdict == "VERIFIED" else "refuted"
        rows[group].append(cid)
        if ok:
            rows[group + "_accepted"].append(cid)
        else:
            rows["without"][cid] = k.get("reason") or "rejected by coqc"
    return rows


def _numeric_orbit(outcome):
    """Decided by a periodic orbit of the numeric layer (a floating-point value, whether from
    the Python claims or the claims file): such a value has no algebraic statement."""
    meth = outcome.method or ""
    return meth.startswith("exact symmetric orbit") or meth.startswith("shooting orbit")


def _reason(outcome, why):
    if _numeric_orbit(outcome):
        return ("decided by the exact relay orbit and the simulation (floating-point numeric layer), "
                "not by an algebraic statement")
    return why
