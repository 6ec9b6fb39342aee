"""How far the harmonic balance is from the exact orbit (kind ``hb_error``): "the harmonic
balance errs by less than 5\\% in the frequency of the exact orbit", over the rows of a table.

The points are the rows of a ``table`` claim of the same file (``table = "tab:x"``, its label):
every row by default, or those ``rows = ["name", ...]`` names.  At each point the model (the
claim's ``model``, which must be the row's) is taken at the row's ``values``, and two numbers
are computed as a table cell takes them (:mod:`.tables`):

* the HB value (``quantity = "frequency"`` or ``"amplitude"``, of ``output`` ``sigma`` or ``x``):
  the exact value at the row's values enclosed by arb, else the one stable numeric HB solution
  (good to 1e-12 relative, taken as :data:`MARGIN` times that);
* the exact orbit's value: :func:`.tables.orbit_enclosure` (the exact orbit of a
  piecewise-linear loop, 1e-9 relative; a shooting orbit, its error estimate), its error bound
  taken :data:`MARGIN` times, as ``orbit_value`` does before it refutes.

The relative error ``|HB - orbit| / |orbit|`` is then an interval with rational ends.  The bound
is read from the paper (``at = { sentence = "...", number = k }``: the k-th printed number after
the sentence, in its paragraph), never from the claims file: ``5\\%``, ``5 \\%``, ``5\\,\\%``,
``\\SI{5}{\\percent}``, ``\\num{5}\\%``, ``5 percent`` are 1/20, as is ``0.05``.  A bare ``5 %``
has two readings: the percent the author meant, and the number as typeset (LaTeX takes the
``%`` for the start of a comment, and a line may end in one to join it to the next): the claim
is decided under both, and UNDECIDED, naming both, when they disagree.  The printed bound is
exact (a threshold, not a rounded value).

"Less than" is strict: VERIFIED when every point's interval lies below the bound, REFUTED when
some point's interval lies at or above it (naming the point, both values and the error),
otherwise UNDECIDED naming the point that straddles it (or whose values are not known).
``relation = "at_most"`` reads "at most" / "within": VERIFIED when every interval lies at or
below the bound, REFUTED when one lies above it.
"""

from __future__ import annotations

import re
from fractions import Fraction

import sympy as sp

from ...errors import ParseError
from ..latex.printed import PERCENT_GAP
from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from . import loops as L
from .compiled import Compiled
from .schema import ClaimsFileError, expect, show

QUANTITIES = ("frequency", "amplitude")
RELATIONS = {"less": "less than", "at_most": "at most"}
#: how many times the stated error bound of a floating-point value is taken
MARGIN = 10

#: what may follow a printed number and make it a percentage: ``\%`` (after ``\num{5}``, whose
#: match stops at the brace), ``\percent`` or the word
_PERCENT_AFTER = re.compile(PERCENT_GAP + r"*(?:\\%|\\(?:text)?percent(?![A-Za-z])|per\s?cent(?![A-Za-z]))")
#: a bare ``%`` after the number in the file as written (a comment to LaTeX)
_RAW_PERCENT = re.compile(r"[ \t~]*(?<!\\)%")


def hb_error(c, ctx, loc, where, assume):
    """The relative error of the HB value against the exact orbit at every row, below the
    printed bound."""
    q = c["quantity"]
    if q not in QUANTITIES:
        raise ClaimsFileError(f"{where}.quantity: {show(q)} is not one of {', '.join(QUANTITIES)}")
    relation = c.get("relation", "less")
    if relation not in RELATIONS:
        raise ClaimsFileError(f"{where}.relation: {show(relation)} is not one of {', '.join(RELATIONS)}")
    output = c.get("output", "sigma")
    readings = printed_bound(ctx.doc, c["at"], where)
    points = _points(c, ctx, where)
    for name, _, pm in points:
        L.check_output(pm, output, f"{where}.output")
    label = c["table"]

    def decide(ctx_):
        return _decide(points, q, output, readings, relation, label)

    statement = (f"the HB {q} of {output} errs by {RELATIONS[relation]} {readings[0][1]} relative to the exact "
                 f"orbit at every row of table {label} ({', '.join(n for n, _, _ in points)})")
    return Compiled(decide, statement)


