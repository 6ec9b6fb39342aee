"""Printed parameter values checked against the conditions the paper states (kind ``assignment``).

An example section prints the values of its design ("we set ``k = -20``", ``T \\in \\{0.05,
0.5\\}``, ``c = 0.9 k = 18``) and the paper has stated, elsewhere, the conditions a design must
meet (``k < 0``, a stability condition in a labelled display, ``d \\neq 0``) and that a model's
polynomial must be Hurwitz.  The claim: every point the printed values give meets every
condition.

* ``at`` and ``given`` (an array of further locations, each of the forms of ``at``) hold the
  printed assignments, read from the paper: ``x = v``, ``x \\in \\{v_1, v_2\\}`` (one point per
  value), or a chain ``x = e_1 = e_2`` (each form after ``x`` is one *reading* of ``x``, a form
  holding other assigned symbols evaluated at their values); ``readings = { x = ['LaTeX', ...] }``
  adds readings the printed text also supports (a corrected form, say).  The points are every
  combination of the values and readings of the symbols.
* ``conditions``: an array, each a location of the paper (``{ label = "eq:stab" }``,
  ``{ after = ..., math = 'f < 0' }``: read from the paper, so an edit of the paper is seen) or a
  LaTeX string; ``hurwitz``: an array of ``{ model = "m", polynomial = "loop" | "sliding" |
  "manifold" }`` (:mod:`.hurwitz`), the model's polynomial at the point decided Hurwitz by its
  Routh-Hurwitz conditions, evaluated exactly.

Every value is an exact rational, so each condition at each point is decided by exact
evaluation: VERIFIED when all hold at every point, REFUTED naming the first point and the
condition that fails there, UNDECIDED when a condition keeps a symbol no assignment fixes (naming
it).  The symbols' declared signs and the paper's standing assumptions (``[paper] assume``) are
conditions too: a printed value outside them (``d = 0`` for a ``d`` declared nonzero) refutes
the claim, naming the declaration.
"""

from __future__ import annotations

import functools
import itertools

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from .compiled import Compiled, declared_symbol, no_undefined
from .locate import anchor_for, locate
from .schema import ClaimsFileError, check_location, expect, show

_SIGNS = {"positive": lambda v: v > 0, "negative": lambda v: v < 0, "nonzero": lambda v: sp.Ne(v, 0),
          "nonnegative": lambda v: v >= 0, "nonpositive": lambda v: v <= 0}


def _locate_more(ctx, cid, key, k, at, where):
    """A further location of the claim (``given[k]``, ``conditions[k]``), found like ``at``."""
    at = check_location(at, f"{where}.{key}[{k}]")
    name = f"{cid}#{key}{k}"
    a = anchor_for(at)
    if a is not None:
        ctx.doc.anchors[name] = a
    return locate(ctx.doc, ctx.notation, name, at)


def _assignments(chains, where, out):
    """``symbol -> [(label, expression)]`` from the printed chains (into ``out``)."""
    for ch in chains:
        lhs = ch.parts[0]
        if not isinstance(lhs, sp.Symbol) or len(ch.parts) < 2:
            raise ClaimsFileError(f"{where}: {show(sp.sstr(ch.parts[0]))} is not an assigned symbol "
                                  "(print x = value, x \\in \\{...\\} or x = form = value)")
        if lhs in out:
            raise ClaimsFileError(f"{where}: {lhs} is assigned twice")
        if ch.relations == ["\\in"]:
            vals = ch.parts[1]
            if not isinstance(vals, sp.FiniteSet):
                raise ClaimsFileError(f"{where}: {lhs} \\in {show(sp.sstr(vals))} is not a finite set")
            out[lhs] = [(f"{lhs} = {sp.sstr(v)}", v) for v in sorted(vals, key=sp.default_sort_key)]
        elif all(r == "=" for r in ch.relations):
            out[lhs] = [(f"{lhs} = {sp.sstr(p)}", p) for p in ch.parts[1:]]
        else:
            raise ClaimsFileError(f"{where}: {show(' '.join(ch.relations))} is not an assignment")
        for _, v in out[lhs]:
            if v.has(lhs):
                raise ClaimsFileError(f"{where}: a reading of {lhs} holds {lhs} itself")
    return out


