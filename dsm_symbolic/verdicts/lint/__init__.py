"""``dsm lint``: check every relation a paper prints, with no claims file.

>>> from dsm_symbolic.verdicts.lint import lint_file          # doctest: +SKIP
>>> report = lint_file("paper.tex")                  # doctest: +SKIP
>>> report.counts                                    # doctest: +SKIP
{'VERIFIED': 5, 'REFUTED': 1, 'NOT-CHECKABLE': 122}

Every display equation and every inline math region with a relation is read
(:mod:`~dsm_symbolic.verdicts.lint.reader`), split into steps -- one per relation of a chain
``a = b = c < d`` and one per connective ``A \\Leftrightarrow B`` between the formulas on
either side -- and each step is decided (:mod:`~dsm_symbolic.verdicts.lint.judge`) with the paper's
definitions in force at that point: VERIFIED, REFUTED (with an exact counterexample) or
NOT-CHECKABLE (with the reason).  A definition itself (``\\tilde f := f\\tau``, ``we set
$f = -40$``) is reported as NOT-CHECKABLE with method "definition", and used from there on
to the end of its section (a number given to a name: in the rest of its paragraph; a new
value for the name, "now take $n = 3$", replaces it).  Notation that plain algebra misreads
(:mod:`~dsm_symbolic.verdicts.lint.notation`) and prose that changes what the math means
(:mod:`~dsm_symbolic.verdicts.lint.scope`: other arithmetic, proofs by contradiction, ``\\iffalse``,
``\\pi`` as a name) give NOT-CHECKABLE with the reason; a refutation in an equation being
solved for a name given an example value is withheld.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import sympy as sp

from ...reading.latex.tables import CONNECTIVES
from . import contradicts as CT
from . import functions as F
from . import judge as J
from . import limits as LM
from . import premises as PR
from . import reader as R
from . import results as RS
from . import roles as RL

__all__ = ["LintReport", "Step", "lint_file", "VERIFIED", "REFUTED", "NOT_CHECKABLE"]

VERIFIED, REFUTED, NOT_CHECKABLE = J.VERIFIED, J.REFUTED, J.NOT_CHECKABLE

_BUILD = {"<": sp.StrictLessThan, ">": sp.StrictGreaterThan, "\\le": sp.LessThan,
          "\\ge": sp.GreaterThan, "\\neq": sp.Ne, "=": sp.Eq}
_NOT_READ = {"\\equiv": "\\equiv (identically equal) is not read as a step",
             "\\in": "set membership", ":=": "a definition inside a chain",
             "\\land": "a logical combination, not a step", "\\lor": "a logical combination, not a step"}


@dataclass
class Step:
    """One decided step."""

    line: int
    label: str
    kind: str          # display / inline
    latex: str
    relation: str
    verdict: str
    reason: str
    method: str = ""
    counterexample: dict | None = None
    definitions: list = field(default_factory=list)
    #: "definition", "assumption" or "" (a relation the paper claims): :mod:`.roles`
    role: str = ""
    #: the two sides of an equality as decided (definitions and functions applied), or None
    sides: tuple | None = field(default=None, repr=False, compare=False)

    def to_json(self):
        return {"line": self.line, "label": self.label, "kind": self.kind, "latex": self.latex,
                "relation": self.relation, "verdict": self.verdict, "reason": self.reason,
                "method": self.method, "counterexample": self.counterexample,
                "definitions": list(self.definitions), "role": self.role}


@dataclass
class LintReport:
    file: str
    steps: list
    definitions: list
    facts: list
    macros: list

    @property
    def counts(self):
        out = {VERIFIED: 0, REFUTED: 0, NOT_CHECKABLE: 0}
        for s in self.steps:
            out[s.verdict] += 1
        return out

    def to_json(self):
        return {"file": self.file, "counts": self.counts,
                "steps": [s.to_json() for s in self.steps],
                "definitions": self.definitions, "sign_facts": self.facts, "macros": self.macros}


def lint_file(path) -> LintReport:
    """Lint one LaTeX file.

    Raises
    ------
    ParseError
        The file is missing, unreadable, not text, or does not balance.
    """
    paper = R.read_paper(path)
    defs: dict = {}          # Symbol -> Definition
    steps: list = []
    made: list = []          # every Definition, in order
    results = _results(paper)
    by_name: dict = {}       # Symbol -> the sign facts on it
    for f in paper.facts:
        for s in f.free_symbols:
            by_name.setdefault(s, []).append(f)
    where = {"paragraph": None, "section": None, "facts": by_name, "functions": {}, "stated": {},
             "premises": {}, "proved": {}}
    signs = J.signed_names(None, {"all_facts": by_name})
    seen: set = set()        # names that already had an equation (for the roles)
    for item in paper.items:
        _scope(item, defs, where)
        got = _withheld(item, _item_steps(item, paper, defs, results, made, where))
        lead = 1 if item.chain is not None and item.chain.leading is not None else 0
        for n, s in enumerate(got):
            s.role = RL.role(s, item, n == lead, seen)
        RL.note(item, seen)
        _restatements(item, got, where["premises"], signs, where["functions"])
        if got:
            RS.record(where["stated"], got[lead] if len(got) > lead else got[0], item,
                      refuted=any(s.verdict == REFUTED for s in got))
        steps.extend(got)
    return LintReport(
        file=paper.file, steps=steps,
        definitions=[d.describe() for d in made],
        facts=[sp.sstr(f) + (f" ({paper.fact_notes[f]})" if f in paper.fact_notes else "") for f in paper.facts],
        macros=paper.macros.describe())


def _restatements(item, got, store, signs, functions):
    """Decide the claimed equalities of ``item`` that restate an earlier equation of its
    section (:mod:`.premises`), then remember its own equation (first side = last side)."""
    PR.enter(store, item.section)
    results = {s.sides[0]: s.sides[1] for s in got
               if s.verdict == NOT_CHECKABLE and not s.role and s.relation == "=" and s.sides is not None
               and isinstance(s.sides[0], sp.Symbol) and isinstance(s.sides[1], sp.Expr)
               and s.sides[1].free_symbols and s.sides[0] not in s.sides[1].free_symbols}
    for name, (line, latex, what) in (PR.solved(results, store, signs) if results else {}).items():
        for s in got:
            if s.verdict == NOT_CHECKABLE and s.sides is not None and getattr(s.sides[0], "name", None) == name:
                s.verdict, s.method = VERIFIED, "exact: the results solve an earlier equation"
                s.reason = (f"solves {what}the paper's equation {latex} (line {line}), {name} for the "
                            f"unknown it is named after, with the results stated before it in the section (before: {s.reason})")
    for s in got:
        if s.verdict == NOT_CHECKABLE and not s.role and s.relation == "=" and s.sides is not None:
            hit = PR.restates(*s.sides, store, signs)
            if hit is not None:
                line, latex, what, renamed = hit
                s.verdict, s.method = VERIFIED, "exact: the same equation as an earlier one"
                s.reason = (f"restates {what}the paper's equation {latex} (line {line}{renamed}): the numerators "
                            f"differ by a factor that does not vanish (before: {s.reason})")
    _contradictions(item, got, store)
    eqs = [s for s in got if s.sides is not None]
    ch = item.chain
    if eqs and ch is not None and all(r == "=" for r in ch.relations) and not ch.part_limits \
            and not any(s.verdict == REFUTED for s in got) and len(eqs) == len(ch.relations):
        PR.note(store, item.line, item.latex.strip(), eqs[0].sides[0], eqs[-1].sides[1], functions)


def _contradictions(item, got, store):
    """REFUTE a derived equality of ``item`` that cannot hold with an established earlier
    equation of its section (:mod:`.contradicts`); remember the item's own established ones."""
    for s in got:
        if s.verdict == NOT_CHECKABLE and not s.role and s.relation == "=" and s.sides is not None \
                and item.derived and not item.no_refute:
            hit = CT.contradicted(PR.difference(*s.sides), store)
            if hit is not None:
                s.verdict, s.method = REFUTED, "exact: no values satisfy it with an earlier equation"
                s.reason = (f"cannot hold with the paper's equation {hit[1]} (line {hit[0]}): no values of the "
                            f"names satisfy both where both are defined (before: {s.reason})")
    for s in got:
        if s.sides is not None and s.relation == "=" and (
                s.verdict == VERIFIED and s.method.startswith(("exact: the same equation", "exact: the results"))
                or s.role == RL.ASSUMPTION):
            CT.note(store, item.line, item.latex.strip(), PR.difference(*s.sides))


