"""Claim kinds of a model's loop: transfer function, describing function, HB equation,
HB frequency and HB amplitude (derived through the dispatch functions of :mod:`.loops`)."""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from ...errors import ProverError
from ...decision.exact.ratfunc import numer_denom
from . import loops as L
from .compiled import Compiled, explain, no_undefined, undecided_on_no_closed_form
from .locate import side
from .printed import amplitude_sides, frequency_value, solved_for
from .hbvariety import Branch, conditions_at, equal_on_branch, linear_parameters, nonnegative_on_branch, on_variety
from .lawkinds import LAW_KINDS
from .orbitvalue import ORBIT_KINDS
from .statekinds import STATE_KINDS
from .responsekinds import RESPONSE_KINDS, frequency_scale
from .tfkind import transfer_function
from .schema import ClaimsFileError, show
from .twobranch import amplitude_branch, decide_amplitude, defined_branch


def _model(ctx, c, where):
    return ctx.models[c["model"]]


def _printed(ctx, loc, c, where):
    return no_undefined(side(loc, c, where), where, ctx.notation.functions)


def describing_function(c, ctx, loc, where, assume):
    from ...decision.exact.decide import equal

    N = ctx.notation
    printed = _printed(ctx, loc, c, where)
    pm = _model(ctx, c, where)
    a, omega = _amplitude_symbol(c, ctx, loc, where)

    def derived():
        return L.describing_function(pm, a, omega)

    def decide(ctx):
        out = explain(equal(N.expand(printed, where), N.expand(derived(), where), assume(ctx),
                            why=f"the describing function of the {pm.nonlinearity.kind} of model {pm.name}, "
                                "from its Fourier integral"), "not the describing function")
        return _within_domain(out, pm.nonlinearity, a, assume(ctx))

    return Compiled(undecided_on_no_closed_form(decide),
                    f"describing function of {pm.name} ({pm.nonlinearity.kind})", derived, variable=a)


def _within_domain(out, nl, a, assumptions):
    """A describing function is the family's formula only above the kind's threshold
    (:mod:`dsm_symbolic.analysis.describing.domain`: ``0`` in a dead zone, ``1/d`` inside saturation,
    undefined below a hysteresis): a printed formula equal to it is VERIFIED when the claim's
    assumptions state that domain (``assume = ['a > \\delta']``), else UNDECIDED naming it.
    The implication is read off the assumptions: one of them says ``c (a - a0) > 0`` (or
    ``>= 0`` for a closed domain) with a positive number ``c``."""
    from ...analysis.describing.domain import formula_condition

    fam = nl.family
    if out.verdict is not VERIFIED or (fam.threshold_key is None and fam.threshold_of is None):
        return out
    cond = formula_condition(nl, a)
    if cond is sp.true or _states(assumptions, cond):
        return out
    out.verdict = UNDECIDED
    out.why = (f"the printed formula equals the derived one, but it is the describing function "
               f"only for {sp.sstr(cond)} ({nl.kind}: {nl.domain()}); state the domain "
               f"(assume = ['{sp.latex(cond)}'])")
    return out


def _positive_part(rel):
    """``(e, strict)`` with ``rel`` equivalent to ``e > 0`` (strict) or ``e >= 0``, or None."""
    if isinstance(rel, (sp.StrictGreaterThan, sp.GreaterThan)):
        return rel.lhs - rel.rhs, isinstance(rel, sp.StrictGreaterThan)
    if isinstance(rel, (sp.StrictLessThan, sp.LessThan)):
        return rel.rhs - rel.lhs, isinstance(rel, sp.StrictLessThan)
    return None


def _states(assumptions, cond):
    want = _positive_part(cond)
    for h in assumptions:
        got = _positive_part(h)
        if got is None or (want[1] and not got[1]):
            continue
        ratio = sp.cancel(got[0] / want[0])
        if ratio.is_number and ratio.is_positive:
            return True
    return False


