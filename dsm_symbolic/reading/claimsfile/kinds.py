"""Claim kinds: each compiles a claim of the file into a decision ``decide(ctx) -> Outcome``.

Compilation reads the paper's side (every location, every LaTeX string) at once, so a label not
in the paper or malformed LaTeX is an error before anything runs; the decision derives the other
side and decides with :mod:`dsm_symbolic.decision.exact.decide` (``equal``, ``holds``, ``prove``,
``rounds_to``).  The kinds of the loops (transfer function, describing function, HB) go through
the dispatch functions of :mod:`.loops`; tables are in :mod:`.tables`.
"""

from __future__ import annotations


import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from . import readings
from .locate import side
from .monotone import monotone
from .valuekind import printed_decimal, short_decimal, value
from .compiled import (Compiled, brief, declared_symbol, explain, no_undefined, squared_sides,
                       undecided_on_no_closed_form)
from .equated import unless_held
from .schema import ClaimsFileError, show


# ------------------------------------------------------------------ algebra


def identity(c, ctx, loc, where, assume):
    from ...decision.exact.decide import equal

    N = ctx.notation
    if "equals" in c:
        paper = no_undefined(side(loc, c, where), where, N.functions)
        derived = no_undefined(N.expr(c["equals"], f"{where}.equals"), where, N.functions)
    else:
        if len(loc.chains) != 1 or loc.chains[0].relations != ["="]:
            raise ClaimsFileError(f"{where}: an identity is one equation a = b (use kind chain for "
                                  "a = b = c, or equals = ...)")
        paper, derived = (no_undefined(p, where, N.functions) for p in loc.chains[0].parts)

    def decide(ctx):
        return explain(equal(N.expand(paper, where), N.expand(derived, where), assume(ctx),
                             why="both sides equal, given the paper's definitions"), "the sides differ")

    return Compiled(decide, f"identity: {loc.latex[:120]}")


def _steps(chain):
    """The steps of a chain: (text, SymPy relation or connective step)."""
    from ..latex.tables import CONNECTIVES

    rels = chain.relations
    if "\\approx" in rels:
        # an approximate value ends the chain: x = \frac{2}{\pi} \approx 0.637
        if rels.index("\\approx") != len(rels) - 1 or any(r in CONNECTIVES for r in rels):
            raise ClaimsFileError("\\approx stands only as the last relation of a chain of equations "
                                  "(x = ... \\approx 0.637): its number is checked to its printed digits")
        if not chain.parts[-1].is_Rational:
            raise ClaimsFileError(f"the right side of \\approx, {show(chain.parts[-1])}, is not a printed number")
        return [(f"{r}", chain.relation(k) if r != "\\approx" else
                 sp.Eq(chain.parts[k], chain.parts[k + 1], evaluate=False), k) for k, r in enumerate(rels)]
    if not any(r in CONNECTIVES for r in rels):
        return [(f"{r}", chain.relation(k), k) for k, r in enumerate(rels)]
    groups, ops, start = [], [], 0
    for k, r in enumerate(rels + [None]):
        if r is None or r in CONNECTIVES:
            groups.append(sp.And(*[chain.relation(j) for j in range(start, k)]))
            if r is not None:
                ops.append((r, k))
            start = k + 1
    out = []
    for (op, k), a, b in zip(ops, groups, groups[1:]):
        step = sp.Implies(a, b) if op == "\\Rightarrow" else sp.Equivalent(a, b)
        out.append((op, step, k))
    return out


def _in_scaled_variables(N, st, A, undecided, one, where):
    """A step the prover leaves open in the original parameters, decided in the paper's scaled
    variables instead (``\\tilde\\omega := \\omega\\tau`` kept as one variable).

    Sound for VERIFIED only: if the step holds for every value of the scaled variable allowed by
    its declaration, and the definition always lands in that set (checked by the prover), then it
    holds for every value of the original parameters.  A refutation in the scaled variable is not
    carried over (the definition may not reach that value): the step stays UNDECIDED."""
    from ...decision.exact.decide import holds

    from ...errors import ProverError

    keep = N.scaled(st)
    if not keep:
        return None
    try:
        out = one(st, tuple(A) + tuple(_declaration(k) for k in keep), keep)
    except ProverError:
        return None
    if out.verdict is not VERIFIED:
        return None
    for k in keep:
        rel = _declaration(k, N.expand(N.definitions[k], where))
        if rel.func(*rel.args) is sp.true:  # SymPy's assumptions: a product of positive symbols
            continue
        try:
            dom = holds(rel, A)
        except ProverError:
            return None
        if dom.verdict is not VERIFIED:
            return None
    out.method = (f"{out.method}; in the scaled variable(s) {', '.join(sorted(x.name for x in keep))}, "
                  "whose definitions stay in their declared domain")[:200]
    return out


