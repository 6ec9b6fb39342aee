"""What the decisions of a paper's claims share: the paper's LaTeX and the derived models.

Everything derived is computed once, lazily, from the composed models
(:mod:`dsm_symbolic.models`), never typed in.
"""

from __future__ import annotations

from functools import cached_property
from pathlib import Path

import sympy as sp

from . import hb
from . import symbols as S
from .errors import LabelNotFound, ParseError
from .models import paper_dynamic_loop, paper_static_loop
from .ratfunc import cancel, factor, numer_denom

#: the paper's displays, shipped with the project
PAPER_DIR = Path(__file__).resolve().parent.parent / "proofs" / "paper" / "displays"

_CANON = {sym.name: sym for sym in (
    S.s, S.stilde, S.t, S.tau, S.K, S.f, S.g, S.h, S.l, S.ftilde, S.gtilde, S.alpha, S.omega,
    S.omegatilde, S.sigmahat, S.u_HB, S.x, S.z, S.xi1, S.xi2)}


def canon(expr):
    """Replace symbols by the canonical ones of the same name (assumptions included)."""
    if not isinstance(expr, sp.Basic):
        return expr
    rep = {sym: _CANON[sym.name] for sym in expr.free_symbols
           if sym.name in _CANON and sym is not _CANON[sym.name]}
    return expr.xreplace(rep) if rep else expr


class PaperSource:
    """The paper's side: one or more LaTeX files searched in order for a label or marker."""

    def __init__(self, paths):
        from .latex import LatexDocument

        self.paths = [Path(p) for p in paths]
        self.docs = [LatexDocument.from_file(p) for p in self.paths]
        self._cache = {}

    @classmethod
    def default(cls):
        files = sorted(PAPER_DIR.glob("*.tex"))
        if not files:
            raise ParseError(f"no .tex files in {PAPER_DIR}")
        return cls(files)

    def display(self, label):
        if label in self._cache:
            return self._cache[label]
        errors = []
        for doc in self.docs:
            try:
                d = doc.display(label)
            except LabelNotFound as exc:
                errors.append(exc)
                continue
            self._cache[label] = d
            return d
        where = ", ".join(str(p) for p in self.paths)
        raise LabelNotFound(f"label {label!r} not found in {where}")

    def has(self, label):
        try:
            self.display(label)
            return True
        except LabelNotFound:
            return False

    def chain(self, label):
        """The display's parts (SymPy, canonical symbols) and relations."""
        key = ("chain", label)
        if key not in self._cache:
            ch = self.display(label).parts()
            ch.parts = [canon(p) for p in ch.parts]
            self._cache[key] = ch
        return self._cache[key]

    def latex(self, label):
        return self.display(label).latex

    def table(self, label):
        for doc in self.docs:
            try:
                return doc.table(label)
            except LabelNotFound:
                continue
        raise LabelNotFound(f"table {label!r} not found")


class Context:
    """Shared state of one run: the paper source and the derived quantities."""

    def __init__(self, paper: PaperSource | None = None):
        self.paper = paper if paper is not None else PaperSource.default()

    def warm(self):
        """Derive the quantities most claims share (before a fork, so workers inherit them)."""
        for name in ("static", "dynamic", "dynamic_hl", "G_S", "G_S_iw", "omega_pS", "N_relay", "G_D",
                     "G_Dx", "G_D_scaled", "G_Dx_scaled", "G_D_lim", "G_Dx_lim", "G_D_lim_iw", "omega_pD"):
            getattr(self, name)
        return self

    def share_loops_with_numeric(self):
        """Hand the composed loops to the numeric layer (one source of truth, composed once)."""
        from .numeric import paper as numeric_paper

        numeric_paper.register("static", self.static)
        numeric_paper.register("dynamic", self.dynamic)

    def memo(self, key, compute):
        """Compute a derived quantity once per run."""
        store = self.__dict__.setdefault("_memo", {})
        if key not in store:
            store[key] = compute()
        return store[key]

    def paper_latex(self, label):
        try:
            return self.paper.latex(label)
        except LabelNotFound:
            return None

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
        return hb.scale(self.dynamic_hl.transfer_function)

    @cached_property
    def G_Dx_scaled(self):
        return hb.scale(self.dynamic_hl.transfer_function_x)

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
        Ga = cancel(self.G_D_scaled.subs(S.gtilde, -al * ft))
        Gxa = cancel(self.G_Dx_scaled.subs(S.gtilde, -al * ft))
        re, im = hb.frequency_response(Ga, S.stilde, w)
        m2x = hb.magnitude_squared(Gxa, S.stilde, w)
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
        roots = [cancel((-a1 + sgn * sp.sqrt(disc)) / (2 * a2)) for sgn in (1, -1)]
        return {"G": Ga, "G_x": Gxa, "re": re, "im": im, "mag2_x": m2x, "P": P.as_expr(), "W": W,
                "roots": roots, "disc": disc, "lead": a2}