def _amplitude_symbol(c, ctx, loc, where):
    """The amplitude variable and the frequency variable (or ``None``): ``amplitude = "a"``,
    ``frequency = "omega"``, or the arguments of ``N(a)`` / ``N(a, omega)`` as printed."""
    def declared(key):
        sym = ctx.notation.symbols.get(c[key])
        if sym is None:
            raise ClaimsFileError(f"{where}.{key}: {show(c[key])} is not declared in [symbols]")
        return sym

    lhs = loc.chains[0].parts[0] if len(loc.chains) == 1 else None
    args = ()
    if lhs is not None and isinstance(lhs, sp.core.function.AppliedUndef) and len(lhs.args) in (1, 2) \
            and all(isinstance(x, sp.Symbol) for x in lhs.args):
        args = lhs.args
    a = declared("amplitude") if "amplitude" in c else args[0] if args else None
    if a is None:
        raise ClaimsFileError(f"{where}: give amplitude = the symbol of the amplitude (no N(a) on the left)")
    omega = declared("frequency") if "frequency" in c else args[1] if len(args) == 2 else None
    return a, omega


def hb_equation(c, ctx, loc, where, assume):
    """The printed HB equation ``G(i w) = c / N(a)``, or any equation linear in ``G(i w)`` that
    papers print (``1 + N(a, w) W(j w) = 0``, ``N(a) W(j w) = -1``): which constant ``c`` it
    prints, against the loop's (``+1`` for the switch form ``G_sw``, ``-1`` for the feedback
    form ``P``)."""
    if len(loc.chains) != 1 or loc.chains[0].relations != ["="]:
        raise ClaimsFileError(f"{where}: an HB equation is one equation G(i w) = c/N(a)")
    transfer = c.get("transfer", "feedback")
    if transfer not in L.INPUTS:
        raise ClaimsFileError(f"{where}.transfer: {show(transfer)} is not one of {', '.join(L.INPUTS)}")
    lhs, rhs = loc.chains[0].parts
    eq = lhs - rhs
    funcs = sorted(eq.atoms(sp.core.function.AppliedUndef), key=str)
    g_app = [f for f in funcs if f.has(sp.I)]
    n_app = [f for f in funcs if not f.has(sp.I)]
    if len(g_app) != 1 or len(n_app) != 1:
        raise ClaimsFileError(f"{where}: expected one transfer function at i omega (G(i\\omega)) and "
                              f"one describing function N(a), found {', '.join(map(str, funcs)) or 'none'} "
                              "(a name the paper applies, W(j\\omega), is a function when [paper] "
                              "functions lists it or a transfer_function claim defines it; j is the "
                              "imaginary unit with [paper] imaginary_unit = \"j\")")
    gs, ns = sp.Dummy("G"), sp.Dummy("N")
    e = sp.expand(eq.xreplace({g_app[0]: gs, n_app[0]: ns}))
    slope = sp.diff(e, gs)
    if slope == 0 or slope.has(gs):
        raise ClaimsFileError(f"{where}: the equation is not linear in {g_app[0]}")
    printed_c = sp.cancel(-(e.subs(gs, 0) / slope) * ns)
    pm = _model(ctx, c, where)
    if pm.delay is not None and not printed_c.has(ns):
        printed_c = _delay_read(ctx, pm, g_app[0], printed_c, where)
        if isinstance(printed_c, Outcome):
            return Compiled(lambda ctx, out=printed_c: out, f"HB equation of {pm.name} ({transfer} form)")
    if printed_c.has(ns) or printed_c.free_symbols:
        raise ClaimsFileError(f"{where}: expected G = c/N with a constant c, got G = {printed_c}/N")
    want = 1 if transfer == "switch" else -1

    def decide(ctx):
        form = "G_sw(i w) = 1/N(a)" if want == 1 else "P(i w) = -1/N(a)"
        if sp.cancel(printed_c - want) == 0:
            return Outcome(VERIFIED, "exact: the printed constant equals the loop's", printed_c, sp.Integer(want),
                           why=f"the loop of model {pm.name} balances with {form} ({transfer} form)")
        return Outcome(REFUTED, "exact: the printed constant differs from the loop's", printed_c,
                       sp.Integer(want), differing_term=sp.cancel(printed_c - want), corrected=sp.Integer(want),
                       why=f"printed G = {printed_c}/N; the loop of model {pm.name} ({transfer} form of G) "
                           f"balances with {form}" + ("; the printed sign gives a negative amplitude"
                                                       if sp.cancel(printed_c + want) == 0 else ""))

    return Compiled(decide, f"HB equation of {pm.name} ({transfer} form)")