def _scope(item, defs, where):
    """Drop the definitions that do not reach ``item``: numbers outside their paragraph, any
    definition outside its section.  Looked at only where the paragraph or section changes."""
    if item.section != where["section"]:
        defs.clear()
    elif item.paragraph != where["paragraph"]:
        for sym in [s for s, d in defs.items() if not d.value.free_symbols]:
            del defs[sym]
    where["section"], where["paragraph"] = item.section, item.paragraph


def _defined_in(step):
    """The names whose definitions a step used."""
    return {sp.Symbol(d.split(" = ")[0]) for d in step.definitions}


def _withheld(item, steps):
    """The steps of ``item`` with a refutation withheld where the prose says it would not stand:
    in a proof by contradiction, or in an equation being solved for a name that an example value
    was given to."""
    for s in steps:
        if s.verdict != REFUTED:
            continue
        restates = item.restated and item.chain is not None and item.chain.parts[0] in _defined_in(s)
        why = item.no_refute or (f"a new value for {item.chain.parts[0]} or a wrong one (a name with a value "
                                 "restated)" if restates else "") or ("an equation being solved: the value given to "
                                 + ", ".join(d.split(" = ")[0] for d in s.definitions)
                                 + " need not hold in it" if item.solving and s.definitions else "")
        if why:
            s.verdict, s.reason = NOT_CHECKABLE, f"{why} (read as plain algebra: {s.reason})"
            s.counterexample = None
    return steps


