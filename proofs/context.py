"""What the first paper's claims share: its LaTeX and the quantities derived from its loops.

Everything derived is computed once, lazily, from the composed models (:mod:`proofs.models`),
never typed in.
"""

from __future__ import annotations

from functools import cached_property
from pathlib import Path

import sympy as sp

from dsm_symbolic.analysis.hb import derive as hb
from dsm_symbolic.verdicts.context import Context, PaperSource
from dsm_symbolic.decision.exact.ratfunc import cancel, factor, numer_denom

from . import symbols as S
from .anchors import PAPER_ANCHORS
from .models import paper_dynamic_loop, paper_static_loop
from .notation import NOTATION

#: the paper as submitted (no markers; the anchors find its unlabeled claims)
PAPER_TEX = Path(__file__).resolve().parent / "paper" / "paper.tex"

#: the paper's scaling by the actuator time constant: f~ = f tau, g~ = g tau
SCALED = {S.f: S.ftilde, S.g: S.gtilde}


class _LazyEntries(dict):
    """A dict some of whose entries are derived on first access, ``thunks[key](self)`` (the
    dict itself, for an entry derived from others), then kept."""

    def __init__(self, entries, **thunks):
        super().__init__(entries)
        self._thunks = thunks

    def __missing__(self, key):
        if key not in self._thunks:
            raise KeyError(key)
        fn = self._thunks.pop(key)
        self[key] = value = fn(self)
        return value


def paper_source(paths=None):
    """A :class:`PaperSource` of the paper's notation and anchors: ``paths`` (LaTeX files), or
    the paper as submitted (:data:`PAPER_TEX`)."""
    return PaperSource([PAPER_TEX] if paths is None else paths, notation=NOTATION, anchors=PAPER_ANCHORS)


