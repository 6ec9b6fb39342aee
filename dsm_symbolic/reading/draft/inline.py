"""Claims in inline math: values printed for derived quantities, chains of connectives, limits,
extrema (``has its minimum at $\\tau = 0$``) and inequalities stated without a condition."""

from __future__ import annotations

import re

import sympy as sp

from ...errors import ParseError
from ..latex.convert import parse_chain
from ..latex.tables import CONNECTIVES
from ...verdicts.lint import reader as R
from . import scan as SC
from .common import _DECIMAL, Claim, _def_names, _exact, _inline_at, _lhs_rhs, _names_of, _plain

def _inline(sc, models, it, out):
    n = len(out.claims)
    _inline_claim(sc, models, it, out)
    for c in out.claims[n:]:
        c.names |= _names_of(it.chain)


_APPROX_VALUE = re.compile(r"^\s*([^=<>]+?)\s*\\approx\s*(-?\d+(?:\.\d+)?)\s*$")


def approximate_value(sc, it, out, models=()):
    """``$\\omega^\\star \\approx 14.142$``: a number printed for a derived quantity, to its digits
    (the reader keeps no chain of an approximation; a value claim compares digits anyway)."""
    m = _APPROX_VALUE.match(it.latex)
    if it.kind != "inline" or it.chain is not None or m is None:
        return
    try:
        ch = parse_chain(f"{m.group(1)} = {m.group(2)}", symbols=R._PlainNames())
    except ParseError:
        return
    if ch.relations != ["="] or not isinstance(ch.parts[0], sp.Symbol) or not ch.parts[1].is_Rational:
        return
    n = len(out.claims)
    _value(sc, it, ch, out, models)
    for c in out.claims[n:]:
        c.names |= _names_of(ch)


_EXTREMUM = re.compile(r"\b(minimum|maximum)\s+at\s*\$?\s*$"
                       r"|\b(largest|smallest)\b[^.$]{0,80}?\bat\s*\$?\s*$", re.I)
#: ``where it reaches $V^{\max} = c$``, right after an extremum's point: the extreme value
_REACHES = re.compile(r"\b(?:where|and)\s+it\s+(?:reaches|attains|takes)\s*\$?\s*$", re.I)


_ALWAYS = re.compile(r"^\s*(?:for (?:every|all)\b[^.]*)?[.;]", re.I)


_CONDITIONAL = re.compile(r"\b(?:if|whenever|when|provided|unless|for some|can|cannot|may|not|never|no|fails?|suppose|assume)\b", re.I)


def _extremum(sc, it, ch, out):
    """``the function $F$ has its minimum at $v = c$``: an ``extremum`` claim of F over v."""
    lhs, rhs = _lhs_rhs(ch)
    prose = SC.prose_before(sc.doc, it.offset, words=12)
    m = _EXTREMUM.search(prose)
    if m is None and _REACHES.search(prose):
        return _extreme_value(sc, it, ch, out)
    if m is None or not isinstance(lhs, sp.Symbol) or not (isinstance(rhs, sp.Expr) and rhs.is_Rational):
        return False
    before = [(o, t, e) for o, t, e in sc.inline_exprs if it.offset - 200 < o < it.offset and e.has(lhs)]
    before = before or _displayed(sc, it, lhs)
    at = _inline_at(sc, it)
    if not before or at is None:
        return False
    of = before[-1][1]
    word = (m.group(1) or m.group(2)).lower()
    c = out.add(Claim("extremum", "extremum", at, f"the {word} of ${of}$ over {lhs}, at the printed point",
                      {"of": of, "over": str(lhs), "find": "argmin" if word in ("minimum", "smallest") else "argmax"},
                      it.line))
    c.names |= {str(x) for x in before[-1][2].free_symbols}
    return True


def _displayed(sc, it, v):
    """``[(offset, latex, expr)]`` of the right side of the last display before ``it`` (within 600
    characters) that gives a name a formula in ``v`` (``V^\\star = F(\\rho)``: "it is largest at")."""
    for other in reversed(sc.paper.items):
        ch = other.chain
        if other.kind != "display" or not (it.offset - 600 < other.offset < it.offset) or ch is None:
            continue
        if ch.relations == ["="] and len(ch.parts) == 2 and isinstance(ch.parts[0], sp.Symbol) \
                and isinstance(ch.parts[1], sp.Expr) and ch.parts[1].has(v) and not ch.parts[1].atoms(sp.Function):
            return [(other.offset, R.part_latex(ch, 1), ch.parts[1])]
        return []
    return []