def _positive_parts(e):
    """A statement that implies ``e > 0``: each factor of a product with a positive coefficient
    ``> 0``, the base of each power with a rational exponent ``> 0`` (the principal root of a
    positive number is positive), recursively; ``e > 0`` itself otherwise.  The prover then
    meets the radicand of ``sqrt(x)``, not the nested radical."""
    if isinstance(e, sp.Mul):
        coeff, rest = e.as_coeff_Mul()
        if coeff > 0:
            return sp.And(*[_positive_parts(f) for f in sp.Mul.make_args(rest)])
    if isinstance(e, sp.Pow) and e.exp.is_Rational:
        return _positive_parts(e.base)
    if e.is_positive:
        return sp.true
    return sp.StrictGreaterThan(e, 0)


def _delay_read(ctx, pm, g, printed_c, where):
    """The constant ``c`` of a delayed loop's printed ``G(i w) D = c/N(a)`` (``printed_c`` is
    ``c/D``): ``D`` must be the part of the delay ``e^{-i w theta}`` that ``G`` lacks.  ``G``
    defined by a claim (``define``) is known, with or without the delay; an undefined ``G`` with
    ``D = e^{-i w theta}`` is the delay-free part, with ``D = 1`` it may be either (UNDECIDED).
    Any other ``D`` is REFUTED (an Outcome is returned in place of ``c``)."""
    from ...decision.exact.exponentials import in_exponentials, split_delay

    w = sp.cancel(g.args[0] / sp.I)
    name = str(g.func)
    known = None  # the delay G holds, when a claim defines G
    if name in ctx.notation.functions:
        _, known = split_delay(ctx.notation._function(name), ctx.notation.laplace)

    def constant(theta_g):  # c = printed_c D with D = e^{-i w (theta - theta_G)}
        k = in_exponentials(printed_c * sp.exp(-sp.I * w * (pm.delay - theta_g)))
        k = sp.cancel(sp.together(k)) if k is not None else None
        return k if k is not None and not k.free_symbols else None

    k = constant(known if known is not None else sp.Integer(0))
    if k is not None:
        return k
    if known is None and constant(pm.delay) is not None:
        return Outcome(UNDECIDED, "the printed G's delay is not known", why=(
            f"model {pm.name} has the input delay {pm.delay}: {name}(i w) is printed without "
            f"e^(-i w {pm.delay}); define {name} by a transfer_function claim to say whether it "
            "holds the delay"))
    return Outcome(REFUTED, "exact: the printed delay factor is not the loop's", printed_c, None,
                   why=f"model {pm.name} has the input delay e^(-{pm.delay} s): the factor of the printed "
                       f"{name}(i w) is not the part of e^(-i w {pm.delay}) that {name} lacks")