class PaperContext(Context):
    """Shared state of one run of the paper's claims: the source and the derived quantities.

    Parameters
    ----------
    paper : PaperSource, optional
        What the Python claims read (default: the paper as submitted, :func:`paper_source`).
    tex : path, optional
        The full paper the claims file's claims are read from (default :data:`PAPER_TEX`;
        ``None``: a source of several files, where the claims file cannot be read).
    claims : path, optional
        The claims file (default: the paper's own, ``proofs/paper/claims.toml``).
    """

    def __init__(self, paper: PaperSource | None = None, *, tex=PAPER_TEX, claims=None):
        super().__init__(paper if paper is not None else paper_source())
        self.tex = None if tex is None else Path(tex)
        self.claims = claims

    @property
    def claims_file(self):
        """The claims file's context (:func:`proofs.claims_file` of this paper and claims file):
        its claims decide there."""
        return self._compiled()[1]

    def _compiled(self):
        from dsm_symbolic.errors import DsmError

        from . import claims_file

        if self.tex is None:
            raise DsmError("the claims file's claims are read from one full paper, not from "
                           + ", ".join(str(p) for p in self.paper.paths))
        return claims_file(self.tex, self.claims)

    def paper_latex(self, label):
        """The LaTeX of ``label``: read by the claims file for its claims, else from the source."""
        cf = self.claims_file
        if cf.paper_latex(label) is not None:
            return cf.paper_latex(label)
        return super().paper_latex(label)

    def source_file(self, claim):
        """The file ``claim`` is read from: the claims file's paper for its claims, else the
        source's file holding the claim's label."""
        if self.tex is None:
            return super().source_file(claim)
        reg, cf = self._compiled()
        if claim.id in reg:
            return cf.source_file(claim)
        return super().source_file(claim)

    def warm(self):
        """Derive the quantities most claims share (before a fork, so workers inherit them).

        The claims file's own derivations are left to the process that decides its claims: warmed
        here they ran serially before the fork (about 0.5 s of the run), and its claims sit
        together in the queue, so one process mostly derives them once anyway."""
        # What Python claims at both ends of the paper read (the runner's two processes start
        # from the two ends): Sigma_D and G_D (Theorem 1, the example).  The static loop's
        # quantities (Sec. II-III only) and Remark 2's (one claim) are derived by the one process
        # that needs them, not serially before the fork.
        for name in ("dynamic", "G_D"):
            getattr(self, name)
        return self

    def share_loops_with_numeric(self):
        """Hand the composed loops to the numeric layer (one source of truth, composed once)."""
        from . import numeric as numeric_paper

        numeric_paper.register("static", self.static)
        numeric_paper.register("dynamic", self.dynamic)

    # -------------------------------------------------------------- models
    @cached_property
    def static(self):
        return paper_static_loop()

    @cached_property
    def dynamic(self):
        return paper_dynamic_loop()

    @cached_property
    def dynamic_hl(self):
        """Sigma_D with the proof's choice h = -1, l = 1."""
        return paper_dynamic_loop(h=-1, l=1)

    # -------------------------------------------------------------- SSM
    @cached_property
    def G_S(self):
        return self.static.transfer_function

    @cached_property
    def G_S_iw(self):
        return hb.frequency_response(self.G_S, S.s, S.omega)

    @cached_property
    def omega_pS(self):
        roots, _ = hb.positive_roots(self.G_S_iw[1], S.omega)
        return roots

    @cached_property
    def N_relay(self):
        return hb.relay_describing_function(S.sigmahat)

    # -------------------------------------------------------------- DSM
    @cached_property
    def G_D(self):
        return self.dynamic.transfer_function

    @cached_property
    def G_Dx(self):
        return self.dynamic.transfer_function_x

    @cached_property
    def G_D_scaled(self):
        """G_D,sigma(s~) with h = -1, l = 1 (eq:DSM_transfer_function_scaled_subs)."""
        return hb.scale(self.dynamic_hl.transfer_function, params=SCALED)

    @cached_property
    def G_Dx_scaled(self):
        return hb.scale(self.dynamic_hl.transfer_function_x, params=SCALED)

    @cached_property
    def G_D_lim(self):
        return hb.limit_rational(self.G_D_scaled, S.gtilde, -S.ftilde)

    @cached_property
    def G_Dx_lim(self):
        return hb.limit_rational(self.G_Dx_scaled, S.gtilde, -S.ftilde)

    @cached_property
    def G_D_lim_iw(self):
        return hb.frequency_response(self.G_D_lim[0], S.stilde, S.omegatilde)

    @cached_property
    def omega_pD(self):
        roots, _ = hb.positive_roots(self.G_D_lim_iw[1], S.omegatilde)
        return roots

    # -------------------------------------------------------------- DSM, finite alpha (Remark 2)
    @cached_property
    def finite_alpha(self):
        """HB of Sigma_D at g~ = -alpha f~ (h = -1, l = 1), without the limit.

        Derivation: with ``c = f~ + g~``-free notation, Im G_D,sigma(i w~) = 0 has numerator
        ``K tau * P(w~^2)`` with ``P`` quadratic in ``W = w~^2``; the product of its roots is
        ``-c^2 < 0`` (``c = -(1-alpha) f~ != 0``), so exactly one root ``W_+`` is positive, and
        ``w~_p = sqrt(W_+)``.  The amplitudes follow from the HB equation (positive convention):
        ``sigma_hat = 4 Re G(i w~_p)/pi``, ``x_hat = 4 |G_x(i w~_p)|/pi``.
        """
        ft, al, w = S.ftilde, S.alpha, S.omegatilde
        W = sp.Symbol("W", positive=True)
        Ga = cancel(self.G_D_scaled.xreplace({S.gtilde: -al * ft}))
        re, im = hb.frequency_response(Ga, S.stilde, w)
        num_im, _ = numer_denom(im)
        _, factors = sp.factor_list(num_im, w)
        quartic = [fa for fa, _ in factors if sp.degree(fa, w) == 4]
        if len(quartic) != 1:
            raise ValueError(f"Im numerator factors unexpectedly: {factors}")
        q = sp.Poly(quartic[0], w)
        if any(k % 2 for (k,) in q.monoms()):
            raise ValueError("Im numerator is not even in w~")
        P = sp.Poly(sp.expand(quartic[0]).subs(w**2, W), W)
        a2, a1, a0 = P.all_coeffs()
        disc = factor(a1**2 - 4 * a2 * a0)
        # a number a2 divides term by term: expand gives cancel's form without its generators
        roots = [(sp.expand if a2.is_Rational else cancel)((-a1 + sgn * sp.sqrt(disc)) / (2 * a2))
                 for sgn in (1, -1)]

        # the x channel (the amplitude of x, region maps and Coq witnesses) is derived on first use
        return _LazyEntries({"G": Ga, "re": re, "im": im, "P": P.as_expr(), "W": W,
                             "roots": roots, "disc": disc, "lead": a2},
                            G_x=lambda d: cancel(self.G_Dx_scaled.xreplace({S.gtilde: -al * ft})),
                            mag2_x=lambda d: hb.magnitude_squared(d["G_x"], S.stilde, w))
