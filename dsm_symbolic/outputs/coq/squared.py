"""Identities with square roots, proved by squaring both sides.

``field`` cannot prove ``b sqrt(x) = sqrt(b^2 x)`` or ``sqrt(1 - b^2/a^2)/a = sqrt(a^2 - b^2)/a^2``:
it treats each ``sqrt`` as an opaque atom.  When both sides are non-negative, ``L = R`` follows
from ``L^2 = R^2`` (``Rsqr_inj``), and the squares distribute over products and quotients
(``Rsqr_mult``, ``Rsqr_div'``) down to ``sqrt(r)^2 = r`` (``Rsqr_sqrt``, given ``0 <= r``), after
which ``field`` closes the goal.  :class:`CoqSquared` is such an identity (or a conjunction of
them, the real and imaginary parts of a complex one); each equation is tried by ``field`` first,
then by squaring.  Each radicand's sign is proved first (``dsm_nonneg`` on the radicand or on
its form as one fraction), so no hypothesis is added that the claim does not state.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .emit_common import AUDIT_NOTE, quantified
from .prelude import PRELUDE
from .printer import NotExportable, exportable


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
    """A :class:`CoqSquared` for an equation or a conjunction of equations with square roots,
    or None (no root, a definition among the hypotheses, or another connective)."""
    eqs = sp.And.make_args(statement) if isinstance(statement, sp.And) else (statement,)
    if not all(isinstance(e, sp.Equality) for e in eqs) or not has_sqrt(statement):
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


SQUARE = ("apply Rsqr_inj; [dsm_nonneg | dsm_nonneg |];"
          " repeat first [rewrite Rsqr_div' | rewrite Rsqr_mult];"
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
    for k, r in enumerate(_radicands(exprs)):
        n, d = sp.fraction(sp.together(r))
        rt, alt = P.expr(r), f"(({P.expr(n)}) / ({P.expr(d)}))"
        body.append(f"  try (assert (Hr{k} : 0 <= {rt}) by (first [dsm_nonneg | timeout 10 nra"
                    f" | (replace ({rt}) with {alt} by (field; dsm_nz); dsm_nonneg)])).")
    if len(item.equations) > 1:
        body.append("  repeat split.")
    body.append(f"  all: first [ (field; dsm_nz) | ({SQUARE}) ].")
    lines = [f"(* dsm-symbolic: Coq export of claim {item.id} (identity, squared) *)"]
    lines += [f"(* {ln} *)" for ln in item.note.replace("*)", "* )").splitlines()]
    lines += ["", PRELUDE, f"Lemma {name} : {goal}.", "Proof."] + body + ["Qed.", "", AUDIT_NOTE.rstrip()]
    return "\n".join(lines) + "\n", name, [name]
