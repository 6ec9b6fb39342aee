"""From a SymPy statement and assumptions to the reduced problem both methods decide.

Steps, each recorded as a reduction ``(kind, from, to, side_conditions)``:

1. ``float-to-rational``: Floats become the Rationals of their decimal text.
2. ``symbol-assumption``: a symbol declared ``positive=True`` adds ``x > 0`` to the domain, etc.
3. ``substitute``: an assumption ``Eq(h, -1)`` (a symbol equal to an expression free of it)
   is substituted everywhere.
4. ``abs-sign-definite`` / ``max-min-sign-definite``: ``Abs(u)`` with the sign of ``u`` fixed by
   the bounds of the domain becomes ``u`` or ``-u``; likewise ``Max``/``Min``.
5. ``sign-definite-factors``: every relation ``lhs op rhs`` becomes ``e op 0`` with
   ``e = lhs - rhs = c * prod f_i^(n_i) / prod f_i^(d_i)`` (irreducible ``f_i`` over the
   generators, no cancellation between numerator and denominator).  A factor whose sign is fixed
   on the domain is dropped (flipping the relation when negative) when it is a constant, a
   radical or other non-polynomial piece, a pure denominator, an even power, or a lone symbol
   that appears nowhere else (a parameter such as ``K`` or ``tau``).  Polynomial numerator
   factors of the remaining variables are kept even when their sign is fixed: deciding them is
   the methods' job.  A relation whose factors are all dropped is decided (``True``/``False``);
   one that changed only by ``lhs - rhs``, factoring and positive rational constants is recorded
   as ``normalize``; a numerator that is identically 0 (``identically-zero``) leaves the
   relation decided where it is defined.
6. ``eliminate-parameters``: symbols left in no relation (``K``, ``tau``) leave the problem, with
   their one-variable bounds; at most two variables may remain.

Signs are fixed by exact interval bounds (:class:`~dsm_symbolic.decision.prover.numbers.Bound`) derived
from the symbol assumptions and the one-variable bounds among the assumptions
(``q < 0``, ``0 < r < 1``), so every side condition is a one-line consequence of them.
"""

from __future__ import annotations

import sympy as sp

from ...errors import ProverError
from . import logic as L
from .exprs import (
    FLIP,
    OP_SIGNS,
    RELATIONS,
    GenRing,
    check_expression,
    collect_generators,
    rationalize_floats,
)
from .facts import Facts
from .numbers import INF, Bound, Undefined, constant_sign, to_fraction
from .problem import Atom, Factor, Problem, Reduction, make_relation

MAX_VARIABLES = 2


def relation_of_sign(e, s):
    if s > 0:
        return sp.StrictGreaterThan(e, 0, evaluate=False)
    return sp.StrictLessThan(e, 0, evaluate=False)


# ----------------------------------------------------------------------------- the pipeline


def _flatten_assumptions(assumptions):
    out = []
    for a in assumptions:
        if a is True or a is sp.true:
            continue
        if isinstance(a, sp.And):
            out.extend(_flatten_assumptions(a.args))
        elif isinstance(a, bool) or isinstance(a, sp.logic.boolalg.Boolean):
            out.append(sp.false if a is False else a)
        else:
            raise ProverError(f"assumption {a!r} is not a SymPy relation or Boolean")
    return out


def _relations(b):
    if isinstance(b, sp.core.relational.Relational):
        yield b
    elif isinstance(b, sp.logic.boolalg.Boolean) and b.args:
        for a in b.args:
            if isinstance(a, sp.logic.boolalg.Boolean):
                yield from _relations(a)


def _check_boolean(b, where):
    if isinstance(b, sp.core.relational.Relational):
        if type(b) not in RELATIONS:
            raise ProverError(f"unsupported relation {type(b).__name__} in {where}")
        check_expression(b.lhs, where)
        check_expression(b.rhs, where)
        return
    if b in (sp.true, sp.false):
        return
    if isinstance(b, (sp.And, sp.Or, sp.Not, sp.Implies, sp.Equivalent, sp.Xor, sp.ITE)):
        for a in b.args:
            _check_boolean(a, where)
        return
    if isinstance(b, sp.Symbol):
        raise ProverError(f"Boolean symbol {b} in {where}: the prover needs relations between real expressions")
    name = getattr(getattr(b, "func", None), "__name__", type(b).__name__)
    raise ProverError(f"unsupported function {name} in {where}")