def _results(paper):
    """Names the paper gives a value by an equation that is not a definition (``\\omega_p =
    1/\\tau``): Symbol -> {"symbolic": [(item, value)] (the first two), paragraph: [(item,
    value)] (the first two with a number)}.  A step in such a name may use that value, so it
    is not refuted as an identity."""
    out = {}
    for item in paper.items:
        ch = item.chain
        if ch is None:
            continue
        skip_first = _defines(item, ch) or item.extremum  # (a condition of an extremum fixes nothing)
        for k, rel in enumerate(ch.relations):
            if rel not in ("=", ":=") or (k == 0 and skip_first):
                continue
            limits = getattr(ch, "part_limits", None) or {}
            if limits.get(k) or limits.get(k + 1):
                continue  # \lim_{x \to a} w = 0 gives w no value: it states a limit
            pairs = [(ch.parts[k], ch.parts[k + 1]), (ch.parts[k + 1], ch.parts[k])]
            if isinstance(ch.parts[k + 1], sp.Symbol):
                # X = Y between two names gives X (\Omega = \omega_n: the frequency is the
                # natural one); a step in Y alone cannot use it, and Y keeps no other value
                pairs = pairs[:1]
            for name, value in pairs:
                if isinstance(name, sp.Symbol) and isinstance(value, sp.Expr) \
                        and name not in value.free_symbols:
                    key = "symbolic" if value.free_symbols else item.paragraph
                    got = out.setdefault(name, {}).setdefault(key, [])
                    if len(got) < 2:
                        got.append((item, value))
    return out


def _known(results, syms, item):
    """{name: line} of the names of a step that an equation of the paper fixes: any equation
    with a symbolic value, one with a number only earlier in the same paragraph."""
    out = {}
    for s in sorted(syms, key=lambda s: s.name):
        got = results.get(s, {})
        hits = [it for it, _ in got.get("symbolic", ()) if it is not item]
        hits += [it for it, _ in got.get(item.paragraph, ())[:1] if it.offset < item.offset]
        if hits:
            out[s.name] = min(hits, key=lambda it: it.offset).line
    return out