def _frozen(rel, point):
    """``rel`` at the point with its sides evaluated and the relation not (``-396/5 < 0``), for
    the derived statement a kernel can check; None for a formula other than relations joined by
    ``and``."""
    if isinstance(rel, sp.core.relational.Relational):
        return rel.func(rel.lhs.xreplace(point), rel.rhs.xreplace(point), evaluate=False)
    if isinstance(rel, sp.And):
        parts = [_frozen(a, point) for a in rel.args]
        return None if None in parts else sp.And(*parts, evaluate=False)
    return None


@functools.lru_cache(maxsize=None)
def _generic_hurwitz(n):
    """The Routh-Hurwitz conditions of ``c_n s^n + ... + c_0`` as ``(coefficients, [e > 0])``."""
    from ...analysis.stability.routh import hurwitz_conditions

    s, cs = sp.Dummy("s"), sp.symbols(f"c0:{n + 1}", cls=sp.Dummy)
    return cs, hurwitz_conditions(sum(c * s**k for k, c in enumerate(cs)), s)


def _resolve(point, where):
    """The point with every assigned symbol inside another's reading replaced by its value."""
    for _ in range(len(point) + 1):
        new = {x: sp.expand(v.xreplace(point)) for x, v in point.items()}
        if new == point:
            return point
        point = new
    raise ClaimsFileError(f"{where}: the assignments refer to each other in a cycle")