def _declaration(sym, value=None):
    """The declared sign of ``sym`` as a relation (of ``value``, default ``sym``)."""
    v = sym if value is None else value
    if sym.is_positive:
        return sp.StrictGreaterThan(v, 0, evaluate=False)
    if sym.is_negative:
        return sp.StrictLessThan(v, 0, evaluate=False)
    if sym.is_nonnegative:
        return sp.GreaterThan(v, 0, evaluate=False)
    if sym.is_nonpositive:
        return sp.LessThan(v, 0, evaluate=False)
    return sp.Ne(v, 0, evaluate=False)


def chain(c, ctx, loc, where, assume):
    from ...decision.exact.decide import equal, holds
    from .charts import conclusion_step, decide as in_chart, limits
    from .quantities import compile_derive

    N = ctx.notation
    if len(loc.chains) != 1:
        raise ClaimsFileError(f"{where}: the location holds {len(loc.chains)} equations; pick one with at.row")
    ch = loc.chains[0]
    if not ch.relations:
        raise ClaimsFileError(f"{where}: no relation in {show(loc.latex)}")
    for p in ch.parts:
        no_undefined(p, where, N.functions)
    try:
        steps = _steps(ch) + conclusion_step(c, ch, where)
    except ClaimsFileError as exc:
        raise ClaimsFileError(f"{where}: {exc}") from None
    local = compile_derive(c, ctx, where)
    approx = printed_decimal(loc.latex, ch.parts[-1], where) if ch.relations[-1] == "\\approx" else None

    def one(st, A, keep=()):
        st = N.expand(limits(N, st, where), where, keep=keep)
        if isinstance(st, sp.Equality):
            # the later side is the claim, the earlier one what the chain has so far
            return equal(st.rhs, st.lhs, A)
        return holds(st, A)

    paper = ctx  # the compiled file (decide's argument is the run's context)

    def run(todo, A):
        """``(failed, done)``: the first step of ``todo`` that is not VERIFIED (None if all are)
        and the outcomes of those decided before it."""
        from ...errors import ProverError

        done = []
        for n, (rel, printed, k) in todo:
            st = local(printed)
            if rel == "\\approx":
                out = _approx_step(N, st.lhs, approx, where)
                done.append(out)
                if out.verdict is not VERIFIED:
                    out.why = f"step {n} of {len(steps)} (\\approx {approx}) is {out.verdict}: {out.why}"
                    out.extra = {"step": n, "steps": len(steps)}
                    return out, done
                continue
            # sides with radicals, both positive: their squares first (fewer variables reach the
            # decision procedures, which can spend their whole time limit on the radicals)
            out = squared_sides(N.expand(limits(N, st, where), where), A, st)
            if out is None:
                try:
                    out = (None if isinstance(st, sp.Equality) else
                           in_chart(N, N.expand(limits(N, st, where), where), A, printed, holds)) or one(st, A)
                except ProverError as exc:  # e.g. three parameters: the scaled variables may do
                    out = Outcome(UNDECIDED, "prover", why=str(exc).splitlines()[0])
                if out.verdict is UNDECIDED:
                    out = _in_scaled_variables(N, st, A, out, one, where) or out
            done.append(out)
            if out.verdict is not VERIFIED:
                a, b = brief(ch.parts[k], 60), brief(ch.parts[k + 1], 60)
                out.why = (f"step {n} of {len(steps)} ({a} {rel} {b}) is {out.verdict}: "
                           + (out.why or "")).strip()
                out.extra = {"step": n, "steps": len(steps)}
                return out, done
        return None, done

    def verified(todo, done, A, why):
        st = [s for _, (_, s, _) in todo]
        return Outcome(VERIFIED, "every step: " + "; ".join(sorted({o.method for o in done}))[:200],
                       sp.And(*st) if len(st) > 1 else st[0], _decided_steps(done, A), tuple(A), why=why)

    def decide(ctx):
        A = assume(ctx)
        todo = list(enumerate(steps, 1))
        name = readings.defining_name(ch, c, paper, loc.line, A)
        if name is not None:  # its first step may define a new name
            return readings.as_definition(name, ch.parts[1], todo, A, run, verified)
        failed, done = run(todo, A)
        return failed or verified(todo, done, A, f"all {len(steps)} steps hold")

    return Compiled(undecided_on_no_closed_form(decide), f"chain of {len(steps)} steps: {loc.latex[:100]}")


