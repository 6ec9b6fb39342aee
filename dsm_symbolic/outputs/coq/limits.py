"""Limits of rational functions as Coquelicot lemmas (``is_lim``), through continuity.

For a rational function ``F(x)`` (SymPy) whose denominators do not vanish at ``x = c``, the
lemma is

    forall params, hyps -> is_lim (fun x => F x) c v

with ``v`` the value SymPy computed (``F(c)`` cancelled).  The proof does not compute a limit:
``is_lim_continuity`` (Coquelicot) reduces it to ``continuity_pt F c``, which the standard
library's ``reg`` tactic proves for a rational expression given that its denominators are
non-zero at ``c``; ``F(c) = v`` is ``field``.  Each denominator factor ``q`` of ``F`` is shown
non-zero at ``c`` by rewriting ``q(c)`` (by ``ring``) into the factored form SymPy found and using
the hypotheses ``f <> 0`` for its factors (:func:`limit_hypotheses` gives them).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import sympy as sp

from .emit_common import AUDIT_NOTE, _assumption_hyps
from .prelude import PRELUDE
from .printer import CoqPrinter, NotExportable, coq_names, exportable, factored_mul

#: the line that loads Coquelicot (after the prelude's ``Require``)
COQUELICOT_REQUIRE = "From Coquelicot Require Import Coquelicot."


@dataclass(frozen=True)
class CoqLimit:
    """``lim_{var -> point} function = value`` for a rational ``function``.

    ``hypotheses`` must make the denominators non-zero at ``point``
    (:func:`limit_hypotheses` computes them)."""

    id: str
    function: Any
    var: Any
    point: Any
    value: Any
    hypotheses: Sequence = ()
    note: str = ""

    @property
    def statement(self):
        # what export() checks for exportability: the value identity at the point
        return sp.Eq(self.function.subs(self.var, self.point), self.value, evaluate=False)


def _den_factors(F, var):
    """The non-constant factors ``q`` (SymPy, as they stand in ``F``) of its denominators."""
    out = []
    for sub in sp.preorder_traversal(F):
        if isinstance(sub, sp.Pow) and sub.exp.is_negative:
            base = sub.base
            parts = base.args if isinstance(base, sp.Mul) else (base,)
            for q in parts:
                if q.free_symbols and q not in out and not q.is_Number:
                    out.append(q)
    return out


def limit_hypotheses(F, var, point):
    """``Ne(f, 0)`` for the factors ``f`` of every denominator factor of ``F`` at ``point``
    that are not positive by their symbols' assumptions."""
    out = []
    for q in _den_factors(F, var):
        qc = sp.factor(q.subs(var, point))
        if qc == 0:
            raise NotExportable(f"denominator factor {q} vanishes at {var} = {point}")
        _, fs = sp.factor_list(qc)
        for b, _k in fs:
            if b.free_symbols and not b.is_positive:
                h = sp.Ne(b, 0, evaluate=False)
                if h not in out:
                    out.append(h)
    return out


#: a side condition ``q <> 0``: a hypothesis, ``dsm_nz``, or the product split first (``PI``
#: is tried before the split: ``apply`` would unfold its definition into a product)
_NZ = ("first [assumption | exact PI_neq0 | (repeat apply Rmult_integral_contrapositive_currified;"
       " first [assumption | dsm_nz])]")


def limit_text(item: CoqLimit, name: str):
    """``(text, main_lemma, lemmas)`` of a limit item; raises NotExportable."""
    F, x, c, v = (sp.sympify(e, strict=True) for e in (item.function, item.var, item.point, item.value))
    ok, why = exportable(sp.Eq(F, v, evaluate=False))
    if not ok:
        raise NotExportable(why)
    if sp.cancel(F.subs(x, c) - v) != 0:
        raise NotExportable(f"the value {v} is not the function at {x} = {c}")
    syms = (F.free_symbols | v.free_symbols | c.free_symbols) - {x}
    for h in item.hypotheses:
        syms |= h.free_symbols
    order = sorted(syms, key=lambda s: s.name)
    names = coq_names(order + [x])
    P = CoqPrinter(names)
    hyps = []
    for s in order:
        hyps.extend(_assumption_hyps(s))
    hyps.extend(item.hypotheses)
    hn = [f"H{i + 1}" for i in range(len(hyps))]
    xs = names[x]
    fun = f"(fun {xs} : R => {P.expr(F)})"
    at = P.with_subs({x: c})
    nz = []
    for k, q in enumerate(_den_factors(F, x), start=1):
        qc = sp.factor(q.subs(x, c))
        cst, fs = sp.factor_list(qc)
        form = factored_mul(*([sp.Integer(cst)] if cst != 1 else []),
                            *[b if e == 1 else sp.Pow(b, e, evaluate=False) for b, e in fs])
        nz.append(f"  assert (Hc{k} : {at.expr(q)} <> 0) by (replace ({at.expr(q)}) with"
                  f" ({P.expr(form)}) by ring; dsm_nz).")
    binders = "forall " + " ".join(names[s] for s in order) + " : R, " if order else ""
    hyp_txt = " -> ".join(P.boolean(h) for h in hyps)
    goal = f"is_lim {fun} ({P.expr(c)}) ({P.expr(v)})"
    lemma = (f"Lemma {name} : {binders}{hyp_txt + ' -> ' if hyp_txt else ''}{goal}.\nProof.\n"
             + (f"  intros {' '.join([names[s] for s in order] + hn)}.\n" if order or hn else "")
             + "\n".join(nz) + ("\n" if nz else "")
             + f"  pose (dsm_F := {fun}).\n"
             + f"  change (is_lim dsm_F ({P.expr(c)}) ({P.expr(v)})).\n"
             + f"  assert (Hv : dsm_F ({P.expr(c)}) = {P.expr(v)}) by (unfold dsm_F; cbv beta; field;"
             + f" repeat split; {_NZ}).\n"
             # the value rewritten in the conclusion only (not the point, which may equal it)
             + f"  assert (Hl : is_lim dsm_F ({P.expr(c)}) (dsm_F ({P.expr(c)}))).\n"
             + "  { apply is_lim_continuity. unfold dsm_F.\n"
             + f"    reg; {_NZ}. }}\n"
             + "  rewrite Hv in Hl. exact Hl.\n"
             + "Qed.")
    header = [f"(* dsm-symbolic: Coq export of claim {item.id} (limit) *)",
              f"(* lim_{{{x} -> {c}}} of the rational function is its value there: continuity *)"]
    if item.note:
        header += [f"(* {ln} *)" for ln in item.note.replace("*)", "* )").splitlines()]
    first, rest = PRELUDE.split("\n", 1)
    text = ("\n".join(header) + "\n\n" + first + "\n" + COQUELICOT_REQUIRE + "\n" + rest + "\n"
            + lemma + "\n\n" + AUDIT_NOTE)
    return text, name, [name]
