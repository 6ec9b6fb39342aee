"""Write the Coq text of a counterexample: ``<name>_cex`` and ``<name>_refuted``."""

from __future__ import annotations

import sympy as sp

from .items import CoqCounterexample
from .numbers import INTERVAL_REQUIRE
from .prelude import PRELUDE
from .printer import CoqPrinter, NotExportable, coq_names
from .emit_common import AUDIT_NOTE, NRA_TIMEOUT, _assumption_hyps, _check_exportable


class CounterexampleWriter:
    """Emit ``<name>_cex`` (the claim fails at the values) and ``<name>_refuted``."""

    def __init__(self, cex: CoqCounterexample, name: str):
        self.cex = cex
        self.name = name
        _check_exportable("statement", cex.statement)
        for k, h in enumerate(cex.hypotheses):
            _check_exportable(f"hypothesis {k + 1}", h)
        syms = set(cex.statement.free_symbols)
        for h in cex.hypotheses:
            syms |= h.free_symbols
        order = list(cex.variables) if cex.variables is not None else sorted(syms, key=lambda s: s.name)
        missing = [s for s in order if s not in cex.values]
        if missing:
            raise NotExportable(f"counterexample gives no value for {missing[0]}")
        for s, v in cex.values.items():
            v = sp.sympify(v, strict=True)
            if not v.is_Rational:
                raise NotExportable(f"counterexample value {s} = {v} is not an exact rational")
        self.vars = order
        self.names = coq_names(order)
        self.P = CoqPrinter(self.names)
        self.PV = self.P.with_subs({s: _value(cex.values[s]) for s in order})
        hyps = []
        for v in order:
            hyps.extend(_assumption_hyps(v))
        hyps.extend(h for h in cex.hypotheses if h not in (sp.true, True))
        self.hyps = hyps

    def text(self):
        cex, name = self.cex, self.name
        st = cex.statement
        premise, conclusion = (st.args[0], st.args[1]) if isinstance(st, sp.Implies) else (None, st)
        given = [self.PV.boolean(h) for h in self.hyps]
        if premise is not None:
            given.append(self.PV.boolean(premise))
        given_txt = " /\\ ".join(f"({g})" for g in given) if given else "True"
        vals = ", ".join(f"{s} = {_value(cex.values[s])}" for s in self.vars)
        cex_name, ref_name = f"{name}_cex", f"{name}_refuted"
        lines = [f"(* dsm-symbolic: Coq export of the counterexample to claim {cex.id} *)"]
        if cex.note:
            lines += [f"(* {line} *)" for line in cex.note.replace("*)", "* )").splitlines()]
        lines.append(f"(* at {vals} *)")
        lines.append("")
        # a value with pi or a square root: the Interval library encloses it (see numbers.py)
        numeric = st.has(sp.pi) or any(p.exp.is_Rational and not p.exp.is_Integer
                                       for p in st.atoms(sp.Pow))
        prelude = PRELUDE
        if numeric:
            first, rest = PRELUDE.split("\n", 1)
            prelude = first + "\n" + INTERVAL_REQUIRE + "\n" + rest
        lines.append(prelude)
        lines.append("(* the hypotheses and premises hold at the values, the conclusion fails *)")
        lines.append(f"Lemma {cex_name} : ({given_txt}) /\\ ~ ({self.PV.boolean(conclusion)}).")
        lines.append("Proof.")
        lines.append("  first [ (dsm_sgn_cases; intuition lra)")
        lines.append(f"        | (dsm_sgn_cases; intuition (timeout {NRA_TIMEOUT} nra))" + (" ]." if not numeric else ""))
        if numeric:
            lines.append("        | (repeat split; first [lra | (apply Rle_not_lt; interval)"
                         " | (apply Rlt_not_le; interval) | interval]) ].")
        lines.append("Qed.")
        lines.append("")
        binders = ("forall " + " ".join(self.names[v] for v in self.vars) + " : R, ") if self.vars else ""
        hyp_txt = " -> ".join(f"({self.P.boolean(h)})" for h in self.hyps)
        claim = binders + (hyp_txt + " -> " if hyp_txt else "") + f"({self.P.boolean(st)})"
        args = " ".join(self.PV.expr(_value(cex.values[s])) for s in self.vars)
        lines.append(f"(* so the claim {cex.id} is false *)")
        lines.append(f"Lemma {ref_name} : ~ ({claim}).")
        lines.append("Proof.")
        lines.append(f"  intro Hall. destruct {cex_name} as [Hgiven Hnot]. apply Hnot.")
        lines.append(f"  apply (Hall {args}); tauto.")
        lines.append("Qed.")
        lines.append("")
        lines.append(AUDIT_NOTE.rstrip())
        return "\n".join(lines) + "\n", ref_name, [cex_name, ref_name]


def _value(v):
    """A counterexample value as an exact SymPy number: strings only as decimal/fraction
    literals (read by ``fractions.Fraction``), never parsed as Python."""
    if isinstance(v, str):
        from fractions import Fraction

        f = Fraction(v)
        return sp.Rational(f.numerator, f.denominator)
    return sp.sympify(v, strict=True)