def _item_steps(item, paper, defs, results, made, where):
    label = ", ".join(item.labels)
    base = dict(line=item.line, label=label, kind=item.kind)
    if item.chain is None:
        return [Step(**base, latex=item.latex, relation="", verdict=NOT_CHECKABLE, reason=item.problem)]
    ch = item.chain
    out = []
    first = 0
    funcs = where["functions"]
    fdef = _function_definition(ch, defs, funcs)
    redef = None if fdef is not None else _function_definition(ch, defs, funcs, again=True)
    applied = _applied_keys(funcs) | set(where.get("keys", {}).values())
    blocked = any(key in paper.functions and key not in applied for _, key in J.calls(item.latex))
    if not blocked:  # (a step with an atom the paper uses as an undefined function gets no verdict)
        ch.parts = [_prepare(p, funcs) for p in ch.parts]
    if ch.leading is not None:
        out.append(Step(**base, latex=f"{ch.leading} {R.part_latex(ch, 0)}", relation=ch.leading,
                        verdict=NOT_CHECKABLE,
                        reason=f"continues the math before it (starts with {ch.leading})"))
    if fdef is not None:
        name, (params, body) = fdef
        text = f"{R.part_latex(ch, 0)} {ch.relations[0]} {R.part_latex(ch, 1)}"
        funcs[name] = (params, body)
        _note_key(where, name, ch)
        out.append(Step(**base, latex=text, relation=ch.relations[0], verdict=NOT_CHECKABLE,
                        reason=f"definition of the function {name}({', '.join(p.name for p in params)}) "
                        f"= {sp.sstr(body)}, applied in the rest of the paper", method="function definition"))
        first = 1
    elif _defines(item, ch, defs) and not RS.derived_number(ch, RS.in_force(where["stated"], defs),
                                                             lambda e: _subs(e, defs)):
        sym, value_raw = ch.parts[0], ch.parts[1]
        value = _subs(value_raw, defs)
        text = f"{R.part_latex(ch, 0)} {ch.relations[0]} {R.part_latex(ch, 1)}"
        why = J.kind_problem(value) if not isinstance(value, sp.MatrixBase) else "a matrix"
        why = why or J.paren_problem(_GAMMA_OF_NUMBER.sub(" 1 ", R.part_latex(ch, 1)), paper.functions)[0] \
            or J.upright_problem(R.part_latex(ch, 1))
        if not why and sym in value.free_symbols:
            why = f"{sym.name} occurs on its own right side"
        if why:
            out.append(Step(**base, latex=text, relation=ch.relations[0], verdict=NOT_CHECKABLE,
                            reason=f"definition of {sym.name} not used: {why}"))
        else:
            defs[sym] = R.Definition(sym.name, sym, value, item.line, text, item.paragraph)
            made.append(defs[sym])
            out.append(Step(**base, latex=text, relation=ch.relations[0], verdict=NOT_CHECKABLE,
                            reason=f"definition of {sym.name} = {sp.sstr(value)}, used "
                            + ("in the rest of its section" if value.free_symbols else "in the rest of its paragraph"),
                            method="definition"))
        first = 1
    segs = R.segments(ch)
    names = set().union(*[p.free_symbols for p in ch.parts if isinstance(p, sp.Basic)])
    names |= set().union(*[defs[s].value.free_symbols for s in names if s in defs])
    facts = list(dict.fromkeys(f for s in sorted(names, key=lambda s: s.name)
                               for f in where["facts"].get(s, ())))
    ctx = {"functions": paper.functions, "applied": applied, "blocked": blocked, "facts": facts,
           "point_facts": [_subs(f, defs) for f in facts], "paragraph": item.paragraph,
           "results": results, "item": item, "real": paper.real, "scalars": RS.scalars(where["stated"], paper.real), "vectors": paper.vectors,
           "defs": defs, "stated": RS.in_force(where["stated"], defs), "all_facts": where["facts"], "imag": paper.imag, "proved": where["proved"],
           "restating": redef is not None and item.restating and redef[1][0] == funcs[redef[0]][0]}  # (same argument)
    for k in range(first, len(ch.relations)):
        rel = ch.relations[k]
        try:
            if rel in CONNECTIVES:
                out.append(_connective(ch, k, segs, defs, ctx, base))
            else:
                out.append(_relation(ch, k, segs, defs, ctx, base, item.fact))
        except (ArithmeticError, TypeError, ValueError, AttributeError, RecursionError,
                NotImplementedError) as exc:  # SymPy gave up on this step: say so, go on
            out.append(Step(**base, latex=f"{R.part_latex(ch, k)} {rel} {R.part_latex(ch, k + 1)}",
                            relation=rel, verdict=NOT_CHECKABLE,
                            reason=f"not decided: {type(exc).__name__} while computing"))
    if redef is not None and not any(s.verdict == REFUTED for s in out):  # a new definition holds from here on
        funcs[redef[0]] = redef[1]
        if out and out[-1].verdict != VERIFIED:
            out[-1].reason += f"; {redef[0]} is this expression from here on"
    return out


#: ``\Gamma(5/4)``: the Gamma function at a number (in a definition of a constant, read so)
_GAMMA_OF_NUMBER = re.compile(r"\\Gamma\s*(?:\\left\s*)?\(\s*[0-9]+\s*(?:/\s*[0-9]+\s*)?(?:\\right\s*)?\)")


