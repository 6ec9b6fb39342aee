"""Table claims: every printed cell of a ``tabular`` against the HB value or the exact orbit of
a model at the row's parameter values.

``rows = [{row = 1, name = "tau=0.01", values = {tau = "0.01"}, model = "m"}]`` and
``columns = [{column = 2, name = "sigma-hb", quantity = "hb_amplitude", output = "sigma"}]``
(rows and columns 1-based, the header row included); each cell is its own claim
``<id>:<row name>:<column name>`` (``<prefix>:...`` with ``prefix = "..."``: several table claims,
each with its own ``depends_on``, may then share the cells' ids of one table);
``cells = {"<row name>:<column name>" = {expected, reason}}`` states the cells expected to be
wrong (the claim's ``reason``, if any, is every other cell's).  Quantities:

* ``hb_frequency``, ``hb_amplitude``: exact closed form at the values (:mod:`.loops`), enclosed
  by arb; without a closed form, :func:`dsm_symbolic.reading.modelfile.read.hb_solutions` (30-digit mpmath,
  returned as a double) with a relative error bound of 1e-12;
* ``exact`` (with ``exact = "LaTeX"``): a formula of the paper's symbols (definitions and
  ``define``d quantities included) at the row's values, enclosed by arb;
* ``orbit_frequency``, ``orbit_amplitude``: the periodic orbit (:func:`.loops.orbit`, the
  routines of ``dsm analyze``): exact for piecewise-linear loops (switching conditions with
  matrix exponentials, roots to double precision) with a relative error bound of 1e-9; by
  shooting for super-twisting and the power relay, with the shooting's error estimate
  (at least 1e-9 relative) as the half-width.

A cell is VERIFIED if the value's enclosure lies within the printed digits (printed +- half a
unit of the last digit), REFUTED if it lies outside, UNDECIDED if it straddles an end.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
from . import loops as L
from .schema import ClaimsFileError, VERDICTS, check_keys, expect, show

QUANTITIES = ("hb_frequency", "hb_amplitude", "orbit_frequency", "orbit_amplitude", "exact")
HB_RTOL = Fraction(1, 10**12)
ORBIT_RTOL = Fraction(1, 10**9)


def _dec(text):
    """A rational enclosure end (``p/q``) as a short decimal for a message."""
    return f"{float(Fraction(text)):.10g}"


def _cell_digits(cell, where):
    """The cell's printed number (canonical text, :func:`~dsm_symbolic.reading.latex.printed.read_printed`:
    ``0.0064``, ``6.31\\cdot10^{-4}``, ``\\num{..}``, ``12\\%``, ``\\SI{3}{\\milli\\second}``), or a
    one-line error naming the cell and what to print instead."""
    from ..latex.printed import read_printed

    return read_printed(cell, source=where)


def enclosure_verdict(lo, hi, printed):
    """Verdict of a value known to lie in ``[lo, hi]`` against printed digits."""
    from ...decision.exact.decide import decimal_places

    from ..latex.printed import accepted

    d = decimal_places(printed)
    p, half = accepted(printed)
    cert = {"printed": printed, "decimals": d, "enclosure": [str(float(lo)), str(float(hi))],
            "accepted_interval": [str(p - half), str(p + half)]}
    if lo >= p - half and hi <= p + half:
        return VERIFIED, cert
    if hi < p - half or lo > p + half:
        return REFUTED, cert
    return UNDECIDED, cert


def compile_table(c, ctx, where, add):
    """Register one claim per cell through ``add(id, decide, statement, where, expected, reason)``."""
    label = c["table"]
    try:
        rows_tex = ctx.doc.table(label)
    except Exception as exc:  # LabelNotFound / ParseError: one line naming the label
        raise type(exc)(f"{where}: table {show(label)}: {str(exc).splitlines()[0]}") from None
    expect(c["rows"], (list,), f"{where}.rows")
    expect(c["columns"], (list,), f"{where}.columns")
    overrides = c.get("cells", {})
    expect(overrides, (dict,), f"{where}.cells")
    used = set()
    for i, r in enumerate(c["rows"]):
        rw = f"{where}.rows[{i}]"
        check_keys(r, {"row", "name", "values", "model"}, rw)
        k = expect(r.get("row"), (int,), f"{rw}.row")
        if not 1 <= k <= len(rows_tex):
            raise ClaimsFileError(f"{rw}.row: {k} is not a row of table {label} ({len(rows_tex)} rows)")
        rname = expect(r.get("name", f"r{k}"), (str,), f"{rw}.name")
        mname = r.get("model", c.get("model"))
        if mname is None:
            raise ClaimsFileError(f"{rw}: no model (give model = ... on the table claim or on the row)")
        if mname not in ctx.spec.models:
            raise ClaimsFileError(f"{rw}.model: no model named {show(mname)}")
        vals = expect(r.get("values", {}), (dict,), f"{rw}.values")
        pm = ctx.model_at(mname, vals, rw)
        for j, col in enumerate(c["columns"]):
            cw = f"{where}.columns[{j}]"
            check_keys(col, {"column", "name", "quantity", "output", "exact", "branch"}, cw)
            q = col.get("quantity")
            if q not in QUANTITIES:
                raise ClaimsFileError(f"{cw}.quantity: {show(q)} is not one of {', '.join(QUANTITIES)}")
            formula = None
            if (q == "exact") != ("exact" in col):
                raise ClaimsFileError(f"{cw}: quantity = \"exact\" goes with exact = \"LaTeX\"")
            if q == "exact":
                formula = ctx.notation.expr(expect(col["exact"], (str,), f"{cw}.exact"), f"{cw}.exact")
            branch = _branch(col, q, cw)
            kc = expect(col.get("column"), (int,), f"{cw}.column")
            if not 1 <= kc <= len(rows_tex[k - 1]):
                raise ClaimsFileError(f"{cw}.column: {kc} is not a column of row {k} of table {label}")
            cname = expect(col.get("name", f"c{kc}"), (str,), f"{cw}.name")
            output = col.get("output", "sigma")
            L.check_output(pm, output, f"{cw}.output")
            digits = _cell_digits(rows_tex[k - 1][kc - 1], f"{where}, cell ({k}, {kc})")
            key = f"{rname}:{cname}"
            ov = overrides.get(key, {})
            check_keys(ov, {"expected", "reason"}, f"{where}.cells.{key}")
            used.add(key)
            exp = ov.get("expected", "VERIFIED")
            if exp not in VERDICTS:
                raise ClaimsFileError(f"{where}.cells.{key}.expected: unknown verdict {show(exp)}")
            if exp != "VERIFIED" and not ov.get("reason"):
                raise ClaimsFileError(f"{where}.cells.{key}: expected = {exp} needs a reason")
            add(f"{c.get('prefix', c['id'])}:{key}", _cell_decision(pm, q, output, digits, formula, ctx.notation,
                                                                    branch),
                f"table {label}, row {rname}, {cname}: printed {digits} is the {q.replace('_', ' ')} of "
                f"{output}", f"table {label}, {rname}, {cname}", exp, ov.get("reason") or c.get("reason", ""))
    extra = sorted(set(overrides) - used)
    if extra:
        raise ClaimsFileError(f"{where}.cells: {show(extra[0])} is not a cell of the table claim")
    if not ctx.lazy:  # lazily: checked when the search is set up (dsm explain)
        from .forensics import check as check_forensics

        check_forensics(c, ctx, where)  # the search space of the simulated cells


def _branch(col, q, where):
    """A column's ``branch`` (:mod:`.branches`), for the HB quantities only."""
    from .branches import AMPLITUDE_ONLY, frequency_branches

    if "branch" not in col:
        return None
    b = expect(col["branch"], (str,), f"{where}.branch")
    if b not in frequency_branches(q) or not q.startswith("hb_"):
        raise ClaimsFileError(f"{where}.branch: {show(b)} needs quantity hb_frequency or hb_amplitude "
                              f"and one of {', '.join(frequency_branches(q))}"
                              + (AMPLITUDE_ONLY if b == "largest" else ""))
    return b


