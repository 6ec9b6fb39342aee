"""Rational functions in the sparse field Q(x1, ..., xn): a fast, exact ``cancel``.

``sympy.cancel`` first runs ``factor_terms``/``together`` on the expression tree, which costs
most of its time on the transfer functions of this project.  An expression built from symbols
and rational numbers with ``+``, ``*`` and integer powers is a rational function; here it is
rebuilt directly in SymPy's sparse rational-function field over ``QQ`` (generators: its
symbols), whose elements are kept as coprime numerator/denominator pairs.  That is a canonical
form, so ``is_zero`` decides ``expr == 0`` identically (as rational functions), exactly as
``cancel(expr) == 0`` does.

Anything else (a radical, ``I``, ``sign``, ``Abs``, a float, a function) is not a rational
function of its symbols in this sense; then these functions fall back to ``sympy.cancel`` (and
:func:`is_zero` answers ``None`` for "not a rational function"), so the result is never
weaker than SymPy's own.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.polys.fields import field as _field


class _NotRational(Exception):
    pass


def _symbols(expr):
    """The symbols of ``expr`` if it is a rational function of them over Q, else raise.

    ``pi`` counts as one more indeterminate (as in ``sympy.cancel``): it is transcendental over
    Q(symbols), so a rational function of it and the symbols vanishes at ``pi`` exactly when it
    vanishes identically, and canonical forms in Q(symbols, pi) decide identities soundly."""
    out = set()
    stack = [expr]
    while stack:
        e = stack.pop()
        if e.is_Symbol or e is sp.pi:
            out.add(e)
        elif e.is_Rational:
            continue
        elif e.is_Add or e.is_Mul:
            stack.extend(e.args)
        elif e.is_Pow and e.exp.is_Integer:
            stack.append(e.base)
        else:
            raise _NotRational(e)
    return tuple(sorted(out, key=sp.default_sort_key))


@lru_cache(maxsize=64)
def _field_of(gens):
    K, *_ = _field(gens, sp.QQ)
    return K


def _rebuild(expr, K, mapping):
    """``expr`` as a pair (numerator, denominator) of polynomials of ``K.ring``, not yet coprime.

    Sums and products are formed without a gcd at each step (equal denominators are added
    directly); the single gcd is taken by the caller.  Raises ZeroDivisionError for a
    division by the zero polynomial.
    """
    R = K.ring
    one = R.one

    def rec(e):
        g = mapping.get(e)
        if g is not None:
            return g, one
        if e.is_Rational:
            return R(K.domain.convert(e)), one
        if e.is_Add:
            num, den = R.zero, one
            for a in e.args:
                n, d = rec(a)
                if d == den:
                    num += n
                elif den == one:
                    num, den = num * d + n, d
                elif d == one:
                    num += n * den
                else:
                    num, den = num * d + n * den, den * d
            return num, den
        if e.is_Mul:
            num, den = one, one
            for a in e.args:
                n, d = rec(a)
                num *= n
                if d != one:
                    den *= d
            return num, den
        if e.is_Pow and e.exp.is_Integer:
            n, d = rec(e.base)
            k = int(e.exp)
            if k < 0:
                if not n:
                    raise ZeroDivisionError(e)
                n, d, k = d, n, -k
            return n**k, d**k
        raise _NotRational(e)  # pragma: no cover - _symbols has screened the expression

    return rec(expr)


def fraction_field_element(expr):
    """``expr`` as an element of Q(symbols), or None if it is not a rational function of its
    symbols or has none (a number)."""
    expr = sp.sympify(expr, strict=True)
    try:
        gens = _symbols(expr)
    except _NotRational:
        return None
    if not gens:
        return None  # a number: SymPy's own arithmetic has it in lowest terms already
    K = _field_of(gens)
    mapping = dict(zip(gens, K.ring.gens))
    try:
        num, den = _rebuild(expr, K, mapping)
        if not den:
            raise ZeroDivisionError(expr)
    except ZeroDivisionError:
        raise ZeroDivisionError(f"division by an expression that is identically 0 in {expr}") from None
    return K.new(num, den)


def cancel(expr):
    """Numerator over denominator, coprime, expanded (like ``sympy.cancel(together(expr))``)."""
    expr = sp.sympify(expr, strict=True)
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(cancel)
    el = fraction_field_element(expr)
    return sp.cancel(sp.together(expr)) if el is None else to_expr(el)


def diff(expr, x):
    """``d expr/dx``, exact: a rational function ``n/d`` of its symbols is differentiated in the
    field, ``(n' d - n d')/d^2`` on its polynomials, in lowest terms (``sympy.diff`` of a
    quotient builds the product-rule sum and spends most of its time in assumption queries on
    it); anything else, or ``x`` not among its symbols, by ``sympy.diff``."""
    expr = sp.sympify(expr, strict=True)
    el = fraction_field_element(expr)
    if el is None or x not in _symbols(expr):
        return sp.diff(expr, x)
    K = el.field
    g = K.ring.gens[_symbols(expr).index(x)]
    n, d = el.numer, el.denom
    return to_expr(K.new(n.diff(g) * d - n * d.diff(g), d * d))


def imaginary_axis_parts(expr, s, w):
    """``expr`` at ``s = i w`` for a rational function with real parameters: ``(Nr, Ni, Dr, Di,
    K)`` with ``expr(i w) = (Nr + i Ni)/(Dr + i Di)``, polynomials of the field ``K`` of ``w`` and
    the other symbols (ordered as :func:`cancel` orders them, so quotients formed in ``K`` print
    as ``cancel`` would print them); None if ``expr`` is not such a function, has no ``s`` or
    already holds ``w``.

    ``(i w)^k`` is ``w^k`` times ``1, i, -1, -i`` for ``k = 0, 1, 2, 3 (mod 4)``: each term of
    the numerator and denominator goes, with its sign, to the real or the imaginary part."""
    expr = sp.sympify(expr, strict=True)
    el = fraction_field_element(expr)
    if el is None:
        return None
    gens = _symbols(expr)
    if s not in gens or w in gens:
        return None
    j = gens.index(s)
    new_gens = tuple(sorted((set(gens) - {s}) | {w}, key=sp.default_sort_key))
    K = _field_of(new_gens)
    R = K.ring
    where = [new_gens.index(w if g == s else g) for g in gens]
    dom = R.domain

    def parts(p):
        re, im = {}, {}
        for monom, c in p.terms():
            k = monom[j]
            m = [0] * len(new_gens)
            for e, t in zip(monom, where):
                m[t] = e
            c = dom.convert_from(c, p.ring.domain)
            target, sign = ((re, 1), (im, 1), (re, -1), (im, -1))[k % 4]
            target[tuple(m)] = c if sign > 0 else -c
        return R.from_dict(re) if re else R.zero, R.from_dict(im) if im else R.zero

    Nr, Ni = parts(el.numer)
    Dr, Di = parts(el.denom)
    return Nr, Ni, Dr, Di, K


def numer_denom(expr):
    """``(numerator, denominator)`` of the cancelled form, both expanded polynomials."""
    el = fraction_field_element(expr)
    if el is None:
        return sp.fraction(sp.cancel(sp.together(expr)))
    return el.numer.as_expr(), el.denom.as_expr()


def is_zero(expr):
    """Is ``expr`` identically 0 as a rational function?  None if it is not a rational function
    of its symbols over Q (radicals, ``I``, functions, floats)."""
    expr = sp.sympify(expr, strict=True)
    if expr.is_Rational:
        return expr == 0
    el = fraction_field_element(expr)
    return None if el is None else not el


def to_expr(el):
    """A field element back as a SymPy expression ``numerator/denominator``."""
    num, den = el.numer.as_expr(), el.denom.as_expr()
    return num if den == 1 else num / den


def _entry_pairs(mats):
    """``(K, pairs)``: the field Q(symbols of all entries) and, per matrix, its rows of
    ``(numerator, denominator)`` polynomials of ``K.ring`` (not yet coprime); None if some entry
    is not a rational function of its symbols, or no entry has a symbol."""
    gens = set()
    try:
        for M in mats:
            for e in M:
                gens.update(_symbols(sp.sympify(e, strict=True)))
    except _NotRational:
        return None
    gens = tuple(sorted(gens, key=sp.default_sort_key))
    if not gens:
        return None
    K = _field_of(gens)
    mapping = dict(zip(gens, K.ring.gens))
    pairs = []
    for M in mats:
        rows = []
        for i in range(M.rows):
            row = []
            for j in range(M.cols):
                num, den = _rebuild(M[i, j], K, mapping)
                if not den:
                    raise ZeroDivisionError(f"division by an expression that is identically 0 in {M[i, j]}")
                row.append((num, den))
            rows.append(row)
        pairs.append(rows)
    return K, pairs


def matrices_in_field(mats):
    """SymPy matrices as DomainMatrices over one field Q(symbols of all entries), or None if
    some entry is not a rational function of its symbols (or no entry has a symbol)."""
    from sympy.polys.matrices import DomainMatrix

    got = _entry_pairs(mats)
    if got is None:
        return None
    K, pairs = got
    dom = K.to_domain()
    return [DomainMatrix([[K.new(n, d) for n, d in row] for row in rows], M.shape, dom)
            for M, rows in zip(mats, pairs)]


def _cleared(R, pairs):
    """``(scale, numerators)``: a row of ``(numerator, denominator)`` pairs times the product of
    its distinct denominators, every entry then a polynomial of ``R``."""
    scale = R.one
    for d in {d for _, d in pairs if d != R.one}:
        scale *= d
    return scale, [num * scale.exquo(den) for num, den in pairs]


def det(M):
    """``det M`` in lowest terms, or None if an entry is not a rational function of its symbols
    (or none has a symbol).  Each row is cleared of its denominators (the determinant scales by
    their product) and the polynomial matrix's determinant is taken fraction free (Bareiss, exact
    divisions), one gcd at the end."""
    from sympy.polys.matrices import DomainMatrix

    got = _entry_pairs([M])
    if got is None:
        return None
    K, (rows,) = got
    R = K.ring
    scale, cleared = R.one, []
    for row in rows:
        sc, polys = _cleared(R, row)
        scale *= sc
        cleared.append(polys)
    return to_expr(K.new(DomainMatrix(cleared, M.shape, R.to_domain()).det(), scale))


def siso_resolvent(A, B, C, s):
    """``C (sI - A)^{-1} B`` in lowest terms, by the determinant lemma on polynomial matrices,
    or None if an entry is not a rational function of its symbols.

    ``C M^{-1} B = det(M + B C)/det(M) - 1`` for ``M = sI - A`` (a rank-one update).  Each row
    of ``[M | B]`` is multiplied by the product of its distinct denominators and ``C`` by that of
    its own (``c``), which leaves ``M^{-1} B`` unchanged and scales the result by ``c``: then
    every entry is a polynomial, both determinants are fraction free (Bareiss, exact
    divisions), and the one quotient ``(det(M' + B'C') - det(M'))/(c det(M'))`` is brought to
    lowest terms at the end, where LU in the field takes a gcd at every step."""
    from sympy.polys.matrices import DomainMatrix

    n = A.rows
    got = _entry_pairs([s * sp.eye(n) - A, B, C])
    if got is None:
        return None
    K, (M, Bp, Cp) = got
    R = K.ring
    rows_m, rows_b = [], []
    for i in range(n):
        _, row = _cleared(R, M[i] + Bp[i])
        rows_m.append(row[:n])
        rows_b.append([row[n]])
    c, row_c = _cleared(R, Cp[0])
    dom = R.to_domain()
    Mp = DomainMatrix(rows_m, (n, n), dom)
    d0 = Mp.det()
    d1 = (Mp + DomainMatrix(rows_b, (n, 1), dom) * DomainMatrix([row_c], (1, n), dom)).det()
    return to_expr(K.new(d1 - d0, d0 * c))


def _factored(p):
    """A polynomial of the field's ring as ``c * f1**k1 * ...`` (irreducible over Q)."""
    coeff, facs = p.factor_list()
    return sp.Mul(p.ring.domain.to_sympy(coeff), *[f.as_expr() ** k for f, k in facs])


def factor(expr):
    """Irreducible factorisation over Q of a rational function: numerator and denominator
    factored in the field's polynomial ring, which skips the expression-level preprocessing
    that makes ``sympy.factor`` slow on large polynomials.  A rational function of its symbols
    and the imaginary unit is given as ``re + I*im``, each part so factored (:func:`_parts`;
    ``sympy.factor`` over Q(i) takes seconds on a transfer function at ``i w``).  Anything else
    (or a plain number) goes to ``sympy.factor``."""
    if isinstance(expr, sp.Expr) and expr.has(sp.I):
        parts = _parts(expr)
        if parts is not None:
            re, im = parts
            return factor(re) + sp.I * factor(im)
    el = fraction_field_element(expr)
    if el is None:
        return sp.factor(expr)
    return _factored(el.numer) / _factored(el.denom)


def _parts(expr):
    """``(re, im)``, rational functions of the real symbols, with ``expr = re + I*im`` (every
    symbol of ``expr`` taken as real), or None where ``expr`` is no rational function of its
    symbols and ``I``: the unit is a fresh indeterminate ``j``, numerator and denominator are
    reduced modulo ``j**2 + 1`` to ``a + b j`` and ``c + d j``, and the quotient is multiplied
    out by the conjugate, exactly."""
    if any(not x.is_real for x in expr.free_symbols):
        return None
    j = sp.Dummy("j")
    el = fraction_field_element(expr.xreplace({sp.I: j}))
    if el is None:
        return None
    gj = el.field.ring(j)
    unit = gj**2 + 1

    def linear(p):
        e = sp.expand(p.rem(unit).as_expr())
        return e.coeff(j, 0), e.coeff(j, 1)

    a, b = linear(el.numer)
    c, d = linear(el.denom)
    den = c**2 + d**2
    return cancel((a * c + b * d) / den), cancel((b * c - a * d) / den)