def _function_definition(ch, defs, funcs, again=False):
    """``(name, (parameters, body))`` if the chain's first step defines a function of the paper
    (``W(s) = ...``, not yet defined; the body with the definitions in force substituted and the
    functions defined before applied), else None.  ``again``: the same for a function that has a
    definition (a new one from here on: ``N(a)`` of another element, ``G(\\tilde s)`` scaled)."""
    if not ch.relations or ch.relations[0] not in ("=", ":=") or 0 in ch.part_limits or 1 in ch.part_limits:
        return None
    got = F.definition(ch.parts[0], ch.parts[1])
    if got is None or (got[0] in funcs) != again:
        return None
    name, (params, value) = got
    body = F.apply(value, funcs)  # in the printed names: definitions apply where it is used
    if J.kind_problem(body):
        return None
    return name, (params, body)


def _prepare(part, funcs):
    """A side with the paper's functions applied and ``Re``/``Im`` evaluated (names real) where
    that can be done exactly; as printed otherwise."""
    if not isinstance(part, sp.Expr):
        return part
    evaluated = F.parts_evaluated(part, funcs)
    return F.apply(evaluated if evaluated is not None else part, funcs)


def _note_key(where, name, ch):
    """Remember how the definition of ``name`` prints its atom (``G_{\\mathrm{D},\\sigma}`` ->
    ``G_D,\\sigma``), so that applications printed the same way are read as applications."""
    m = R._ATOM_CALL.match(R.part_latex(ch, 0))
    if m:
        where.setdefault("keys", {})[name] = R.atom_key(m.group(1))


def _applied_keys(funcs):
    """Printed atom keys (``G_S``) of the functions the paper defines: applications of them are
    read as such, not as products."""
    return {name for name in funcs}


def _defines(item, ch, defs=()):
    """Is the chain's first step a definition of a plain name (or a new value for a name that
    has one: "now take $n = 3$")?"""
    if not ch.relations or ch.relations[0] not in (":=", "=") or 0 in ch.part_limits or item.extremum:
        return False
    if not isinstance(ch.parts[0], sp.Symbol) or "(" in R.part_latex(ch, 0):
        return False
    if len(ch.parts) > 1 and isinstance(ch.parts[1], sp.Symbol) and ch.relations[0] == "=":
        return False  # a = b between two names says nothing definite
    return ch.relations[0] == ":=" or (item.kind == "inline" and item.defining) \
        or (ch.parts[0] in defs and not item.restated)


def _subs(e, defs):
    if not defs or not isinstance(e, sp.Basic):
        return e
    return e.xreplace({s: d.value for s, d in defs.items()})


def _used(exprs, defs):
    syms = set()
    for e in exprs:
        if isinstance(e, sp.Basic):
            syms |= e.free_symbols
    return [defs[s].describe() for s in sorted((s for s in syms if s in defs), key=lambda s: s.name)]


def _segment_of(segs, k):
    for a, b in segs:
        if a <= k <= b:
            return a, b
    return k, k


def _decide_statement(make, raw_parts, subd_parts, latex, ctx):
    """An inequality or connective step, ``make(parts)`` building the statement from its sides.

    First in the printed names under the paper's sign facts (a statement true for all values
    of a name is true for the value the paper defines), then with the definitions substituted.
    The method of a verdict reached in the printed names ends in ``:raw``.
    """
    for obj in tuple(raw_parts) + tuple(subd_parts):
        why = J.kind_problem(obj)
        if why:
            return J.nc(why)
    v = J.statement(make(raw_parts), raw_parts, latex, ctx)
    if v.verdict == VERIFIED or list(raw_parts) == list(subd_parts):
        v.method += ":raw"
        return v
    sub = J.statement(make(subd_parts), subd_parts, latex, ctx)
    if sub.verdict != VERIFIED and v.reason.startswith("false for some"):
        v.method += ":raw"  # the printed names' counterexample says more than "undecided"
        return v
    return sub


