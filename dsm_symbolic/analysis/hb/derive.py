"""Harmonic balance, derived: describing functions, frequency responses, HB frequency and amplitude.

Sign convention (made explicit, since papers differ): the loop is

    w' = A w + B n(sigma),    sigma = C w,    G(s) = C (sI - A)^{-1} B,

with the reaching-law gain ``-K`` *inside* ``B``.  With
``sigma = a sin(w t)`` the fundamental of ``n(sigma)`` is ``N(a) sigma``, and the linear part
returns ``sigma = G(i w) N(a) sigma``, so the HB equation of *this* loop is

    G(i w_p) = 1 / N(a)                         ("positive" convention)

while a paper may print ``-1/N(a) = G(i w_p)``, which is the HB equation of
a negative-feedback loop ``n(-sigma)`` ("negative" convention).  :func:`hb_amplitude` solves
either and says which gives a positive amplitude.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...loops import symbols as S
from ...decision.exact.ratfunc import cancel, imaginary_axis_parts, numer_denom, to_expr

CONVENTIONS = ("positive", "negative")


# ------------------------------------------------------------------ describing functions


def _fundamental(pieces, theta):
    """First Fourier coefficients ``(a1, b1)`` of a piecewise n(theta) on ``[0, 2 pi]``.

    ``a1 = (1/pi) int_0^{2 pi} n cos``, ``b1 = (1/pi) int_0^{2 pi} n sin``; ``pieces`` is a list
    of ``(lo, hi, value)`` covering ``[0, 2 pi]``, each integrated in closed form.
    """
    a1 = b1 = sp.Integer(0)
    for lo, hi, value in pieces:
        value = sp.sympify(value, strict=True)
        if value.has(theta):
            a1 += sp.integrate(value * sp.cos(theta), (theta, lo, hi))
            b1 += sp.integrate(value * sp.sin(theta), (theta, lo, hi))
        else:  # constant piece: antiderivatives c sin and -c cos (checked by differentiation)
            a1 += _definite(value * sp.cos(theta), value * sp.sin(theta), theta, lo, hi)
            b1 += _definite(value * sp.sin(theta), -value * sp.cos(theta), theta, lo, hi)
    return a1 / sp.pi, b1 / sp.pi


def _definite(integrand, antiderivative, theta, lo, hi):
    """``int_lo^hi integrand`` by the fundamental theorem of calculus; the antiderivative is
    checked (its derivative must equal the integrand identically) before it is used."""
    if sp.expand(sp.diff(antiderivative, theta) - integrand) != 0:
        raise ValueError(f"{antiderivative} is not an antiderivative of {integrand}")
    return antiderivative.subs(theta, hi) - antiderivative.subs(theta, lo)


def relay_describing_function(a=S.sigmahat, M=sp.Integer(1)):
    """Describing function of the ideal relay ``n(e) = M sign(e)``, from its Fourier integral.

    With ``e = a sin(theta)``, ``a > 0``: ``sign(e) = sign(sin theta)`` changes sign only at the
    zeros of ``sin`` in ``[0, 2 pi]`` (found by ``solveset``), and is constant between them
    (its value taken at the midpoint); ``N(a) = (b1 + i a1)/a``.  The result is ``4 M/(pi a)``;
    the integrals are taken once per process (:func:`_unit_relay_harmonic`).
    """
    a1, b1 = _unit_relay_harmonic()
    return cancel(M * (b1 + sp.I * a1) / a)


@lru_cache(maxsize=1)
def _unit_relay_harmonic():
    """``(a1, b1)`` of ``sign(sin theta)``: they do not depend on ``a``, and ``M`` scales them
    (the integrals are linear), so ``solveset`` and the integrals (a tenth of a second) run
    once per process, whichever amplitude symbol and gain a caller names."""
    theta = sp.Symbol("theta", real=True)
    zeros = sorted(sp.solveset(sp.sin(theta), theta, sp.Interval(0, 2 * sp.pi)), key=float)
    pieces = [(lo, hi, sp.sign(sp.sin((lo + hi) / 2))) for lo, hi in zip(zeros[:-1], zeros[1:])]
    return _fundamental(pieces, theta)


def hysteresis_relay_describing_function(a=S.sigmahat, M=sp.Integer(1), b=sp.Symbol("b", positive=True)):
    """Relay with hysteresis ``b`` (to +M when e rises through +b, to -M when it falls through
    -b), for ``a > b``.  With ``e = a sin(theta)`` the output is +M on ``(theta_0, pi + theta_0)``
    and -M elsewhere, ``theta_0 = asin(b/a)``.  Result: ``4M/(pi a) (sqrt(1 - b^2/a^2) - i b/a)``.

    The formula only (for ``a >= b``); below ``b`` the describing function is undefined, which
    :meth:`dsm_symbolic.analysis.describing.Nonlinearity.describing_function` says (a one-line error).
    """
    theta = sp.Symbol("theta", real=True)
    th0 = sp.asin(b / a)
    pieces = [(0, th0, -M), (th0, sp.pi + th0, M), (sp.pi + th0, 2 * sp.pi, -M)]
    a1, b1 = _fundamental(pieces, theta)
    return sp.expand(sp.simplify((b1 + sp.I * a1) / a))


def saturation_describing_function(a=S.sigmahat, k=sp.Integer(1), d=sp.Symbol("d", positive=True)):
    """Saturation ``n(e) = k e`` for ``|e| <= d``, ``k d sign(e)`` beyond, for ``a > d``.

    Odd and single valued, so ``a1 = 0`` and, by quarter-wave symmetry,
    ``b1 = (4/pi) int_0^{pi/2} n(a sin th) sin th``, split at ``theta_1 = asin(d/a)``.

    The formula only (for ``a > d``); for ``a <= d`` the describing function is the slope ``k``,
    which :meth:`dsm_symbolic.analysis.describing.Nonlinearity.describing_function` returns there.
    """
    theta = sp.Symbol("theta", real=True)
    th1 = sp.asin(d / a)
    b1 = (4 / sp.pi) * (sp.integrate(k * a * sp.sin(theta) ** 2, (theta, 0, th1))
                        + sp.integrate(k * d * sp.sin(theta), (theta, th1, sp.pi / 2)))
    return sp.simplify(b1 / a)


# ------------------------------------------------------------------ frequency response


def _split_iw(poly_expr, s, w):
    """Real and imaginary parts of ``p(i w)`` for a polynomial ``p`` with real coefficients.

    ``(i w)^k`` is ``w^k`` times ``1, i, -1, -i`` for ``k = 0, 1, 2, 3 (mod 4)``.
    """
    P = sp.Poly(poly_expr, s)
    re = im = sp.Integer(0)
    for (k,), c in P.terms():
        r = k % 4
        term = c * w**k
        if r == 0:
            re += term
        elif r == 1:
            im += term
        elif r == 2:
            re -= term
        else:
            im -= term
    return sp.expand(re), sp.expand(im)


def _delay_factor(G, s):
    """``(R, theta)`` with ``G = R e^{-theta s}`` (:func:`dsm_symbolic.decision.exact.exponentials.split_delay`),
    ``theta`` real; ``(G, 0)`` for a ``G`` without exponentials of ``s``."""
    if not isinstance(G, sp.Basic) or not G.has(sp.exp):
        return G, sp.Integer(0)
    from ...decision.exact.exponentials import split_delay

    R, theta = split_delay(G, s)
    if theta != 0 and theta.is_real is not True:
        raise ValueError(f"the delay {theta} of {G} is not real")
    return R, theta


def frequency_response(G, s=S.s, w=S.omega):
    """``(Re G(i w), Im G(i w))`` as rational functions of ``w`` (parameters real).

    With ``G = N/D``: ``G(i w) = N(i w) conj(D(i w)) / |D(i w)|^2``, formed on the polynomials
    of the field of ``w`` and the parameters when ``G`` is rational in its symbols
    (:func:`dsm_symbolic.decision.exact.ratfunc.imaginary_axis_parts`), else on SymPy expressions.
    """
    G, theta = _delay_factor(G, s)
    if theta != 0:  # G = R(s) e^{-theta s}: R(i w) turned by e^{-i w theta}
        from ...decision.exact.exponentials import delayed

        return delayed(*frequency_response(G, s, w), w * theta)
    parts = imaginary_axis_parts(G, s, w)
    if parts is not None:
        Nr, Ni, Dr, Di, K = parts
        mag2 = Dr**2 + Di**2
        return to_expr(K.new(Nr * Dr + Ni * Di, mag2)), to_expr(K.new(Ni * Dr - Nr * Di, mag2))
    num, den = sp.fraction(cancel(G))
    Nr, Ni = _split_iw(num, s, w)
    Dr, Di = _split_iw(den, s, w)
    mag2 = sp.expand(Dr**2 + Di**2)
    re = cancel((Nr * Dr + Ni * Di) / mag2)
    im = cancel((Ni * Dr - Nr * Di) / mag2)
    return re, im


def magnitude_squared(G, s=S.s, w=S.omega):
    """``|G(i w)|^2`` as a rational function of ``w`` (a delay ``e^{-theta s}`` has modulus 1)."""
    G, _ = _delay_factor(G, s)
    parts = imaginary_axis_parts(G, s, w)
    if parts is not None:
        Nr, Ni, Dr, Di, K = parts
        return to_expr(K.new(Nr**2 + Ni**2, Dr**2 + Di**2))
    num, den = sp.fraction(cancel(G))
    Nr, Ni = _split_iw(num, s, w)
    Dr, Di = _split_iw(den, s, w)
    return cancel((Nr**2 + Ni**2) / (Dr**2 + Di**2))


def solve_linear(expr, var):
    """The solution of ``expr = 0`` for ``var``, ``expr`` affine in ``var`` (no ``solve``)."""
    e = sp.expand(expr)
    a = sp.diff(e, var)
    if a.has(var) or a == 0:
        raise ValueError(f"{expr} is not affine in {var} with a nonzero slope")
    return cancel(-e.subs(var, 0) / a)


def positive_roots(expr, w=S.omega, *, exact=False, assumptions=(), numeric=False):
    """All positive solutions of ``expr(w) = 0`` for a rational function with parameters.

    The numerator is factored; factors that cannot vanish for ``w > 0`` under the symbols'
    assumptions (a positive constant, a power of ``w``, a sum of positive terms) are dropped,
    the rest solved in closed form.  A candidate root is dropped when SymPy's assumptions show
    it not positive.  With ``exact`` the positive roots of each factor are counted and found
    under the symbols' declarations (:func:`dsm_symbolic.decision.exact.rootsigns.positive_roots_of`: Descartes'
    rule with the coefficients' signs, the quadratic's positive root by its formula, else each
    root's sign by the prover), and a factor whose positive roots the declarations do not
    settle (with ``assumptions``, relations of the parameters) is a ValueError, never a guess.
    Without ``exact`` a root of unknown sign is kept:
    positive under assumptions the caller states.  A factor with constant coefficients and no
    solution in radicals gives its positive real roots as exact algebraic or certified numbers
    (:func:`_positive_numeric_roots`).
    With ``numeric`` (the loop at numbers), every factor with constant coefficients is solved
    so from the start, rather than in radicals whose signs SymPy decides by evaluating Cardano's
    and Ferrari's forms (seconds for a quartic).
    Returns ``(roots, dropped_factors)``.
    """
    fast = _positive_roots_rational(expr, w)
    if fast is not None:
        return fast
    num, _ = numer_denom(expr)  # in lowest terms: a factor shared with the denominator is no root
    c, factors = sp.factor_list(num, w)
    roots, dropped = [], []
    for fac, _mult in factors:
        if not fac.has(w):
            dropped.append(fac)
            continue
        if numeric and fac.free_symbols == {w} and fac != w:
            roots += _positive_numeric_roots(fac, w)
            continue
        if fac.is_positive or (-fac).is_positive or fac == w:
            dropped.append(fac)
            continue
        if exact:
            from ...decision.exact.rootsigns import positive_roots_of

            roots += positive_roots_of(fac, w, assumptions)
            continue
        found = sp.roots(sp.Poly(fac, w))
        if sum(found.values()) != sp.degree(fac, w):
            if fac.free_symbols == {w}:
                roots += _positive_numeric_roots(fac, w)
                continue
            raise ValueError(f"cannot solve {fac} = 0 for {w} in closed form")
        for r in sorted(found, key=sp.default_sort_key):
            if r.is_positive is False or (r.is_real is False):
                continue
            if (-r).is_positive:
                continue
            roots.append(r)
    return roots, dropped


def _positive_numeric_roots(fac, w):
    """The positive roots of a factor with constant coefficients and no roots in radicals (the
    loop at numbers): with rational coefficients exact algebraic numbers (``CRootOf``: an
    isolating interval refined exactly on demand), else certified numbers
    (:class:`.certroot.CertifiedRoot`: isolated and proved real in ball arithmetic, the
    coefficients ``pi``, ``Gamma`` values ... enclosed); each sign decided from its interval, a
    root whose sign stays open a ValueError."""
    P = sp.Poly(fac, w)
    if P.domain in (sp.ZZ, sp.QQ):
        found = P.real_roots()
    else:
        from ...decision.exact.certroot import real_roots
        from ...errors import NumericError

        try:
            found = real_roots(fac, w)
        except NumericError as exc:
            raise ValueError(f"cannot isolate the roots of {fac} = 0: {exc}") from None
    out = []
    for r in found:
        if r.is_positive is None:
            raise ValueError(f"cannot decide the sign of a root of {fac} = 0")
        if r.is_positive:
            out.append(r)
    return out


def _positive_roots_rational(expr, w):
    """:func:`positive_roots` of a rational function of ``w`` alone with rational coefficients
    (a loop at exact parameter values), decided exactly and without SymPy's assumptions: the
    numerator's irreducible factors over Q (the primitive integer factors ``sympy.factor_list``
    gives); a factor's number of positive roots counted by Sturm's theorem (an irreducible
    factor other than ``w`` has no root at 0 and only simple roots); a factor with none dropped;
    the closed-form roots of the others kept where an arb enclosure shows them real and
    positive (a real ball: every radicand enclosed as nonnegative).  The kept roots must be as
    many as the Sturm count, else None (and :func:`positive_roots` decides as for any
    expression).  Also None for anything but such a function."""
    from ...decision.exact.intervals import to_arb

    if expr.free_symbols != {w}:
        return None
    try:
        num, _ = numer_denom(expr)
        P = sp.Poly(num, w)
    except (sp.PolynomialError, ZeroDivisionError):
        return None
    if P.domain not in (sp.ZZ, sp.QQ):
        return None
    _, Z = P.clear_denoms()
    _, factors = Z.factor_list()
    roots, dropped = [], []
    for fac, _mult in factors:
        fe = fac.as_expr()
        if fac.degree() == 0 or fe == w:
            dropped.append(fe)
            continue
        count = fac.count_roots(0, None)
        if count == 0:
            dropped.append(fe)  # no positive real root (Sturm)
            continue
        found = _roots_of_even(fac, w) or sp.roots(fac)
        if sum(found.values()) != fac.degree():
            return None
        keep = []
        for r in sorted(found, key=sp.default_sort_key):
            try:
                b = to_arb(r)
            except (ValueError, TypeError):
                continue  # not a real radical expression (I, an unknown function): not kept
            if b.is_finite() and b > 0:
                keep.append(r)
        if len(keep) != count:
            return None
        roots += keep
    return roots, dropped


def _roots_of_even(fac, w):
    """The roots ``{r: multiplicity}`` of a polynomial in ``w^2`` alone (the frequency equation of
    a loop whose phase crossing is at ``Im G = 0`` often is), as the square roots ``+-sqrt(u)`` of
    the roots ``u`` of the polynomial in ``u = w^2`` (half the degree, so ``sympy.roots`` solves
    a quadratic instead of decomposing a quartic); None if it is not such a polynomial, or if
    the roots in ``u`` are not all found."""
    if fac.degree() < 4 or any(k % 2 for (k,) in fac.monoms()):
        return None
    u = sp.Dummy("u")
    g = sp.Poly.from_dict({(k // 2,): c for (k,), c in fac.terms()}, u, domain=fac.domain)
    found_u = sp.roots(g)
    if sum(found_u.values()) != g.degree():
        return None
    out = {}
    for r, m in found_u.items():
        if r == 0:
            return None  # w = 0 a double root: left to sympy.roots
        for x in (sp.sqrt(r), -sp.sqrt(r)):
            out[x] = out.get(x, 0) + m
    return out


# ------------------------------------------------------------------ scaling and limits


def scale(expr, tau=S.tau, params=None):
    """Substitute ``s = s~/tau``, ``w = w~/tau`` and ``p = p~/tau`` for each ``p -> p~`` of
    ``params`` (rates scaled by the time constant, as a paper defines them), then cancel."""
    sub = {S.s: S.stilde / tau, S.omega: S.omegatilde / tau}
    sub.update({p: q / tau for p, q in (params or {}).items()})
    return cancel(expr.xreplace(sub))  # symbols for expressions: one simultaneous replacement


def limit_rational(expr, var, target):
    """Limit of a rational function as ``var -> target``.

    If the cancelled denominator does not vanish identically at a finite ``target`` the function
    is continuous there and the limit is the value (method "continuity").  At ``+-oo`` the
    degrees in ``var`` decide: a numerator of lower degree gives 0, one of the same degree the
    quotient of the leading coefficients (method "leading terms"); a higher one, and a
    denominator that vanishes at a finite target, SymPy's ``limit``.  Returns
    ``(value, method)``.
    """
    e = cancel(expr)
    num, den = sp.fraction(e)
    if getattr(target, "is_infinite", False):
        P, Q = sp.Poly(num, var), sp.Poly(den, var)
        if P.degree() < Q.degree():
            return sp.Integer(0), "leading terms (the numerator of lower degree)"
        if P.degree() == Q.degree():
            return cancel(P.LC() / Q.LC()), "leading terms (numerator and denominator of one degree)"
        return sp.limit(e, var, target), "sympy.limit"
    d0 = sp.expand(den.subs(var, target))
    if d0 != 0:
        return cancel(num.subs(var, target) / d0), "continuity (denominator nonzero at the limit point)"
    return sp.limit(e, var, target), "sympy.limit"


# ------------------------------------------------------------------ the HB equation


def hb_amplitude(re_at_wp, convention="positive", N=None, a=S.sigmahat):
    """Solve the HB equation at ``w_p`` (where ``Im G = 0``) for the amplitude ``a``.

    positive:  ``G(i w_p) = 1/N(a)``   (loop ``w' = A w + B n(sigma)``)
    negative:  ``G(i w_p) = -1/N(a)``  (the negative-feedback form)

    ``N`` defaults to the relay's describing function derived from its Fourier integral.
    Returns the unique solution ``a`` of the (linear in 1/N) equation, which may be negative.
    """
    if convention not in CONVENTIONS:
        raise ValueError(f"convention={convention!r} must be one of {CONVENTIONS}")
    if N is None:
        N = relay_describing_function(a)
    a_free = sp.Symbol("a_free", real=True)
    sign = 1 if convention == "positive" else -1
    resid = cancel(re_at_wp - sign / N.subs(a, a_free))
    try:
        # for the relay 1/N(a) = pi a / 4 is affine in a: one solution
        return solve_linear(sp.fraction(sp.together(resid))[0], a_free)
    except ValueError:
        sol = sp.solve(resid, a_free)
    if len(sol) != 1:
        raise ValueError(f"HB equation has {len(sol)} solutions for the amplitude, expected 1")
    return cancel(sol[0])
