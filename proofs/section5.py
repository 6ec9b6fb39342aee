"""Section V, the example: parameters and the example's prose claims (Table I is in the claims file)."""

import sympy as sp

from dsm_symbolic.analysis.hb import derive as hb
from . import symbols as S
from dsm_symbolic.verdicts.registry import REFUTED, VERIFIED, Outcome
from dsm_symbolic.decision.exact.decide import equal
from dsm_symbolic.decision.exact.ratfunc import factor

from . import REGISTRY as R
from .section4 import _sigma_D_lim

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


# example:f is a claims-file claim (kind assignment, proofs/paper/claims.toml).


@R.claim("example:z0", section="V", where="Sec. V", label="example:z0",
         statement="sigma_D(t0) = 0 with h = -1, l = 1 means z0 = x0",
         expected=VERIFIED, reason="h z0 + l x0 = -z0 + x0 = 0 <=> z0 = x0")
def _(ctx):
    ch = ctx.paper.chain("example:z0")
    z0, x0 = sp.symbols("z0 x0", real=True)  # the reader's names for z_0, x_0
    ex = example(ctx)
    sigma0 = ctx.dynamic.sigma.subs({S.z: z0, S.x: x0, S.h: ex["h"], S.l: ex["l"]})
    sol = [hb.solve_linear(sigma0, z0)]
    by_name = {s.name: s for s in (z0, x0)}
    paper = [p.xreplace({s: by_name.get(s.name, s) for s in p.free_symbols}) for p in ch.parts]
    return equal(paper[-1], sol[0]) if len(sol) == 1 else Outcome(REFUTED, "exact", why=str(sol))


# example:stability is a claims-file claim (kind assignment): every printed value and reading
# of g against f < 0, (16) and the Hurwitz cubic.


# Table I (tab:compare_magnitudes): its 16 cells are claims of the claims file
# (proofs/paper/claims.toml, ids table1:<scenario>:<column>).


# ------------------------------------------------------------------ prose claims of the example
# (monotone in tau, the frequencies compared) are claims of the claims file; the Coq export
# rebuilds the pair comparison from this helper.


def _sigma_D_of_tau(ctx):
    f0 = ctx.paper.chain("example:f").parts[-1]
    return _sigma_D_lim(ctx).subs({S.K: example(ctx)["K"]}).subs(ft, f0 * S.tau), f0
