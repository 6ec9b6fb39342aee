"""Claims matched to what the models derive, one per display or inline relation that fits a kind.

Each match says why it was made (``why``); whatever does not fit is a note with the reason.
Matching is conservative where a claim could refute: an equation becomes an ``identity`` or a
``chain`` only where it reads as a derivation (three or more sides, a rewrite through a
definition the paper makes, a part of a transfer function the draft defines), never an equation
being solved; an HB frequency or amplitude only where its formula names the actuator's
parameters (a formula without them is about another loop).
"""

from __future__ import annotations

import dataclasses
import re

import sympy as sp

from ..claimsfile.locate import row_pieces
from ..latex.convert import parse_chain
from ..latex.tables import CONNECTIVES
from ...verdicts.lint import reader as R
from ...verdicts.lint.notation import UNIT_NOT_READ
from . import models as M
from . import scan as SC
from . import circular as CI
from .common import (_FIXED_FREQ, _FREQ, _FREQ_VARIABLE, UNCHECKED, Claim, Matched, S, _balance_form, _def_names, _expanded,
                     _functions_ok, _hysteresis_missing, _inline_at, _is_amplitude_name, _latex_of, _lhs_rhs,
                     _names_by_first_step, _names_of, _plain, _stated_before, _sym, define_name)
from .inline import _inline, approximate_value
from .prose import comparisons
from .responses import frequency_response as _frequency_response, settle_pending as _settle_pending
from .stability import hurwitz_claim, hurwitz_polynomials, sliding_claim

def match(sc, models) -> Matched:
    out = Matched()
    _definitions(sc, out)
    for it in sc.paper.items:
        try:
            _item(sc, models, it, out)
        except (ArithmeticError, TypeError, ValueError, AttributeError, NotImplementedError, RecursionError) as exc:
            # SymPy on math no paper of the examples prints: the item is left to the reader
            out.notes.append((it.line, it.latex, f"the draft could not read it ({type(exc).__name__})"))
    _settle_pending(out)
    # the condition a describing function is printed with is the claim's assume, not a claim
    assumed = {(c.line, a) for c in out.claims + out.unchecked if c.kind == "describing_function"
               for a in c.keys.get("assume", ())}
    out.notes = [n for n in out.notes if (n[0], n[1]) not in assumed]
    try:
        comparisons(sc, models, out)
    except (ArithmeticError, TypeError, ValueError, AttributeError) as exc:
        out.notes.append((0, "comparisons in words", f"the draft could not read them ({type(exc).__name__})"))
    try:
        hurwitz_polynomials(sc, models, out)
    except (ArithmeticError, TypeError, ValueError, AttributeError, NotImplementedError, RecursionError) as exc:
        out.notes.append((0, "Hurwitz polynomials", f"the draft could not read them ({type(exc).__name__})"))
    return out


def _item(sc, models, it, out):
    if it.kind == "display":
        _display(sc, models, it, out)
    elif it.chain is not None and hurwitz_claim(sc, models, it, it.chain, _inline_at(sc, it), out):
        return
    elif it.chain is not None and not it.fact:
        if _inline_switch(sc, models, it, out):
            return
        _inline(sc, models, it, out)
    elif it.chain is None:
        if it.kind == "inline" and it.problem.endswith(UNIT_NOT_READ):  # (so it gives no example value)
            out.notes.append((it.line, it.latex, it.problem))
        approximate_value(sc, it, out, models)


def _inline_switch(sc, models, it, out):
    """A describing function or an HB equation printed inline (``$N(a) = 4/(\\pi a)$``)."""
    for fn in (_df, _hb_equation):
        n = len(out.claims)
        got = fn(sc, models, it, it.chain, _inline_at(sc, it) or None, out)
        if got == UNCHECKED:
            return True
        if got is True:
            if out.claims[n:] and out.claims[-1].at is None:
                out.claims.pop()
                return False
            out.claims[-1].names |= _names_of(it.chain)
            return True
    return False