def _symbol_assumptions(symbols):
    out = []
    for s in sorted(symbols, key=lambda x: x.name):
        if s.is_integer or s.is_rational:
            kind = "integer" if s.is_integer else "rational"
            raise ProverError(f"symbol {s} is declared {kind}; the prover decides real variables only")
        if s.is_real is False:
            raise ProverError(f"symbol {s} is declared non-real; the prover decides real variables only")
        kw = {"evaluate": False}
        if s.is_positive:
            out.append(sp.StrictGreaterThan(s, 0, **kw))
        elif s.is_negative:
            out.append(sp.StrictLessThan(s, 0, **kw))
        else:
            if s.is_nonnegative:
                out.append(sp.GreaterThan(s, 0, **kw))
            elif s.is_nonpositive:
                out.append(sp.LessThan(s, 0, **kw))
            if s.is_nonzero:
                out.append(sp.Unequality(s, 0, **kw))
    return out


def _simple_bound(rel):
    """``(symbol, Bound or 'nonzero')`` for a one-variable linear relation with rational data."""
    op = RELATIONS.get(type(rel))
    if op is None or op == "==":
        return None
    e = rel.lhs - rel.rhs
    syms = e.free_symbols
    if len(syms) != 1:
        return None
    (s,) = syms
    if e.has(sp.pi, sp.E, sp.gamma):
        return None
    try:
        p = sp.Poly(e, s, domain="QQ")
    except (sp.PolynomialError, sp.CoercionFailed, sp.GeneratorsNeeded):
        return None
    if p.degree() != 1:
        return None
    a, b = p.all_coeffs()
    c = to_fraction(-b / a)
    if a < 0:
        op = FLIP[op]
    if op == "!=":
        return (s, "nonzero") if c == 0 else None
    if op == "<":
        return s, Bound(-INF, c, True, True)
    if op == "<=":
        return s, Bound(-INF, c, True, False)
    if op == ">":
        return s, Bound(c, INF, True, True)
    return s, Bound(c, INF, False, True)


def _reduce_piecewise(e, facts: Facts, reductions, where):
    """Replace Abs/Max/Min whose branch is fixed by the bounds (innermost first)."""
    if e.is_Atom:
        return e
    args = [_reduce_piecewise(a, facts, reductions, where) for a in e.args]
    if any(a is not b for a, b in zip(args, e.args)):
        e = e.func(*args)
    if isinstance(e, sp.Abs):
        u = e.args[0]
        s = facts.sign(u)
        if s is not None:
            new = u if s > 0 else -u
            reductions.append(Reduction("abs-sign-definite", e, new, (relation_of_sign(u, s),)))
            return new
        return e
    if isinstance(e, (sp.Max, sp.Min)) and len(e.args) == 2:
        a, b = e.args
        s = facts.sign(a - b)
        if s is not None:
            bigger, smaller = (a, b) if s > 0 else (b, a)
            new = bigger if isinstance(e, sp.Max) else smaller
            reductions.append(Reduction("max-min-sign-definite", e, new,
                                        (relation_of_sign(a - b, s),)))
            return new
    return e


class _Builder:
    def __init__(self, ring: GenRing, facts: Facts, variables):
        self.ring = ring
        self.facts = facts
        self.variables = variables
        self.var_index = frozenset(range(len(variables)))
        self.factors: list[Factor] = []
        self.by_key: dict = {}
        self.raw_atoms: list = []  # (relation, op, const, {fid: [num, den]}, is_bound)

    def factor_id(self, poly) -> int:
        key = str(poly)
        fid = self.by_key.get(key)
        if fid is not None:
            return fid
        expr = self.ring.to_sympy(poly)
        used = self.ring.used(poly)
        polynomial = used <= self.var_index
        b = self.facts.poly_bound(self.ring, poly)
        sign = b.sign()
        if not polynomial and sign is None:
            sign = self.facts.of(expr).sign()
        if sign is None and not expr.free_symbols:
            # a constant such as 1 + sqrt(2) - sqrt(3 + 2 sqrt(2)): decided exactly (it may be 0)
            try:
                sign = constant_sign(expr)
            except Undefined:
                sign = None
        fid = len(self.factors)
        self.factors.append(Factor(fid, poly, expr, frozenset(expr.free_symbols), polynomial, sign))
        self.by_key[key] = fid
        return fid

    def raw_atom(self, rel, is_bound=False):
        op = RELATIONS[type(rel)]
        e = rel.lhs - rel.rhs
        n, d = self.ring.to_ratfunc(e)
        mults: dict[int, list] = {}
        const = 0
        if not n.is_zero():
            cn, fn = n.factor()
            const = 1 if cn > 0 else -1
            fids = [(self.factor_id(f), int(m)) for f, m in fn]
            if any(self.factors[fid].sign == 0 for fid, _m in fids):
                const = 0  # a factor that is the constant 0: the numerator vanishes identically
            else:
                for fid, m in fids:
                    mults.setdefault(fid, [0, 0])[0] += m
        cd, fd = d.factor()
        if cd < 0:
            const = -const
        for f, m in fd:
            mults.setdefault(self.factor_id(f), [0, 0])[1] += int(m)
        self.raw_atoms.append((rel, op, const, mults, is_bound))
        return len(self.raw_atoms) - 1