def _cell_decision(pm, quantity, output, digits, formula=None, notation=None, branch=None):
    def decide(ctx):
        if quantity == "exact":
            return _exact_cell(pm, formula, notation, digits)
        if branch is not None:
            return _branch_cell(pm, quantity, output, digits, branch)
        if quantity.startswith("hb_"):
            return _hb_cell(pm, quantity, output, digits)
        return _orbit_cell(pm, quantity, output, digits)
    return decide


def _exact_cell(pm, formula, notation, digits):
    from ...decision.exact.decide import rounds_to

    e = pm.at_values(notation.expand(formula, "table cell"))
    if e.free_symbols:
        return Outcome(UNDECIDED, "exact formula", why="the formula still holds "
                       f"{', '.join(sorted(x.name for x in e.free_symbols))} at the row's values")
    verdict, cert = rounds_to(e, digits)
    return Outcome(verdict, "exact value enclosed by arb vs printed digits", sp.Rational(Fraction(digits)), e,
                   certificate=cert, why=f"exact value {_dec(cert['enclosure'][0])}, printed {digits}")


def _branch_cell(pm, quantity, output, digits, branch):
    """The HB quantity of the named branch at the row's values, a certified number."""
    from ...decision.exact.decide import rounds_to
    from .branches import amplitude_at, frequency_at

    point = dict(pm.model.values)
    try:
        e = (frequency_at(pm, point, branch) if quantity == "hb_frequency"
             else amplitude_at(pm, point, branch, output))
    except L.NoClosedForm as exc:
        return Outcome(UNDECIDED, f"branch {branch}", why=str(exc).splitlines()[0])
    verdict, cert = rounds_to(e, digits)
    return Outcome(verdict, f"HB value of branch {branch} (certified root) enclosed by arb vs printed digits",
                   sp.Rational(Fraction(digits)), e, certificate=cert,
                   why=f"HB value {_dec(cert['enclosure'][0])} ({branch} root), printed {digits}")