def _balances_at(out, pm, w, wp, k, A, point, note):
    """None when every balance condition of model ``pm`` holds at the printed frequency ``wp``
    (``out.method`` then names how), else the outcome that says which fails."""
    from ...decision.exact.decide import holds

    for cond in L.balance_conditions(pm, w):
        cond = cond.xreplace(point)
        if cond is sp.true:
            continue
        if cond is sp.false:
            return Outcome(REFUTED, "exact", wp * k, out.derived, A, why=(
                f"at the printed frequency the HB equation has no positive amplitude{note}"),
                counterexample={x.name: str(v) for x, v in point.items()} or None)
        lhs = cond.lhs.subs(w, wp)
        try:
            bal = holds(cond.func(sp.cancel(lhs) if not lhs.has(sp.Pow) else lhs, 0), A)
            if bal.verdict is UNDECIDED and lhs.has(sp.Pow):
                # the same sign, factored (an identity): radicals in a product the prover
                # splits, where the expanded form leaves boxes open near the origin
                bal = holds(cond.func(sp.factor(lhs), 0), A)
        except ProverError as exc:  # cos(w theta) of a delay: no polynomial statement
            bal = Outcome(UNDECIDED, "prover", why=f"the balance condition {sp.sstr(cond)[:60]} at "
                          f"the printed frequency is beyond the prover ({str(exc).splitlines()[0]})")
        if bal.verdict is not VERIFIED:
            bal.why = ("at the printed frequency the HB equation has no positive amplitude "
                       "(the opposite sign convention?): " + (bal.why or ""))
            return bal
        out.method += "; positive amplitude: " + bal.method
    return None


def _example_point_of_number(ctx, wp, E, w):
    """``(point, note)``: ``({}, "")`` unless the printed frequency ``wp`` is a number and the
    frequency equation ``E`` holds parameters; then the paper's example values of those
    parameters and a note for the reason, or ``(None, why)`` when one has no example."""
    from .readings import example_point

    params = E.free_symbols - {w}
    if not wp.is_number or not params:
        return {}, ""
    point, missing = example_point(ctx, params)
    if missing:
        return None, (f"the printed frequency is a number, so a frequency at some parameters, not for all of "
                      f"them; {', '.join(missing)} {'has' if len(missing) == 1 else 'have'} no example value "
                      "to decide it at (give example = ... in [symbols])")
    return point, " at the paper's example values " + ", ".join(f"{x.name} = {sp.sstr(v)}" for x, v in point.items())


def hb_frequency(c, ctx, loc, where, assume):
    from ...decision.exact.decide import equal, holds

    N = ctx.notation
    pm = _model(ctx, c, where)
    if "variable" in c:
        if "scale" in c:
            raise ClaimsFileError(f"{where}.scale: scales a printed frequency, not a frequency equation")
        return _frequency_equation_claim(c, ctx, loc, where, assume, pm)
    # a frequency printed in a scaled variable (scale = '\tau' for w~ = w tau) is the loop's
    # frequency times the scale: the printed value over the scale is decided, the scaled one defined
    k = frequency_scale(c, ctx, where)
    # w_p = F, or m w_p^n = F (the positive root); other equations are the equation form
    printed = frequency_value(*solved_for(c, ctx, loc, where, "frequency", L.parameters(pm)), where)
    printed = no_undefined(printed, where, N.functions) / k

    def derived():
        w = sp.Dummy("w", positive=True)
        roots = L.frequencies(pm, w, assume(ctx))
        if len(roots) != 1:
            raise L.NoClosedForm(f"model {pm.name} has {len(roots)} closed-form HB frequencies")
        return roots[0] * k

    def decide(ctx):
        # w_p is an HB frequency iff it is positive and a zero of the frequency equation
        A = assume(ctx)
        wp = N.expand(printed, where)
        w = sp.Dummy("w", positive=True)
        E = L.frequency_equation(pm, w)
        # a printed number is a frequency at some parameters, not one for all of them: it is
        # decided at the paper's example values (readings.example_point)
        point, note = _example_point_of_number(ctx, wp, E, w)
        if point is None:
            return Outcome(UNDECIDED, "no example values", wp * k, None, tuple(A), why=note)
        E, A = E.xreplace(point), tuple(a.xreplace(point) for a in A)
        num, den = numer_denom(E)
        out = equal(sp.expand(num.subs(w, wp)), sp.Integer(0), A,
                    why=f"the printed frequency is a zero of model {pm.name}'s HB frequency equation{note}")
        out.paper, out.derived = wp * k, None  # both in the printed (scaled) variable
        try:
            out.derived = derived().xreplace(point)
        except L.NoClosedForm:
            pass
        if out.verdict is not VERIFIED:
            out.why = f"the printed frequency is not a zero of the HB frequency equation ({sp.sstr(E)[:80]} = 0){note}"
            out.corrected = out.derived
            if point and out.verdict is REFUTED:
                out.counterexample = {x.name: str(v) for x, v in point.items()}
            return out
        pos = holds(_positive_parts(wp), A)  # sufficient: the factors and radicands > 0
        if pos.verdict is not VERIFIED:
            pos = holds(wp > 0, A)
        if pos.verdict is not VERIFIED:
            pos.why = "the printed frequency is not positive: " + (pos.why or "")
            return pos
        # a zero of the frequency equation is an HB frequency only if the real part balances
        # with a positive amplitude
        failed = _balances_at(out, pm, w, wp, k, A, point, note)
        if failed is not None:
            return failed
        if c.get("only") and point:
            # at the example values: the positive zeros of the numeric equation, counted exactly
            return _only_root(out, num, w, A)
        if c.get("only"):
            # "the only positive root": every positive zero in closed form (a factor without
            # one is NoClosedForm, so UNDECIDED), and exactly one of them
            roots = L.frequencies(pm, w, A)
            if len(roots) != 1:
                return Outcome(REFUTED, "exact roots", wp, roots,
                               why=f"the frequency equation has {len(roots)} positive zeros: {roots}")
            out.why = f"the only positive zero of the frequency equation ({roots[0]}); " + out.why
        return out

    return Compiled(undecided_on_no_closed_form(decide), f"HB frequency of {pm.name}",
                    _defined_frequency(derived, decide, ctx, lambda: N.expand(printed, where) * k, where))


