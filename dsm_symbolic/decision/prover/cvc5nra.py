"""cvc5 on the polynomial form: a second decision procedure for nonlinear real arithmetic.

cvc5 decides quantifier-free nonlinear real arithmetic by cylindrical algebraic coverings
(``nl-cov``, on by default for ``QF_NRA``), a complete procedure independent of Z3's nlsat: two
solvers from two code bases, both installed from PyPI (``cvc5``, BSD licence), so the rule that two
methods must agree holds on any machine without QEPCAD B.

The queries are those of :mod:`.nra`, asked of a :class:`Cvc5Session`.  Every term is built from
exact rationals (``mkReal("p/q")``); models are read exactly: a rational value as it is, a real
algebraic number by a rational inside its isolating interval, narrowed by exact bisection on its
defining polynomial to width ``2^-100`` (the caller re-checks any model in the original
statement, so the rational chosen can never make a false counterexample).
"""

from __future__ import annotations

from fractions import Fraction

from ...errors import ProverError
from . import nra

INSTALL = "pip install 'cvc5>=1.2'"


def load_cvc5():
    """The ``cvc5`` module, or a one-line :class:`ProverError` saying how to install it."""
    try:
        import cvc5
    except ImportError:
        raise ProverError(f"the decision procedure cvc5 (nonlinear real arithmetic) needs the Python "
                          f"package cvc5; install it with {INSTALL}") from None
    return cvc5


def _poly_coefficients(term, var, kinds) -> dict:
    """``{degree: Fraction}`` of a univariate polynomial term in ``var`` (sums, products and
    rational constants, as cvc5 prints a defining polynomial)."""
    k = term.getKind()
    if k == kinds.CONST_RATIONAL:
        return {0: Fraction(term.getRealValue())}
    if k == kinds.VARIABLE:
        if term != var:
            raise ProverError(f"internal: cvc5 defining polynomial in {term}, not {var}")
        return {1: Fraction(1)}
    parts = [_poly_coefficients(c, var, kinds) for c in term]
    if k == kinds.ADD:
        out: dict = {}
        for p in parts:
            for d, c in p.items():
                out[d] = out.get(d, 0) + c
        return out
    if k == kinds.MULT:
        out = {0: Fraction(1)}
        for p in parts:
            nxt: dict = {}
            for d1, c1 in out.items():
                for d2, c2 in p.items():
                    nxt[d1 + d2] = nxt.get(d1 + d2, 0) + c1 * c2
            out = nxt
        return out
    if k == kinds.NEG:
        return {d: -c for d, c in parts[0].items()}
    if k == kinds.SUB:
        out = dict(parts[0])
        for d, c in parts[1].items():
            out[d] = out.get(d, 0) - c
        return out
    raise ProverError(f"internal: cvc5 defining polynomial has a {k} term")


def _sign_at(coeffs: dict, x: Fraction) -> int:
    v = sum(c * x ** d for d, c in coeffs.items())
    return (v > 0) - (v < 0)


#: width of the interval an algebraic model value is narrowed to (bits)
BISECTION_BITS = 100


def _narrowed(lo: Fraction, hi: Fraction, coeffs: dict) -> Fraction:
    """A rational near the root of ``coeffs`` isolated in ``[lo, hi]``: exact bisection while the
    polynomial changes sign across the interval (a simple root), else the midpoint."""
    slo, shi = _sign_at(coeffs, lo), _sign_at(coeffs, hi)
    if slo == 0:
        return lo
    if shi == 0:
        return hi
    if slo == shi:
        return (lo + hi) / 2
    eps = Fraction(1, 2 ** BISECTION_BITS)
    while hi - lo > eps:
        mid = (lo + hi) / 2
        s = _sign_at(coeffs, mid)
        if s == 0:
            return mid
        if s == slo:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