def _extreme_value(sc, it, ch, out):
    """``at $\\rho = 1$, where it reaches $V^{\\max} = c$``: the extreme value of the extremum
    claim drafted just before (its function, over the same variable)."""
    lhs, rhs = _lhs_rhs(ch)
    last = out.claims[-1] if out.claims else None
    if last is None or last.kind != "extremum" or last.keys.get("find") not in ("argmin", "argmax") \
            or not isinstance(lhs, sp.Symbol) or not isinstance(rhs, sp.Expr) or it.offset - 300 > _offset_of(sc, last):
        return False
    at = _inline_at(sc, it)
    if at is None:
        return False
    find = last.keys["find"][3:]
    c = out.add(Claim("extremum", "extremum", at, f"the {find}imum value of ${last.keys['of']}$ over {last.keys['over']}",
                      {"of": last.keys["of"], "over": last.keys["over"], "find": find}, it.line))
    c.names |= set(last.names) | {str(x) for x in rhs.free_symbols}
    return True


def _offset_of(sc, claim):
    return next((x.offset for x in sc.paper.items if x.line == claim.line and x.kind == "inline"), -10**9)


def _statement(sc, it, ch, out):
    """``$\\hat\\sigma < 2K\\tau$ for every $K, \\tau > 0$``: an inequality in a quantity an earlier
    claim derives, stated without a condition (the sentence ends, or says *for every*)."""
    if len(ch.parts) != 2 or ch.relations[0] not in ("<", ">", "\\le", "\\ge") or not _plain(ch.parts):
        return False
    names = _names_of(ch)
    if not names & set(out.defined) or ch.part_limits:
        return False
    end = sc.doc.clean[it.offset:it.offset + 400]
    after = re.sub(r"\$[^$]*\$", " M ", end[end.find("$") + 1:] if "$" in end else "")
    prose = SC.prose_before(sc.doc, it.offset, words=20)
    sentence = re.split(r"[.!?]\s", prose)[-1]
    if not _ALWAYS.match(after) or _CONDITIONAL.search(sentence):
        return False
    at = _inline_at(sc, it)
    if at is None:
        return False
    out.add(Claim("statement", "statement", at, "an inequality in a derived quantity, stated without a condition",
                  {"quantifier": "forall"}, it.line))
    return True


def _limit_readable(sc, ch, out):
    """Does the expression under the limit depend on its variable, through what it prints or a
    name an earlier claim or definition gives a value?  ``\\lim_{\\mu \\to 0} V^\\star = 0`` with
    ``V^\\star`` given no value would be decided as the limit of a constant."""
    lims = ch.part_limits.get(0, ())
    head = ch.parts[0]
    if not lims or not isinstance(head, sp.Basic):
        return False
    names = {str(x) for x in head.free_symbols}
    given = set(out.defined) | {n for _, n, _ in out.definitions}
    if _held(sc, ch, out):
        # a name the paper equates to an expression (nu_HB = sqrt(...)) that no claim gives its
        # value: the limit would be taken with it constant, and a true limit refuted
        return False
    return all(str(v) in names or names & given for v, _ in lims)


def _held(sc, ch, out):
    """The names under a limit that the paper equates to an expression in the limit's variable
    (``\\nu_{HB} = \\sqrt{\\varpi_n(...)}`` under ``\\varpi_n \\to \\infty``) and no claim defines."""
    names = {str(x) for x in ch.parts[0].free_symbols} if isinstance(ch.parts[0], sp.Basic) else set()
    given = set(out.defined) | {n for _, n, _ in out.definitions}
    var = {str(v) for v, _ in ch.part_limits.get(0, ())}
    eq = _equated(sc)
    return {n for n in names - given - var if eq.get(n, set()) & var}


def _equated(sc):
    """``{name: the names of its expression}`` for every equation ``X = e`` of the paper (``e``
    not a number and free of ``X``): quantities that change with those names."""
    out = {}
    for it in sc.paper.items:
        ch = it.chain
        if ch is None or it.table or not ch.relations or ch.relations[0] not in ("=", ":=") or ch.part_limits:
            continue
        head, value = ch.parts[0], ch.parts[1]
        if isinstance(head, sp.Symbol) and isinstance(value, sp.Expr) and not value.is_number \
                and head not in value.free_symbols:
            out.setdefault(str(head), set()).update(str(x) for x in value.free_symbols)
    return out