def _defined_frequency(derived, decide, ctx, printed, where):
    """What an hb_frequency claim's ``define`` names: the closed form, or (a delay: none) the
    printed zero once the claim verifies it; unverified, no value (saying so)."""
    def named():
        try:
            return derived()
        except L.NoClosedForm as exc:
            if decide(ctx).verdict is not VERIFIED:
                raise L.NoClosedForm(f"{exc}; {where}'s printed frequency is not verified, so "
                                     "its define has no value") from None
            return printed()

    return named


def hb_amplitude(c, ctx, loc, where, assume):
    from ...decision.exact.decide import equal

    N = ctx.notation
    # the display as an equation for the amplitude: \hat\sigma = F, \sqrt{A} = F, A^2 = F, ...
    pm = _model(ctx, c, where)
    printed, other, sym = solved_for(c, ctx, loc, where, "amplitude", L.parameters(pm))
    for e in (printed, other):
        if e is not None:
            no_undefined(e, where, N.functions)
    output = c.get("output", "sigma")
    L.check_output(pm, output, f"{where}.output", extra=("switch",))
    freq = None
    if "frequency" in c:
        freq = N.expr(c["frequency"], f"{where}.frequency")

    def w0():
        if freq is not None:
            return N.expand(freq, where)
        w = sp.Dummy("w", positive=True)
        roots = L.frequencies(pm, w, assume(ctx))
        if len(roots) != 1:
            raise L.NoClosedForm(f"model {pm.name} has {len(roots)} closed-form HB frequencies "
                                 "(give frequency = ...)")
        return roots[0]

    branch = amplitude_branch(c, where)

    def derived(b=branch):  # b: one of two amplitudes (:mod:`.twobranch`)
        return L.amplitude(pm, w0(), output, b)

    def decide_one(ctx, a):
        A = assume(ctx)
        a = N.expand(a, where)
        p, d = (N.expand(e, where) for e in amplitude_sides(printed, other, sym, a))
        wsym = N.expand(freq, where) if freq is not None else w0()
        # decided where the HB solution exists (:mod:`.hbvariety`): a symbol stands for a zero of
        # the frequency equation, a parameter it holds linearly is eliminated; the balance
        # conditions there (a positive amplitude) join the assumptions
        if isinstance(wsym, sp.Symbol) and freq is not None:
            branch = on_variety(pm, wsym, where)
        else:
            conds = conditions_at(pm, wsym)
            if conds is None:
                return Outcome(UNDECIDED, "balance conditions", p, d, tuple(A), why=(
                    f"at the frequency {sp.sstr(wsym)[:50]} a balance condition of model {pm.name} fails: "
                    "there is no HB solution, so no HB amplitude"))
            branch = Branch(None, None, (), conds)
        nonneg = nonnegative_on_branch(d, pm, wsym)
        if branch.par is not None:
            p = sp.cancel(branch.at(p)) if not p.has(sp.Pow) else branch.at(p)
            d, A = branch.at(d), tuple(branch.at(x) for x in A)
        bare = other is None or other == sym
        what = f"the HB amplitude of {output} of model {pm.name}" + (
            "" if bare else f", in the printed {sp.sstr(other)[:40]} = ...")
        out = equal_on_branch(p, d, A, branch, what, nonneg, lambda o: explain(o, "not " + what))
        if out.verdict is REFUTED and bare:
            flip = equal(p, -d, tuple(A) + branch.extra)
            if flip.verdict is VERIFIED:
                out.why = "the printed amplitude is the negative of the loop's: the opposite HB sign convention"
        if out.verdict is REFUTED and freq is None:
            out = _at_a_named_frequency(out, p, d, tuple(A) + branch.extra, pm, sym, w0)
        if out.verdict is REFUTED and out.paper is not None and out.paper.is_number \
                and out.derived is not None and not out.derived.is_number:
            # a printed number is an amplitude at some parameters: at the example values
            from .readings import at_examples

            out = at_examples(out, ctx, out.paper, out.derived)
        return out

    def decide(ctx):
        return decide_amplitude(pm, w0(), branch, lambda b: decide_one(ctx, derived(b)))

    return Compiled(undecided_on_no_closed_form(decide), f"HB amplitude of {output}, model {pm.name}",
                    defined_branch(derived, decide, ctx, branch))


