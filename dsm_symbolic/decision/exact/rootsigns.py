"""The positive roots of a polynomial with parameters, counted and found exactly.

A frequency equation with parameters has closed-form roots whose signs SymPy's assumptions often
cannot settle (``sqrt(-3a/2 - sqrt(9a^2 - 14a + 9)/2 + 3/2)`` is not real for any ``a > 0``, but
SymPy does not know it).  Keeping such a root as "positive" miscounts the HB frequencies; here
the count comes first, and only exact arguments are used:

* an even polynomial ``f(w) = g(w^2)`` has the positive roots ``sqrt(W)``, ``W`` the positive
  roots of ``g``;
* Descartes' rule of signs with the coefficients' signs (SymPy's assumptions, else the prover,
  under the symbols' declarations; a coefficient of unknown sign takes every sign): when every
  choice gives 0 sign changes there is no positive root, when every choice gives exactly 1 there
  is exactly one;
* one positive root of ``A x + C``: ``-C/A``; of ``A x^2 + B x + C`` (``A``, ``C`` of opposite
  signs, so the roots are real with product ``C/A < 0``): ``(-B + sign(A) sqrt(B^2 - 4AC))/(2A)``;
  of a higher degree: the one closed-form root left when SymPy's assumptions exclude all others;
* otherwise each closed-form root is decided by the prover: its radicands ``>= 0`` (real) or one
  ``< 0`` everywhere (not real), then ``r > 0`` or ``r <= 0``.

What none of these settles is a ValueError naming the factor or the root: the caller's claim is
UNDECIDED, never decided on a guessed count.
"""

from __future__ import annotations

import itertools

import sympy as sp

_MAX_UNKNOWN = 8  # coefficients of unknown sign tried in every combination