# ------------------------------------------------------------------ definitions
def _definitions(sc, out):
    """``x := e`` anywhere; ``x = c`` for a constant ``c`` after *with*, *where*, ... (not a
    number: that is an example value)."""
    for it in sc.paper.items:
        ch = it.chain
        if ch is None or len(ch.parts) != 2 or it.kind != "inline":
            continue
        lhs, rhs = ch.parts
        if not isinstance(lhs, sp.Symbol) or not isinstance(rhs, sp.Expr):
            continue
        if ch.relations == [":="] or (ch.relations == ["="] and it.defining and not rhs.free_symbols
                                        and not rhs.is_Rational and rhs.has(sp.gamma, sp.pi)) \
                or (ch.relations == ["="] and it.defining and _names_a_coefficient(sc, it, lhs, rhs)):
            at = _inline_at(sc, it)
            if at is None:
                continue
            out.definitions.append((at, str(lhs), rhs))


def _names_a_coefficient(sc, it, lhs, rhs):
    """``with parameters $a_2 = 2l\\tau - f l\\tau^2$``: a name the display just before uses, given
    a formula in other names, and never given one elsewhere."""
    if not rhs.free_symbols or lhs in rhs.free_symbols or rhs.atoms(sp.Function):
        return False
    before = [d for d in sc.paper.items if d.kind == "display" and d.offset < it.offset]
    if not before or it.offset - before[-1].offset > 600:
        return False
    d = before[-1]
    if d.chain is None or lhs not in set().union(*(p.free_symbols for p in d.chain.parts if isinstance(p, sp.Basic))):
        return False
    others = [o for o in sc.paper.items if o is not it and o.chain is not None and o.chain.parts
              and o.chain.parts[0] == lhs and o.chain.relations[:1] in (["="], [":="])]
    same = all(len(o.chain.parts) == 2 and isinstance(o.chain.parts[1], sp.Expr)
               and sp.expand(o.chain.parts[1] - rhs) == 0 for o in others)
    return same and not any(o.offset < it.offset for o in others)  # the first of equal ones


def _display_at(sc, it, equation=None):
    label = SC.label_of(it)
    if label is not None:
        return label if equation is None else {"label": label, "equation": equation}
    if equation is not None:
        return None
    nxt = [d for d in sc.paper.items if d.kind == "display" and d.offset > it.offset]
    if nxt and nxt[0].labels:
        return {"before": nxt[0].labels[0]}
    return None


# ------------------------------------------------------------------ displays
def _display(sc, models, it, out):
    if it.chain is None and SC.label_of(it) and _control_law(sc, models, it, out):
        return
    if it.chain is None:
        pieces = row_pieces(it.latex)
        if len(pieces) > 1 and SC.label_of(it):
            for k, piece in enumerate(pieces, 1):
                try:
                    ch = parse_chain(piece, symbols=R._PlainNames())
                except Exception:
                    out.notes.append((it.line, piece, "not read"))
                    continue
                out.names |= {str(x) for p in ch.parts if isinstance(p, sp.Basic) for x in p.free_symbols}
                _equation(sc, models, it, ch, out, equation=k, latex=piece)
            return
        out.notes.append((it.line, it.latex, it.problem or "not read"))
        return
    k = SC.piece_index(sc, it)
    if k is False:
        out.notes.append((it.line, it.latex, "one of several equations of its row, which the claims "
                                             "file cannot point to"))
        return
    _equation(sc, models, it, it.chain, out, equation=k, latex=it.latex)


def _control_law(sc, models, it, out):
    """``u = -l^{-1}(K\\sign(\\sigma_D) + h f z + h g x)``: the control law an ``[smc]`` model
    composes from its reaching law and manifold (lint withholds such rows for the notation
    ``l^{-1}(...)``, the claims file's reader takes them)."""
    try:
        ch = parse_chain(it.latex, symbols=R._PlainNames())
    except Exception:
        return False
    lhs, rhs = _lhs_rhs(ch)
    if lhs != _sym("u") or not isinstance(rhs, sp.Expr) or len(rhs.atoms(sp.sign)) != 1:
        return False
    (sg,) = rhs.atoms(sp.sign)
    sig = sg.args[0]
    if not isinstance(sig, sp.Symbol) or not str(sig).startswith("sigma"):
        return False
    suffix = str(sig)[len("sigma"):].lstrip("_")
    hits = [m for m in models if m.form == "smc" and m.suffix == suffix and m.reaching]
    if len(hits) != 1:
        return False
    m = hits[0]
    c = out.add(Claim("control-law", "model_equation", SC.label_of(it),
                      f"u solved from the reaching law through manifold {sig} of model {m.name}",
                      {"model": m.name, "quantity": "control_law", "sliding": str(sig)}, it.line))
    c.names |= _names_of(ch)
    return True