def _relation(ch, k, segs, defs, ctx, base, item_fact=False):
    rel = ch.relations[k]
    la, lb = R.part_latex(ch, k), R.part_latex(ch, k + 1)
    a_raw, b_raw = ch.parts[k], ch.parts[k + 1]
    step = dict(base, latex=f"{la} {rel} {lb}", relation=rel)
    used = _used((a_raw, b_raw), defs)
    lim = k in ch.part_limits or k + 1 in ch.part_limits
    if rel in _NOT_READ:
        v = J.nc(_NOT_READ[rel])
    elif k == 0 and rel == "=" and ctx["item"].extremum:
        return Step(**step, verdict=NOT_CHECKABLE, method="extremum condition",
                    reason="where the prose says an extremum is attained: a condition of the extremum "
                    "(lint does not decide extrema), neither a definition nor a value of the name")
    elif lim:
        lctx = dict(ctx, derivation=False, known={}, constant_side=False)
        v = J.nc(J.paren_problem(la + " ; " + lb, ctx["functions"], ctx["applied"])[0]) if ctx["blocked"] else \
            LM.limit_relation(a_raw, b_raw, ch, k, la, lb, lctx, _BUILD,
                                 (lambda e: _subs(e, defs)) if defs else None)
    else:
        a, b = _subs(a_raw, defs), _subs(b_raw, defs)
        s0, s1 = _segment_of(segs, k)
        parts = ch.parts[s0:s1 + 1]
        syms = set().union(*[p.free_symbols for p in (a_raw, b_raw, a, b) if isinstance(p, sp.Basic)])
        sctx = dict(ctx, derivation=len(parts) >= 3 or (k == 0 and ctx.get("restating")), known=_known(ctx["results"], syms, ctx["item"]),
                    constant_side=any(isinstance(p, sp.Expr) and p.is_number for p in parts)
                    and any(isinstance(p, sp.Basic) and p.free_symbols for p in parts))
        v = None
        one_name = rel != "=" and not J.paren_problem(la + " ; " + lb, ctx["functions"])[0] and any(
            isinstance(x, sp.Symbol) for x in (a_raw, b_raw)) and any(
            isinstance(x, sp.Expr) and x.is_Rational for x in (a_raw, b_raw))
        if item_fact:
            v = J.nc("a sign condition the paper states; used as an assumption for inequalities")
        elif one_name:
            v = J.nc("a condition on one name: an assumption or requirement, not a derivation")
        elif rel == "=":
            if used:  # an identity in the printed names holds for any values they are given
                v = J.equality(a_raw, b_raw, a_raw, b_raw, la, lb, sctx)
                used = [] if v.verdict == VERIFIED else used
            if v is None or v.verdict != VERIFIED:
                v = J.equality(a_raw, b_raw, a, b, la, lb, sctx)
            if v.verdict == REFUTED:  # one reader's bug cannot refute alone
                from .second import checked

                v = checked(v, la, lb, a_raw, b_raw, lambda e: _subs(e, defs))
            v = RS.retry(v, lambda x, y: J.equality(a_raw, b_raw, x, y, la, lb, dict(sctx, known={})),
                         a_raw, b_raw, RS.under_limit(ctx["stated"], ch), lambda e: _subs(e, defs),
                         signs=J.signed_names(None, ctx))
        else:
            build = _BUILD[rel]
            v = _decide_statement(lambda ps: build(ps[0], ps[1], evaluate=False), (a_raw, b_raw),
                                  (a, b), la + " ; " + lb, sctx)
            used = [] if v.method.endswith(":raw") else used
            v.method = v.method.removesuffix(":raw")
            v = RS.retry(v, lambda x, y: J.statement(build(x, y, evaluate=False), (x, y), la + " ; " + lb,
                                                     dict(sctx, facts=LM.facts_on(ctx["all_facts"], (x, y)))),
                         a_raw, b_raw, ctx["stated"], lambda e: _subs(e, defs), refute=False)
    v = _parts_read_real(v, la + " " + lb)
    sides = (_subs(a_raw, defs), _subs(b_raw, defs)) if rel == "=" and not lim else None
    if sides is not None and J.reading_problem(la, lb, (a_raw, b_raw) + sides, _calls_read(ctx, sides)):
        sides = None  # (a step that may be misread neither restates an equation nor is one)
    return Step(**step, verdict=v.verdict, reason=v.reason, method=v.method,
                counterexample=v.counterexample, definitions=used, sides=sides)


_PARTS = re.compile(r"\\(?:Im|Re|Imag|Real)(?![A-Za-z])|\\operatorname\s*\{\s*(?:Im|Re)\s*\}")