def positive_roots_of(fac, w, assumptions=()):
    """The positive roots of the polynomial ``fac`` in ``w`` (module docstring), in closed form,
    each once; ValueError when the declarations and ``assumptions`` (relations of the
    parameters) do not settle them."""
    P = sp.Poly(fac, w)
    coeffs = P.all_coeffs()[::-1]  # coeffs[k] multiplies w^k
    if P.degree() >= 2 and all(c == 0 for c in coeffs[1::2]):
        W = sp.Dummy("W", positive=True)
        g = sum(c * W ** (k // 2) for k, c in enumerate(coeffs) if k % 2 == 0)
        return [sp.sqrt(r) for r in positive_roots_of(g, W, assumptions)]
    signs = [_sign(c, assumptions) for c in reversed(coeffs)]  # highest degree first
    low, high = _descartes(signs)
    if high == 0:
        return []
    if low == high == 1:
        one = _the_positive_root(P, signs)
        if one is not None:
            return [one]
    return _each_root(P, w, assumptions)


def count_positive_roots(num, w, assumptions=()):
    """The number of distinct positive roots of the polynomial ``num`` in ``w`` for every value
    of the parameters (declarations and ``assumptions``): per irreducible factor, Descartes'
    count when it is 0 or 1 whatever the unknown signs, else the closed-form roots of
    :func:`positive_roots_of`; ValueError when the count is not settled."""
    _, factors = sp.factor_list(sp.expand(num), w)
    total = 0
    for fac, _mult in factors:
        if not fac.has(w) or fac == w:
            continue
        P = sp.Poly(fac, w)
        low, high = _descartes([_sign(c, assumptions) for c in P.all_coeffs()])
        total += high if low == high and high <= 1 else len(positive_roots_of(fac, w, assumptions))
    return total


def _sign(c, assumptions):
    """``1``, ``-1`` or ``0`` when the declarations (and assumptions) settle the sign of ``c``,
    else None."""
    from .decide import holds
    from ...errors import ProverError

    c = sp.expand(c)
    if c == 0:
        return 0
    if c.is_positive:
        return 1
    if c.is_negative:
        return -1
    seen = _signs_seen(c, assumptions)
    for st, sgn in ((c > 0, 1), (c < 0, -1)):
        if -sgn in seen or 0 in seen:  # a point of the domain where the sign is not sgn
            continue
        try:
            if holds(st, assumptions).verdict.name == "VERIFIED":
                return sgn
        except ProverError:
            return None
    return None


#: the magnitudes of the points :func:`_signs_seen` tries: small and large, below and above 1
_MAGNITUDES = tuple(sp.Rational(n, d) for n, d in ((1, 10), (1, 3), (1, 2), (2, 3), (1, 1), (3, 2),
                                                   (2, 1), (3, 1), (7, 2), (10, 1), (40, 1), (100, 1)))


def _signs_seen(c, assumptions, tries=64):
    """The signs (``1``, ``-1``, ``0``) that ``c`` takes, exactly, at a few rational points of its
    domain (each value of its symbol's declared sign, every assumption holding there): a sign
    seen at such a point shows that the opposite strict sign does not hold everywhere, so the
    prover need not be asked it.  The points are a fixed pseudo-random sequence (runs repeat)."""
    from .points import certified_in_domain, rational_points

    parts = [p for a in assumptions for p in (a.args if isinstance(a, sp.And) else (a,))]
    syms = sorted(c.free_symbols.union(*(p.free_symbols for p in parts)), key=sp.default_sort_key)
    seen = set()
    for point in rational_points(syms, tries, seed=20261225, magnitudes=_MAGNITUDES):
        if not certified_in_domain(point, parts):
            continue
        v = c.xreplace(point)
        if v.is_Rational:
            seen.add(1 if v > 0 else -1 if v < 0 else 0)
        if {1, -1} <= seen:
            break
    return seen


def _descartes(signs):
    """``(fewest, most)`` sign changes of the coefficient signs (highest degree first) over every
    sign (``1``, ``-1``, ``0``) of the unknown ones (None); ``(0, degree)`` with too many
    unknowns."""
    unknown = [k for k, x in enumerate(signs) if x is None]
    if len(unknown) > _MAX_UNKNOWN:
        return 0, len(signs) - 1
    counts = set()
    for choice in itertools.product((1, -1, 0), repeat=len(unknown)):
        seq = list(signs)
        for k, x in zip(unknown, choice):
            seq[k] = x
        nz = [x for x in seq if x != 0]
        counts.add(sum(1 for a, b in zip(nz, nz[1:]) if a != b))
    return min(counts), max(counts)


def _the_positive_root(P, signs):
    """The one positive root of ``P`` (exactly one, by Descartes), or None if not found."""
    c = P.all_coeffs()
    if P.degree() == 1 and signs[0] in (1, -1):
        return sp.cancel(-c[1] / c[0])
    if P.degree() == 2 and signs[0] in (1, -1) and signs[2] == -signs[0]:
        A, B, C = c
        return (-B + signs[0] * sp.sqrt(sp.expand(B**2 - 4 * A * C))) / (2 * A)
    found = sp.roots(P)
    if sum(found.values()) != P.degree():
        return None
    left = [r for r in found if not _not_positive(r)]
    return left[0] if len(left) == 1 else None


def _not_positive(r):
    """SymPy's assumptions show ``r`` not a positive real number."""
    return r.is_positive is False or r.is_real is False or bool((-r).is_nonnegative)


def _each_root(P, w, assumptions):
    found = sp.roots(P)
    if sum(found.values()) != P.degree():
        raise ValueError(f"cannot solve {polynomial_text(P, w)} = 0 for {w.name} in closed form")
    return [r for r in sorted(found, key=sp.default_sort_key)
            if not _not_positive(r) and (r.is_positive or _positive(r, assumptions))]


def polynomial_text(P, w, limit=100):
    """``P`` (a polynomial in ``w``) for a message: whole when short, else its leading terms, whole,
    then ``...``, the degree and the count of terms (``h*w**5 + ... (degree 5 in w, 6 terms)``);
    never a term cut in the middle.  The variable prints as its name (``w``, not the dummy's ``_w``)."""
    P = sp.Poly(P, w)
    x = sp.Symbol(w.name)
    terms = [sp.sstr(c * x**k[0]) for k, c in P.terms()]
    whole = " + ".join(terms).replace("+ -", "- ")
    if len(whole) <= limit:
        return whole
    shown = []
    for t in terms:
        if shown and len(" + ".join(shown + [t])) > limit:
            break
        shown.append(t)
    head = " + ".join(shown).replace("+ -", "- ")
    return f"{head} + ... (degree {P.degree()} in {x}, {len(terms)} terms)"


def _positive(r, assumptions):
    """Is the closed-form root ``r`` real and positive for every value of its parameters allowed
    by their declarations and the assumptions (the prover)?  ValueError when that depends on the parameters or the
    prover cannot tell."""
    from .decide import holds
    from ...errors import ProverError

    what = f"the sign of the root {sp.sstr(r)[:80]}"
    if r.has(sp.I):
        raise ValueError(f"{what}: not shown real (a complex closed form)")

    def proved(st):
        try:
            return holds(st, assumptions).verdict.name == "VERIFIED"
        except ProverError:
            return False

    rads = sorted({p.base for p in r.atoms(sp.Pow) if p.exp.is_Rational and p.exp.q % 2 == 0},
                  key=sp.count_ops)  # innermost first: a radicand holds the radicals inside it
    for rad in rads:
        if rad.is_nonnegative or proved(rad >= 0):
            continue
        if proved(rad < 0):
            return False  # an even root of a negative number: not real, so not a real root
        raise ValueError(f"{what}: the radicand {sp.sstr(rad)[:60]} is not shown of one sign under "
                         f"the declarations{_ASK}")
    if proved(r > 0):
        return True
    if proved(r <= 0):
        return False
    raise ValueError(f"{what}: the declarations of its symbols (and the claim's assumptions) do not "
                     f"settle it{_ASK}")


#: what settles the sign of a root: the condition under which the loop has that solution
_ASK = (" (state the condition under which the HB solution exists, assume = ['...'] on the claim "
        "or in [paper] assume)")
