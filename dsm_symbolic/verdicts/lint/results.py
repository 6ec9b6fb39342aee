r"""Steps that follow from a result the paper stated before them, or from a constant it defines
in closed form (``\gamma = 2\Gamma(5/4)/(\sqrt{\pi}\,\Gamma(7/4))``, wherever it is used).

A result is a claimed equation ``X = e`` of a plain name (``\omega^\star = 1/\sqrt{T\mu}``,
``\hat\sigma = 9K\tau/\pi``), not refuted by lint; a later step in ``X`` that lint cannot
decide as printed (``A^\star = 1.248\cdot10^{-2}`` for the example's values) is decided again
with the latest earlier result for each such name substituted, and then the definitions in force:

* VERIFIED when it holds so: a derivation step from the result, which the reason names (the
  result itself is judged where it is printed; a wrong result does not make a step that follows
  from it wrong as a step);
* never REFUTED: a step that does not follow may be right where the result is wrong, so it is
  NOT-CHECKABLE with the result named ("does not follow from ... (line N): one of the two is
  wrong").
"""

from __future__ import annotations

import sympy as sp

#: largest expression (SymPy nodes) whose limit is taken by substitution
MAX_LIMIT_OPS = 120
#: substitution rounds (a result may be in other results' names: V = omega A)
_ROUNDS = 3


def record(results, step, item, refuted=False):
    """Note ``item``'s first step as a result if it is a claimed ``X = e`` that lint did not
    refute (``e`` not a number: a number is a value to check, not a formula).  A chain of
    equalities ``X = e_1 = ... = e_n`` none of whose steps is refuted (``refuted``: some is)
    gives ``X = e_n``, its last form.  The first equation of a name, which :mod:`.roles` counts
    as a definition (``\\omega_{p} = 1/\\tau`` with no prose announcing a result), is a result
    too where no part of it may be misread."""
    ch = item.chain
    if step.method == "extremum condition":
        return  # ("largest when $x = y$": where an extremum is, not a value of x)
    if ch is not None and not refuted and step.role != "assumption":
        _record_solved_limits(results, ch, item)
    if ch is not None and step.method == "definition" and ch.relations[0] == "=":
        value = ch.parts[1]
        if isinstance(value, sp.Expr) and value.is_number and not value.is_Rational:
            # a constant in closed form (gamma = 2 Gamma(5/4)/...): the same in the whole paper
            results.setdefault(ch.parts[0], []).append((value, item.line, step.latex))
        return
    if step.role == "definition" and step.sides is None:
        return  # (the first equation of a name is a result only where it cannot be misread)
    if ch is not None and ch.part_limits and set(ch.part_limits) == {0} and step.relation == "=" \
            and step.role != "assumption" and step.verdict != "REFUTED" and not refuted \
            and all(r == "=" for r in ch.relations):
        # lim_{P} X = e_1 = ... = e_n: the limit of X in the process P is e_n (a later lim_{P} X)
        name, value = ch.parts[0], ch.parts[-1]
        if isinstance(name, sp.Symbol) and isinstance(value, sp.Expr) and value.free_symbols \
                and name not in value.free_symbols:
            results.setdefault(limit_key(name, ch.part_limits[0]), []).append((value, item.line, step.latex))
        return
    if ch is None or step.role == "assumption" or step.relation != "=" or step.verdict == "REFUTED" or refuted \
            or any(r != "=" for r in ch.relations) or ch.part_limits:
        return
    name, value = ch.parts[0], ch.parts[-1]
    if isinstance(name, sp.Symbol) and isinstance(value, sp.Expr) and value.free_symbols \
            and name not in value.free_symbols:
        results.setdefault(name, []).append((value, item.line, step.latex))
    elif _power_of_name(name) and isinstance(value, sp.Expr) and value.free_symbols \
            and name.base not in value.free_symbols:
        # X^2 = e (the roots of a balance, a_-^2 = ...): X is determined, up to its sign
        results.setdefault(power_key(*_power_of_name(name)), []).append((value, item.line, step.latex))


def power_key(name, n):
    """The key of a result ``name^n = e`` among the results (``n`` a whole number, 2 or more)."""
    return ("power", name, n)


def _power_of_name(e):
    """``(X, n)`` for ``X^n`` (a name to a whole power of 2 or more), else None."""
    if isinstance(e, sp.Pow) and isinstance(e.base, sp.Symbol) and e.exp.is_Integer and e.exp >= 2:
        return e.base, int(e.exp)
    return None