def _calls_read(ctx, sides):
    """``ctx`` with the applications the sides hold counted as applied where they can be nothing
    else: a function the paper prints on a left side (``N(A) = ...``), or one of two or more
    arguments (``N(a, \\omega)``: a list in parentheses is no factor).  For :mod:`.premises`
    they are applications, mapped to the paper's definitions there."""
    from sympy.core.function import AppliedUndef

    apps = {f.func.__name__ for o in sides if isinstance(o, sp.Basic) for f in o.atoms(AppliedUndef)
            if f.func.__name__ in ctx["functions"] or len(f.args) >= 2}
    return dict(ctx, applied=set(ctx["applied"]) | apps)


def _parts_read_real(v, latex):
    """A step with a real or imaginary part was evaluated with the names read as real: say so,
    and do not refute on that reading."""
    if not _PARTS.search(latex) or v.verdict == NOT_CHECKABLE:
        return v
    if v.verdict == REFUTED:
        return J.nc(f"a real or imaginary part, read with the names real: {v.reason}")
    v.reason += " (real and imaginary parts taken with the names read as real)"
    return v


def _formula(ch, seg):
    """(relations, LaTeX, parts, problem) of the formula on parts seg[0]..seg[1]."""
    a, b = seg
    texts = [R.part_latex(ch, a)]
    rels, parts = [], [ch.parts[a]]
    for j in range(a, b):
        rels.append(ch.relations[j])
        texts += [ch.relations[j], R.part_latex(ch, j + 1)]
        parts.append(ch.parts[j + 1])
    text = " ".join(texts)
    if not rels:
        return rels, text, parts, "a side of the connective has no relation"
    if any(j in ch.part_limits for j in range(a, b + 1)):
        return rels, text, parts, LM.LIMIT_PROBLEM
    bad = [r for r in rels if r not in _BUILD]
    if bad:
        return rels, text, parts, _NOT_READ.get(bad[0], f"the relation {bad[0]}")
    return rels, text, parts, ""


def _conj(rels, parts):
    return sp.And(*[_BUILD[r](x, y, evaluate=False) for r, x, y in zip(rels, parts, parts[1:])])


def _connective(ch, k, segs, defs, ctx, base):
    rel = ch.relations[k]
    left = _segment_of(segs, k)[0], k
    right = k + 1, _segment_of(segs, k + 1)[1]
    rl, tl, pl, wl = _formula(ch, left)
    rr, tr, pr, wr = _formula(ch, right)
    step = dict(base, latex=f"{tl} {rel} {tr}", relation=rel)
    used = _used(pl + pr, defs)
    limited = None
    if (wl or wr) in (LM.LIMIT_PROBLEM,) and not (wl and wl != LM.LIMIT_PROBLEM) and not (wr and wr != LM.LIMIT_PROBLEM):
        limited = LM.limit_parts(ch, left[0], right[1], ctx)
        if limited is not None:
            wl = wr = ""
            (pl, pr), lim_used = (limited[0][:len(pl)], limited[0][len(pl):]), limited[1]
    if rel in _NOT_READ:
        v = J.nc(_NOT_READ[rel])
    elif wl or wr:
        v = J.nc(wl or wr)
    elif "=" in rl + rr and rel == "\\Rightarrow":
        v = J.nc("an implication between equations (solving an equation)")
    else:
        n = len(pl)
        join = sp.Equivalent if rel == "\\Leftrightarrow" else sp.Implies

        def make(ps):
            return join(_conj(rl, list(ps[:n])), _conj(rr, list(ps[n:])))

        raw = pl + pr
        if limited is not None:  # the results brought names in: their sign facts too
            ctx = dict(ctx, facts=list(dict.fromkeys(list(ctx["facts"]) + LM.facts_on(ctx["all_facts"], raw))))
        v = _decide_statement(make, raw, [_subs(p, defs) for p in raw], tl + " ; " + tr, ctx)
        if v.method.endswith(":raw"):
            used = []
            v.method = v.method.removesuffix(":raw")
        if limited is not None:  # the limits taken by substitution: verified, never refuted
            if v.verdict != VERIFIED:
                v = J.nc(f"a limit: at the limit values, {v.reason}")
            else:
                v.reason += "; the limits at their values" + (
                    f", following from the paper's {'; '.join(lim_used)}" if lim_used else "")
                v.method += "; limit by substitution"
    return Step(**step, verdict=v.verdict, reason=v.reason, method=v.method,
                counterexample=v.counterexample, definitions=used)
