"""Identities with square roots, proved by squaring both sides.

``field`` cannot prove ``b sqrt(x) = sqrt(b^2 x)`` or ``sqrt(1 - b^2/a^2)/a = sqrt(a^2 - b^2)/a^2``:
it treats each ``sqrt`` as an opaque atom.  When both sides are non-negative, ``L = R`` follows
from ``L^2 = R^2`` (``Rsqr_inj``), and the squares distribute over products and quotients
(``Rsqr_mult``, ``Rsqr_div'``) down to ``sqrt(r)^2 = r`` (``Rsqr_sqrt``, given ``0 <= r``) and
``|x|^2 = x^2`` (``Rsqr_abs``), after which ``field`` closes the goal.  :class:`CoqSquared` is such an identity (or a conjunction of
them, the real and imaginary parts of a complex one); each equation is tried by ``field`` first,
then by squaring.  Each radicand's sign is proved first (``dsm_nonneg`` on the radicand or on
its form as one fraction), so no hypothesis is added that the claim does not state.

Two more ways are tried after squaring: a radicand written two ways (``r (a + b)`` and
``a r + b r``) is made one by ``replace ... by ring``, so ``field`` meets one atom; and an
identity with a root inside a sum (``(a + sqrt(r))^2 = a^2 + 2 a sqrt(r) + r``) holds modulo
``sqrt(r)^2 = r``: its difference is ``N / D`` by ``field``, ``N`` a combination of
``sqrt(r_k)^2 - r_k`` by ``ring`` (``dsm_eq_by_num``).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .emit_common import AUDIT_NOTE, quantified
from .prelude import PRELUDE
from .printer import NotExportable, exportable, norm_rel


@dataclass(frozen=True)
class CoqSquared:
    """``lhs_k = rhs_k`` for every pair of ``equations`` under ``hypotheses`` (relations, no
    definitions)."""

    id: str
    equations: tuple
    hypotheses: tuple = ()
    note: str = ""

    @property
    def statement(self):
        eqs = [sp.Eq(a, b, evaluate=False) for a, b in self.equations]
        return eqs[0] if len(eqs) == 1 else sp.And(*eqs, evaluate=False)


def has_sqrt(e):
    return any(p.exp.is_Rational and p.exp.q == 2 for p in e.atoms(sp.Pow))


def squared_item(cid, statement, hypotheses, note=""):
    """A :class:`CoqSquared` for an equation or a conjunction of equations with square roots or
    absolute values (``|x|^2 = x^2``), or None (neither, a definition among the hypotheses, or
    another connective)."""
    eqs = sp.And.make_args(statement) if isinstance(statement, sp.And) else (statement,)
    if not all(isinstance(e, sp.Equality) for e in eqs):
        return None
    if not (has_sqrt(statement) or statement.has(sp.Abs)):
        return None
    if any(isinstance(h, sp.Equality) for h in hypotheses):
        return None
    return CoqSquared(cid, tuple((e.lhs, e.rhs) for e in eqs), tuple(hypotheses), note)


def _radicands(exprs):
    out = []
    for e in exprs:
        for p in sp.preorder_traversal(e):
            if isinstance(p, sp.Pow) and p.exp.is_Rational and p.exp.q == 2 and p.base not in out:
                out.append(p.base)
    return out


def _cancel_kept_roots(e):
    """``cancel(e)`` with every square root a placeholder, restored after (SymPy would take
    ``omega`` out of ``sqrt(omega^2 R)``, which ``field`` then cannot match)."""
    roots = {p: sp.Dummy() for p in sp.preorder_traversal(e)
             if isinstance(p, sp.Pow) and p.exp.is_Rational and p.exp.q == 2}
    back = {u: p for p, u in roots.items()}
    return sp.cancel(sp.together(e.xreplace(roots))).xreplace(back)


def _denominators_nonzero(exprs, P):
    """``D <> 0`` for each sum ``D`` in a denominator, through its factored form
    (``4 T k mu w^2 - 4 k`` as ``4 k (T mu w^2 - 1)``, whose factors ``dsm_nz`` finds among the
    hypotheses): the side conditions ``field`` states are such sums as written."""
    dens = []
    for e in exprs:
        for p in sp.preorder_traversal(e):
            if (isinstance(p, sp.Pow) and p.exp.is_negative and isinstance(p.base, sp.Add)
                    and p.base not in dens):
                dens.append(p.base)
    lines = []
    for d in dens:
        f = sp.factor(d)
        if f != d:
            lines.append(f"  try (assert ({P.expr(d)} <> 0) by (replace ({P.expr(d)}) with"
                         f" ({P.expr(f)}) by ring; dsm_nz)).")
    return lines


def _same_radicands(exprs, P):
    """``replace`` each radicand by the first one equal to it as a polynomial
    (``r2 (a + b)`` under one root, ``a r2 + b r2`` under the other), by ``ring``: ``field``
    sees one atom where the two sides wrote one root two ways."""
    firsts, lines = [], []
    for r in _radicands(exprs):
        same = next((f for f in firsts if sp.expand(f - r) == 0), None)
        if same is None:
            firsts.append(r)
        elif P.expr(same) != P.expr(r):
            lines.append(f"  try (replace ({P.expr(r)}) with ({P.expr(same)}) by ring).")
    return lines


#: the largest numerator (in terms) reduced modulo ``sqrt(r)^2 = r``: a bound on the division
MAX_MOD_TERMS = 400


def _modulo_roots(lhs, rhs, P):
    """A tactic for ``lhs = rhs`` where, each root ``sqrt(r)`` an atom ``u``, the numerator of
    ``lhs - rhs`` is ``sum_k Q_k (u_k^2 - r_k)`` (``(a + sqrt(r))^2 = a^2 + 2 a sqrt(r) + r``):
    ``dsm_eq_by_num`` with the difference by ``field``, that numerator written as the
    combination by ``ring`` and each ``sqrt(r)^2`` rewritten to ``r``; or None."""
    from . import algebra as A

    roots = square_roots([lhs, rhs])
    if not roots:
        return None
    us = {p: sp.Dummy(f"u{k}", real=True) for k, p in enumerate(roots)}
    diff = sp.cancel(sp.together((lhs - rhs).xreplace(us)))
    num, den = sp.fraction(diff)
    num = sp.expand(num)
    if num == 0 or len(sp.Add.make_args(num)) > MAX_MOD_TERMS:
        return None
    rels = [us[p] ** 2 - p.base for p in roots]
    Q, rem = A.reduce_mod(num, rels, list(us.values()))
    if Q is None or rem != 0:
        return None
    PA = P.with_atoms({u: p for p, u in us.items()})
    combo = " + ".join(f"({PA.expr(q)}) * ({PA.expr(us[p])} ^ 2 - {P.expr(p.base)})"
                       for q, p in zip(Q, roots) if q != 0)
    return (f"apply (dsm_eq_by_num _ _ ({PA.expr(num)}) ({PA.expr(den)}));"
            f" [dsm_nz | field; dsm_nz | replace ({PA.expr(num)}) with ({combo}) by ring;"
            " rewrite ?pow2_sqrt by (first [assumption | dsm_nonneg | timeout 10 nra]); ring]")


def square_roots(exprs):
    """The distinct ``sqrt(r)`` of ``exprs`` (the powers of exponent ``1/2``), in order."""
    out = []
    for e in exprs:
        for p in sp.preorder_traversal(e):
            if isinstance(p, sp.Pow) and p.exp == sp.S.Half and p not in out:
                out.append(p)
    return out


def _sides_by_hypothesis(exprs, hypotheses, P):
    """``0 <= S`` for a side ``S`` whose sign comes from a hypothesis ``0 < q`` with ``q`` a
    quotient (``4 k X / (pi D sqrt R)`` with ``0 < X / D``): ``S = (S / q) q``, by ``field``, and
    ``0 <= S / q`` by the sign tactic. Each a ``try``: a fact in the context for the
    ``dsm_nonneg`` of the squaring step, which ends in ``assumption``."""
    quots = []
    for h in hypotheses:
        if not isinstance(h, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)):
            continue
        a, op, q = norm_rel(h)
        if a == 0 and not sp.fraction(sp.together(q))[1].is_Number:
            quots.append((q, "apply Rlt_le; assumption" if op == "<" else "assumption"))
    lines = [] if not quots else _denominators_nonzero(list(exprs) + [q for q, _ in quots], P)
    for x in exprs:
        xn = sp.fraction(sp.together(x))[0]
        for q, use in quots:
            if sp.gcd(xn, sp.fraction(sp.together(q))[0]).free_symbols:
                r = _cancel_kept_roots(x / q)
                lines.append(f"  try (assert (0 <= {P.expr(x)}) by (replace ({P.expr(x)}) with"
                             f" (({P.expr(r)}) * ({P.expr(q)})) by (field; dsm_nz);"
                             f" apply Rmult_le_pos; [dsm_nonneg | {use}])).")
    return lines


def _sample(exprs, hypotheses):
    """A rational point of the hypotheses (:func:`.algebra.find_sample`), or None: it orients
    the factors of a positive form, nothing more (coqc checks what is built from it)."""
    from . import algebra as A

    rels = [h for h in hypotheses if isinstance(h, sp.core.relational.Relational)]
    syms = set().union(*(getattr(x, "free_symbols", set()) for x in exprs))
    try:
        return A.find_sample(sorted(syms, key=lambda s: s.name), rels)
    except (TypeError, ValueError, sp.PolynomialError):
        return None


def _positive_form(x, point):
    """``x`` (rational, no root or ``|.|``) as a product of factors positive at ``point``
    (:func:`.algebra.positive_form`: ``K tau (2 - f tau)`` for ``2 K tau - f K tau^2``), which
    ``dsm_nonneg`` follows factor by factor; or None."""
    from . import algebra as A

    if point is None or x.has(sp.Abs) or has_sqrt(x) or not x.free_symbols:
        return None
    try:
        form = A.positive_form(x, point)
    except (TypeError, ValueError, sp.PolynomialError):
        return None
    return None if form is None or form == x else form


def _sides_by_form(exprs, point, P):
    """``0 <= S`` for a side ``S`` through its positive form (:func:`_positive_form`), equal to
    it by ``field``.  Each a ``try``, a fact for the squaring step (which ends in
    ``assumption``)."""
    lines = []
    for x in exprs:
        form = _positive_form(x, point)
        if form is not None:
            lines.append(f"  try (assert (0 <= {P.expr(x)}) by (replace ({P.expr(x)}) with"
                         f" ({P.expr(form)}) by (field; dsm_nz); dsm_nonneg)).")
    return lines


SQUARE = ("apply Rsqr_inj; [dsm_nonneg | dsm_nonneg |];"
          " repeat first [rewrite Rsqr_div' | rewrite Rsqr_mult]; rewrite <- ?Rsqr_abs;"
          " rewrite ?Rsqr_sqrt by (first [assumption | dsm_nonneg | timeout 10 nra]);"
          " unfold Rsqr; field; dsm_nz")


def squared_text(item: CoqSquared, name: str):
    """``(text, main_lemma, lemmas)``; raises NotExportable."""
    ok, why = exportable(item.statement)
    if not ok:
        raise NotExportable(why)
    order, names, P, hyps, goal = quantified(item.statement, item.hypotheses)
    body = [f"  intros {' '.join(names[v] for v in order)} "
            + " ".join(f"H{k}" for k in range(len(hyps))) + "." if order or hyps else "  idtac.",
            "  pose proof PI_RGT_0 as Hpi."]
    exprs = [x for pair in item.equations for x in pair]
    point = _sample(exprs, item.hypotheses)
    for k, r in enumerate(_radicands(exprs)):
        n, d = sp.fraction(sp.together(r))
        rt, alt = P.expr(r), f"(({P.expr(n)}) / ({P.expr(d)}))"
        form = _positive_form(r, point)
        by_form = "" if form is None else f" | (replace ({rt}) with ({P.expr(form)}) by (field; dsm_nz); dsm_nonneg)"
        body.append(f"  try (assert (Hr{k} : 0 <= {rt}) by (first [dsm_nonneg | timeout 10 nra"
                    f" | (replace ({rt}) with {alt} by (field; dsm_nz); dsm_nonneg){by_form}])).")
    body += _same_radicands(exprs, P)
    body += _sides_by_hypothesis(exprs, item.hypotheses, P)
    body += _sides_by_form(exprs, point, P)
    if len(item.equations) > 1:
        body.append("  repeat split.")
    # ``ring`` with each quotient's inverse an atom: an identity whose difference has a zero
    # numerator holds even where its denominator vanishes (``0 / d = 0`` in Coq)
    mod = _modulo_roots(*item.equations[0], P) if len(item.equations) == 1 else None
    body.append(f"  all: first [ (field; dsm_nz) | (unfold Rdiv; ring) | ({SQUARE})"
                + (f" | ({mod})" if mod else "") + " ].")
    lines = [f"(* dsm-symbolic: Coq export of claim {item.id} (identity, squared) *)"]
    lines += [f"(* {ln} *)" for ln in item.note.replace("*)", "* )").splitlines()]
    lines += ["", PRELUDE, f"Lemma {name} : {goal}.", "Proof."] + body + ["Qed.", "", AUDIT_NOTE.rstrip()]
    return "\n".join(lines) + "\n", name, [name]