def build_problem(statement, assumptions=(), max_variables=MAX_VARIABLES) -> Problem:
    """Validate, reduce and factor ``statement`` under ``assumptions``; more than
    ``max_variables`` remaining variables (None: any number) raise :class:`ProverError`."""
    if isinstance(statement, bool):
        statement = sp.true if statement else sp.false
    if not isinstance(statement, sp.logic.boolalg.Boolean):
        raise ProverError(f"statement {statement!r} is not a SymPy relation or Boolean")
    if isinstance(assumptions, sp.Basic):
        assumptions = (assumptions,)
    original_statement = statement
    hyps = _flatten_assumptions(list(assumptions))
    original_assumptions = tuple(hyps)
    reductions: list[Reduction] = []

    # 1. floats
    statement, hyps = _rationalize(statement, hyps, reductions)
    _check_boolean(statement, "the statement")
    for h in hyps:
        _check_boolean(h, f"the assumption {h}")

    # 2. symbol assumptions
    symbols = set(statement.free_symbols).union(*[h.free_symbols for h in hyps]) if hyps else set(statement.free_symbols)
    sym_hyps = _symbol_assumptions(symbols)
    for h in sym_hyps:
        reductions.append(Reduction("symbol-assumption", h.lhs, h))
    hyps = sym_hyps + hyps

    # 3. substitutions Eq(symbol, expression free of it)
    statement, hyps, substitutions = _substitute_equalities(statement, hyps, reductions)
    hyps = [h for h in hyps if h is not sp.true]
    vacuous = any(h is sp.false for h in hyps)

    # simple bounds
    bounds, nonzero, bound_rels, other_hyps = _split_bounds(hyps)
    facts = Facts(bounds, nonzero)
    if any(b.is_empty() for b in bounds.values()):
        vacuous = True

    # 4. Abs / Max / Min with a fixed branch
    statement = _map_relations(statement, lambda r: _reduce_relation(r, facts, reductions))
    other_hyps = [_map_relations(h, lambda r: _reduce_relation(r, facts, reductions)) for h in other_hyps]

    # 5. the generator ring over every relation
    all_syms, ring, builder, st_formula, hy_formulas, bound_ids = _raw_formulas(
        statement, other_hyps, bound_rels, facts)

    # 6. which sign-fixed factors to drop
    factors = builder.factors
    atoms, atom_formula = _reduce_atoms(builder, reductions)

    def resolve(leaf):
        return atom_formula[leaf[1]]

    st_formula = L.substitute(st_formula, resolve)
    hyp_formula = L.AND(*[L.substitute(h, resolve) for h in hy_formulas])

    # 7. the remaining variables
    variables, used = _remaining_variables(st_formula, hyp_formula, atoms, factors, max_variables)
    bound_parts = [atom_formula[bound_ids[h]] for s, h in bound_rels if s in used]
    eliminated, empty = _eliminated(all_syms, used, substitutions, bounds)
    vacuous = vacuous or empty
    var_bounds = {v: bounds.get(v, Bound()) for v in variables}
    if eliminated:
        elim = tuple(sorted(eliminated, key=lambda x: x.name))
        reductions.append(Reduction("eliminate-parameters", sp.Tuple(*elim), sp.Tuple(*variables),
                                    tuple(h for s, h in bound_rels if s in eliminated)))

    clamp = _clamped_radicands(factors, facts)
    is_identity = _is_identity_statement(statement)
    return Problem(
        variables=variables, ring=ring, factors=factors, atoms=atoms, statement=st_formula,
        hypotheses=hyp_formula, bound_formula=L.AND(*bound_parts), bounds=var_bounds,
        nonzero=nonzero, reductions=reductions, original_statement=original_statement,
        original_assumptions=original_assumptions, substitutions=substitutions,
        eliminated=eliminated, is_identity=is_identity, vacuous=vacuous, clamp=frozenset(clamp))