def printed_bound(doc, at, where):
    """``[(value, shown)]``: the k-th printed number after the location's sentence as an exact
    Fraction (a percentage divided by 100) and how it was printed; two readings when a bare
    ``%`` follows the number (the percent the author meant, and the number as typeset, where
    LaTeX takes the ``%`` for a comment)."""
    from ..latex.printed import read_printed
    from .locate import number_after

    if "sentence" not in at or "number" not in at:
        raise ClaimsFileError(f"{where}.at: the bound is read from the paper: give at = {{ sentence = "
                              "\"...\", number = k }, the k-th printed number after the sentence")
    m, end, tail = number_after(doc, at, where, ": no printed bound")
    text = m.group()
    try:
        canonical = read_printed(text, source=where)
    except ParseError:
        raise ClaimsFileError(f"{where}.at.number: {show(text)} after the sentence is not a printed "
                              "bound (write 5\\%, 0.05 or \\SI{5}{\\percent})") from None
    value = Fraction(str(canonical))
    if not _is_percentage(text):
        after = _PERCENT_AFTER.match(tail, m.end())
        raw = _RAW_PERCENT.match(doc.text, end + m.end())
        if after is not None:
            value, text = value / 100, text + tail[m.end():after.end()]
        elif raw is not None:
            bare = doc.text[end + m.end():raw.end()]
            return [(value / 100, " ".join((text + bare).split())),
                    (value, f"{text} (as typeset: the bare % starts a LaTeX comment)")]
    return [(value, " ".join(text.split()))]


def _is_percentage(text):
    return bool(re.search(r"\\%|\\percent", text))


def _points(c, ctx, where):
    """``[(name, values, model)]``: the rows of the table claims of label ``c["table"]`` that the
    claim names (every one by default), each model at the row's values."""
    label = c["table"]
    tables = [t for t in ctx.spec.claims if t.get("kind") == "table" and t.get("table") == label]
    if not tables:
        raise ClaimsFileError(f"{where}.table: no table claim of the file checks table {show(label)} "
                              "(its rows are the points)")
    rows = {}
    for t in tables:
        for r in t.get("rows") if isinstance(t.get("rows"), list) else ():
            if not isinstance(r, dict):
                continue  # the table claim refuses it
            name = r.get("name", f"r{r.get('row')}")
            got = (r.get("values", {}), r.get("model", t.get("model")))
            if rows.setdefault(name, got) != got:
                raise ClaimsFileError(f"{where}.table: row {show(name)} of table {show(label)} is given "
                                      "twice with different values or models")
    if not rows:
        raise ClaimsFileError(f"{where}.table: the table claims of {show(label)} have no rows")
    names = expect(c.get("rows", list(rows)), (list,), f"{where}.rows")
    if not names:
        raise ClaimsFileError(f"{where}.rows: names no row")
    out = []
    for k, n in enumerate(names):
        expect(n, (str,), f"{where}.rows[{k}]")
        if n not in rows:
            raise ClaimsFileError(f"{where}.rows[{k}]: {show(n)} is not a row of table {show(label)} "
                                  f"(rows: {', '.join(rows)})")
        values, model = rows[n]
        if model is not None and model != c["model"]:
            raise ClaimsFileError(f"{where}.rows[{k}]: row {show(n)} of table {show(label)} is of model "
                                  f"{show(model)}, not {show(c['model'])}")
        out.append((n, values, ctx.model_at(c["model"], values, f"{where}, row {n}")))
    return out


def hb_interval(pm, quantity, output):
    """``(lo, hi, method)``: the HB quantity at the model's values, or an UNDECIDED Outcome."""
    from ...decision.exact.intervals import enclose
    from .tables import HB_RTOL, _exact_hb_value, numeric_hb_value

    e = _exact_hb_value(pm, f"hb_{quantity}", output)
    if e is not None:
        try:
            lo, hi = enclose(e)
            return lo, hi, "exact HB value (arb)"
        except (ValueError, TypeError, ArithmeticError):
            pass  # no ball for it: the numeric HB
    v = numeric_hb_value(pm, f"hb_{quantity}", output)
    if isinstance(v, Outcome):
        return v
    r = abs(v) * HB_RTOL * MARGIN
    return v - r, v + r, f"numeric HB (+-{MARGIN}x1e-12 rel.)"


def orbit_interval(pm, quantity, output):
    """``(lo, hi, method)``: the exact orbit's quantity, its error bound taken MARGIN times, or
    an UNDECIDED Outcome."""
    from .tables import orbit_enclosure

    got = orbit_enclosure(pm, f"orbit_{quantity}", output)
    if isinstance(got, Outcome):
        return got
    v, err, method, _ = got
    return v - MARGIN * err, v + MARGIN * err, f"{method} x{MARGIN}"


def relative_error(h_lo, h_hi, o_lo, o_hi):
    """An interval ``(lo, hi)`` holding ``|h - o|/|o|`` for every ``h`` in ``[h_lo, h_hi]`` and ``o``
    in ``[o_lo, o_hi]``; None when the orbit's interval holds 0."""
    if o_lo <= 0 <= o_hi:
        return None
    d_lo, d_hi = h_lo - o_hi, h_hi - o_lo
    if d_lo >= 0:
        a_lo, a_hi = d_lo, d_hi
    elif d_hi <= 0:
        a_lo, a_hi = -d_hi, -d_lo
    else:
        a_lo, a_hi = Fraction(0), max(-d_lo, d_hi)
    m_lo, m_hi = (o_lo, o_hi) if o_lo > 0 else (-o_hi, -o_lo)
    return a_lo / m_hi, a_hi / m_lo


