"""Real roots of polynomials with transcendental coefficients, as certified numbers.

At a paper's example values an HB frequency equation is a polynomial in ``w`` whose
coefficients are numbers such as ``4 pi - 3`` (the describing functions carry ``pi``): SymPy's
``CRootOf`` needs rational coefficients, and a quintic has no radicals.  :class:`CertifiedRoot`
is the ``k``-th real root (ascending) of such a polynomial as a SymPy number:

* its enclosure comes from :func:`.nonlinear.arbroots.real_roots_poly` (acb's root finder
  isolates every complex root of the polynomial whose coefficients are arb balls; a real root is
  proved by a certified sign change at the two ends of its real segment), then narrowed by
  bisection with certified signs; it is recomputed at a higher working precision whenever a
  narrower enclosure is asked for (``ball(prec)``);
* it has no free symbols, ``is_real`` and a sign decided from its enclosure (``is_positive`` is
  None while the enclosure straddles 0), and ``evalf`` gives digits of the enclosure's midpoint
  with an enclosure narrower than the precision asked for, so SymPy's comparisons of numbers,
  and :func:`.intervals.enclose` (which reads the ball itself), are as sound as for ``sqrt(2)``.

Nothing here guesses: a polynomial whose roots cannot be isolated, or a root whose reality cannot
be certified, raises :class:`~dsm_symbolic.errors.NumericError`.
"""

from __future__ import annotations

import sympy as sp

from ...errors import NumericError


class _Certified(sp.Expr):
    """A real number known by the balls ``ball(prec)`` of a subclass: no free symbols, left alone
    by substitutions, its digits (``evalf``) those of a ball narrower than asked for."""

    is_number = True
    is_real = True
    is_extended_real = True
    is_commutative = True
    is_finite = True

    @property
    def free_symbols(self):
        return set()

    def _eval_subs(self, old, new):
        return self

    def xreplace(self, rule, hack2=False):
        return rule.get(self, self) if isinstance(rule, dict) else self

    def _arb_ball_(self, prec):
        """:func:`~dsm_symbolic.decision.exact.intervals.to_arb`'s protocol: the ball at ``prec`` bits."""
        return self.ball(prec)

    def _eval_evalf(self, prec):
        b = self.ball(prec + 16)
        return sp.Float(b.mid().str(int(prec * 0.302) + 8, radius=False), precision=prec)


class CertifiedRoot(_Certified):
    """The ``index``-th real root, in ascending order, of ``poly`` (a polynomial in ``var`` with
    real constant coefficients, squarefree)."""

    def __new__(cls, poly, var, index):
        if not isinstance(poly, sp.Expr) or not isinstance(var, sp.Symbol):
            raise TypeError("CertifiedRoot takes a SymPy polynomial and its variable")
        return sp.Expr.__new__(cls, poly, var, sp.Integer(index))

    @property
    def poly(self):
        return self.args[0]

    @property
    def var(self):
        return self.args[1]

    @property
    def index(self):
        return int(self.args[2])

    def ball(self, prec=128):
        """An arb ball holding the root, narrower than ``2^-prec`` relative to it."""
        return _enclosure(self.poly, self.var, self.index, max(int(prec), 64))

    def _eval_is_positive(self):
        b = self.ball(64)
        return True if b > 0 else False if b <= 0 else None

    def _eval_is_negative(self):
        b = self.ball(64)
        return True if b < 0 else False if b >= 0 else None

    def _eval_is_zero(self):
        b = self.ball(64)
        return False if 0 not in b else None

    def _sympystr(self, printer):
        return f"root{self.index}({printer.doprint(self.poly)}, {printer.doprint(self.var)})"

    def _latex(self, printer):
        return (r"\operatorname{root}_{" + str(self.index) + "}\\left(" + printer.doprint(self.poly)
                + "\\right)")


_CACHE: dict = {}


def _coeffs(poly, var, prec):
    import flint

    from .intervals import to_arb

    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        return [to_arb(c) for c in reversed(sp.Poly(poly, var).all_coeffs())]
    finally:
        flint.ctx.prec = old


def _enclosure(poly, var, index, prec):
    import flint

    from .arbroots import _certain_sign, _narrow, real_roots_poly

    key = (poly, var, index)
    have = _CACHE.get(key)
    if have is not None and have[0] >= prec:
        return have[1]
    work = prec + 64
    old = flint.ctx.prec
    flint.ctx.prec = work
    try:
        cs = _coeffs(poly, var, work)
        roots = real_roots_poly(cs, f"the polynomial {sp.sstr(poly)[:60]}")
        if index >= len(roots):
            raise NumericError(f"the polynomial {sp.sstr(poly)[:60]} has {len(roots)} real roots, "
                               f"not {index + 1}")
        lo, hi = roots[index]
        p = flint.arb_poly(cs)
        s_lo = _certain_sign(p(lo))
        if s_lo != 0:
            lo, hi = _narrow(p, lo, hi, s_lo, 2.0 ** -(prec + 4))
        ball = flint.arb(lo.lower()).union(flint.arb(hi.upper()))
    finally:
        flint.ctx.prec = old
    _CACHE[key] = (prec, ball)
    return ball


