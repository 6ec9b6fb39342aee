r"""SymPy -> Coq (``Reals``) printer, and the test of what can be exported.

The printer covers exactly the fragment the exported claims live in:

* numbers: integers, rationals ``p/q`` printed ``(p/q)``; floats are refused (inexact);
* ``Add``, ``Mul``, ``Pow`` with integer exponent (``x ^ n``, ``n`` a ``nat`` literal; negative
  exponents become a division) or half-integer exponent (``sqrt x ^ k``);
* ``Abs`` -> ``Rabs``, ``sign`` -> ``dsm_sgn`` (defined in the prelude), ``pi`` -> ``PI``;
* relations ``< <= > >= = !=`` (``a > b`` is printed ``b < a`` so that every strict relation is
  ``Rlt``), and the connectives ``And`` ``/\``, ``Or`` ``\/``, ``Not`` ``~``, ``Implies`` ``->``,
  ``Equivalent`` ``<->``.

Everything else (``sin``, ``exp``, ``I``, ``re``, limits, symbolic exponents, ...) raises
:class:`NotExportable` with the reason; :func:`exportable` turns that into ``(False, reason)``.

Compound sub-terms are always parenthesised, so the printed text never depends on Coq's
precedence table.  Symbol names are mapped to Coq identifiers by :func:`coq_names`
(``qtilde -> qt``, keywords and library names get a trailing ``_``).
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.core.relational import Relational
from sympy.logic.boolalg import BooleanFalse, BooleanTrue

from ...errors import ProverError


class NotExportable(ProverError):
    """A statement is outside the fragment that is exported to Coq; the message says why."""


#: Coq keywords and the library names the generated files use; a symbol with one of these names
#: gets a trailing underscore.
RESERVED = frozenset(
    """as at cofix else end exists exists2 fix for forall fun if IF in let match mod Prop return
    Set then Type using where with Definition Lemma Theorem Proof Qed Admitted Axiom Parameter
    R PI sqrt Rabs Rlt Rle Rgt Rge Rdiv Rminus Rmult Rplus Ropp Rinv IZR INR pow nat Z True
    False not and or iff eq dsm_sgn lra nra ring field""".split()
)

_TRANSCENDENTAL = (
    sp.sin, sp.cos, sp.tan, sp.cot, sp.sec, sp.csc, sp.asin, sp.acos, sp.atan, sp.atan2,
    sp.acot, sp.sinh, sp.cosh, sp.tanh, sp.asinh, sp.acosh, sp.atanh, sp.exp, sp.log,
    sp.LambertW, sp.erf, sp.gamma,
)
_COMPLEX_PARTS = (sp.re, sp.im, sp.arg, sp.conjugate)


def _strip_suffix(name: str) -> str:
    for suffix, short in (("tilde", "t"), ("hat", "h"), ("bar", "b"), ("dot", "d")):
        if name.endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)] + short
    return name


def coq_ident(name: str) -> str:
    """A valid Coq identifier for a SymPy symbol name (``qtilde -> qt``, ``tau -> tau``)."""
    base = _strip_suffix(str(name))
    base = re.sub(r"[^A-Za-z0-9_']", "_", base)
    if not base or not (base[0].isalpha()):
        base = "v_" + base
    if base in RESERVED or base.startswith("H") and base[1:].isdigit():
        base += "_"
    return base


def coq_names(symbols) -> dict:
    """Map symbols to distinct Coq identifiers, deterministically (sorted by SymPy name)."""
    out, used = {}, set()
    for sym in sorted(symbols, key=lambda s: (s.name, str(s.assumptions0))):
        ident = coq_ident(sym.name)
        cand, k = ident, 2
        while cand in used:
            cand, k = f"{ident}_{k}", k + 1
        used.add(cand)
        out[sym] = cand
    return out


def lemma_ident(claim_id: str) -> str:
    """A Coq lemma (and file) name for a claim id: ``thm:inequality -> thm_inequality``."""
    base = re.sub(r"[^A-Za-z0-9_]+", "_", str(claim_id)).strip("_")
    if not base or not base[0].isalpha():
        base = "c_" + base
    if base in RESERVED:
        base += "_"
    return base


def norm_rel(rel):
    """``(a, op, b)`` with ``op`` in ``< <= = <>`` (``a > b`` becomes ``(b, '<', a)``)."""
    if isinstance(rel, sp.StrictLessThan):
        return rel.lhs, "<", rel.rhs
    if isinstance(rel, sp.LessThan):
        return rel.lhs, "<=", rel.rhs
    if isinstance(rel, sp.StrictGreaterThan):
        return rel.rhs, "<", rel.lhs
    if isinstance(rel, sp.GreaterThan):
        return rel.rhs, "<=", rel.lhs
    if isinstance(rel, sp.Equality):
        return rel.lhs, "=", rel.rhs
    if isinstance(rel, sp.Unequality):
        return rel.lhs, "<>", rel.rhs
    raise NotExportable(f"not a relation: {rel}")


class CoqPrinter:
    """Print SymPy expressions and statements as Coq terms over ``R``.

    Parameters
    ----------
    names : dict
        Symbol -> Coq identifier (see :func:`coq_names`).
    subs : dict, optional
        Symbol -> expression printed in its place (``(expr)``), without SymPy evaluating
        anything: used to print a goal after Coq's ``subst`` of a defining hypothesis, or a
        statement at the values of a counterexample.
    atoms : dict, optional
        Placeholder symbol -> the expression it stands for (``sqrt(1 - 2 ft)``, ``pi``); used to
        print expressions computed on an abstraction (see :mod:`dsm_symbolic.outputs.coq.algebra`).
    """

    def __init__(self, names, subs=None, atoms=None):
        self.names = dict(names)
        self.subs = dict(subs or {})
        self.atoms = dict(atoms or {})

    def with_subs(self, subs):
        return CoqPrinter(self.names, {**self.subs, **subs}, self.atoms)

    def with_atoms(self, atoms):
        return CoqPrinter(self.names, self.subs, {**self.atoms, **atoms})

    # -- expressions -------------------------------------------------------------------------
    def expr(self, e) -> str:
        e = sp.Integer(e) if isinstance(e, int) and not isinstance(e, bool) else e
        if isinstance(e, bool) or isinstance(e, (BooleanTrue, BooleanFalse)):
            raise NotExportable(f"boolean {e} where a real expression was expected")
        if isinstance(e, sp.Float):
            raise NotExportable(f"floating-point literal {e} (inexact; use a Rational)")
        if isinstance(e, sp.Integer):
            return str(e.p) if e.p >= 0 else f"({e.p})"
        if isinstance(e, sp.Rational):
            return f"({e.p}/{e.q})"
        if e is sp.pi:
            return "PI"
        if e is sp.E:
            raise NotExportable("transcendental content (E)")
        if e is sp.I:
            raise NotExportable("complex content (I)")
        if e.is_Number:  # oo, zoo, nan
            raise NotExportable(f"not a real number ({e})")
        if isinstance(e, sp.Symbol):
            if e in self.atoms:
                return self.expr(self.atoms[e])
            if e in self.subs:
                return "(" + self.expr(self.subs[e]) + ")"
            if e not in self.names:
                raise NotExportable(f"symbol {e} has no Coq name")
            return self.names[e]
        if isinstance(e, sp.Add):
            return self._add(e)
        if isinstance(e, sp.Mul):
            return self._mul(e)
        if isinstance(e, sp.Pow):
            return self._pow(e)
        if isinstance(e, sp.Abs):
            return f"(Rabs {self.expr(e.args[0])})"
        if isinstance(e, sp.sign):
            return f"(dsm_sgn {self.expr(e.args[0])})"
        if isinstance(e, _TRANSCENDENTAL):
            raise NotExportable(f"transcendental content ({type(e).__name__})")
        if isinstance(e, _COMPLEX_PARTS):
            raise NotExportable(f"complex part ({type(e).__name__})")
        if isinstance(e, (sp.Limit, sp.Integral, sp.Derivative, sp.Sum, sp.Product)):
            raise NotExportable(f"unevaluated {type(e).__name__.lower()}")
        if isinstance(e, sp.Piecewise):
            raise NotExportable("piecewise expression")
        if isinstance(e, (Relational, sp.logic.boolalg.Boolean)):
            raise NotExportable(f"statement {e} where a real expression was expected")
        name = type(e).__name__
        raise NotExportable(f"unsupported function ({name})")

    def _add(self, e):
        parts = []
        for i, t in enumerate(e.as_ordered_terms()):
            neg, body = _split_sign(t)
            if neg:
                parts.append(("- " if i == 0 else " - ") + self.expr(body))
            else:
                parts.append(("" if i == 0 else " + ") + self.expr(t))
        return "(" + "".join(parts) + ")"

    def _mul(self, e):
        args = list(e.args)
        coeff = sp.Integer(1)
        num, den = [], []
        for a in args:
            if a.is_Rational:
                coeff *= a
            elif isinstance(a, sp.Pow) and a.exp.is_Rational and a.exp.is_negative:
                den.append(self._pow_pos(a.base, -a.exp))
            else:
                num.append(self.expr(a))
        neg = coeff < 0
        coeff = abs(coeff)
        if coeff.p != 1:
            num.insert(0, str(coeff.p))
        if coeff.q != 1:
            den.insert(0, str(coeff.q))
        text = " * ".join(num) if num else "1"
        if den:
            text = f"{text} / " + (den[0] if len(den) == 1 else "(" + " * ".join(den) + ")")
        return "(" + ("- " if neg else "") + text + ")"

    def _pow(self, e):
        base, ex = e.base, e.exp
        if not ex.is_Rational:
            raise NotExportable(f"symbolic exponent ({ex})")
        if ex.is_negative:
            return "(1 / " + self._pow_pos(base, -ex) + ")"
        return self._pow_pos(base, ex)

    def _pow_pos(self, base, ex):
        if ex.is_Integer:
            if ex == 1:
                return self.expr(base)
            return f"({self.expr(base)} ^ {int(ex)})"
        if ex.q == 2:
            root = f"(sqrt {self.expr(base)})"
            return root if ex.p == 1 else f"({root} ^ {ex.p})"
        if positive_constant(base):
            return f"(Rpower {self.expr(base)} ({ex.p} / {ex.q}))"
        raise NotExportable(f"rational power {ex} of {base} (only integer and half-integer powers, "
                            "and other powers of a positive constant, are exported)")

    # -- statements --------------------------------------------------------------------------
    def rel(self, r) -> str:
        a, op, b = norm_rel(r)
        return f"{self.expr(a)} {op} {self.expr(b)}"

    def boolean(self, b) -> str:
        if isinstance(b, bool):
            return "True" if b else "False"
        if isinstance(b, BooleanTrue):
            return "True"
        if isinstance(b, BooleanFalse):
            return "False"
        if isinstance(b, Relational):
            return self.rel(b)
        if isinstance(b, sp.And):
            return " /\\ ".join(self._wrap(a) for a in b.args)
        if isinstance(b, sp.Or):
            return " \\/ ".join(self._wrap(a) for a in b.args)
        if isinstance(b, sp.Not):
            return "~ " + self._wrap(b.args[0])
        if isinstance(b, sp.Implies):
            return f"{self._wrap(b.args[0])} -> {self._wrap(b.args[1])}"
        if isinstance(b, sp.Equivalent):
            args = list(b.args)
            if len(args) != 2:
                return " /\\ ".join(f"({self._wrap(x)} <-> {self._wrap(y)})"
                                    for x, y in zip(args, args[1:]))
            return f"{self._wrap(args[0])} <-> {self._wrap(args[1])}"
        if isinstance(b, sp.logic.boolalg.Boolean):
            raise NotExportable(f"unsupported connective ({type(b).__name__})")
        raise NotExportable(f"not a statement ({type(b).__name__})")

    def _wrap(self, b):
        return "(" + self.boolean(b) + ")"


def _split_sign(t):
    """``(True, -t)`` when the term ``t`` carries an explicit negative number, else ``(False, t)``.

    The sign is taken off the numeric factor only, without re-evaluating the product: an
    unevaluated ``s * (-K/(s X))`` keeps its ``s`` (SymPy would cancel it when negating)."""
    if t.is_Number:
        return (True, -t) if t < 0 else (False, t)
    if isinstance(t, sp.Mul):
        args = list(t.args)
        for k, a in enumerate(args):
            if a.is_Rational and a < 0:
                c = -a
                rest = args[:k] + ([c] if c != 1 else []) + args[k + 1:]
                if not rest:
                    return True, c
                return True, (rest[0] if len(rest) == 1 else sp.Mul(*rest, evaluate=False))
    return False, t


def positive_constant(base) -> bool:
    """Is ``base`` a constant (no symbol) that SymPy knows to be positive?

    Only there is SymPy's principal root ``base**(p/q)`` the real number Coq's
    ``Rpower base (p/q) = exp (p/q * ln base)``; at a base that is zero, negative or of unknown
    sign the two differ (``Rpower 0 y = 1``), so such a power is not exported."""
    return not base.free_symbols and base.is_positive is True


def factored_mul(*factors):
    """A ``Mul`` kept as written (``evaluate=False``): printed factor by factor, in this order."""
    factors = [f for f in factors if f != 1]
    if not factors:
        return sp.Integer(1)
    if len(factors) == 1:
        return factors[0]
    return sp.Mul(*factors, evaluate=False)


def _walk_exportable(e):
    """Raise NotExportable for the first construct outside the exported fragment."""
    if isinstance(e, (bool, BooleanTrue, BooleanFalse)):
        return
    if isinstance(e, sp.Float):
        raise NotExportable(f"floating-point literal {e} (inexact; use a Rational)")
    if isinstance(e, _TRANSCENDENTAL):
        raise NotExportable(f"transcendental content ({type(e).__name__})")
    if isinstance(e, _COMPLEX_PARTS):
        raise NotExportable(f"complex part ({type(e).__name__})")
    if e is sp.I:
        raise NotExportable("complex content (I)")
    if e is sp.E:
        raise NotExportable("transcendental content (E)")
    if isinstance(e, sp.Pow) and not e.exp.is_Rational:
        raise NotExportable(f"symbolic exponent ({e.exp})")
    if (isinstance(e, sp.Pow) and e.exp.is_Rational and not e.exp.is_Integer and e.exp.q != 2
            and not positive_constant(e.base)):
        raise NotExportable(f"rational power {e.exp} of {e.base} (only integer and half-integer "
                            "powers, and other powers of a positive constant, are exported)")
    if isinstance(e, (sp.Limit, sp.Integral, sp.Derivative, sp.Sum, sp.Product)):
        raise NotExportable(f"unevaluated {type(e).__name__.lower()}")
    if isinstance(e, sp.Piecewise):
        raise NotExportable("piecewise expression")
    if isinstance(e, sp.Function) and not isinstance(e, (sp.Abs, sp.sign)):
        raise NotExportable(f"unsupported function ({type(e).__name__})")
    if e.is_Number and not e.is_Rational and e is not sp.pi:
        raise NotExportable(f"not a real number ({e})")
    for a in e.args:
        _walk_exportable(a)


def exportable(statement) -> tuple[bool, str]:
    """Can ``statement`` be exported to Coq?  ``(True, "")`` or ``(False, reason)``.

    Refused: non-statements (a bare expression), statements SymPy already evaluated to
    ``True``/``False``, floats (a numeric table cell: exact claims only), transcendental
    functions, complex parts, limits and integrals, powers other than integer and half-integer.
    """
    if isinstance(statement, bool) or isinstance(statement, (BooleanTrue, BooleanFalse)):
        return False, f"statement evaluated to {bool(statement)} by SymPy before export (nothing left to check)"
    if not isinstance(statement, sp.logic.boolalg.Boolean):
        return False, "not a statement (a bare expression)"
    if not statement.free_symbols and statement.atoms(sp.Float):
        flt = sorted(statement.atoms(sp.Float), key=str)[0]
        return False, f"numeric table cell (floating-point literal {flt})"
    try:
        _walk_exportable(statement)
    except NotExportable as exc:
        return False, str(exc)
    return True, ""