def _decided_steps(done, A=()):
    """The conjunction of what each step decided, in the paper's variables with the chain's
    definitions expanded (``printed = derived`` for an identity step, the statement for a
    prover step, a relation or a connective of relations; a step SymPy reduced to True is left
    out), or None when a step decided something else (a printed decimal).  A step decided
    under assumptions other than the chain's ``A`` (in the paper's scaled variables) is
    ``assumptions -> step``: what the prover established for every value of its variables."""
    from sympy.core.relational import Relational
    from sympy.logic.boolalg import BooleanFunction

    out = []
    for o in done:
        if (o.method or "").startswith("exact:") and isinstance(o.paper, sp.Expr) \
                and isinstance(o.derived, sp.Expr):
            st = sp.Eq(o.paper, o.derived, evaluate=False)
        elif (o.method or "").startswith("prover:") and isinstance(o.derived, (Relational,
                                                                          BooleanFunction)):
            st = o.derived
        elif o.derived is not sp.true:  # a step SymPy reduced to True states nothing
            return None
        else:
            continue
        own = tuple(a for a in o.assumptions or () if a not in tuple(A))
        out.append(sp.Implies(sp.And(*own, evaluate=False) if len(own) > 1 else own[0], st,
                              evaluate=False) if own else st)
    if not out:
        return None
    return out[0] if len(out) == 1 else sp.And(*out, evaluate=False)


def _approx_step(N, e, digits, where):
    """``e \\approx digits``: the exact value of ``e`` rounds to the printed digits (arb)."""
    from fractions import Fraction

    from ...decision.exact.decide import rounds_to

    e = N.expand(e, where)
    if getattr(e, "free_symbols", None):
        return Outcome(UNDECIDED, "approximate value of an expression", why=(
            f"the value before \\approx still holds {', '.join(sorted(x.name for x in e.free_symbols))}; "
            "check it at values with a value claim (values = {...})"))
    verdict, cert = rounds_to(e, digits)
    return Outcome(verdict, "arb enclosure vs printed digits", sp.Rational(Fraction(str(digits))), e,
                   certificate=cert, why=f"exact value {short_decimal(cert['enclosure'][0])}, printed {digits}")


def _exists(S, A):
    """``exists``: VERIFIED with a witness where the negation is refuted, REFUTED where it holds."""
    from ...decision.exact.decide import prove

    neg = prove(sp.Not(S), A)
    if neg.verdict is REFUTED:
        return Outcome(VERIFIED, "prover: witness (the negation is refuted)", None, S, tuple(A),
                       why=f"witness {neg.counterexample} (re-checked exactly)",
                       extra={"witness": neg.counterexample}, certificate=neg.certificate)
    if neg.verdict is VERIFIED:
        return Outcome(REFUTED, "prover: the negation holds everywhere", None, S, tuple(A),
                       why="no point of the domain satisfies the statement",
                       certificate=neg.certificate)
    return Outcome(UNDECIDED, neg.method, None, S, tuple(A), why=neg.why)