def _equation(sc, models, it, ch, out, equation=None, latex=""):
    at = _display_at(sc, it, equation)
    if at is None:
        out.notes.append((it.line, latex, "no unique location for an unlabelled display"))
        return
    if ch.part_limits or "\\lim" in latex:
        out.notes.append((it.line, latex, "a limit inside a display: no kind the draft places"))
        return
    if SC.label_of(it) and equation is None and _control_law(sc, models, it, out):
        return
    if CI.defining_equation(models, it, at, out) == UNCHECKED:
        return
    reason = None
    for fn in (hurwitz_claim, sliding_claim, _tf, _df, _hb_equation, _frequency, _amplitude, _amplitude_chain,
               _frequency_equation, _frequency_response, CI.restated_part, _chain, _identity):
        reason = fn(sc, models, it, ch, at, out)
        if reason == UNCHECKED:
            return
        if reason is True:
            out.claims[-1].names |= _names_of(ch)
            return
        if isinstance(reason, str):
            break
    out.notes.append((it.line, latex, reason or "matches no kind the draft knows"))


def _tf(sc, models, it, ch, at, out):
    lhs, rhs = _lhs_rhs(ch)
    if not isinstance(lhs, sp.Function) or lhs.args != (S,) or not isinstance(rhs, sp.Expr):
        return None
    if not rhs.has(S) or rhs.atoms(sp.Function):
        return None
    name = type(lhs).__name__
    printed, rhs = rhs, _expanded(rhs, out)
    for m, output in [(m, o) for m in _by_suffix(models, name) for o in ("sigma", "x")]:
        want = M.feedback_tf(m, output)
        if want is None:
            continue
        form = "feedback" if sp.cancel(rhs - want) == 0 else ("switch" if sp.cancel(rhs + want) == 0 else None)
        if form:
            out.forms[name] = form
            keys = {"model": m.name, "input": form}
            if output == "x":
                keys["output"] = "x"
            if m.printed_at == it.line:
                return CI.restated_tf(m, it, name, it.latex.split("(")[0].strip(), keys, at, out)
            if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", name):
                keys["define"] = define_name(name, it)
                out.functions[name] = None
            why = f"the loop of model {m.name} ({'; '.join(m.sources)})"
            what = f"a rational function of s times the delay e^(-{m.delay} s)" if m.delay else "a rational function of s"
            c = out.add(Claim("tf", "transfer_function", at, f"{name}(s) is {what}; {why}",
                              keys, it.line))
            out.functions[name] = c.id
            return True
    if CI.closed_tf(sc, _by_suffix(models, name), it, name, printed, at, out):
        return True
    return (f"{name}(s) is a transfer function, but equals no loop read from the paper's equations "
            "(the draft may misread them): check it by hand")


def _nonlin_params(m):
    return {str(x) for k, v in m.nonlin.items() if k != "kind" for x in getattr(v, "free_symbols", ())} \
        | ({str(x) for x in m.gain.free_symbols} if m.gain is not None else set())


def _suffix_of(name):
    """The subscript a quantity's name ends in (``omega_pS``: "S", ``sigmahat_D``: "D")."""
    m = re.search(r"_(?:p)?([A-Z][A-Za-z]*)$", name)
    return m.group(1) if m else ""


def _by_suffix(models, name):
    """The models whose manifold subscript the name carries, when the models differ by it."""
    suf = _suffix_of(name)
    if len({m.suffix for m in models}) > 1 and suf:
        hit = [m for m in models if m.suffix and suf.startswith(m.suffix)]
        if hit:
            return hit
    return models


