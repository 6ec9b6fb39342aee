"""Write the Coq text of one item: its lemmas and their proof scripts.

Layout of a file for a claim ``NAME`` (every lemma quantifies all variables and hypotheses):

* ``NAME_fact<k>``      the auxiliary facts (``CoqItem.facts``),
* ``NAME_step<i>_sc<j>`` the side conditions of reduction step ``i``,
* ``NAME_step<i>``       the step itself: ``from <-> to`` (or ``to -> from`` for ``implies``),
* ``NAME_leaf``          the last ``to``, proved by tactics or a certificate,
* ``NAME``               the claim as stated, from the chain (no tactic search here),
* no ``Print Assumptions`` here: it costs more than the proofs, so :func:`runner.check` prints
  the assumptions of all main lemmas at once in ``DsmAudit.v`` and refuses the export if
  anything but the standard library's axioms for ``R`` appears.

Proof scripts try tactics in a fixed order inside ``first [...]``; each branch first prints a
marker ``dsm-method <lemma> <method>``, so the log tells which method closed each leaf (the last
marker printed for a lemma is the one that succeeded, when the file is accepted).
"""

from __future__ import annotations

import sympy as sp
from sympy.core.relational import Relational

from . import algebra as A
from .emit_common import (AUDIT_NOTE, NRA_TIMEOUT, _assumption_hyps, _check_exportable, _diff,
                          _flatten_and, _Names, _relations_in, _seq)
from .items import REDUCTION_KINDS, CoqItem
from .prelude import PRELUDE
from .printer import CoqPrinter, NotExportable, coq_names, factored_mul, norm_rel
from .tactics import LeafTactics

#: the sign of a radicand: ``lra``, the structural sign tactic (a sum of non-negative terms of
#: high degree, where ``nra`` finds no product), then ``nra``; each bounded
RADICAND_SIGN = "first [lra | timeout 10 dsm_nonneg | timeout 10 nra]"