def _root(name, results, subs):
    """``(n, |X| or X, [results used])``: the value of ``name`` that the latest result ``X^n =
    e`` determines at the values in force (the real n-th root, of e >= 0 for an even n), or None."""
    got = [(k[2], rs[-1]) for k, rs in results.items() if isinstance(k, tuple) and k[0] == "power"
           and k[1] == name]
    if not got:
        return None
    n, (e, line, tex) = max(got, key=lambda g: g[1][1])
    (value,), used = substituted([e], results, subs)
    if not (isinstance(value, sp.Expr) and value.is_number and value.is_real):
        return None
    if n % 2 == 0 and not value.is_nonnegative:
        return None
    return n, sp.real_root(value, n), [f"{tex} (line {line})"] + used


def _record_solved_limits(results, ch, item):
    r"""``... \Rightarrow \lim_P X = e_1 = ... = e_n``: a limit the chain solves for after an
    implication or equivalence (none of its steps refuted) is a result ``lim_P X = e_n``."""
    from ...reading.latex.tables import CONNECTIVES

    cuts = [k for k, r in enumerate(ch.relations) if r in CONNECTIVES]
    for c, k in enumerate(cuts):
        first, last = k + 1, (cuts[c + 1] if c + 1 < len(cuts) else len(ch.relations))
        rels = ch.relations[first:last]
        lims = ch.part_limits.get(first)
        if not rels or any(r != "=" for r in rels) or not lims \
                or any(j in ch.part_limits for j in range(first + 1, last + 1)):
            continue
        name, value = ch.parts[first], ch.parts[last]
        if isinstance(name, sp.Symbol) and isinstance(value, sp.Expr) and value.free_symbols \
                and name not in value.free_symbols:
            from .reader import part_latex

            tex = " ".join(f"{part_latex(ch, first)} = {part_latex(ch, last)}".split())
            results.setdefault(limit_key(name, lims), []).append((value, item.line, tex))


def limit_key(name, limits):
    """The key of a limit result ``lim_{limits} name = e`` among the results (no Symbol: the
    value of ``name`` itself is not what it gives)."""
    return ("lim", name, tuple(limits))


def stated_limit(part, limits, results):
    """``(e, "its latex (line N)")`` where the paper stated ``lim_{limits} part = e`` before
    (``part`` a name), else None."""
    if not limits or not isinstance(part, sp.Symbol):
        return None
    got = results.get(limit_key(part, limits))
    if not got:
        return None
    value, line, tex = got[-1]
    return value, f"{tex} (line {line})"


def under_limit(results, ch):
    r"""``results`` for the later forms of a chain that opens with a limit (``\lim_P F =
    e_1 = e_2``: each ``e`` is the value at the limit): with every name ``X`` of which the paper
    stated ``\lim_P X = v`` before taken as ``v`` ("inserting (12) into the real part of the
    limit gives")."""
    lims = ch.part_limits.get(0) if ch.part_limits and set(ch.part_limits) == {0} else None
    if not lims:
        return results
    out = dict(results)
    for key, got in results.items():
        if isinstance(key, tuple) and key[0] == "lim" and key[2] == tuple(lims):
            out[key[1]] = got
    return out


def scalars(results, real):
    """``real`` with the names a result makes scalars: a result in lowercase names (read as
    commuting scalars), real names and such names (``\\Omega^\\star = \\beta/(2\\alpha\\mu)``,
    then ``A^\\star = 2\\alpha k/(\\pi(\\Omega^\\star)^2)``): a capital letter alone does not
    make those matrices."""
    from .judge import _UPPER

    out = set(real)
    for _ in range(_ROUNDS):
        new = {name for name, got in results.items() if name not in out and isinstance(name, sp.Symbol)
               and any(all(x in out or not _UPPER.match(x.name) for x in v.free_symbols) for v, _, _ in got)}
        if not new:
            break
        out |= new
    return out


def in_force(results, defs):
    """``results`` without those a later definition replaces: a name given a value (``we now
    take $\\varepsilon = 0.005$``) after a result for it was stated has that value from there on
    (``defs``: Symbol -> Definition in force, with its line)."""
    if not defs:
        return results
    out = {}
    for name, got in results.items():
        d = defs.get(name)
        kept = got if d is None else [r for r in got if r[1] > d.line]
        if kept:
            out[name] = kept
    return out