def _pick(models, names, two_args=None, quantity="", same_switch=False):
    models = _by_suffix(models, quantity) if quantity else models
    """The model a formula in ``names`` is about: the one whose switch parameters it names most;
    with none named, the relay (whose HB frequency does not depend on them)."""
    if not models:
        return None
    if two_args is not None:
        cands = [m for m in models if (m.kind == "super_twisting") == two_args]
    else:
        cands = list(models)
    if not cands:
        return None
    score = [(len(_nonlin_params(m) & names), m) for m in cands]
    best = max(s for s, _ in score)
    top = [m for s, m in score if s == best]
    if len(top) == 1:
        return top[0]
    if same_switch and all(m.nonlin == top[0].nonlin and m.gain == top[0].gain for m in top):
        return top[0]  # a describing function is the switch's alone, whatever the manifold
    whole = [m for m in top if _nonlin_params(m) <= names]
    if best and len(whole) == 1:
        return whole[0]  # the one switch whose every parameter the formula names
    if best == 0:
        relay = [m for m in top if m.kind == "relay"]
        return relay[0] if len(relay) == 1 else None
    return None


def _df(sc, models, it, ch, at, out):
    lhs, rhs = _lhs_rhs(ch)
    if not isinstance(lhs, sp.Function) or not type(lhs).__name__.startswith("N"):
        return None
    if not all(isinstance(a, sp.Symbol) for a in lhs.args) or not lhs.args:
        return None
    names = {str(x) for x in rhs.free_symbols}
    m = _pick(models, names, two_args=len(lhs.args) == 2, same_switch=True)
    if m is None:
        return "a describing function, but no model (or several) fits it"
    extra = names - {str(a) for a in lhs.args} - _nonlin_params(m) - _def_names(out) - {"pi", "i"}
    if extra:
        return (f"a describing function naming {', '.join(sorted(extra))}, which the switch of model "
                f"{m.name} ({m.kind}) does not have: another switch's?")
    keys = {"model": m.name}
    amp = str(lhs.args[0])
    out.positive.setdefault(amp, "the describing function's amplitude")
    if m.kind in ("relay_hysteresis", "dead_zone_relay"):
        b = str(m.nonlin["hysteresis" if m.kind == "relay_hysteresis" else "dead_zone"])
        cond = _stated_before(sc, it, amp, b)
        if cond is None:
            return (f"the describing function of the {m.kind.replace('_', ' ')} holds for {amp} > {b}, which the "
                    "text before it does not state")
        keys["assume"] = [cond]
    out.switches[type(lhs).__name__] = m.name
    if m.switch_at == it.line:
        return CI.unchecked_df(m, it, keys, at, out)
    out.add(Claim("df", "describing_function", at, f"N of the argument(s) {', '.join(map(str, lhs.args))}; "
                  f"the switch of model {m.name} ({m.kind})", keys, it.line))
    return True


def _hb_equation(sc, models, it, ch, at, out):
    lhs, rhs = _lhs_rhs(ch)
    if lhs is None or not isinstance(lhs, sp.Expr) or not isinstance(rhs, sp.Expr):
        return None
    if isinstance(rhs, sp.Function) and not isinstance(lhs, sp.Function):
        lhs, rhs = rhs, lhs
    lhs, rhs = _balance_form(lhs, rhs)
    if not isinstance(lhs, sp.Function) or len(lhs.args) != 1 or not (lhs.args[0].has(_sym("i")) or lhs.args[0].has(sp.I)):
        return None
    ns = [f for f in rhs.atoms(sp.Function) if type(f).__name__.startswith("N")]
    if len(ns) != 1:
        return None
    g = type(lhs).__name__
    n = type(ns[0]).__name__
    m = next((m for m in models if m.name == out.switches[n]), None) if n in out.switches else \
        _pick(_by_suffix(models, g), set(), two_args=len(ns[0].args) == 2)
    if m is None:
        return "a harmonic-balance equation, but no model (or several) fits it"
    form = out.forms.get(g, "feedback")
    w = sp.cancel(lhs.args[0].subs(_sym("i"), sp.I) / sp.I)
    if isinstance(w, sp.Symbol):
        out.positive.setdefault(str(w), "the HB equation's frequency")
    if CI.hb_sign_read(m, it):
        return CI.unchecked_hb(m, it, g, form, at, out)
    out.add(Claim("hb-equation", "hb_equation", at, f"{g}(i w) against 1/{type(ns[0]).__name__}: the HB equation "
                  f"of model {m.name}, {g} in the {form} form" + (" (claim " + out.functions[g] + ")" if g in out.functions else ""),
                  {"model": m.name, "transfer": form}, it.line))
    return True