def _exact_hb_value(pm, quantity, output):
    """The cell's HB quantity as an exact number at the row's values, or ``None``: the symbolic
    closed form at those values, else the loop solved at them (exact roots of the frequency
    equation with numbers for coefficients, each balance condition decided there:
    :func:`.quantities.hb_at_point`, where a sign the declarations leave open symbolically is
    settled by the numbers)."""
    from .quantities import hb_at_point

    try:
        w0, a, ax = L.hb_values(pm)
        return pm.at_values({"hb_frequency": w0, "hb_amplitude": a if output == "sigma" else ax}[quantity])
    except L.NoClosedForm:
        pass
    point = dict(pm.model.values)
    from ...errors import DsmError

    try:
        return hb_at_point(pm, quantity, output, point) if point else None
    except (DsmError, ArithmeticError, TypeError, ValueError):  # no exact value: the numeric HB
        return None


def _hb_cell(pm, quantity, output, digits):
    from ...decision.exact.decide import rounds_to

    e = _exact_hb_value(pm, quantity, output)
    if e is not None:
        verdict, cert = rounds_to(e, digits)
        return Outcome(verdict, "exact HB value enclosed by arb vs printed digits", sp.Rational(Fraction(digits)),
                       e, certificate=cert, why=f"exact HB value {_dec(cert['enclosure'][0])}, printed {digits}")
    v = numeric_hb_value(pm, quantity, output)
    if isinstance(v, Outcome):
        return v
    verdict, cert = enclosure_verdict(v * (1 - HB_RTOL), v * (1 + HB_RTOL), digits)
    two = quantity == "hb_amplitude" and L.amplitude_branches(pm, L._W) is not None
    return Outcome(verdict, "HB solution (mpmath, 30 digits) +-1e-12 rel. vs printed digits",
                   sp.Rational(Fraction(digits)), sp.Float(float(v), 15), certificate=cert,
                   why=f"HB value {float(v):.10g}, printed {digits}" + (
                       " (the one stable of the two HB amplitudes: the column names no branch; "
                       'branch = "largest" takes the closed form)' if two else ""))