def statement(c, ctx, loc, where, assume):
    from ...decision.exact.decide import holds
    from .charts import decide as in_chart, limits
    from .compiled import not_on_a_free_root
    from .quantities import compile_derive, compile_hurwitz
    from ..modelfile.grammar import exact_number
    from . import loops as L
    from .implicit import forall_at_roots, frequency_roots

    N = ctx.notation
    if len(loc.chains) == 1:
        st = loc.chains[0].statement()
    else:
        st = sp.And(*[ch.statement() for ch in loc.chains])
    no_undefined(st, where, N.functions)
    local = compile_derive(c, ctx, where)
    stable = compile_hurwitz(c, ctx, where)
    # the variables the claim is written in: the statement's and its assumptions' (as printed)
    written = sp.And(st, *[N.expr(t, f"{where}.assume") for t in c.get("assume", [])])
    if "hurwitz" in c and "witness" not in c:
        raise ClaimsFileError(f"{where}.hurwitz: the conditions are checked at a witness (give witness)")
    q = c.get("quantifier", "forall")
    if q not in ("forall", "exists"):
        raise ClaimsFileError(f"{where}.quantifier: {show(q)} is not forall or exists")
    wit = c.get("witness")
    point = {}
    if wit is not None:
        if q != "exists" or not isinstance(wit, dict):
            raise ClaimsFileError(f"{where}.witness: a table of values, for quantifier = exists")
        for name, v in wit.items():
            point[declared_symbol(ctx, name, f"{where}.witness")] = exact_number(v, f"{where}.witness.{name}")

    def one(stmt, A_, keep=()):
        return holds(N.expand(stmt, where, keep=keep), A_)

    def decide(ctx):
        from ...errors import ProverError

        fixed = {} if point else local.fixed_in(st)  # a number at values: the assumptions there too
        A = tuple(a.xreplace(fixed) for a in assume(ctx)) if fixed else assume(ctx)
        if point:
            # a witness: the statement and the assumptions at the point, decided exactly
            S = N.expand(limits(N, local(st, point), where), where)
            at = sp.And(*(list(A) + [S] + stable(point))).xreplace(point)
            out = holds(at, ())
            # what was decided, each relation's sides at the point, unevaluated (SymPy reduced
            # the relations of numbers to True): the Coq export re-checks that arithmetic
            out.derived = at_point(sp.And(*A, st, evaluate=False), point,
                                   lambda e: N.expand(limits(N, local(e, point), where), where))
            out.extra = {"witness": {k.name: str(v) for k, v in point.items()}}
            out.why = f"at the witness {out.extra['witness']}: " + (out.why or "")
            return out
        try:
            st_ = limits(N, local(st), where)
        except L.NoClosedForm as exc:  # an HB frequency as every balancing zero of its equation
            roots = frequency_roots(c, ctx)
            if q != "forall" or not roots:
                raise
            return forall_at_roots(lambda w: N.expand(limits(N, local(st.xreplace(w)), where), where), roots, A,
                                   str(exc).splitlines()[0])
        S = N.expand(st_, where)
        A = tuple(A) + local.conditions(st)  # where a derived pair of HB amplitudes exists
        if q == "forall":
            out = squared_sides(S, A, st_)  # radicals on both positive sides: the squares first
            if out is not None:
                return out
            try:
                out = in_chart(N, S, A, written, holds) or holds(S, A)
            except ProverError as exc:
                out = Outcome(UNDECIDED, "prover", why=str(exc).splitlines()[0])
            if out.verdict is UNDECIDED:
                out = _in_scaled_variables(N, st_, A, out, one, where) or out
            return out
        return _exists(S, A)

    def decided(ctx):
        out = not_on_a_free_root(N, decide(ctx))
        return out if point else unless_held(ctx, N.expand(st, where), None, out)  # a witness: its point

    return Compiled(undecided_on_no_closed_form(decided), f"{q}: {loc.latex[:110]}")


def at_point(b, point, value):
    """The statement ``b`` at ``point``: each relation ``x R y`` as ``value(x) R value(y)`` at the
    point, its connectives kept, nothing evaluated (a relation of numbers stays a relation)."""
    from sympy.core.relational import Relational

    if isinstance(b, Relational):
        return b.func(*(_expr(value(x)).xreplace(point) for x in b.args), evaluate=False)
    if isinstance(b, (sp.And, sp.Or, sp.Not, sp.Implies, sp.Equivalent)):
        return b.func(*(at_point(a, point, value) for a in b.args), evaluate=False)
    return b


def _expr(v):
    """``v`` as a SymPy object: the readings give SymPy objects or Python numbers, never text
    (a string here would be a defect, and is refused rather than parsed)."""
    if isinstance(v, sp.Basic):
        return v
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return sp.Number(v)
    raise TypeError(f"at_point: a value {type(v).__name__}, not a SymPy expression")