def _quantity_ok(m, names, frequency=False):
    """Does a formula in ``names`` name every parameter of the model's loop (the actuator's)?
    A frequency need not name a gain of the loop (``k`` of ``k/(s(Ts+1))``), on which the phase,
    and so the HB frequency, does not depend."""
    want = {str(x) for x in m.loop_tf.free_symbols} - {"s"}
    if frequency:
        want -= {str(x) for x in m.loop_tf.free_symbols if x != S and not sp.cancel(m.loop_tf / x).has(x)}
    return want <= names


def _without_actuator(sc, models, m, it):
    """The loop of ``m`` without its actuator, when the sentence before says so ("without
    actuator the switch alone would oscillate at"), added to ``models``; else None."""
    prose = SC.prose_before(sc.doc, it.offset, words=25).lower()
    if not re.search(r"\bwithout\b[^.]*\bactuator", prose) or m.loop_tf.free_symbols - {S} == set():
        return None
    name = m.name + "_no_actuator"
    for other in models:
        if other.name == name:
            return other
    bare = dataclasses.replace(m, name=name, loop_tf=sp.Integer(1) / S, keywords=(), params=m.params - {
        str(x) for x in m.loop_tf.free_symbols}, sources=[x for x in m.sources if not x.startswith("actuator")]
        + [f"no actuator, line {it.line}: the sentence before says so"])
    if m.form == "smc":
        bare.smc = {k: v for k, v in m.smc.items() if k != "actuator"}
    else:
        bare.tf_latex = "\\frac{1}{s}"
    models.append(bare)
    return bare


_HB_WORDS = re.compile(r"oscillat|periodic|chatter|harmonic|limit cycle|\bHB\b|describing function", re.I)


def _in_hb_context(sc, it, out):
    """After a drafted HB equation, or in a sentence about the oscillation: a frequency printed
    elsewhere (an actuator's corner frequency) is no HB frequency."""
    return any(c.kind == "hb_equation" for c in out.claims) or \
        bool(_HB_WORDS.search(SC.prose_before(sc.doc, it.offset, words=30)))


def _frequency(sc, models, it, ch, at, out):
    lhs, rhs = _lhs_rhs(ch)
    if not isinstance(lhs, sp.Symbol) or not _FREQ.match(str(lhs)) or str(lhs) in _FREQ_VARIABLE:
        return None
    if not isinstance(rhs, sp.Expr) or rhs.has(S) or rhs.atoms(sp.Function) - rhs.atoms(sp.gamma):
        return None
    names = {str(x) for x in rhs.free_symbols}
    if any(_FREQ.match(n) for n in names) or not names:
        return None
    if not _in_hb_context(sc, it, out):
        return "a frequency printed before any harmonic balance: an HB frequency?"
    m = _pick(models, names, quantity=str(lhs))
    if m is None:
        return "a frequency, but no model (or several) fits it"
    if _hysteresis_missing(m, names | _def_names(out)):
        return _hysteresis_missing(m, names | _def_names(out))
    if not _quantity_ok(m, names | _def_names(out), frequency=True):
        bare = _without_actuator(sc, models, m, it)
        if bare is None:
            return f"a frequency without the parameters of model {m.name}'s actuator: about another loop?"
        m = bare
    out.positive[str(lhs)] = "an HB frequency"
    out.defined[str(lhs)] = "frequency"
    out.spellings[str(lhs)] = R.part_latex(ch, 0)
    out.add(Claim(f"frequency-{lhs}", "hb_frequency", at, f"{lhs} = a formula in the parameters of model {m.name}",
                  {"model": m.name, "define": str(lhs)}, it.line))
    return True