def _inline_claim(sc, models, it, out):
    ch = it.chain
    if ch.relations == ["="] and _extremum(sc, it, ch, out):
        return
    if _statement(sc, it, ch, out):
        return
    if ch.part_limits or "\\lim" in it.latex:
        at = _inline_at(sc, it)
        if at is not None and it.latex.lstrip().startswith("\\lim") and ch.relations == ["="]:
            if _limit_readable(sc, ch, out):
                out.add(Claim("limit", "limit", at, "a limit, printed with its value", {}, it.line))
            elif held := sorted(_held(sc, ch, out)):
                out.notes.append((it.line, it.latex, f"a limit of {', '.join(held)}, which the paper equates to an "
                                  "expression that no drafted claim defines: taken as a constant the limit would "
                                  "be wrong; give it a define (e.g. its hb_frequency claim) and add the limit claim"))
        return
    if ch.relations and all(r == "=" for r in ch.relations) and isinstance(ch.parts[-1], sp.Expr) \
            and ch.parts[-1].is_Rational and len(ch.parts) >= 2:
        _value(sc, it, ch, out, models)
        return
    if any(r in CONNECTIVES for r in ch.relations) and _plain(ch.parts) and not ch.part_limits:
        at = _inline_at(sc, it)
        if at is not None:
            out.add(Claim("chain", "chain", at, "relations joined by connectives: every step decided", {}, it.line))


def _solved(out):
    """name -> (model, quantity) for the quantities drafted claims give only through an equation
    (a frequency equation's variable, an amplitude on it): a value of one is derived, not read."""
    got = {}
    for c in out.claims:
        if c.kind == "hb_frequency" and c.keys.get("variable"):
            got.setdefault(c.keys["variable"], (c.keys["model"], "hb_frequency"))
        elif c.kind == "hb_amplitude" and "define" not in c.keys and c.id.startswith("amplitude-"):
            got.setdefault(c.id[len("amplitude-"):], (c.keys["model"], "hb_amplitude"))
    return got


def _value(sc, it, ch, out, models=()):
    lhs = ch.parts[0]
    if not isinstance(lhs, sp.Expr):
        return
    names = {str(x) for x in lhs.free_symbols}
    printed = R.part_latex(ch, len(ch.parts) - 1)
    if not _DECIMAL.match(printed.strip()):
        return
    derived = set(out.defined) | _def_names(out)
    # a number printed before it for a result (an HB frequency or amplitude, a name the paper
    # derives: "the ideal relay gives $\Omega^\ast = ...$") is no value the claim is taken at
    results = (set(out.positive) | set(SC.derived(sc))) - {n for m in models for n in m.params}
    near = {n: v for n, v in sc.values_near(it.offset, it.paragraph).items()
            if n not in names and n not in derived and n not in out.variables and n not in results}
    at = _inline_at(sc, it)
    if at is None:
        return
    vals = {n: _exact(v.value) for n, v in near.items()}
    solved = _solved(out)
    if len(ch.parts) == 2 and isinstance(lhs, sp.Symbol) and str(lhs) in solved and vals and str(lhs) not in derived:
        model, quantity = solved[str(lhs)]
        out.add(Claim("value", "value", at, f"a number printed for {lhs}, the {quantity} of model {model} "
                      f"at the values the paragraph gives", {"exact": R.part_latex(ch, 0), "derive": {
                          str(lhs): {"model": model, "quantity": quantity}}, "values": vals}, it.line))
    elif len(ch.parts) == 2 and names & derived:
        keys = {"exact": R.part_latex(ch, 0)}
        if vals:
            keys["values"] = vals
        out.add(Claim("value", "value", at, f"a number printed for {', '.join(sorted(names & derived))}, "
                      "which an earlier claim derives (or the paper defines)", keys, it.line))
    elif len(ch.parts) >= 3 and it.defining and vals and not (names - set(vals)) - {str(lhs)}:
        rest = set().union(*({str(x) for x in p.free_symbols} for p in ch.parts[1:-1]))
        if rest and rest <= set(vals):
            out.add(Claim("value", "value", at, f"a chain ending in a number, at the values the paragraph gives "
                          f"({', '.join(f'{k} = {v}' for k, v in sorted(vals.items()))})", {"values": vals}, it.line))