def _at_a_named_frequency(out, p, d, A, pm, sym, w0):
    """A refuted amplitude whose printed side holds a name that is no parameter of the model
    (``4M/\\pi |W(j\\omega_h)|``): the name may be the loop's HB frequency, which the claim
    does not say (``frequency``).  Refuted only if it is refuted with the name as that frequency
    too; otherwise UNDECIDED, naming it."""
    from ...decision.exact.decide import equal

    foreign = sorted(p.free_symbols - L.parameters(pm) - {sym}, key=lambda x: x.name)
    if not foreign:
        return out
    try:
        wp = w0()
    except L.NoClosedForm:
        wp = None
    names = ", ".join(x.name for x in foreign)
    if wp is not None:
        alt = [equal(p.xreplace({x: wp}), d, A).verdict for x in foreign]
        if VERIFIED not in alt and len(foreign) == 1:
            out.why += f"; refuted with {names} as model {pm.name}'s HB frequency too"
            return out
    reading = ("it holds with it as the loop's HB frequency" if wp is not None
               else "the loop's HB frequency has no closed form to try")
    return Outcome(UNDECIDED, out.method, out.paper, out.derived, out.assumptions,
                   why=f"REFUTED with {names} free, but {names} is no parameter of model {pm.name} and "
                       f"{reading}: give frequency = '...' if it is that frequency, or name the model "
                       f"whose amplitude this is [as read: {out.why}]",
                   extra={"as_read": "REFUTED", "counterexample_as_read": out.counterexample})