def numeric_hb_value(pm, quantity, output):
    """The HB quantity of the one stable numeric HB solution at the model's values (a Fraction
    of the double :func:`.loops.hb_numeric` reports, good to :data:`HB_RTOL` relative), or an
    UNDECIDED :class:`Outcome` when the solutions do not single one out."""
    sols = L.hb_numeric(pm)
    stable = [x for x in sols if x.get("stable")] or sols
    if not sols:
        return Outcome(UNDECIDED, "modelfile.hb_solutions", why="no HB solution at the row's values "
                       "(the loop's response meets no -1/N there): no value for the cell to agree with")
    if len(stable) != 1:
        return Outcome(UNDECIDED, "modelfile.hb_solutions", why=f"{len(sols)} HB solutions "
                       f"({len(stable)} stable): the cell does not say which")
    key = {"hb_frequency": "frequency", "hb_amplitude": "amplitude" if output == "sigma" else "amplitude_x"}[quantity]
    return Fraction(stable[0][key])


def orbit_enclosure(pm, quantity, output):
    """``(v, err, method, extra)``: the orbit's quantity ``v`` (a Fraction) and its error bound
    ``err`` (the exact orbit: relative 1e-9; a shooting orbit: its error estimate, at least that),
    or an UNDECIDED :class:`Outcome` when the orbit or its error bound is not known."""
    from ...errors import NumericError

    try:
        cyc = L.orbit(pm)
    except (NumericError, L.NoClosedForm) as exc:
        return Outcome(UNDECIDED, "exact orbit", why=str(exc).splitlines()[0])
    key = {"orbit_frequency": "frequency",
           "orbit_amplitude": "amplitude" if output == "sigma" else "amplitude_x"}[quantity]
    v = Fraction(cyc[key])
    if "frequency_error" not in cyc:
        return (v, abs(v) * ORBIT_RTOL, "exact symmetric orbit (matrix exponentials) +-1e-9 rel.",
                {"stable": bool(cyc.get("stable"))})
    # a shooting orbit (a loop that is not piecewise linear): the value is known to within its
    # error estimate (the difference to a run with twice the steps), never better than the
    # Newton tolerance
    ekey = {"frequency": "frequency_error", "amplitude": "amplitude_error"}.get(key)
    if ekey is None:
        return Outcome(UNDECIDED, "shooting orbit", why=f"the shooting orbit gives no error estimate "
                       f"for {key}")
    err = max(Fraction(cyc[ekey]), abs(v) * ORBIT_RTOL)
    return (v, err, "shooting orbit +- its error estimate",
            {"stable": bool(cyc.get("stable")), "error_estimate": float(err)})


def _orbit_cell(pm, quantity, output, digits):
    got = orbit_enclosure(pm, quantity, output)
    if isinstance(got, Outcome):
        return got
    v, err, method, extra = got
    verdict, cert = enclosure_verdict(v - err, v + err, digits)
    shown = (f"exact orbit {float(v):.8g}" if "error_estimate" not in extra
             else f"shooting orbit {float(v):.8g} +- {float(err):.2g}")
    return Outcome(verdict, f"{method} vs printed digits", sp.Rational(Fraction(digits)),
                   sp.Float(float(v), 15), certificate=cert, why=f"{shown}, printed {digits}", extra=extra)