def _pct(x):
    return f"{100 * float(x):.6g} %"


def _point(name, values, pm, q, output):
    """What is known at one point: a dict (values, both intervals, the error's), or a reason."""
    h = hb_interval(pm, q, output)
    if isinstance(h, Outcome):
        return f"row {name}: no HB value ({h.why})"
    o = orbit_interval(pm, q, output)
    if isinstance(o, Outcome):
        return f"row {name}: no exact orbit ({o.why})"
    err = relative_error(h[0], h[1], o[0], o[1])
    if err is None:
        return f"row {name}: the orbit's {q} is not known to be nonzero"
    return {"row": name, "values": dict(values), "hb": (h[0], h[1]), "orbit": (o[0], o[1]),
            "error": err, "methods": (h[2], o[2])}


def _side(p, bound, relation):
    """``"below"``, ``"above"`` (the claim fails there) or ``"straddles"``."""
    lo, hi = p["error"]
    if hi < bound or (relation == "at_most" and hi == bound):
        return "below"
    if lo > bound or (relation == "less" and lo == bound):
        return "above"
    return "straddles"


def _shown(p, q):
    mid = lambda iv: float((iv[0] + iv[1]) / 2)  # noqa: E731
    vals = ", ".join(f"{k} = {v}" for k, v in p["values"].items())
    return (f"row {p['row']}{f' ({vals})' if vals else ''}: HB {q} {mid(p['hb']):.8g}, exact orbit "
            f"{mid(p['orbit']):.8g}, relative error in [{_pct(p['error'][0])}, {_pct(p['error'][1])}]")


def _decide(points, q, output, readings, relation, label):
    """The verdict at every point; with two readings of the bound, theirs if they agree, else
    UNDECIDED naming both."""
    found, open_ = [], []
    for name, values, pm in points:
        got = _point(name, values, pm, q, output)
        (found if isinstance(got, dict) else open_).append(got)
    outs = [_verdict(found, open_, len(points), bound, shown, relation, q, label) for bound, shown in readings]
    if len(outs) == 1:
        return outs[0]
    out = outs[0]
    if out.verdict is outs[1].verdict:
        out.why = f"{out.why}; the same under the reading {readings[1][1]}"
        return out
    out.extra = dict(out.extra, readings={shown: str(o.verdict) for (_, shown), o in zip(readings, outs)})
    out.why = (f"{out.verdict} with the bound read as {readings[0][1]}, {outs[1].verdict} with "
               f"{readings[1][1]}: print \\% [as read: {out.why}]")
    out.verdict = UNDECIDED
    return out


def _verdict(found, open_, n, bound, shown, relation, q, label):
    """The outcome of the points known (``found``) and not (``open_``, reasons) against one
    reading of the bound."""
    sides = [(p, _side(p, bound, relation)) for p in found]
    above = [p for p, s in sides if s == "above"]
    straddle = [p for p, s in sides if s == "straddles"]
    cert = {"bound": str(bound), "printed": shown, "relation": relation, "points": [
        {"row": p["row"], "values": {k: str(v) for k, v in p["values"].items()},
         "hb": [str(float(x)) for x in p["hb"]], "orbit": [str(float(x)) for x in p["orbit"]],
         "relative_error": [str(float(x)) for x in p["error"]], "methods": list(p["methods"]), "side": s}
        for p, s in sides]}
    word = RELATIONS[relation]
    method = f"relative error |HB - orbit|/|orbit| as an interval vs the printed bound ({word})"
    worst = max(found, key=lambda p: p["error"][1], default=None)
    derived = None if worst is None else sp.Float(float(worst["error"][1]), 15)
    if above:
        p = max(above, key=lambda p: p["error"][0])
        why = f"{_shown(p, q)}: not {word} {shown}" + (f" ({len(above)} of {n} rows fail)" if len(above) > 1 else "")
        return Outcome(REFUTED, method, sp.Rational(bound), sp.Float(float(p["error"][0]), 15),
                       certificate=cert, why=why)
    if straddle or open_:
        why = "; ".join([f"{_shown(p, q)} straddles the bound {shown}" for p in straddle] + open_)
        return Outcome(UNDECIDED, method, sp.Rational(bound), derived, certificate=cert, why=why)
    why = (f"the relative error is {word} {shown} (bound {float(bound):.6g}) at every row of table "
           f"{label}; the largest: {_shown(worst, q)}")
    return Outcome(VERIFIED, method, sp.Rational(bound), derived, certificate=cert, why=why)


HB_ERROR_KINDS = {"hb_error": hb_error}