def _frequency_equation_claim(c, ctx, loc, where, assume, pm):
    """A printed frequency *equation* ``lhs = rhs`` in the frequency symbol ``variable``.

    Both it and the derived equation ``E(w) = 0`` are solved for a parameter ``q`` they hold
    linearly: ``q = q_p(w, ...)`` and ``q = q_d(w, ...)``.  If ``q_p = q_d`` identically, the two
    equations have the same zeros for every choice of parameters (VERIFIED).  If not, at a
    point where they differ with ``q_d`` admissible, ``w`` is an HB frequency of the loop with
    ``q = q_d`` that the printed equation misses (REFUTED, the point is the counterexample).
    """
    N = ctx.notation
    wsym = N.symbols.get(c["variable"])
    if wsym is None:
        raise ClaimsFileError(f"{where}.variable: {show(c['variable'])} is not declared in [symbols]")
    if len(loc.chains) != 1 or loc.chains[0].relations != ["="]:
        raise ClaimsFileError(f"{where}: a frequency equation is one equation lhs = rhs")
    lhs, rhs = (no_undefined(p, where, N.functions) for p in loc.chains[0].parts)

    def decide(ctx):
        A = assume(ctx)
        # the variable is the equation's unknown, even where a claim names its root (define)
        printed = sp.expand(numer_denom(N.expand(lhs - rhs, where, keep=(wsym,), keep_derived=(wsym,)))[0])
        derived = sp.expand(numer_denom(L.frequency_equation(pm, wsym))[0])
        mine = {par: val for par, val, _ in linear_parameters(printed, wsym)}
        for par, qd, extra in linear_parameters(derived, wsym):
            if par in mine:
                qp = mine[par]
                # compared where the HB solution exists: a point where they differ refutes only
                # if the loop balances there with par = qd (:mod:`.hbvariety`)
                conds = conditions_at(pm, wsym, par, qd)  # None: no HB solution (only an identity holds)

                def refuted(out, qp=qp, qd=qd, par=par):
                    out.why = (f"the printed frequency equation differs from the loop's "
                               f"({sp.sstr(derived)[:80]} = 0): solved for {par}, {sp.sstr(qp)[:50]} "
                               f"!= {sp.sstr(qd)[:50]}")
                    return out

                out = equal_on_branch(qp, qd, A, Branch(par, qd, extra, conds), f"the printed and the "
                                      f"derived frequency equations give the same {par}", False, refuted)
                return _only_root(out, derived, wsym, A) if c.get("only") else out
        from .freqbranch import decide_inverted  # an arc tangent: a branch of the equation
        from .freqnumeric import decide_at_numbers  # numbers for the parameters

        out = decide_inverted(N.expand(lhs - rhs, where), derived, pm, wsym, A, where) or \
            decide_at_numbers(printed, derived, wsym, A, ctx, loc.latex)
        if out is not None:
            return out
        raise L.NoClosedForm(f"{where}: no parameter occurs linearly in both frequency equations")

    return Compiled(undecided_on_no_closed_form(decide), f"HB frequency equation of {pm.name}")


def _only_root(out, num, wsym, A):
    """``only = true`` on a frequency equation: the equation (VERIFIED the same as the loop's)
    has exactly one positive root in ``wsym``, counted exactly (:mod:`dsm_symbolic.decision.exact.rootsigns`)
    under the declarations and assumptions; another count REFUTED, an unsettled one UNDECIDED."""
    from ...decision.exact.rootsigns import count_positive_roots

    if out.verdict is not VERIFIED:
        return out
    try:
        if any(f.has(wsym) for f in num.atoms(sp.Function)):
            raise ValueError("the equation is transcendental in the frequency (an input delay)")
        n = count_positive_roots(num, wsym, tuple(A))
    except (ValueError, sp.PolynomialError) as exc:
        return Outcome(UNDECIDED, "positive roots not counted", why=(
            f"the equation is the loop's, but its positive roots are not counted: {exc}"))
    if n != 1:
        return Outcome(REFUTED, "exact count of positive roots", None, None, tuple(A),
                       why=f"the frequency equation has {n} positive roots in {wsym}, not exactly one")
    out.method += "; exactly one positive root (Descartes / exact roots)"
    out.why = f"the only positive root in {wsym}; " + (out.why or "")
    return out


LOOP_KINDS = {"transfer_function": transfer_function, "describing_function": describing_function,
              "hb_equation": hb_equation, "hb_frequency": hb_frequency, "hb_amplitude": hb_amplitude,
              **RESPONSE_KINDS, **LAW_KINDS, **ORBIT_KINDS, **STATE_KINDS}
