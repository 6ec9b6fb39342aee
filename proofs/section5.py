"""Section V, the example: parameters and the example's prose claims (Table I is in the claims file)."""

import sympy as sp

from . import symbols as S
from dsm_symbolic.verdicts.registry import REFUTED, VERIFIED, Outcome
from dsm_symbolic.decision.exact.decide import holds
from dsm_symbolic.analysis.stability.routh import is_hurwitz_exact

from . import REGISTRY as R
from .section4 import _cubic, _sigma_D_lim

ft = S.ftilde


def example(ctx):
    """The example's parameters as printed (Section V), read from the paper's LaTeX:
    ``tau in {0.01, 0.1}``, ``K = 1``, ``h = -1``, ``l = 1``, ``f = -40``."""
    def read():
        taus = ctx.paper.chain("example:tau").parts[-1]
        if not isinstance(taus, sp.FiniteSet) or len(taus) != 2:
            raise ValueError(f"example:tau: expected two values, got {taus}")
        sel = {str(ch.parts[0]): ch.parts[-1] for ch in ctx.paper.display("example:selection").row_chains()}
        return {"taus": tuple(sorted(taus)), "K": ctx.paper.chain("example:K").parts[-1],
                "h": sel["h"], "l": sel["l"], "f": ctx.paper.chain("example:f").parts[-1]}

    return ctx.memo("example", read)


def _example_values(ctx):
    """f and the printed chain 'g = 0.98 f = 39.6' as read from the paper."""
    ch = ctx.paper.chain("example:g")
    fch = ctx.paper.chain("example:f")
    f0 = fch.parts[-1]
    return f0, ch


def g_readings(ctx):
    """The three readings of 'g = 0.98 f = 39.6' with f = -40."""
    f0, ch = _example_values(ctx)
    factor = [p for p in ch.parts if p.has(S.f)][0].subs(S.f, 1)
    return {"g = 0.98 f (as printed)": factor * f0,
            "g = -0.98 f (limit g -> -f)": -factor * f0,
            "g = 39.6 (printed value)": ch.parts[-1]}


@R.claim("example:f", section="V", where="Sec. V", label="example:f", kind="definition",
         statement="f = -40, h = -1, l = 1, K = 1, tau in {0.01, 0.1}",
         expected=VERIFIED, reason="the example's parameters as printed satisfy f < 0 and l != 0")
def _(ctx):
    f0 = ctx.paper.chain("example:f").parts[-1]
    return holds(sp.And(sp.Lt(f0, 0), sp.Ne(example(ctx)["l"], 0)))


@R.claim("example:stability", section="V", where="Sec. V", kind="numeric",
         statement="the example's parameters meet every stability condition (f < 0, (16), Hurwitz cubic), "
                   "for tau = 0.01 and 0.1 and every reading of g",
         expected=VERIFIED, reason="exact evaluation of the derived conditions at rational parameters",
         depends_on=("dsm:routh-hurwitz", "eq:DSM_stability_reduced", "dsm:manifold-stable"))
def _(ctx):
    f0 = ctx.paper.chain("example:f").parts[-1]
    rows = {}
    for name, g0 in g_readings(ctx).items():
        ex = example(ctx)
        for tau0 in ex["taus"]:
            pt = {S.f: f0, S.g: g0, S.h: ex["h"], S.l: ex["l"], S.tau: tau0}
            c16 = bool(f0 - g0 * ex["h"] / ex["l"] < 0)
            hur = is_hurwitz_exact(sp.expand(_cubic(ctx).subs(pt)), S.s)
            rows[f"{name}, tau={tau0}"] = {"f<0": bool(f0 < 0), "(16)": c16, "hurwitz": hur}
    ok = all(all(v.values()) for v in rows.values())
    return Outcome(VERIFIED if ok else REFUTED, "exact rational evaluation", None, None,
                   why="; ".join(f"{k}: {'ok' if all(v.values()) else v}" for k, v in rows.items()),
                   extra={"cases": rows})


# Table I (tab:compare_magnitudes): its 16 cells are claims of the claims file
# (proofs/paper/claims.toml, ids table1:<scenario>:<column>).


# ------------------------------------------------------------------ prose claims of the example
# (monotone in tau, the frequencies compared) are claims of the claims file; the Coq export
# rebuilds the pair comparison from this helper.


def _sigma_D_of_tau(ctx):
    f0 = ctx.paper.chain("example:f").parts[-1]
    return _sigma_D_lim(ctx).subs({S.K: example(ctx)["K"]}).subs(ft, f0 * S.tau), f0