def derived_number(ch, results, subs):
    """Is the chain's first step a number for a name the paper derived before, which the values
    in force determine (``A_0 = 4\\alpha k/\\pi`` earlier, then "with the amplitude $A_0 =
    0.0347$")?  Then it is a value to check, not one chosen (``subs``: the definitions in force
    substituted)."""
    name, printed = ch.parts[0], ch.parts[1] if len(ch.parts) > 1 else None
    if not (isinstance(printed, sp.Expr) and printed.is_number):
        return False
    if name not in results:  # a_- = 0.0202 after a_-^2 = ... (a balance's root): also a result
        return isinstance(name, sp.Symbol) and _root(name, results, subs) is not None
    (value,), _ = substituted([name], results, subs)
    return isinstance(value, sp.Expr) and not value.free_symbols


def substituted(exprs, results, subs, which=-1):
    """``(exprs with the results and then the definitions substituted, [results used])``;
    ``which``: the latest (-1) or the first (0) result stated for each name."""
    used = {}
    out = list(exprs)
    for _ in range(_ROUNDS):
        names = set().union(*[e.free_symbols for e in out if isinstance(e, sp.Basic)])
        hits = {s: results[s][which] for s in names if s in results}
        if not hits:
            break
        used.update(hits)
        out = [e.xreplace({s: v for s, (v, _, _) in hits.items()}) if isinstance(e, sp.Basic) else e
               for e in out]
    return [subs(e) for e in out], [f"{t} (line {line})" for _, (_, line, t) in sorted(
        used.items(), key=lambda kv: kv[0].name)]


def retry(v, decide, a, b, results, subs, refute=True, signs=None):
    """The verdict ``v`` of ``a = b`` or ``a < b`` (NOT-CHECKABLE), decided again through the
    results (``refute``: say that a refuted equality does not follow; an inequality lint only
    verifies; ``signs``: the names the paper states positive or negative, for a value of a
    name given by a result ``X^n = e``, :func:`from_root`)."""
    from .judge import NOT_CHECKABLE, REFUTED, VERIFIED, Verdict

    if v.verdict != NOT_CHECKABLE or not results:
        return v
    (a2, b2), used = substituted([a, b], results, subs)
    if not used:
        return from_root(v, decide, a, b, results, subs, signs or {}) if refute else v
    w = decide(a2, b2)
    if w.verdict != VERIFIED:  # a result restated later (A = (4M/pi)|W(j w)|): the first form too
        (a3, b3), used3 = substituted([a, b], results, subs, which=0)
        if used3 != used:
            w3 = decide(a3, b3)
            if w3.verdict == VERIFIED:
                w, used = w3, used3
    if w.verdict == VERIFIED:
        return Verdict(VERIFIED, f"{w.reason}, following from the paper's {'; '.join(used)}",
                       f"{w.method}; from a stated result", w.counterexample)
    if w.verdict == REFUTED and refute:
        return Verdict(NOT_CHECKABLE, f"does not follow from the paper's {'; '.join(used)}: one of "
                       f"the two is wrong ({w.reason})")
    return v


def from_root(v, decide, a, b, results, subs, signs):
    """``X = c`` (``c`` a number) where the paper stated ``X^n = e`` before: decided with ``X``
    the real root of ``e`` at the values in force; for an even ``n`` the root of the sign the
    paper states for ``X`` (``X > 0``), else of the printed sign, and then a match is only
    NOT-CHECKABLE (the paper does not say which root ``X`` is).  Never REFUTED: the value may
    be right where the result is wrong."""
    from .judge import REFUTED, VERIFIED, Verdict, nc

    name, printed = (a, b) if isinstance(a, sp.Symbol) else (b, a)
    if not (isinstance(name, sp.Symbol) and isinstance(printed, sp.Expr) and printed.is_number
            and printed.is_real):
        return v
    got = _root(name, results, subs)
    if got is None:
        return v
    n, root, used = got
    sign = signs.get(name) if n % 2 == 0 else 1
    value = root * (sign or (-1 if printed.is_negative else 1))
    w = decide(value, b) if name is a else decide(a, value)
    src = f"the paper's {'; '.join(used)}"
    if w.verdict == VERIFIED and sign:
        return Verdict(VERIFIED, f"{w.reason}, following from {src}", f"{w.method}; from a stated result",
                       w.counterexample)
    if w.verdict == VERIFIED:
        which = "negative" if printed.is_negative else "positive"
        return nc(f"the {which} root of {src} ({w.reason}); the paper does not state the sign of {name.name}")
    if w.verdict == REFUTED:
        return nc(f"does not follow from {src}: one of the two is wrong ({w.reason})")
    return v