def _amplitude(sc, models, it, ch, at, out):
    lhs, rhs = _lhs_rhs(ch)
    if not isinstance(lhs, sp.Symbol) or not _is_amplitude_name(sc, str(lhs)) or not isinstance(rhs, sp.Expr):
        return None  # the amplitude of the sliding variable or of the state, not of another signal
    if not _in_hb_context(sc, it, out):
        return "an amplitude printed before any harmonic balance: an HB amplitude?"
    calls = [f for f in rhs.atoms(sp.Function) - rhs.atoms(sp.gamma, sp.Abs)]
    if rhs.has(S) or any(type(f).__name__ not in out.functions for f in calls) or not rhs.free_symbols:
        return None
    names = {str(x) for x in rhs.free_symbols}
    through = [c for c in out.claims if calls and c.id in {out.functions[type(f).__name__] for f in calls}]
    if through:  # |W(i omega_h)|: W's loop, so its parameters
        names |= {str(x) for c in through for m in models if m.name == c.keys.get("model")
                  for x in m.loop_tf.free_symbols} - {"s"}
    m = _frequency_model(models, names, out) or _pick(models, names, quantity=str(lhs))
    if m is None:
        return "an amplitude, but no model (or several) fits it"
    freq = [n for n in names if n in out.variables]
    if any(_FREQ.match(n) and n not in out.variables for n in names):
        return "an amplitude in a frequency the draft has not placed"
    if not _quantity_ok(m, names | _def_names(out)):
        return f"an amplitude without the parameters of model {m.name}'s actuator: about another loop?"
    if not freq and _hysteresis_missing(m, names | _def_names(out)):
        return _hysteresis_missing(m, names | _def_names(out))
    keys = {"model": m.name}
    if str(lhs).startswith("xhat"):
        keys["output"] = "x"
    if freq:
        keys["frequency"] = _latex_of(sc, freq[0])
    else:
        keys["define"] = str(lhs)
        out.defined[str(lhs)] = "amplitude"
    out.positive[str(lhs)] = "an HB amplitude"
    out.spellings[str(lhs)] = R.part_latex(ch, 0)
    out.add(Claim(f"amplitude-{lhs}", "hb_amplitude", at, f"{lhs} = a formula in the parameters of model {m.name}"
                  + (f", on the frequency equation in {freq[0]}" if freq else ""), keys, it.line))
    return True


def _frequency_model(models, names, out):
    """The model of the frequency equation whose variable the amplitude names, or None."""
    for c in out.claims:
        if c.kind == "hb_frequency" and c.keys.get("variable") in names:
            return next((m for m in models if m.name == c.keys.get("model")), None)
    return None


def _amplitude_chain(sc, models, it, ch, at, out):
    """``\\hat x_S = \\hat\\sigma_S = F``: the amplitude of x equals one an earlier claim derives and
    a formula; decided as the HB amplitude of x (the formula, the chain's last side)."""
    if len(ch.parts) != 3 or ch.relations != ["=", "="] or not all(isinstance(p, sp.Symbol) for p in ch.parts[:2]):
        return None
    x, q = map(str, ch.parts[:2])
    if not x.startswith("xhat") or out.defined.get(q) != "amplitude" or not isinstance(ch.parts[2], sp.Expr):
        return None
    names = {str(v) for v in ch.parts[2].free_symbols}
    m = _pick(models, names, quantity=x)
    if m is None or not _quantity_ok(m, names | _def_names(out)):
        return None
    out.add(Claim(f"amplitude-{x}", "hb_amplitude", at, f"{x} = {q} = a formula: the HB amplitude of x of model {m.name}",
                  {"model": m.name, "output": "x"}, it.line))
    return True


def _frequency_equation(sc, models, it, ch, at, out):
    lhs, rhs = _lhs_rhs(ch)
    if lhs is None or not isinstance(lhs, sp.Expr) or not isinstance(rhs, sp.Expr):
        return None
    e = lhs - rhs
    if e.atoms(sp.Function) or e.has(S):
        return None
    ws = [x for x in e.free_symbols if _FREQ.match(str(x)) and str(x) not in _FREQ_VARIABLE]
    if len(ws) != 1 or str(ws[0]) in out.defined or str(ws[0]) in _def_names(out):
        return None
    w = ws[0]
    both = lhs.has(w) and rhs.has(w)  # 4MK(1 - w^2 T_1 T_2) = pi h w (1 + w^2 T_1^2)(1 + w^2 T_2^2)
    if both and not (_in_hb_context(sc, it, out) and sp.cancel(e) != 0):
        return None
    names = {str(x) for x in e.free_symbols} - {str(w)}
    m = _pick(models, names)
    if m is None or m.kind == "relay":
        return None
    if not _quantity_ok(m, names) or names - m.params - _def_names(out):
        return None  # a name beyond the loop's parameters (A_h = F(w), an amplitude): not w's equation
    out.variables.add(str(w))
    out.positive[str(w)] = "an HB frequency"
    shape = (f"in {w} and the switch's parameters of model {m.name}" if both else
             f"in {w} alone on one side, the switch's parameters of model {m.name} on the other")
    out.add(Claim(f"frequency-equation-{w}", "hb_frequency", at, f"an equation {shape}: its frequency equation",
                  {"model": m.name, "variable": str(w)}, it.line))
    return True