def real_roots(poly, var):
    """Every real root of ``poly`` (a squarefree polynomial in ``var`` with real constant
    coefficients) as :class:`CertifiedRoot`, ascending."""
    import flint

    from .arbroots import PREC, real_roots_poly

    old = flint.ctx.prec
    flint.ctx.prec = PREC
    try:
        n = len(real_roots_poly(_coeffs(poly, var, PREC), f"the polynomial {sp.sstr(poly)[:60]}"))
    finally:
        flint.ctx.prec = old
    if not isinstance(poly, sp.Expr):
        raise TypeError("real_roots takes a SymPy polynomial")
    poly = poly.xreplace({var: _X})
    return [CertifiedRoot(poly, _X, k) for k in range(n)]


_X = sp.Dummy("x", real=True)


class CertifiedZero(_Certified):
    """The one zero of a real analytic function ``f`` of ``var`` (polynomials, ``cos``, ``sin``,
    ``exp`` with real constant coefficients: a transcendental HB equation, e.g. an input
    delay's ``M (I(w) cos(w theta) - R(w) sin(w theta)) - c Q(w)``) in the bracket
    ``[lo, hi]`` (exact rationals, ``0 < lo < hi``).

    The caller certifies that the bracket holds exactly one zero, a simple one
    (:func:`.nonlinear.arbroots.real_roots_function`: a certified sign change and a derivative
    excluding 0); here the sign change is certified again at the ends (arb), and ``ball(prec)``
    narrows the bracket by bisection on certified signs of ``f`` at rational midpoints, each
    enclosed by :func:`.intervals.to_arb` (a midpoint where the sign is not certain at twice the
    precision is moved by a quarter of the width).  As :class:`CertifiedRoot` it is a SymPy number
    with no free symbols whose sign, comparisons and ``evalf`` come from its enclosure."""

    def __new__(cls, f, var, lo, hi):
        if not isinstance(f, sp.Expr) or not isinstance(var, sp.Symbol):
            raise TypeError("CertifiedZero takes a SymPy expression and its variable")
        lo, hi = sp.Rational(lo), sp.Rational(hi)
        if not 0 < lo < hi:
            raise ValueError(f"CertifiedZero: the bracket [{lo}, {hi}] is not positive and ordered")
        return sp.Expr.__new__(cls, f, var, lo, hi)

    def bracket(self):
        """The bracket as given: ``(lo, hi)``, exact rationals."""
        return self.args[2], self.args[3]

    def _sign(self, x, prec):
        import flint

        from .intervals import to_arb

        for p in (prec, 2 * prec):
            with flint.ctx.workprec(p):
                b = to_arb(self.args[0].xreplace({self.args[1]: x}))
            if b > 0 or b < 0:
                return 1 if b > 0 else -1
        return 0

    def ball(self, prec=128):
        """An arb ball holding the zero, narrower than ``2^-prec`` relative to it."""
        import flint

        prec = max(int(prec), 64)
        key = ("zero",) + tuple(self.args)
        have = _CACHE.get(key)
        if have is not None and have[0] >= prec:
            return have[1]
        lo, hi = (have[2], have[3]) if have is not None else self.bracket()
        s_lo, s_hi = self._sign(lo, prec + 64), self._sign(hi, prec + 64)
        if s_lo * s_hi != -1:
            raise NumericError(f"CertifiedZero: no certified sign change on [{float(lo):.6g}, {float(hi):.6g}]")
        tol = sp.Rational(1, 2 ** (prec + 4)) * lo
        while hi - lo > tol:
            m = (lo + hi) / 2
            s = self._sign(m, prec + 64)
            if s == 0:
                m = lo + (hi - lo) / 4
                s = self._sign(m, prec + 64)
                if s == 0:
                    raise NumericError(f"CertifiedZero: the sign near {float(m):.12g} is not certain")
            lo, hi = (m, hi) if s == s_lo else (lo, m)
        with flint.ctx.workprec(prec + 64):  # the ends converted exactly enough
            ball = flint.arb(flint.fmpq(int(lo.p), int(lo.q))).union(flint.arb(flint.fmpq(int(hi.p), int(hi.q))))
        _CACHE[key] = (prec, ball, lo, hi)
        return ball

    def _eval_is_positive(self):
        return True  # its bracket is positive

    def _eval_is_negative(self):
        return False

    def _eval_is_zero(self):
        return False

    def _sympystr(self, printer):
        lo, hi = self.bracket()
        return f"zero({printer.doprint(self.args[0])}, in [{float(lo):.8g}, {float(hi):.8g}])"