def extremum(c, ctx, loc, where, assume):
    N = ctx.notation
    of = no_undefined(N.expr(c["of"], f"{where}.of"), where, N.functions)
    x = declared_symbol(ctx, c["over"], f"{where}.over")
    find = c.get("find", "argmin")
    if find not in ("argmin", "argmax", "min", "max"):
        raise ClaimsFileError(f"{where}.find: {show(find)} is not argmin, argmax, min or max")
    printed = no_undefined(side(loc, c, where), where, N.functions)

    def decide(ctx):
        over = _over(N, x, of, printed, assume(ctx), where)
        if over is None:
            return Outcome(UNDECIDED, "not decided", None, None, (),
                           why=f"{x} is defined ({x} := {sp.sstr(N.expand(x, where))[:60]}) and no "
                               f"change of variables to it was found: over {x} the other symbols "
                               f"of its definition would have to vary with it")
        f, p, x_, A, chart = over
        held = sorted((k for k in N.implicit if k != x_ and k in f.free_symbols), key=str)
        held = held and f"{held[0]} stands for {N.implicit[held[0]]}: it changes with {x}, not a free symbol"
        out = _extremum_of(f, p, x_, A, find, held, _spelling(N, None if chart else printed, where))
        if chart:
            out.method = f"{out.method}; in the paper's variable {x}"[:200]
            out.why = f"decided in {x} (a bijective change of variables): " + (out.why or "")
        return out

    return Compiled(decide, f"{find} over {c['over']}: {loc.latex[:100]}")


def _spelling(N, printed, where):
    """How the paper writes an extremum's values: its printed side and its named constants."""
    from .extremal import Spelling

    values = {k: N.expand(k, where) for k in N.definitions}
    return Spelling(printed, {k: v for k, v in values.items() if isinstance(v, sp.Expr) and v.is_number})


def _over(N, x, of, printed, A, where):
    """``(f, p, x, A, chart)``: the function, the printed side, the variable and the assumptions
    of an extremum over ``x``, expanded.  A defined ``x`` (``\\rho := \\mu/T``) is substituted
    by the expansion, so the claim is decided in its chart instead (``x`` a variable, a symbol of
    its definition eliminated: ``\\mu = \\rho T``, the others fixed); None when it has none."""
    from .charts import Chart

    f, p = N.expand(of, where), N.expand(printed, where)
    if N.expand(x, where) == x:
        return f, p, x, A, False
    chart = Chart(N, x, extra=(of, printed)) if x in N.definitions else None
    xc = next((k for k in chart.back if k.name == x.name), None) if chart else None
    if xc is None:
        return None
    A = [chart.forward(a) for a in A] + list(chart.conditions)
    return chart.forward(f), chart.forward(p), xc, A, True


def _extremum_of(f, p, x, A, find, held="", spelling=None):
    """The extremum claim ``find`` of ``f`` over ``x`` with the printed ``p``, decided under ``A``;
    ``held``: why ``f``'s values are not decided (a root of an HB equation in it), after the
    domain of an argmin or argmax point; ``spelling``: how the paper writes the values."""
    from ...decision.exact.decide import holds
    from .extremal import (attained_value, by_stationary_point, domain_at, nonnegative_by_squares,
                           nonnegative_through_radical, parameters, point_against_true, real)

    def undecided():
        return Outcome(UNDECIDED, "implicitly defined quantity", p, f, tuple(A), why=held)

    sgn = 1 if find in ("argmin", "min") else -1
    if find.startswith("arg"):
        # x0 is an extremum point: x0 in the domain, and f(x) - f(x0) has one sign on it
        # the point must satisfy the symbol's declaration too (x0 = 0 for a positive x is out)
        dom = domain_at(x, p, A)
        if any(d is sp.false for d in dom):
            return Outcome(REFUTED, "exact: the point is outside the domain", p, None, tuple(A),
                           why=f"{x} = {p} violates the declaration or assumptions of {x}: the "
                               f"{find} is not attained in the domain")
        # for every parameter value the assumptions allow (those not about x are hypotheses)
        if not real(p, parameters(x, A)):
            return Outcome(UNDECIDED, "not decided", p, None, tuple(A),
                           why=f"{x} = {p} is not shown real for every value of the parameters the "
                               f"assumptions allow (a root of a quantity of unknown sign)")
        inside = holds(sp.And(*dom), parameters(x, A)) if dom else None
        if inside is not None and inside.verdict is not VERIFIED:
            inside.why = f"{x} = {p} is not in the domain: " + (inside.why or "")
            return inside
        if held:
            return undecided()
        gap = sgn * (f - f.xreplace({x: p}))
        if nonnegative_by_squares(gap, x, A) or nonnegative_through_radical(gap, x, A):
            return Outcome(VERIFIED, "exact: f - f(x0) factors into real squares", p, f, tuple(A),
                           why=f"{find} of {sp.sstr(f)[:60]} over {x}: f - f({p}) has one sign, a product of "
                               f"real squares and factors of that sign")
        missed = point_against_true(f, p, x, A, find, spelling)
        if missed is not None:
            return missed
        out = holds(sgn * (f - f.xreplace({x: p})) >= 0, A)
        out.why = f"{find} of {sp.sstr(f)[:60]} over {x}: " + (out.why or "")
        return out
    # a value m: f >= m on the domain, and m attained at a point of the domain
    if held:
        return undecided()
    early = by_stationary_point(f, p, x, A, find, spelling)
    if early is not None:
        return early
    out = holds(sgn * (f - p) >= 0, A)
    if out.verdict is not VERIFIED:
        # what was decided is the bound, not yet the value: say so (a method that verified it
        # verified the bound only)
        out.why = (f"the bound {sp.sstr(f)[:50]} {'>=' if sgn > 0 else '<='} {sp.sstr(p)[:40]} (the first "
                   f"half of '{find} = {sp.sstr(p)[:40]}', attainment not yet tried): " + (out.why or ""))
        return out
    return attained_value(f, p, x, A, find, out, spelling)