def _rationalize(statement, hyps, reductions):
    """Step 1: Floats become the Rationals of their decimal text."""
    new_st = rationalize_floats(statement)
    if new_st != statement:
        reductions.append(Reduction("float-to-rational", statement, new_st))
        statement = new_st
    new_h = []
    for h in hyps:
        h2 = rationalize_floats(h)
        if h2 != h:
            reductions.append(Reduction("float-to-rational", h, h2))
        new_h.append(h2)
    return statement, new_h


def _substitute_equalities(statement, hyps, reductions):
    """Step 3: each assumption ``Eq(s, v)`` with ``s`` a symbol free in ``v`` is substituted."""
    substitutions: dict = {}
    changed = True
    while changed:
        changed = False
        for h in hyps:
            if isinstance(h, sp.Equality):
                for s, v in ((h.lhs, h.rhs), (h.rhs, h.lhs)):
                    if s.is_Symbol and s not in v.free_symbols and s not in substitutions:
                        rep = {s: v}
                        new_statement = statement.xreplace(rep)
                        reductions.append(Reduction("substitute", statement, new_statement, (h,)))
                        statement = new_statement
                        hyps = [x.xreplace(rep) for x in hyps if x is not h]
                        substitutions = {k: e.xreplace(rep) for k, e in substitutions.items()}
                        substitutions[s] = v
                        changed = True
                        break
                if changed:
                    break
    return statement, hyps, substitutions


def _split_bounds(hyps):
    """The one-variable bounds among ``hyps`` apart from the other assumptions."""
    bounds: dict = {}
    nonzero = set()
    bound_rels = []
    other_hyps = []
    for h in hyps:
        sb = _simple_bound(h) if isinstance(h, sp.core.relational.Relational) else None
        if sb is None:
            other_hyps.append(h)
            continue
        s, b = sb
        bound_rels.append((s, h))
        if b == "nonzero":
            nonzero.add(s)
        else:
            bounds[s] = bounds[s].intersect(b) if s in bounds else b
    return bounds, frozenset(nonzero), bound_rels, other_hyps


def _raw_formulas(statement, other_hyps, bound_rels, facts):
    """Step 5: the ring of every relation's generators, and the formulas over raw atoms."""
    all_rels = list(_relations(statement))
    for h in other_hyps:
        all_rels.extend(_relations(h))
    all_rels.extend(h for _, h in bound_rels)
    all_syms = sorted(set().union(*[r.free_symbols for r in all_rels]) if all_rels else set(),
                      key=lambda x: x.name)
    gens = collect_generators([r.lhs - r.rhs for r in all_rels], all_syms)
    ring = GenRing(gens)
    builder = _Builder(ring, facts, all_syms)

    st_raw = {}
    st_formula = L.from_sympy(statement, lambda r: ("raw", st_raw.setdefault(r, builder.raw_atom(r))))
    hy_formulas = [L.from_sympy(h, lambda r: ("raw", st_raw.setdefault(r, builder.raw_atom(r)))) for h in other_hyps]
    bound_ids = {}
    for s, h in bound_rels:
        bound_ids[h] = builder.raw_atom(h, is_bound=True)
    return all_syms, ring, builder, st_formula, hy_formulas, bound_ids


def _base_droppable(f: Factor, num, den):
    if not f.sign:  # unknown, or the constant 0 (in a denominator: undefined everywhere)
        return False
    return (not f.symbols) or (not f.polynomial) or num == 0 or (num + den) % 2 == 0


def _lone_symbol(f: Factor):
    return f.polynomial and f.expr.is_Symbol


def _core_symbols(builder):
    """The symbols of the factors that stay in some relation other than a bound."""
    factors = builder.factors
    core = set()
    for rel, op, const, mults, is_bound in builder.raw_atoms:
        if is_bound:
            continue
        for fid, (num, den) in mults.items():
            f = factors[fid]
            if _base_droppable(f, num, den):
                continue
            if _lone_symbol(f) and f.sign is not None:
                continue
            core |= f.symbols
    return core


def _reduce_atoms(builder, reductions):
    """Step 6: each raw atom without its droppable factors: an Atom, or decided."""
    core = _core_symbols(builder)

    def droppable(f, num, den):
        if _base_droppable(f, num, den):
            return True
        return _lone_symbol(f) and bool(f.sign) and not (f.symbols & core)

    atoms: list[Atom] = []
    atom_formula: dict[int, tuple] = {}
    for i, raw in enumerate(builder.raw_atoms):
        atom_formula[i] = _reduce_atom(raw, builder.factors, droppable, atoms, reductions)
    return atoms, atom_formula