def limit_value(expr, limits, signs=None):
    """``expr`` at the limit point(s) ``limits`` ((var, target), innermost last) when it is a
    rational function whose reduced denominator does not vanish identically there (then the
    limit is the value, for generic values of the other names); None otherwise.

    ``signs`` ({name: +1 or -1}, the names the paper states positive or negative): an
    expression with radicals of those names is read with each written ``s * y**2`` (``y > 0``),
    which makes ``sqrt`` exact; a limit ``x -> c`` of such a name is then ``y -> sqrt(s c)``
    (a limit inside the stated sign, from that side), and the value is written back in ``x``."""
    if signs and not _rational(expr):
        return _limit_under_signs(expr, limits, signs)
    return _rational_limit(expr, limits)


def _rational(e):
    from ...decision.exact import ratfunc

    try:
        ratfunc._symbols(e.xreplace({sp.pi: sp.Dummy("pi")}))
        return True
    except ratfunc._NotRational:
        return False


def _limit_under_signs(expr, limits, signs):
    """:func:`limit_value` through the substitution ``x = s * y**2`` of the signed names."""
    if not isinstance(expr, sp.Expr):
        return None
    signs = {x: s for x, s in signs.items() if x in expr.free_symbols}
    ys = {x: sp.Symbol(f"{x.name}_sq", positive=True) for x in signs}
    new = []
    for var, target in limits:
        if var in signs:
            if not (isinstance(target, sp.Expr) and target.is_Rational and signs[var] * target >= 0):
                return None
            root = sp.sqrt(signs[var] * target)
            if not root.is_Rational:
                return None
            var, target = ys[var], root
        elif isinstance(target, sp.Basic) and target.free_symbols & set(signs):
            return None
        new.append((var, target))
    val = _rational_limit(expr.xreplace({x: signs[x] * y ** 2 for x, y in ys.items()}), new)
    if val is None:
        return None
    return val.xreplace({y: sp.sqrt(signs[x] * x) for x, y in ys.items()})


def _rational_limit(expr, limits):
    from ...decision.exact import ratfunc
    from .functions import small

    # in the rational-function field, pi an indeterminate (as sympy.cancel takes it), not
    # through sympy.cancel: a tenth of a second per limit of the first paper
    pi = sp.Dummy("pi")
    e = expr.xreplace({sp.pi: pi}) if isinstance(expr, sp.Expr) else expr
    for var, target in reversed(tuple(limits)):
        if not isinstance(e, sp.Expr) or not isinstance(target, sp.Expr) or target.is_infinite:
            return None  # (at infinity no value by substitution: oo/oo is nan)
        target = target.xreplace({sp.pi: pi})
        try:
            ratfunc._symbols(e)
            ratfunc._symbols(target)
        except ratfunc._NotRational:
            return None
        if not small(e, MAX_LIMIT_OPS):
            return None
        num, den = ratfunc.numer_denom(e)
        at = den.xreplace({var: target})
        if ratfunc.is_zero(at) is not False:  # 0 there (None: cannot happen, screened above)
            return None
        e = ratfunc.cancel(num.xreplace({var: target}) / at)
    return e.xreplace({pi: sp.pi})


def limit_step(a, b, ch, k, decide, results, subs, signs=None):
    """The verdict of ``a = b`` (sides ``k``, ``k + 1`` of ``ch``) with its limits evaluated,
    after the results and definitions: VERIFIED or NOT-CHECKABLE, never REFUTED (``signs``: the
    paper's sign facts, for :func:`limit_value`)."""
    from .judge import NOT_CHECKABLE, VERIFIED, Verdict, nc

    raw, known, lim_used = [a, b], set(), []
    for i, j in enumerate((k, k + 1)):  # lim_{P} X where the paper stated lim_{P} X = e before
        got = stated_limit(raw[i], ch.part_limits.get(j, ()), results)
        if got is not None:
            raw[i], note = got
            known.add(j)
            lim_used.append(note)
    (a2, b2), used = substituted(raw, results, subs)
    used = lim_used + used
    sides = []
    for side, j in ((a2, k), (b2, k + 1)):
        lims = ch.part_limits.get(j, ()) if j not in known else ()
        val = limit_value(side, lims, signs) if lims else side
        if val is None:
            return nc("a limit lint does not evaluate (not a rational function continuous at the point)")
        sides.append(val)
    w = decide(*sides)
    given = f", following from the paper's {'; '.join(used)}" if used else ""
    if w.verdict == VERIFIED:
        return Verdict(VERIFIED, f"the limit of a rational function where it is continuous: {w.reason}{given}",
                       f"{w.method}; limit by substitution")
    why = "; one of them is wrong" if used else ""
    return Verdict(NOT_CHECKABLE, f"a limit: the sides differ at the limit point{given}{why} ({w.reason})"
                   if w.verdict != NOT_CHECKABLE else f"a limit: {w.reason}")