def limit(c, ctx, loc, where, assume):
    from ...analysis.hb import derive as hb
    from ...decision.exact.decide import equal

    N = ctx.notation
    if "of" in c:
        for k in ("var", "to"):
            if k not in c:
                raise ClaimsFileError(f"{where}: of needs var and to")
        expr = no_undefined(N.expr(c["of"], f"{where}.of"), where, N.functions)
        var = declared_symbol(ctx, c["var"], f"{where}.var")
        to = N.expr(c["to"], f"{where}.to")
        printed = no_undefined(side(loc, c, where), where, N.functions)
    else:
        if len(loc.chains) != 1:
            raise ClaimsFileError(f"{where}: pick one equation with at.row")
        ch = loc.chains[0]
        lims = [k for k in range(len(ch.parts)) if k in ch.part_limits]
        if len(lims) != 1 or len(ch.parts) != 2 or len(ch.part_limits[lims[0]]) != 1:
            raise ClaimsFileError(f"{where}: expected \\lim_{{v \\to t}} X = value (or give of, var, to)")
        k = lims[0]
        expr = no_undefined(ch.parts[k], where, N.functions)
        var, to = ch.part_limits[k][0]
        printed = no_undefined(ch.parts[1 - k], where, N.functions)

    def decide(ctx):
        e = N.expand(expr, where)
        held = N.implicit_in(e) + N.implicit_in(N.expand(printed, where))
        if held:  # a root of an HB equation is a function of the parameters, not a constant
            return Outcome(UNDECIDED, "implicitly defined quantity", why=(
                f"the limit holds {held[0]}: a quantity defined implicitly, not a free symbol "
                "(give it a closed form with define, or state the limit of its equation)"))
        if isinstance(e, sp.Expr) and e.is_rational_function(var):
            val, how = hb.limit_rational(e, var, to)
        else:
            val, how = sp.limit(e, var, to), "sympy.limit"
        out = equal(N.expand(printed, where), val, assume(ctx))
        out.method = f"limit by {how}; {out.method}"
        out = unless_held(ctx, e, var, out, what=f"the limit is {sp.sstr(val)[:60]}")
        if how.startswith("continuity") and out.verdict is VERIFIED and to.is_finite:
            # what the limit was taken of, for a kernel check (dsm coq: continuity at the point)
            out.certificate = dict(out.certificate or {}, limit={"of": e, "var": var, "to": to})
        return out

    return Compiled(undecided_on_no_closed_form(decide), f"limit as {var} -> {to}: {loc.latex[:100]}")


ALGEBRA = {"identity": identity, "chain": chain, "statement": statement, "extremum": extremum,
           "limit": limit, "value": value, "monotone": monotone}