class Cvc5Session:
    """A :class:`~dsm_symbolic.decision.prover.nra.Session` on cvc5 (logic ``QF_NRA``, incremental, with
    models)."""

    def __init__(self, pf, formula, timeout):
        cvc5 = load_cvc5()
        self.kinds = cvc5.Kind
        self.pf = pf
        s = cvc5.Solver()
        s.setLogic("QF_NRA")
        s.setOption("produce-models", "true")
        s.setOption("incremental", "true")
        if timeout is not None:
            s.setOption("tlimit-per", str(max(1, int(1000 * timeout))))
        self.solver = s
        real = s.getRealSort()
        self.vars = [s.mkConst(real, n) for n in pf.names]
        self._polys: dict = {}
        self._result = None
        s.assertFormula(self.formula(formula))

    # -- terms ------------------------------------------------------------------------------
    def _rational(self, c) -> object:
        return self.solver.mkReal(f"{int(c.numerator)}/{int(c.denominator)}")

    def poly(self, i):
        got = self._polys.get(i)
        if got is None:
            s, K = self.solver, self.kinds
            terms = []
            for exps, c in self.pf.polys[i].to_dict().items():
                factors = [self._rational(Fraction(int(c.p), int(c.q)))]
                for j, k in enumerate(exps):
                    factors += [self.vars[j]] * int(k)
                terms.append(factors[0] if len(factors) == 1 else s.mkTerm(K.MULT, *factors))
            got = terms[0] if len(terms) == 1 else s.mkTerm(K.ADD, *terms)
            self._polys[i] = got
        return got

    def leaf(self, i):
        K = self.kinds
        p, zero = self.poly(i), self.solver.mkReal(0)
        op = self.pf.ops[i]
        if op == "!=":
            return self.solver.mkTerm(K.DISTINCT, p, zero)
        kind = {"<": K.LT, "<=": K.LEQ, ">": K.GT, ">=": K.GEQ, "==": K.EQUAL}[op]
        return self.solver.mkTerm(kind, p, zero)

    def formula(self, f):
        s, K = self.solver, self.kinds
        tag = f[0]
        if tag == "T":
            return s.mkTrue()
        if tag == "F":
            return s.mkFalse()
        if tag in ("and", "or"):
            parts = [self.formula(p) for p in f[1]]
            return parts[0] if len(parts) == 1 else s.mkTerm(K.AND if tag == "and" else K.OR, *parts)
        if tag == "not":
            return s.mkTerm(K.NOT, self.formula(f[1]))
        return self.leaf(f[1])

    # -- the session ------------------------------------------------------------------------
    @staticmethod
    def warm_up():
        """cvc5's start-up on a one-line query, in this process (as ``Z3Session.warm_up``)."""
        cvc5 = load_cvc5()
        s = cvc5.Solver()
        s.setLogic("QF_NRA")
        x = s.mkConst(s.getRealSort(), "dsm_warm_up")
        s.assertFormula(s.mkTerm(cvc5.Kind.GT, s.mkTerm(cvc5.Kind.MULT, x, x), s.mkReal(2)))
        s.checkSat()

    def check(self) -> str:
        r = self.solver.checkSat()
        self._result = r
        return "sat" if r.isSat() else "unsat" if r.isUnsat() else "unknown"

    def value(self, name):
        v = self.solver.getValue(self.vars[self.pf.names.index(name)])
        if v.isRealValue():
            return Fraction(v.getRealValue()), True
        if v.isRealAlgebraicNumber():
            lo = Fraction(v.getRealAlgebraicNumberLowerBound().getRealValue())
            hi = Fraction(v.getRealAlgebraicNumberUpperBound().getRealValue())
            x = self.solver.mkVar(self.solver.getRealSort(), "x")
            coeffs = _poly_coefficients(v.getRealAlgebraicNumberDefiningPolynomial(x), x, self.kinds)
            return _narrowed(lo, hi, coeffs), False
        raise ProverError(f"internal: cvc5 model value {v} is not a number")

    def push(self):
        self.solver.push()

    def pop(self):
        self.solver.pop()

    def fix(self, name, q: Fraction):
        s = self.solver
        s.assertFormula(s.mkTerm(self.kinds.EQUAL, self.vars[self.pf.names.index(name)], self._rational(q)))

    def reason_unknown(self) -> str:
        r = self._result
        return f"unknown ({r.getUnknownExplanation()})" if r is not None else "unknown"

    def model_text(self) -> str:
        return "; ".join(f"{n} = {self.solver.getValue(v)}" for n, v in zip(self.pf.names, self.vars))


def check(pf, formula, timeout=None, rational=False):
    """As :func:`~dsm_symbolic.decision.prover.nra.check`, on cvc5."""
    return nra.check(Cvc5Session, pf, formula, timeout, rational)


def decide(pf, timeout=None):
    """Decide the universal statement of ``pf`` on cvc5 (:func:`~dsm_symbolic.decision.prover.nra.decide`)."""
    return nra.decide(Cvc5Session, pf, timeout, solver="cvc5")
