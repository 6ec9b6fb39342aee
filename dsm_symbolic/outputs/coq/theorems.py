"""Theorems composed from the lemmas of their steps, in one Coq file.

A :class:`CoqTheorem` is a statement with hypotheses and an ordered list of steps.  Each step
is an ordinary :class:`~.items.CoqItem` (proved by the usual leaf tactics and reduction chains
of :mod:`.emit`) whose conclusion the theorem's proof adds to its context:

* a step whose statement is ``Equivalent(A, B)`` contributes ``B`` (``A`` must follow from what
  is known: the hypotheses and earlier steps);
* any other step contributes its statement.

The theorem's proof only instantiates step lemmas and closes with ``assumption``/``lra``
(chaining equalities); it proves nothing by itself that a step did not state.  So the file
holds the whole chain, and ``Print Assumptions`` of the theorem (recorded by the runner in
``results.json``) lists only the axioms of ``R`` the steps rest on.

Nothing here knows a paper: the steps are given as items, the statement as SymPy.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

import sympy as sp
from sympy.core.relational import Relational

from .emit import ItemWriter
from .emit_common import AUDIT_NOTE, _assumption_hyps
from .items import CoqItem
from .prelude import PRELUDE
from .printer import CoqPrinter, NotExportable, coq_names, exportable

#: closing tactic for a step's premises and the theorem's goal: a hypothesis, linear arithmetic
#: (non-linear sub-terms are atoms), or a chain of two equalities
CLOSE = r"""Ltac dsm_close := first [ assumption | (symmetry; assumption) | lra
  | (eapply eq_trans; [eassumption | eassumption])
  | (eapply eq_trans; [eassumption | symmetry; eassumption])
  | (eapply eq_trans; [symmetry; eassumption | eassumption]) ].

(* two positive numbers compare as their squares *)
Lemma dsm_lt_of_sq_lt : forall x a : R, 0 < x -> 0 < a -> x ^ 2 < a ^ 2 -> x < a.
Proof. intros x a Hx Ha H. nra. Qed."""


@dataclass(frozen=True)
class CoqTheorem:
    """A theorem and the steps it is proved from (see the module doc).

    Parameters
    ----------
    id : str
        The claim id; the theorem lemma is named after it.
    statement : sympy relation
        The conclusion.
    hypotheses : sequence of sympy relations
        The premises (symbol assumptions are added as for :class:`CoqItem`).
    steps : sequence of ``(label, CoqItem)`` or ``(label, CoqItem, conclusion)``
        In order; each step's lemma is ``<name>__<label>``.  ``conclusion`` names the side of an
        ``Equivalent`` the theorem gains (SymPy orders the sides; default: the second).
    uses : sequence of str
        Ids of the claims whose statements the steps are (recorded as the theorem's chain).
    final : ``"direct"`` or ``"square"``
        How the conclusion ``a < b`` follows from the steps: ``dsm_close`` (a hypothesis, linear
        arithmetic, a chain of equalities), or for positive ``a``, ``b`` through ``a^2 < b^2``
        (``a^2`` rewritten by its hypothesis, then each variable a step defines).
    """

    id: str
    statement: Any
    hypotheses: Sequence = ()
    steps: Sequence = ()
    variables: Optional[Sequence] = None
    uses: Sequence = ()
    note: str = ""
    chain: Sequence = field(default=())
    final: str = "direct"


def _body(text):
    """A step file without its header comments, prelude and audit note."""
    start = text.index(PRELUDE) + len(PRELUDE)
    return text[start:].replace(AUDIT_NOTE, "").strip()


def theorem_text(thm: CoqTheorem, name: str):
    """``(text, main_lemma, lemmas)`` of a theorem; raises NotExportable."""
    ok, why = exportable(thm.statement)
    if not ok:
        raise NotExportable(f"statement: {why}")
    syms = set(thm.statement.free_symbols)
    for h in thm.hypotheses:
        syms |= h.free_symbols
    order = list(thm.variables) if thm.variables is not None else sorted(syms, key=lambda s: s.name)
    names = coq_names(order)
    P = CoqPrinter(names)
    hyps = []
    for v in order:
        hyps.extend(_assumption_hyps(v))
    hyps.extend(thm.hypotheses)
    blocks, lemmas, asserts, defined = [], [], [], []
    for k, st_k in enumerate(thm.steps, start=1):
        label, step = st_k[0], st_k[1]
        wanted = st_k[2] if len(st_k) > 2 else None
        if not isinstance(step, CoqItem):
            raise NotExportable(f"step {label!r} is not a CoqItem")
        lname = f"{name}__{label}"
        w = ItemWriter(step, lname)
        missing = set(w.vars) - set(order)
        if missing:
            raise NotExportable(f"step {label!r} has variables {sorted(map(str, missing))} the theorem lacks")
        text, main, step_lemmas = w.text()
        blocks.append(f"(* step {k}: {label} *)\n" + _body(text))
        lemmas.extend(step_lemmas)
        args = " ".join([names[v] for v in w.vars] + ["ltac:(dsm_close)"] * len(w.hyps))
        term = f"({main} {args})" if args else main
        st = step.statement
        if isinstance(st, sp.Equivalent):
            concl = wanted if wanted is not None else st.args[1]
            if concl not in st.args:
                raise NotExportable(f"step {label!r}: {concl} is not a side of its equivalence")
            how = f"first [apply (proj1 {term}) | apply (proj2 {term})]; dsm_close"
        else:
            concl = st
            how = f"exact {term}"
        asserts.append(f"  assert (S{k} : {P.boolean(concl)}) by ({how}).")
        if isinstance(concl, sp.Equality) and concl.lhs in order:
            defined.append(f"S{k}")
    binders = ("forall " + " ".join(names[v] for v in order) + " : R, ") if order else ""
    hyp_txt = " -> ".join(P.boolean(h) if isinstance(h, Relational) else f"({P.boolean(h)})" for h in hyps)
    goal = binders + (hyp_txt + " -> " if hyp_txt else "") + P.boolean(thm.statement)
    hn = [f"H{i + 1}" for i in range(len(hyps))]
    intros = "  intros " + " ".join([names[v] for v in order] + hn) + "." if order or hn else ""
    if thm.final == "square":
        # a^2 < b^2: rewrite a^2 by its hypothesis, then every variable a step defined
        rw = "".join(f"; try rewrite {sk}" for sk in defined)
        last = ["  apply dsm_lt_of_sq_lt; [dsm_close | dsm_close | ].",
                "  match goal with H : ?a = _ |- ?a < _ => rewrite H end" + rw + ".",
                "  first [assumption | lra]."]
    elif thm.final == "direct":
        last = ["  dsm_close."]
    else:
        raise NotExportable(f"final={thm.final!r} is neither 'direct' nor 'square'")
    proof = [x for x in [intros] if x] + asserts + last
    main = f"Lemma {name} : {goal}.\nProof.\n" + "\n".join(proof) + "\nQed."
    header = [f"(* dsm-symbolic: Coq export of claim {thm.id} (theorem) *)"]
    if thm.note:
        header += [f"(* {ln} *)" for ln in thm.note.replace("*)", "* )").splitlines()]
    if thm.uses:
        header.append("(* steps restate the claims " + ", ".join(thm.uses) + " *)")
    text = ("\n".join(header) + "\n\n" + PRELUDE + "\n" + CLOSE + "\n\n" + "\n\n".join(blocks)
            + f"\n\n(* the theorem {thm.id}, from the steps *)\n" + main + "\n\n" + AUDIT_NOTE)
    lemmas.append(name)
    return text, name, lemmas