def _chain(sc, models, it, ch, at, out):
    if len(ch.parts) < 3 or not _plain(ch.parts) or ch.part_limits or "\\lim" in it.latex:
        return None
    named = _names_by_first_step(sc, it, ch, out)
    if any(isinstance(p, sp.Symbol) for p in ch.parts[1 if named else 0:]):
        return "a chain naming a quantity (a bare symbol side): not a derivation the draft can place"
    # a side through a function a claim defines (W(i omega)) or a quantity a claim derives
    # (omega^star A^star) has that function's or quantity's names
    names = [frozenset(_expanded(p, out).free_symbols) - {sp.Symbol("i")} for p in ch.parts
             if not any(type(f).__name__ in out.functions for f in p.atoms(sp.Function))
             and not {str(x) for x in p.free_symbols} & (set(out.defined) | ({named} if named else set()))]
    if len(set(names)) > 1 or len(names) < (1 if named else 2):
        return "a chain whose sides are not in the same names: an equation, not a derivation?"
    fixed = {str(x) for p in ch.parts for x in p.free_symbols if _FIXED_FREQ.match(str(x))}
    if fixed - set(out.defined):
        return "a chain at a frequency the draft has not derived: it may hold there only"
    if any(p.is_Number for p in ch.parts) and not all(not p.free_symbols for p in ch.parts):
        return "a chain with a constant side: an equation being solved?"
    if not _functions_ok(ch.parts, out):
        return "a chain through a function the draft does not define"
    if any(r not in ("=", "<", ">", "\\le", "\\ge") + tuple(CONNECTIVES) for r in ch.relations):
        return None
    if named:
        out.definitions.append(({"latex": f"{R.part_latex(ch, 0)} := {R.part_latex(ch, 1)}"}, named, ch.parts[1]))
    out.add(Claim("chain", "chain", at, f"a derivation of {len(ch.parts)} sides: every step decided"
                  + (f" ({named} defined by the first)" if named else ""), {}, it.line))
    return True


def _identity(sc, models, it, ch, at, out):
    lhs, rhs = _lhs_rhs(ch)
    if lhs is None or not _plain([lhs, rhs]) or not _functions_ok([lhs, rhs], out):
        return None
    if ch.part_limits or "\\lim" in it.latex or isinstance(lhs, sp.Symbol) or isinstance(rhs, sp.Symbol):
        return None
    heads = [f for f in lhs.atoms(sp.Function) if type(f).__name__ in out.functions]
    fixed = [str(x) for x in (lhs - rhs).free_symbols if _FIXED_FREQ.match(str(x))]
    if heads and any(n not in out.defined for n in fixed):
        return "an equation at a frequency the draft has not derived: it may hold there only"
    part = heads and isinstance(lhs, (sp.re, sp.im, sp.Abs)) and not rhs.atoms(sp.Function)
    defs = _def_names(out)
    ln, rn = {str(x) for x in lhs.free_symbols}, {str(x) for x in rhs.free_symbols}
    rewrite = bool((rn & defs) and not (ln & defs)) or bool((ln & defs) and not (rn & defs))
    if part:
        why = f"a part of {type(heads[0]).__name__}, which claim {out.functions[type(heads[0]).__name__]} defines"
    elif rewrite and (ln - defs) & (rn - defs) and \
            {str(x) for x in _expanded(lhs, out).free_symbols} == {str(x) for x in _expanded(rhs, out).free_symbols}:
        why = "the same quantity rewritten through the paper's definition of " + ", ".join(sorted((ln | rn) & defs))
    else:
        return None
    out.add(Claim("identity", "identity", at, why, {}, it.line))
    return True


# ------------------------------------------------------------------ inline