class _Assignment:
    def __init__(self, c, ctx, loc, where):
        self.c, self.where, self.N = c, where, ctx.notation
        values = _assignments(loc.chains, where, {})
        given = c.get("given", [])
        expect(given, (list,), f"{where}.given")
        for k, at in enumerate(given):
            _assignments(_locate_more(ctx, c["id"], "given", k, at, where).chains, f"{where}.given[{k}]", values)
        self._more_readings(ctx, values)
        self.values = values
        self.conditions = self._conditions(ctx)
        self.polys = self._polynomials(ctx)
        if not self.conditions and not self.polys:
            raise ClaimsFileError(f"{where}: give conditions or hurwitz (what the values must meet)")
        self.paper_assume = [self.N.expr(t, f"paper.assume[{k}]") for k, t in enumerate(ctx.spec.assume)]

    def _more_readings(self, ctx, values):
        extra = self.c.get("readings", {})
        expect(extra, (dict,), f"{self.where}.readings")
        for name, texts in extra.items():
            sym = declared_symbol(ctx, name, f"{self.where}.readings")
            if sym not in values:
                raise ClaimsFileError(f"{self.where}.readings.{name}: {name} is not assigned at the locations")
            expect(texts, (list,), f"{self.where}.readings.{name}")
            for j, t in enumerate(texts):
                expect(t, (str,), f"{self.where}.readings.{name}[{j}]")
                e = self.N.expr(t, f"{self.where}.readings.{name}[{j}]")
                values[sym].append((f"{name} = {sp.sstr(e)} (reading {t})", e))

    def _conditions(self, ctx):
        conds = self.c.get("conditions", [])
        expect(conds, (list,), f"{self.where}.conditions")
        out = []
        for k, cd in enumerate(conds):
            w = f"{self.where}.conditions[{k}]"
            if isinstance(cd, str):
                out.append((cd, self.N.expr(cd, w)))
                continue
            expect(cd, (dict,), w)
            loc = _locate_more(ctx, self.c["id"], "conditions", k, cd, self.where)
            rel = sp.And(*[ch.statement() for ch in loc.chains])
            out.append((loc.latex.split("\\label")[0].strip(), rel))
        for text, rel in out:
            no_undefined(rel, self.where, self.N.functions)
            if not isinstance(rel, (sp.core.relational.Relational, sp.logic.boolalg.BooleanFunction)):
                raise ClaimsFileError(f"{self.where}.conditions: {show(text)} is not a condition (a relation)")
        return out

    def _polynomials(self, ctx):
        from ...analysis.stability.polynomials import POLYNOMIALS

        hs = self.c.get("hurwitz", [])
        expect(hs, (list,), f"{self.where}.hurwitz")
        out = []
        for k, h in enumerate(hs):
            w = f"{self.where}.hurwitz[{k}]"
            expect(h, (dict,), w)
            if set(h) - {"model", "polynomial"} or "model" not in h:
                raise ClaimsFileError(f"{w}: give model (and polynomial), not {show(sorted(h))}")
            if h["model"] not in ctx.models:
                raise ClaimsFileError(f"{w}.model: no model named {show(h['model'])}")
            which = h.get("polynomial", "loop")
            if which not in POLYNOMIALS:
                raise ClaimsFileError(f"{w}.polynomial: {show(which)} is not one of {', '.join(POLYNOMIALS)}")
            out.append((ctx.models[h["model"]], which))
        return out

    def points(self):
        syms = list(self.values)
        for combo in itertools.product(*(self.values[x] for x in syms)):
            point = {x: self.N.expand(v, self.where) for x, (_, v) in zip(syms, combo)}
            point = _resolve(point, self.where)
            yield ", ".join(lab for lab, _ in combo), point

    def decide(self, ctx_):
        rows, failed, frozen = {}, None, []
        for name, point in self.points():
            checks = self._declared(point)
            conds = [(text, self.N.expand(rel, self.where)) for text, rel in self.conditions]
            frozen += [_frozen(rel, point) for _, rel in conds]
            checks += [(text, rel.xreplace(point)) for text, rel in conds] + self._hurwitz_at(point, frozen)
            row = {}
            for text, val in checks:
                if val is not None and not isinstance(val, sp.logic.boolalg.BooleanAtom):
                    val = sp.simplify(val)
                if val is None:
                    return Outcome(UNDECIDED, "exact rational evaluation", why=f"at {name}: {text}")
                if val not in (sp.true, sp.false):
                    left = sorted(x.name for x in getattr(val, "free_symbols", ()))
                    return Outcome(UNDECIDED, "exact rational evaluation",
                                   why=f"at {name}: {text} keeps {', '.join(left) or sp.sstr(val)}, "
                                       "which no assignment fixes")
                row[text] = bool(val)
                if val is sp.false and failed is None:
                    failed = (name, text, point)
            rows[name] = row
        extra = {"cases": rows}
        if failed is not None:
            name, text, point = failed
            return Outcome(REFUTED, "exact rational evaluation", None, None,
                           counterexample={x.name: str(v) for x, v in point.items()},
                           why=f"at {name}: {text} fails", extra=extra)
        # every condition at every point, each side evaluated: what the evaluation decided
        derived = None if None in frozen else sp.And(*frozen, evaluate=False)
        return Outcome(VERIFIED, "exact rational evaluation", None, derived, why=(
            f"{len(rows)} point(s), each meeting {len(self.conditions) + len(self.polys)} condition(s)"),
            extra=extra)

    def _declared(self, point):
        """The declared signs of the assigned symbols and the paper's assumptions, at the point."""
        out = [(f"{x} {word}, as declared", test(v)) for x, v in point.items()
               for word, test in _SIGNS.items() if getattr(x, f"is_{word}")]
        return out + [(f"the paper's assumption {sp.sstr(a)}", self.N.expand(a, self.where).xreplace(point))
                      for a in self.paper_assume]

    def _hurwitz_at(self, point, frozen):
        """``(text, holds)`` per model polynomial at the point; its conditions, each side
        evaluated, into ``frozen`` (None where there are none)."""
        from ...analysis.stability.polynomials import model_polynomial

        out = []
        for pm, which in self.polys:
            s = self.N.laplace
            sym = pm.memo(("hurwitz", which), lambda: model_polynomial(pm, which, s))
            text = f"{which} polynomial of {pm.name} Hurwitz"
            P = sp.Poly(sp.expand(sym.xreplace(point)), s)
            if P.free_symbols - {s}:
                left = ", ".join(sorted(x.name for x in P.free_symbols - {s}))
                out.append((f"{text}: the polynomial keeps {left}, which no assignment fixes", None))
                frozen.append(None)
                continue
            if P.degree() != sp.Poly(sym, s).degree():
                out.append((f"{text}: its leading coefficient vanishes at the point", None))
                frozen.append(None)
                continue
            cs, generic = _generic_hurwitz(P.degree()) if P.degree() > 0 else ((), [])
            at = dict(zip(cs, reversed(P.all_coeffs())))
            conds = [sp.StrictGreaterThan(sp.cancel((g.lhs - g.rhs).xreplace(at)), 0, evaluate=False)
                     for g in generic]
            frozen += conds
            out.append((f"{text} ({sp.sstr(P.as_expr())})", sp.And(*[c.func(*c.args) for c in conds])))
        return out


def assignment(c, ctx, loc, where, assume):
    """Compile an ``assignment`` claim (see the module docstring)."""
    if c.get("assume"):
        raise ClaimsFileError(f"{where}.assume: an assignment is checked at its printed values; "
                              "state what they must meet as conditions")
    claim = _Assignment(c, ctx, loc, where)
    names = ", ".join(x.name for x in claim.values)
    return Compiled(claim.decide, f"the printed values of {names} against the stated conditions")