class ItemWriter(LeafTactics):
    """Emit the lemmas of one :class:`CoqItem` (see the module docstring)."""

    def __init__(self, item: CoqItem, name: str):
        self.item = item
        self.name = name
        stmt = item.statement
        _check_exportable("statement", stmt)
        for k, h in enumerate(item.hypotheses):
            _check_exportable(f"hypothesis {k + 1}", h)
        for k, f in enumerate(item.facts):
            _check_exportable(f"fact {k + 1}", f)
        for i, red in enumerate(item.reductions):
            if len(red) != 4:
                raise NotExportable(f"reduction {i + 1}: expected (kind, from, to, side_conditions)")
            kind, frm, to, scs = red
            if kind not in REDUCTION_KINDS:
                raise NotExportable(f"reduction {i + 1}: unknown kind {kind!r}")
            _check_exportable(f"reduction {i + 1} (from)", frm)
            _check_exportable(f"reduction {i + 1} (to)", to)
            for j, sc in enumerate(scs):
                _check_exportable(f"reduction {i + 1} side condition {j + 1}", sc)
        rels = _relations_in(stmt)
        self.kind = item.kind or ("identity" if rels and all(isinstance(r, sp.Equality) for r in rels)
                                  else "inequality")
        if self.kind not in ("identity", "inequality"):
            raise NotExportable(f"kind {self.kind!r} is neither 'identity' nor 'inequality'")
        syms = set(stmt.free_symbols)
        for h in item.hypotheses:
            syms |= h.free_symbols
        for f in item.facts:
            syms |= f.free_symbols
        for _, frm, to, scs in item.reductions:
            syms |= frm.free_symbols | to.free_symbols
            for sc in scs:
                syms |= sc.free_symbols
        if item.variables is not None:
            order = list(item.variables)
            missing = syms - set(order)
            if missing:
                raise NotExportable(f"variables do not list {sorted(map(str, missing))}")
        else:
            order = sorted(syms, key=lambda s: s.name)
        self.vars = order
        self.complex_vars = [v for v in order if v.is_real is not True]
        if self.complex_vars and self.kind == "inequality":
            raise NotExportable(f"inequality over the non-real symbol {self.complex_vars[0]}")
        self.names = coq_names(order)
        self.P = CoqPrinter(self.names)
        hyps = []
        for v in order:
            hyps.extend(_assumption_hyps(v))
        for h in item.hypotheses:
            if h in (sp.true, True):
                continue
            if h in (sp.false, False):
                raise NotExportable("a hypothesis is False (SymPy evaluated it)")
            hyps.append(h)
        self.hyps = hyps
        self.hyp_names = [f"H{i + 1}" for i in range(len(hyps))]
        # defining equations x = expr: Coq substitutes them (subst x)
        defs, defined = [], set()
        for h, hn in zip(hyps, self.hyp_names):
            if isinstance(h, sp.Equality):
                for x, v in ((h.lhs, h.rhs), (h.rhs, h.lhs)):
                    if isinstance(x, sp.Symbol) and x not in v.free_symbols and x not in defined \
                            and not (v.free_symbols & defined):
                        defs.append((x, v, hn))
                        defined.add(x)
                        break
        self.defs = [(x, v) for x, v, _ in defs]
        self.def_hyps = {hn for _, _, hn in defs}
        self.PS = self.P.with_subs(dict(self.defs))
        self.abst = A.Abstraction()
        # a sample point (guides the orientation of factors only)
        free = [v for v in order if v not in defined]
        conds = [h for h, hn in zip(hyps, self.hyp_names) if hn not in self.def_hyps]
        self.point = A.find_sample(free + [x for x, _ in self.defs], conds, self.defs)
        self.binders = ("forall " + " ".join(self.names[v] for v in order) + " : R, ") if order else ""
        self.args = " ".join([self.names[v] for v in order] + self.hyp_names)

    # -- working forms -------------------------------------------------------------------------
    def W(self, e):
        """Abstracted expression with the definitions substituted (mirrors Coq after subst)."""
        a = self.abst(sp.sympify(e, strict=True))
        for _ in range(len(self.defs) + 1):
            rep = {x: self.abst(v) for x, v in self.defs if x in a.free_symbols}
            if not rep:
                break
            a = a.xreplace(rep)
        return a

    def pa(self, e):
        """Print an abstracted expression (placeholders printed as their atoms, after subst)."""
        return self.PS.with_atoms(self.abst.atom_of).expr(e)

    def apoint(self):
        return A.atom_point(self.abst, self.point)

    # -- statements ------------------------------------------------------------------------------
    def lemma_type(self, goal_text):
        hyps = " -> ".join(self._hyp_text(h) for h in self.hyps)
        body = (hyps + " -> " if hyps else "") + goal_text
        return self.binders + body

    def _hyp_text(self, h):
        t = self.P.boolean(h)
        return t if isinstance(h, Relational) else f"({t})"

    def call(self, lemma):
        return f"({lemma} {self.args})" if self.args else lemma

    def intros(self):
        names = [self.names[v] for v in self.vars] + self.hyp_names
        return f"intros {' '.join(names)}." if names else ""

    def subst_lines(self):
        return [f"subst {self.names[x]}." for x, _ in self.defs]

    # -- atoms facts -----------------------------------------------------------------------------
    def atom_facts(self, exprs, fresh):
        """``pose proof`` lines for the sqrt/PI/Rabs atoms of ``exprs`` (printed after subst)."""
        sqrt_bases, has_pi, abs_args = [], False, []
        subs = dict(self.defs)

        def walk(x):
            nonlocal has_pi
            if isinstance(x, sp.Symbol):
                if x in subs:
                    walk(subs[x])
                return
            if x is sp.pi:
                has_pi = True
            if isinstance(x, sp.Pow) and x.exp.is_Rational and x.exp.q == 2:
                t = self.PS.expr(x.base)
                if t not in sqrt_bases:
                    sqrt_bases.append(t)
            if isinstance(x, sp.Abs):
                t = self.PS.expr(x.args[0])
                if t not in abs_args:
                    abs_args.append(t)
            for a in getattr(x, "args", ()):
                if isinstance(a, sp.Basic):
                    walk(a)

        for e in exprs:
            walk(e)
        lines = []
        if has_pi:
            lines.append(f"pose proof PI_RGT_0 as {fresh('Hpi')}.")
        for b in sqrt_bases:
            lines.append(f"pose proof (sqrt_pos {b}) as {fresh('Hsq')}.")
            hr = fresh("Hrad")
            lines.append(f"try (assert ({hr} : 0 <= {b}) by ({RADICAND_SIGN});"
                         f" pose proof (pow2_sqrt {b} {hr}) as {fresh('Hsq2_')};"
                         f" try (assert ({fresh('Hsqp')} : 0 < sqrt {b}) by"
                         f" (apply sqrt_lt_R0; first [lra | timeout 10 nra]))).")
        for a in abs_args:
            lines.append(f"pose proof (Rabs_pos {a}) as {fresh('Habs')}.")
        return lines

    # -- relations known in a context --------------------------------------------------------------
    def relations(self, work_exprs, ctx, fresh):
        """Relations for reductions modulo ``sqrt(e)^2 = e`` and the context's equations.

        Returns (list of :class:`Relation`, the assert lines proving each ``text = 0``)."""
        rels, lines = [], []
        atoms = set()
        for e in work_exprs:
            atoms |= e.free_symbols
        for u in self.abst.sqrt_atoms():
            if u not in atoms:
                continue
            orig_base = self.abst.atom_of[u].base
            base = self.W(orig_base)
            text = f"({self.pa(u)} ^ 2 - {self.PS.expr(orig_base)})"
            hn = fresh("Hrel")
            rels.append(A.Relation.of(u ** 2 - base, text, hn))
            lines.append(f"assert ({hn} : {text} = 0) by (rewrite pow2_sqrt; [first [ring | field] | {RADICAND_SIGN}])")
        for rel, hname in ctx:
            if isinstance(rel, sp.Equality) and hname not in self.def_hyps:
                lw, rw = self.W(rel.lhs), self.W(rel.rhs)
                text = f"({self.pa(lw)} - {self.pa(rw)})"
                hn = fresh("Hrel")
                rels.append(A.Relation.of(lw - rw, text, hn))
                lines.append(f"assert ({hn} : {text} = 0) by (first [lra | (rewrite {hname}; first [ring | field])])")
        return rels, lines

    def mod_text(self, quotients, rels):
        """Print ``sum q_k * X_k`` with the relation texts verbatim."""
        parts = [f"({self.pa(sp.expand(q * r.scale))}) * {r.text}" for q, r in zip(quotients, rels) if q != 0]
        return " + ".join(parts) if parts else "0"

    # -- non-zero facts ---------------------------------------------------------------------------
    def nz_lines(self, exprs, ctx, fresh, work_extra=()):
        """Asserts ``q <> 0`` for every factor of every denominator ``field`` will meet."""
        lines, seen = [], set()
        # factors of the hypotheses p <> 0
        for rel, hname in ctx:
            if isinstance(rel, sp.Unequality) and (rel.rhs == 0 or rel.lhs == 0):
                p = rel.lhs if rel.rhs == 0 else rel.rhs
                pw = self.W(p)
                c, fn, _ = A.factor_parts(pw)
                ptxt = self.PS.expr(p)
                if rel.lhs == 0:
                    continue
                for q, _k in fn:
                    qt = self.pa(q)
                    if qt in seen or qt == ptxt:
                        continue
                    rest = sp.cancel(pw / q)
                    seen.add(qt)
                    lines.append(f"assert ({fresh('Hnzh')} : {qt} <> 0) by (apply (dsm_nz_factor {ptxt}"
                                 f" ({self.pa(rest)}) {qt}); [field; dsm_nz | exact {hname}])")
        bases = []
        subs = dict(self.defs)
        for e in exprs:
            for b in A.denominator_bases(e, subs):
                bases.append(self.W(b))
        bases.extend(work_extra)
        sqrt_atoms = sorted(self.abst.sqrt_atoms(), key=lambda u: u.name)
        rel_state = {}

        def factor_proof(q):
            """dsm_nz, or first reduce q modulo sqrt(e)^2 = e (dsm_nz_mod) when that shrinks it."""
            if not (q.free_symbols & set(sqrt_atoms)):
                return "(dsm_nz)"
            if "rels" not in rel_state:
                rels, rlines = self.relations([sp.Mul(*sqrt_atoms)], [], fresh)
                rel_state["rels"] = rels
                lines.extend(rlines)
            rels = rel_state["rels"]
            T, qr = A.reduce_mod(q, [r.poly for r in rels], sqrt_atoms)
            if T is None or sp.expand(qr - q) == 0:
                return "(dsm_nz)"
            form = A.positive_form(qr, self.apoint()) or A.positive_form(-qr, self.apoint())
            if form is None:
                form = sp.factor(qr)
            rw = ", ".join(f"?{r.proof}" for r in rels)
            return (f"(apply (dsm_nz_mod {self.pa(q)} ({self.pa(form)}) ({self.mod_text(T, rels)}));"
                    f" [first [ring | field] | rewrite {rw}; first [ring | field] | dsm_nz])")

        for bw in bases:
            c, fn, _ = A.factor_parts(bw)
            if c is None:
                continue
            prod = []
            for q, k in fn:
                if q.is_Number:
                    continue
                qt = self.pa(q)
                prod.append(q if k == 1 else sp.Pow(q, k, evaluate=False))
                if qt in seen:
                    continue
                seen.add(qt)
                lines.append(f"assert ({fresh('Hnz')} : {qt} <> 0) by {factor_proof(q)}")
            if len(prod) > 1 or (prod and c not in (1, -1)):
                form = factored_mul(*([sp.Integer(c.p)] if abs(c.p) != 1 or c.p < 0 else []), *prod)
                ft = self.pa(form)
                if ft not in seen:
                    seen.add(ft)
                    lines.append(f"assert ({fresh('Hnz')} : {ft} <> 0) by (dsm_nz)")
        return lines

    def bool_lines(self, lemma, b, ctx, fresh, indent="  "):
        """Tactic lines proving the boolean ``b`` (original form) with context ``ctx``."""
        if b in (sp.true, True):
            return [indent + "exact I."]
        if isinstance(b, Relational):
            tac, _ = self.rel_tactic(lemma, b, ctx, fresh)
            return [indent + tac + "."]
        if isinstance(b, sp.And):
            args = list(b.args)
            first, rest = args[0], (sp.And(*args[1:], evaluate=False) if len(args) > 2 else args[1])
            out = [indent + "split."]
            out += [indent + "{"] + self.bool_lines(lemma, first, ctx, fresh, indent + "  ") + [indent + "}"]
            out += [indent + "{"] + self.bool_lines(lemma, rest, ctx, fresh, indent + "  ") + [indent + "}"]
            return out
        if isinstance(b, sp.Implies):
            pat, new = self.intro_pattern(b.args[0], fresh)
            return [indent + f"intros {pat}."] + self.bool_lines(lemma, b.args[1], ctx + new, fresh, indent)
        if isinstance(b, sp.Equivalent) and len(b.args) == 2:
            p, q = b.args
            out = [indent + "split."]
            pat, new = self.intro_pattern(p, fresh)
            out += [indent + "{", indent + f"  intros {pat}."]
            out += self.bool_lines(lemma, q, ctx + new, fresh, indent + "  ") + [indent + "}"]
            pat, new = self.intro_pattern(q, fresh)
            out += [indent + "{", indent + f"  intros {pat}."]
            out += self.bool_lines(lemma, p, ctx + new, fresh, indent + "  ") + [indent + "}"]
            return out
        if isinstance(b, sp.Not):
            pat, _new = self.intro_pattern(b.args[0], fresh)
            return [indent + f"intros {pat}.", indent + f"first [lra | timeout {NRA_TIMEOUT} nra]."]
        return [indent + f"first [lra | timeout {NRA_TIMEOUT} nra | tauto]."]

    def intro_pattern(self, p, fresh):
        parts = _flatten_and(p)
        names = [fresh("Hp") for _ in parts]
        ctx = [(r, n) for r, n in zip(parts, names) if isinstance(r, Relational)]
        if len(names) == 1:
            return names[0], ctx
        pat = names[-1]
        for n in reversed(names[:-1]):
            pat = f"[{n} {pat}]"
        return pat, ctx

    # -- lemmas -----------------------------------------------------------------------------------
    def base_ctx(self):
        return [(h, n) for h, n in zip(self.hyps, self.hyp_names) if isinstance(h, Relational)]

    def prologue(self, extra, exprs, fresh):
        """intros, pose proof of ``extra`` [(lemma, name, relation)], subst, atom facts."""
        lines = []
        if self.intros():
            lines.append(self.intros())
        ctx = self.base_ctx()
        for lemma, hn, relation in extra:
            lines.append(f"pose proof {self.call(lemma)} as {hn}.")
            if isinstance(relation, Relational):
                ctx.append((relation, hn))
        lines += self.subst_lines()
        lines += self.atom_facts(list(exprs) + [r for r, _ in ctx], fresh)
        # hypotheses that defined a symbol are gone after subst
        ctx = [(r, n) for r, n in ctx if n not in self.def_hyps]
        return lines, ctx

    def leaf_lemma(self, lemma, goal, extra=()):
        fresh = _Names()
        pro, ctx = self.prologue(extra, [goal], fresh)
        body = self.bool_lines(lemma, goal, ctx, fresh)
        return self._lemma_text(lemma, self.P.boolean(goal), ["  " + x for x in pro] + body)

    def step_lemma(self, lemma, i, kind, frm, to, scs, sc_lemmas):
        fresh = _Names()
        extra = [(scl, f"Hsc{j + 1}", sc) for j, (scl, sc) in enumerate(zip(sc_lemmas, scs))]
        pro, ctx = self.prologue(extra, [frm, to], fresh)
        pairs = _diff(frm, to)
        if pairs is None:
            raise NotExportable(f"reduction {i}: 'from' and 'to' differ in their logical structure")
        body = []
        for rf, rt in pairs:
            hk = fresh("Hstep")
            if kind == "implies":
                body.append(f"  assert ({hk} : {self.P.with_subs(dict(self.defs)).rel(rt)} -> "
                            f"{self.PS.rel(rf)}).")
                pat = fresh("Hto")
                tac, _ = self.rel_tactic(lemma, rf, ctx + [(rt, pat)], fresh)
                body += ["  {", f"    intro {pat}.", "    " + tac + ".", "  }"]
            else:
                body.append(f"  assert ({hk} : {self.PS.rel(rf)} <-> {self.PS.rel(rt)}).")
                body += ["  {"] + ["    " + x for x in self.pair_proof(kind, rf, rt, ctx, extra, fresh, i)] + ["  }"]
        body.append("  tauto.")
        goal = (f"({self.P.boolean(to)}) -> ({self.P.boolean(frm)})" if kind == "implies"
                else f"({self.P.boolean(frm)}) <-> ({self.P.boolean(to)})")
        return self._lemma_text(lemma, goal, ["  " + x for x in pro] + body)

    def pair_proof(self, kind, rf, rt, ctx, extra, fresh, i):
        """Proof of ``rf <-> rt`` (one changed relation of a step)."""
        out = []
        a, op, b = norm_rel(rf)
        c, op2, d = norm_rel(rt)
        if op != op2:
            raise NotExportable(f"reduction {i}: relation {op} becomes {op2}")
        aw, bw = self.W(a), self.W(b)
        cw, dw = self.W(c), self.W(d)
        if kind == "abs":
            for ab in sorted(rf.atoms(sp.Abs), key=lambda e: (-sp.count_ops(e), str(e))):
                E = ab.args[0]
                sign = None
                for _lemma, hn, sc in extra:
                    if not isinstance(sc, Relational):
                        continue
                    x, o, y = norm_rel(sc)
                    if x == E and y == 0:
                        sign = ("neg", o, hn)
                    elif y == E and x == 0:
                        sign = ("pos", o, hn)
                if sign is None:
                    raise NotExportable(f"reduction {i} (abs): no side condition gives the sign of {E}")
                et = self.PS.expr(E)
                side, o, hn = sign
                if side == "neg":
                    lem = f"(Rabs_left {et} {hn})" if o == "<" else f"(Rabs_left1 {et} {hn})"
                    repl = -self.W(E)
                else:
                    lem = (f"(Rabs_pos_eq {et} (Rlt_le _ _ {hn}))" if o == "<"
                           else f"(Rabs_pos_eq {et} {hn})")
                    repl = self.W(E)
                out.append(f"rewrite {lem}.")
                u = self.abst(ab)
                aw, bw = aw.xreplace({u: repl}), bw.xreplace({u: repl})
        if kind == "square":
            ha = hb = None
            for _lemma, hn, sc in extra:
                if not isinstance(sc, Relational):
                    continue
                x, o, y = norm_rel(sc)
                if x == 0 and y == a:
                    ha = hn if o == "<=" else f"(Rlt_le _ _ {hn})"
                if x == 0 and y == b:
                    hb = hn if o == "<=" else f"(Rlt_le _ _ {hn})"
            if ha is None or hb is None:
                raise NotExportable(f"reduction {i} (square): side conditions 0 <= a and 0 <= b are needed")
            lem = "dsm_sq_lt_iff" if op == "<" else "dsm_sq_le_iff"
            out.append(f"apply (iff_trans ({lem} {self.PS.expr(a)} {self.PS.expr(b)} {ha} {hb})).")
            aw, bw = aw ** 2, bw ** 2
        if op == "=" and sp.cancel(sp.together(aw - bw)) == 0:
            # both sides identities (an abs step on an identity): prove each side by itself
            to_tac = self.identity_tactic(rt, cw, dw, ctx, fresh)[1]
            nz = self.nz_lines([a, b], ctx, fresh)
            out.append("split; intros _.")
            out.append(f"- {to_tac}.")
            out.append("- " + _seq(nz + ["field; dsm_nz"]) + ".")
            return out
        out.extend(self.closer(op, aw, bw, cw, dw, [a, b, c, d], ctx, fresh, i))
        return out

    def closer(self, op, aw, bw, cw, dw, exprs, ctx, fresh, i):
        """``a op b <-> c op d`` via ``c - d = m (a - b) + r``, ``r = 0`` (dsm_iff_*)."""
        df, dt = sp.together(aw - bw), sp.together(cw - dw)
        if df == 0:
            raise NotExportable(f"reduction {i}: the 'from' relation is trivial (a - b = 0)")
        rels, rel_lines = self.relations([aw, bw, cw, dw], ctx, fresh)
        gens = list(self.abst.sqrt_atoms())
        m = sp.cancel(dt / df)
        if rels:
            mn, md = sp.fraction(m)
            _, mn_r = A.reduce_mod(mn, [r.poly for r in rels], gens)
            _, md_r = A.reduce_mod(md, [r.poly for r in rels], gens)
            if md_r != 0:
                m = sp.cancel(mn_r / md_r)
        r = sp.together(dt - m * df)
        rn, rd = A.rational_parts(r)
        if rn == 0:
            rtxt, rproof = "0", "reflexivity"
        else:
            Q, rem = A.reduce_mod(rn, [x.poly for x in rels], gens)
            if Q is None or rem != 0:
                rtxt, rproof = "0", "reflexivity"   # let field fail: the step is not an identity
            else:
                c, fn, _ = A.factor_parts(rd)
                dform = factored_mul(*([sp.Integer(c.p)] if c.p != 1 else []),
                                     *[q if k == 1 else sp.Pow(q, k, evaluate=False) for q, k in fn])
                if c.q != 1:
                    dform = factored_mul(dform, sp.Pow(sp.Integer(c.q), -1, evaluate=False))
                num = self.mod_text(Q, rels)
                rtxt = f"({num}) / ({self.pa(dform)})" if dform != 1 else f"({num})"
                rw = ", ".join(f"?{x.proof}" for x in rels)
                rproof = f"rewrite {rw}; first [ring | field]"
        if op == "=":
            mform = sp.factor(m)
            lemma, msign = "dsm_iff_eq", "dsm_nz"
        else:
            mform = A.positive_form(m, self.apoint())
            if mform is None:
                mform = sp.factor(m)
            lemma, msign = ("dsm_iff_lt" if op == "<" else "dsm_iff_le"), "dsm_pos"
        extra_dens = [sp.fraction(sp.together(m))[1], rd]
        nz = self.nz_lines(exprs, ctx, fresh, work_extra=[x for x in extra_dens if not x.is_Number])
        out = [x + "." for x in nz + rel_lines]
        out.append(f"apply ({lemma} _ _ _ _ ({self.pa(mform)}) ({rtxt})).")
        out.append(f"- {msign}.")
        out.append("- field; dsm_nz.")
        out.append(f"- {rproof}.")
        return out

    def _lemma_text(self, lemma, goal_text, proof_lines):
        lines = [f"Lemma {lemma} : {self.lemma_type(goal_text)}.", "Proof."]
        lines += proof_lines
        lines.append("Qed.")
        return "\n".join(lines)

    # -- the whole file -----------------------------------------------------------------------------
    def text(self):
        it, name = self.item, self.name
        blocks, lemmas = [], []
        fact_lemmas = []
        for k, fct in enumerate(it.facts):
            ln = f"{name}_fact{k + 1}"
            blocks.append(f"(* fact {k + 1} *)\n" + self.leaf_lemma(ln, fct))
            fact_lemmas.append((ln, fct))
            lemmas.append(ln)
        chain = []
        current = it.statement
        for i, (kind, frm, to, scs) in enumerate(it.reductions, start=1):
            if sp.srepr(frm) != sp.srepr(current) and self.P.boolean(frm) != self.P.boolean(current):
                raise NotExportable(f"reduction {i}: 'from' is not the previous statement")
            sc_names = []
            for j, sc in enumerate(scs, start=1):
                ln = f"{name}_step{i}_sc{j}"
                blocks.append(f"(* step {i}, side condition {j} *)\n" + self.leaf_lemma(ln, sc))
                sc_names.append(ln)
                lemmas.append(ln)
            ln = f"{name}_step{i}"
            what = "implies the previous statement" if kind == "implies" else "is equivalent to it"
            blocks.append(f"(* step {i} ({kind}): the next statement {what} *)\n"
                          + self.step_lemma(ln, i, kind, frm, to, scs, sc_names))
            lemmas.append(ln)
            chain.append((ln, kind))
            current = to
        extra = [(ln, f"Hf{k + 1}", f) for k, (ln, f) in enumerate(fact_lemmas)]
        if chain:
            leaf = f"{name}_leaf"
            blocks.append("(* the last statement of the chain *)\n" + self.leaf_lemma(leaf, current, extra))
            lemmas.append(leaf)
            proof = []
            if self.intros():
                proof.append("  " + self.intros())
            for ln, kind in chain:
                proof.append(f"  apply {self.call(ln)}." if kind == "implies"
                             else f"  apply (proj2 {self.call(ln)}).")
            proof.append(f"  exact {self.call(leaf)}.")
            main = self._lemma_text(name, self.P.boolean(it.statement), proof)
        else:
            main = self.leaf_lemma(name, it.statement, extra)
        blocks.append(f"(* the claim {it.id} *)\n" + main)
        lemmas.append(name)
        header = [f"(* dsm-symbolic: Coq export of claim {it.id!s} ({self.kind}) *)"]
        if it.note:
            header += [f"(* {line} *)" for line in it.note.replace("*)", "* )").splitlines()]
        if self.complex_vars:
            header.append("(* " + ", ".join(str(v) for v in self.complex_vars) + " ranges over C in the paper;"
                          " checked over R: a rational-function identity that holds for all real values"
                          " outside the poles has a zero numerator polynomial, so it holds over C. *)")
        text = "\n".join(header) + "\n\n" + PRELUDE + "\n" + "\n\n".join(blocks) + "\n\n" + AUDIT_NOTE
        return text, name, lemmas
