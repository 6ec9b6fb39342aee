"""Z3's nlsat on the polynomial form: a decision procedure for nonlinear real arithmetic.

The queries (:mod:`.nra`) are asked of a :class:`Z3Session`.  Every term is built
from exact rationals (``RealVal("p/q")``), never from floats; the solver is the ``qfnra-nlsat``
tactic (complete for quantifier-free nonlinear real arithmetic).  Models are read exactly:
rationals as they are, algebraic numbers by a rational in their isolating interval, which the
caller re-checks in the original statement.
"""

from __future__ import annotations

from fractions import Fraction

from ...errors import ProverError
from . import nra

INSTALL = "pip install 'z3-solver>=4.12'"


def load_z3():
    """The ``z3`` module, or a one-line :class:`ProverError` saying how to install it."""
    try:
        import z3
    except ImportError:
        raise ProverError(f"the decision procedure z3 (nlsat) needs the Python package z3-solver; "
                          f"install it with {INSTALL}") from None
    return z3


class Z3Encoder:
    """Exact Z3 terms for a :class:`~dsm_symbolic.decision.prover.polyform.PolyForm`."""

    def __init__(self, pf, z3):
        self.pf = pf
        self.z3 = z3
        self.vars = [z3.Real(n) for n in pf.names]
        self._polys: dict = {}

    def poly(self, i):
        got = self._polys.get(i)
        if got is None:
            z3 = self.z3
            terms = []
            for exps, c in self.pf.polys[i].to_dict().items():
                t = z3.RealVal(f"{int(c.p)}/{int(c.q)}")
                for j, k in enumerate(exps):
                    k = int(k)
                    if k:
                        t = t * (self.vars[j] ** k if k > 1 else self.vars[j])
                terms.append(t)
            got = z3.Sum(terms) if len(terms) > 1 else terms[0]
            self._polys[i] = got
        return got

    def leaf(self, i):
        p = self.poly(i)
        op = self.pf.ops[i]
        return {"<": p < 0, "<=": p <= 0, ">": p > 0, ">=": p >= 0, "==": p == 0, "!=": p != 0}[op]

    def formula(self, f):
        z3 = self.z3
        tag = f[0]
        if tag == "T":
            return z3.BoolVal(True)
        if tag == "F":
            return z3.BoolVal(False)
        if tag == "and":
            return z3.And(*[self.formula(p) for p in f[1]])
        if tag == "or":
            return z3.Or(*[self.formula(p) for p in f[1]])
        if tag == "not":
            return z3.Not(self.formula(f[1]))
        return self.leaf(f[1])


def _value(z3, v) -> Fraction:
    """A rational value of a model entry: exact for rationals, else a rational inside the
    isolating interval of the algebraic number (precision 30 decimals)."""
    if z3.is_rational_value(v):
        return Fraction(int(v.numerator_as_long()), int(v.denominator_as_long()))
    if z3.is_algebraic_value(v):
        a = v.approx(30)
        return Fraction(int(a.numerator_as_long()), int(a.denominator_as_long()))
    raise ProverError(f"internal: z3 model value {v} is not a number")


class Z3Session:
    """A :class:`~dsm_symbolic.decision.prover.nra.Session` on Z3: the ``qfnra-nlsat`` tactic after
    ``simplify``, one solver with the formula asserted."""

    def __init__(self, pf, formula, timeout):
        z3 = load_z3()
        self.z3, self.pf = z3, pf
        self.enc = Z3Encoder(pf, z3)
        self.solver = z3.Then("simplify", "qfnra-nlsat").solver()
        if timeout is not None:
            self.solver.set("timeout", max(1, int(1000 * timeout)))
        self.solver.add(self.enc.formula(formula))
        self._model = None

    @staticmethod
    def warm_up():
        """Z3's start-up (its main context, the tactics' tables) on a one-line query, in this
        process, so that the children of :func:`~dsm_symbolic.decision.prover.nra.check` inherit it
        instead of each paying it again (a third to a half of a small query's time)."""
        z3 = load_z3()
        x = z3.Real("dsm_warm_up")
        solver = z3.Then("simplify", "qfnra-nlsat").solver()
        solver.add(x * x > 2)
        solver.check()

    def check(self) -> str:
        r = self.solver.check()
        self._model = self.solver.model() if r == self.z3.sat else None
        return "sat" if r == self.z3.sat else "unsat" if r == self.z3.unsat else "unknown"

    def value(self, name):
        v = self._model.eval(self.enc.vars[self.pf.names.index(name)], model_completion=True)
        return _value(self.z3, v), bool(self.z3.is_rational_value(v))

    def push(self):
        self.solver.push()

    def pop(self):
        self.solver.pop()

    def fix(self, name, q: Fraction):
        self.solver.add(self.enc.vars[self.pf.names.index(name)] == self.z3.RealVal(f"{q.numerator}/{q.denominator}"))

    def reason_unknown(self) -> str:
        return self.solver.reason_unknown()

    def model_text(self) -> str:
        return str(self._model)


def check(pf, formula, timeout=None, rational=False):
    """``("sat", model)``, ``("unsat", None)`` or ``("unknown", reason)`` for ``formula`` (a
    polyform formula) together with the graphs and enclosures of ``pf``; with ``rational``, a
    model with irrational values of the variables is replaced by a rational one where a short
    search finds it (:func:`~dsm_symbolic.decision.prover.nra.check`)."""
    return nra.check(Z3Session, pf, formula, timeout, rational)


def decide(pf, timeout=None):
    """Decide the universal statement of ``pf`` (:func:`~dsm_symbolic.decision.prover.nra.decide`)."""
    return nra.decide(Z3Session, pf, timeout, solver="z3")


def witness(pf, formula, timeout=None):
    """A model of ``G /\\ formula`` (an existential witness), or None; ``("unknown", why)``."""
    return check(pf, formula, timeout)
