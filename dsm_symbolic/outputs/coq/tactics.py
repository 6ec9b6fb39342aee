"""The leaf tactics of :class:`dsm_symbolic.outputs.coq.emit.ItemWriter`: the Coq tactic proving one
relation (identity, positivity, certificate), as a mixin of the writer."""

from __future__ import annotations

import sympy as sp

from . import algebra as A
from .emit_common import NRA_TIMEOUT, _seq, ctx_has_inequalities
from .printer import factored_mul, norm_rel
from .sqineq import SquaredLeaf


class LeafTactics(SquaredLeaf):
    """The leaf tactics of :class:`dsm_symbolic.outputs.coq.emit.ItemWriter` (methods on the writer's state)."""

    # -- leaf tactics -------------------------------------------------------------------------------
    def rel_tactic(self, lemma, rel, ctx, fresh):
        """A tactic proving the relation ``rel`` (original form) in the context ``ctx``
        (list of (relation, hypothesis name)); returns a single Coq tactic expression."""
        a, op, b = norm_rel(rel)
        aw, bw = self.W(a), self.W(b)
        k = fresh("leaf@" + lemma)
        key = lemma if k.endswith("@" + lemma + "1") else lemma + ":" + k.rsplit(lemma, 1)[1]
        mark = lambda m: f'idtac "dsm-method" "{key}" "{m}"'  # noqa: E731
        branches = []
        ctx_exprs = [rel] + [r for r, _ in ctx]
        if op == "=":
            ident = self.identity_tactic(rel, aw, bw, ctx, fresh)
            branches.append(f"({mark(ident[0])}; {ident[1]})")
            if self.kind != "identity" or ctx_has_inequalities(ctx):
                branches.append(f"({mark('lra')}; lra)")
                branches.append(f"({mark('nra')}; timeout {NRA_TIMEOUT} nra)")
        elif op in ("<", "<="):
            if self.item.proof != "certificate":
                branches.append(f"({mark('lra')}; lra)")
                branches.append(f"({mark('nra')}; timeout {NRA_TIMEOUT} nra)")
                pos = self.positivity_tactic(rel, aw, bw, op, ctx, fresh)
                if pos:
                    branches.append(f"({mark('positivity')}; {pos})")
            for hyp in self.scaled_hypothesis_tactics(aw, bw, op, ctx):
                branches.append(f"({mark('scaled hypothesis')}; {hyp})")
            if self.item.proof != "tactic":
                cert = self.certificate_tactic(aw, bw, op, ctx, fresh)
                if cert:
                    branches.append(f"({mark('certificate')}; {cert})")
            sq = self.squared_tactic(lemma, a, op, b, ctx, fresh)
            if sq:
                branches.append(f"({mark('squared')}; {sq})")
        else:  # <>
            branches.append(f"({mark('lra')}; lra)")
            branches.append(f"({mark('nra')}; timeout {NRA_TIMEOUT} nra)")
        if not branches:
            branches.append(f"({mark('none')}; fail)")
        return "first [ " + "\n      | ".join(branches) + " ]", ctx_exprs

    def identity_tactic(self, rel, aw, bw, ctx, fresh):
        """``("field", tac)`` or ``("field-mod", tac)`` for ``a = b``."""
        a, _, b = norm_rel(rel)
        n, d = A.rational_parts(aw - bw)
        nz = self.nz_lines([a, b], ctx, fresh)
        if n == 0:
            return "field", _seq(nz + ["field; dsm_nz"])
        rels, rel_lines = self.relations([aw, bw], ctx, fresh)
        if rels:
            gens = list(self.abst.sqrt_atoms())
            Q, rem = A.reduce_mod(n, [r.poly for r in rels], gens)
            if Q is not None and rem == 0:
                c, fn, fd = A.factor_parts(d)
                dform = factored_mul(*([sp.Integer(c.p)] if c.p != 1 else []),
                                     *[q if k == 1 else sp.Pow(q, k, evaluate=False) for q, k in fn])
                if c.q != 1:
                    dform = factored_mul(dform, sp.Pow(sp.Integer(c.q), -1, evaluate=False))
                ntxt = self.mod_text(Q, rels)
                dtxt = self.pa(dform)
                nz = self.nz_lines([a, b], ctx, fresh, work_extra=[d])
                rw = ", ".join(f"?{r.proof}" for r in rels)
                tac = nz + rel_lines + [f"apply (dsm_eq_by_num _ _ ({ntxt}) ({dtxt}));"
                                        f" [dsm_nz | field; dsm_nz | rewrite {rw}; first [ring | field]]"]
                return "field-mod", _seq(tac)
        # not an identity according to SymPy: still let Coq try (and reject)
        return "field", _seq(nz + ["field; dsm_nz"])

    def positivity_tactic(self, rel, aw, bw, op, ctx, fresh):
        diff = sp.together(bw - aw)
        num, den = sp.fraction(diff)
        if den.is_Number:
            num = sp.expand(num)
            deg = sp.Poly(num, *sorted(num.free_symbols, key=str)).total_degree() if num.free_symbols else 0
            if deg <= 1 and not self.square_factors(diff):
                return None  # linear: lra already decided it
        form = A.positive_form(diff, self.apoint())
        if form is None:
            return None
        a, _, b = norm_rel(rel)
        nz = self.nz_lines([a, b], ctx, fresh, work_extra=[den] if not den.is_Number else [])
        lemma = "dsm_lt_of_pos" if op == "<" else "dsm_le_of_nonneg"
        tac_sign = "dsm_pos" if op == "<" else "dsm_nonneg"
        hints = [f"pose proof (pow2_ge_0 ({self.pa(f)})) as {fresh('Hsqf')}" for f in self.square_factors(form)]
        return _seq(nz + hints + [f"apply ({lemma} _ _ ({self.pa(form)})); [field; dsm_nz | {tac_sign}]"])

    def square_factors(self, form):
        """The factors ``F`` that divide the numerator of ``form`` to an even power once each
        square root of a symbol ``sqrt(x)`` is a variable ``u`` with ``x = u^2``, every such
        root at once (``x + 1 - 2 sqrt(x)`` is ``(u - 1)^2``, ``x + y - 2 sqrt(x) sqrt(y)`` is
        ``(u - v)^2``). ``0 <= F^2`` is a theorem, given to the sign tactic as a fact: with
        ``sqrt(x)^2 = x`` in the context it closes such a leaf by ``lra``."""
        num = sp.fraction(sp.together(form))[0]
        roots = {}
        for u in self.abst.sqrt_atoms():
            x = self.abst.atom_of[u].base
            if u in num.free_symbols and isinstance(x, sp.Symbol) and x not in roots:
                roots[x] = u
        out = []
        for subs in [{x: u ** 2} for x, u in roots.items()] + ([{x: u ** 2 for x, u in roots.items()}]
                                                              if len(roots) > 1 else []):
            try:
                _c, facs = sp.factor_list(sp.expand(num.xreplace(subs)))
            except sp.PolynomialError:
                continue
            us = {subs[x].base for x in subs}
            out += [f for f, k in facs if k % 2 == 0 and us & f.free_symbols and f not in out]
        return out

    def scaled_hypothesis_tactics(self, aw, bw, op, ctx):
        """The goal ``a < b`` as a hypothesis ``c < d`` times a factor ``m`` (``a - b = m (c - d)``,
        an identity of rational functions): ``dsm_iff_lt`` with ``0 < m`` by ``dsm_pos`` and the
        identity by ``field``. Tried for each hypothesis of the same strictness (a strict one
        also for ``<=``) where ``m`` is a product of powers, positive at the sample point."""
        point = self.apoint()
        out = []
        for rel, h in ctx:
            if not isinstance(rel, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)):
                continue
            x, o, y = norm_rel(rel)
            if op == "<" and o != "<":
                continue
            xw, yw = self.W(x), self.W(y)
            if not (xw - yw).free_symbols & (aw - bw).free_symbols:
                continue
            m = sp.cancel(sp.together((aw - bw) / (xw - yw)))
            if any(isinstance(t, sp.Add) for t in sp.fraction(m)) or m.is_Number and m <= 0:
                continue  # a sum: not a factor dsm_pos can show positive
            try:
                if not point or not sp.N(m.xreplace(point)) > 0:
                    continue
            except TypeError:
                continue
            lem = "dsm_iff_lt" if o == "<" else "dsm_iff_le"
            sides = " ".join(f"({self.pa(e)})" for e in (xw, yw, aw, bw))
            use = f"(proj1 ({lem} {sides} ({self.pa(m)}) 0 ltac:(dsm_pos) ltac:(field; dsm_nz) eq_refl) {h})"
            out.append(f"exact {use}" if o == op else f"apply Rlt_le; exact {use}")
        return out

    def certificate_tactic(self, aw, bw, op, ctx, fresh):
        """Positivstellensatz certificate found by LP (see :func:`algebra.find_certificate`).

        In Coq: assume the negated goal, assert every product of the certificate non-negative
        (or positive) from the hypotheses, assert the certificate identity
        ``sum lam_j * P_j + ... = 0`` (checked by ``field``: the weights are rationals), and let
        ``lra`` combine them into ``0 < 0``."""
        goal = sp.together(bw - aw)
        gnum, gden = sp.fraction(goal)
        if not gden.is_Number:
            return None
        gens = []   # (poly, strict, text)
        for rel, _h in ctx:
            if not isinstance(rel, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)):
                continue
            x, o, y = norm_rel(rel)
            xw, yw = self.W(x), self.W(y)
            g = sp.together(yw - xw)
            if not sp.fraction(g)[1].is_Number:
                continue
            gens.append((sp.expand(g), o == "<", f"({self.pa(yw)} - {self.pa(xw)})"))
        # keep the generators connected to the goal through shared symbols (a smaller LP and a
        # certificate that does not wander through unrelated parameters)
        present = set(gnum.free_symbols)
        grew = True
        while grew:
            grew = False
            for g, _, _ in gens:
                fs = g.free_symbols
                if fs & present and not fs <= present:
                    present |= fs
                    grew = True
        gens = [x for x in gens if x[0].free_symbols & present]
        for u, kind in self.abst.kind.items():
            if u not in present:
                continue
            if kind == "sqrt":
                gens.append((u, False, self.pa(u)))
            elif kind in ("pi",):
                gens.append((u, True, "PI"))
            elif kind == "abs":
                gens.append((u, False, self.pa(u)))
        neg = sp.expand(aw - bw)
        gens.append((neg, op == "<=", f"({self.pa(aw)} - {self.pa(bw)})"))
        rels, rel_lines = self.relations([aw, bw] + [g for g, _, _ in gens], ctx, fresh)
        try:
            cert = A.find_certificate([(g, st) for g, st, _ in gens], [r.poly for r in rels])
        except (sp.PolynomialError, ValueError, ZeroDivisionError):
            cert = None
        if cert is None:
            return None
        hneg = fresh("Hneg")
        lines = ["apply Rnot_le_lt" if op == "<" else "apply Rnot_lt_le", f"intro {hneg}"]
        lines += rel_lines
        terms = []
        for lam, combo in cert.products:
            if combo[0] == "sq":
                mt = self.pa(combo[1])
                prod = f"{mt} * {mt}"
                lines.append(f"assert ({fresh('Hcp')} : 0 <= {prod}) by (apply Rle_0_sqr)")
            else:
                prod = " * ".join(gens[i][2] for i in combo)
                rel_s = "<" if all(gens[i][1] for i in combo) else "<="
                lines.append(f"assert ({fresh('Hcp')} : 0 {rel_s} {prod}) by (dsm_prod)")
            terms.append(f"{self.pa(sp.Rational(lam))} * ({prod})")
        for k, t in cert.multipliers:
            r = rels[k]
            tt = self.pa(sp.expand(t * r.scale))
            lines.append(f"assert ({fresh('Hce')} : ({tt}) * {r.text} = 0) by"
                         f" (rewrite {r.proof}; first [ring | field])")
            terms.append(f"({tt}) * {r.text}")
        if cert.constant != 0:
            terms.append(self.pa(sp.Rational(cert.constant)))
        lines.append(f"assert ({fresh('Hcert')} : {' + '.join(terms)} = 0) by (field)")
        lines.append("lra")
        return _seq(lines)