def _reduce_atom(raw, factors, droppable, atoms, reductions):
    """The formula of one raw atom (appending its Atom to ``atoms`` when one is left)."""
    rel, op, const, mults, is_bound = raw
    kept = []
    side = []
    for fid in sorted(mults):
        num, den = mults[fid]
        f = factors[fid]
        if not is_bound and droppable(f, num, den):
            if (num + den) % 2 == 1 and f.sign < 0:
                const = -const
            if f.symbols or f.expr.has(sp.pi, sp.E, sp.gamma) or not f.expr.is_Rational:
                side.append(relation_of_sign(f.expr, f.sign))
            continue
        kept.append((fid, num, den))
    if const < 0:
        op = FLIP[op]
        const = 1
    red_expr = sp.Mul(*[factors[fid].expr ** (num - den) for fid, num, den in kept]) if const else sp.Integer(0)
    if not kept and const != 0:
        value = const in OP_SIGNS[op]
        formula = L.TRUE if value else L.FALSE
        reductions.append(Reduction("sign-definite-factors", rel, sp.true if value else sp.false, tuple(side)))
    elif not kept and const == 0:
        value = 0 in OP_SIGNS[op]
        formula = L.TRUE if value else L.FALSE
        reductions.append(Reduction("identically-zero", rel, sp.true if value else sp.false, tuple(side)))
    else:
        atoms.append(Atom(op, const, tuple(kept), red_expr, rel, is_bound))
        formula = ("atom", len(atoms) - 1)
        if not is_bound:
            target = make_relation(red_expr, op)
            if side:
                reductions.append(Reduction("sign-definite-factors", rel, target, tuple(side)))
            elif target != rel and not (isinstance(rel.rhs, sp.Number) and rel.rhs == 0
                                        and target.lhs == rel.lhs and type(target) is type(rel)):
                # lhs - rhs, factored, positive constants dropped: an equivalence on its own
                reductions.append(Reduction("normalize", rel, target, ()))
    return formula


def _remaining_variables(st_formula, hyp_formula, atoms, factors, max_variables):
    """Step 7: the variables left in the reduced formulas (at most ``max_variables``)."""
    used = set()
    for a in _atoms_in(st_formula) | _atoms_in(hyp_formula):
        for fid, _, _ in atoms[a].factors:
            used |= factors[fid].symbols
    variables = tuple(sorted(used, key=lambda x: x.name))
    if max_variables is not None and len(variables) > max_variables:
        names = ", ".join(v.name for v in variables)
        raise ProverError(f"after the reductions the statement has {len(variables)} free variables "
                          f"({names}); the methods exact and interval decide at most {max_variables}")
    return variables, used


def _eliminated(all_syms, used, substitutions, bounds):
    """The parameters in no remaining relation with their bounds, and whether one is empty."""
    eliminated = {}
    empty = False
    for s in all_syms:
        if s not in used and s not in substitutions:
            eliminated[s] = bounds.get(s, Bound())
            if s in bounds and bounds[s].is_empty():
                empty = True
    return eliminated, empty


def _clamped_radicands(factors, facts):
    """Radicands shown >= 0 on the domain (the interval evaluator may clamp them)."""
    clamp = set()
    for f in factors:
        for p in f.expr.atoms(sp.Pow):
            if not p.exp.is_Integer and facts.of(p.base).nonnegative():
                clamp.add(p.base)
    return clamp


def _atoms_in(f) -> set:
    return {leaf[1] for leaf in L.leaves(f) if leaf[0] == "atom"}


def _is_identity_statement(b) -> bool:
    """An equality (or a conjunction of equalities): enclosures cannot prove it."""
    if isinstance(b, sp.Equality):
        return True
    if isinstance(b, sp.And):
        return all(_is_identity_statement(a) for a in b.args)
    return False


def _map_relations(b, fn):
    if isinstance(b, sp.core.relational.Relational):
        return fn(b)
    if isinstance(b, sp.logic.boolalg.Boolean) and b.args and not isinstance(b, sp.Symbol):
        args = [_map_relations(a, fn) for a in b.args]
        if any(x is not y for x, y in zip(args, b.args)):
            return b.func(*args)
    return b


def _reduce_relation(rel, facts, reductions):
    if not rel.has(sp.Abs, sp.Max, sp.Min):
        return rel
    lhs = _reduce_piecewise(rel.lhs, facts, reductions, rel)
    rhs = _reduce_piecewise(rel.rhs, facts, reductions, rel)
    if lhs is rel.lhs and rhs is rel.rhs:
        return rel
    return type(rel)(lhs, rhs)
