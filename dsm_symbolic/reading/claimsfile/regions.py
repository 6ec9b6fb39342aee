"""The ``[[regions]]`` section of a claims file: the region maps of ``dsm region``.

A region is a two-parameter plane of the paper (a box, its two ranges exact numbers) and named
predicates in those two parameters, each LaTeX (relations, joined by ``\\land``, ``\\lor``) or
a claim's statement (``{ claim = "ID" }``, its ``at.latex`` or ``at.math``):
"where is the loop Hurwitz", "where is the new design's amplitude below the old one's".  ``let``
names sub-expressions (a root, a ratio), each LaTeX that may use the earlier ones; ``values``
fixes other declared symbols at exact numbers.  Read with the notation of the compiled paper
(:func:`regions` with ``notation``), the paper's definitions and the quantities its claims
``define`` (an HB amplitude, a frequency) are substituted too, except where a parameter of the
box is itself a defined name (``\\tilde f := f\\tau``: then the box's parameter is that name).
The classifier is :func:`dsm_symbolic.decision.prover.region.region_document`.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .schema import ClaimsFileError, show


@dataclass(frozen=True)
class Region:
    """One region map: ``box`` ``{Symbol: (lo, hi)}`` and ``predicates`` ``{name: Boolean}``."""

    id: str
    where: str
    statement: str
    box: dict
    predicates: dict


def regions(spec, notation=None):
    """Every ``[[regions]]`` table of the validated claims file ``spec``, read (one-line
    :class:`ClaimsFileError` naming the key on bad math) with ``notation`` (the compiled paper's
    :class:`~.mathtext.Notation`; default: the declared symbols alone)."""
    return [read_region(spec, r, k, notation) for k, r in enumerate(spec.regions)]


def region_named(spec, name=None, notation=None):
    """The region ``name`` (default: the file's only one)."""
    found = regions(spec, notation)
    if not found:
        raise ClaimsFileError(f"{spec.source}: no [[regions]] table (a region map names a box and "
                              f"its predicates, see docs/CLAIMS_FILE.md)")
    if name is None:
        if len(found) > 1:
            raise ClaimsFileError(f"{spec.source}: {len(found)} regions ({', '.join(r.id for r in found)}): "
                                  f"name one with --region ID")
        return found[0]
    for r in found:
        if r.id == name:
            return r
    raise ClaimsFileError(f"--region={show(name)}: not a region of {spec.source} "
                          f"({', '.join(r.id for r in found)})")


def read_region(spec, raw, k, notation=None):
    """The :class:`Region` of the ``k``-th ``[[regions]]`` table ``raw``."""
    from .mathtext import Notation

    N = notation or Notation(spec)
    table, allowed = dict(N.table), set(N.allowed)
    try:
        return _read_region(spec, N, raw, f"regions[{k}] ({raw['id']})")
    finally:  # the box's and the let's names are this region's alone
        N.table, N.allowed = table, allowed


def _read_region(spec, N, raw, where):
    from ..modelfile.grammar import exact_number

    box = {}
    for name, (lo, hi) in raw["box"].items():
        var = N.symbols.get(name) or sp.Symbol(name, real=True)
        lo_v = exact_number(lo, f"{where}.box.{name}[0]")
        hi_v = exact_number(hi, f"{where}.box.{name}[1]")
        if not lo_v < hi_v:
            raise ClaimsFileError(f"{where}.box.{name}: [{lo}, {hi}] is empty (LO must be below HI)")
        box[var] = (sp.Rational(lo_v), sp.Rational(hi_v))
        within_declaration(var, box[var], f"{where}.box.{name}")
        _name(N, name, var)
    fixed = {}
    for name, v in raw.get("values", {}).items():
        sym = N.symbols.get(name)
        if sym is None or sym in box:
            raise ClaimsFileError(f"{where}.values.{name}: not a declared symbol outside the box")
        fixed[sym] = exact_number(v, f"{where}.values.{name}")
        broken = [k for k, ok in _SIGNS.items() if getattr(sym, f"is_{k}") and not ok(fixed[sym])]
        if broken:
            raise ClaimsFileError(f"{where}.values.{name}: {v} is not {broken[0]}, as {name} is declared")
    lets = {}
    for name, text in raw.get("let", {}).items():
        sym = sp.Symbol(name)
        if name in N.symbols or sym in lets or any(v.name == name for v in box):
            raise ClaimsFileError(f"{where}.let.{name}: the name is declared or used already")
        lets[sym] = _read(N, text, f"{where}.let.{name}", lets, fixed, box)
        _name(N, name, sym)
    preds = {}
    for name, text in raw["predicates"].items():
        text = _claim_latex(spec, text, f"{where}.predicates.{name}") if isinstance(text, dict) else text
        p = _read(N, text, f"{where}.predicates.{name}", lets, fixed, box)
        if not isinstance(p, sp.logic.boolalg.Boolean) or p in (sp.true, sp.false):
            raise ClaimsFileError(f"{where}.predicates.{name}: {show(text)} is not a relation in "
                                  f"{', '.join(v.name for v in box)}")
        extra = sorted(x.name for x in p.free_symbols if x not in box)
        if extra:
            raise ClaimsFileError(f"{where}.predicates.{name}: symbol {show(extra[0])} is neither a "
                                  f"parameter of the box nor fixed by values")
        preds[name] = p
    return Region(raw["id"], raw.get("where", ""), raw.get("statement", ""), box, preds)


def _claim_latex(spec, ref, where):
    """The LaTeX of the claim ``ref["claim"]`` names: its statement as the file writes it
    (``at.latex`` of a prose claim, else ``at.math``)."""
    cid = ref["claim"]
    claim = next((c for c in spec.claims if c["id"] == cid), None)
    if claim is None:
        raise ClaimsFileError(f"{where}: claim {show(cid)} is not in the file")
    at = claim.get("at")
    text = (at.get("latex") or at.get("math")) if isinstance(at, dict) else None
    if not text:
        raise ClaimsFileError(f"{where}: claim {show(cid)} writes no LaTeX of its own (at.latex or "
                              f"at.math): give the predicate as LaTeX")
    return text


#: the declarations of a symbol and the test of a value against each
_SIGNS = {"positive": lambda v: v > 0, "negative": lambda v: v < 0, "nonnegative": lambda v: v >= 0,
          "nonpositive": lambda v: v <= 0, "nonzero": lambda v: v != 0}


def within_declaration(var, rng, where):
    """A declared parameter's range stays in its declared domain: SymPy simplified what was read
    with the declaration (``\\sqrt{k^2}`` is ``k`` for a positive ``k``), so the predicate is
    the paper's only there."""
    lo, hi = rng
    if (var.is_nonnegative and lo < 0) or (var.is_nonpositive and hi > 0) or \
            (var.is_nonzero and lo < 0 < hi):
        sign = next(k for k in ("positive", "nonnegative", "negative", "nonpositive", "nonzero")
                    if getattr(var, f"is_{k}"))
        raise ClaimsFileError(f"{where}: [{lo}, {hi}] leaves the declared domain ({var.name} is {sign})")


def _name(N, name, sym):
    """Let the reader of ``N`` read ``name`` as ``sym`` (a box parameter or a ``let`` name)."""
    N.table[name] = sym
    N.allowed.add(sym)


def _read(N, text, where, lets, fixed, box):
    """``text`` read by ``N``, the ``let`` names (each already free of earlier ones), the
    paper's definitions and defined quantities (but those of the box's names) and the fixed
    ``values`` substituted."""
    from ...errors import DsmError

    try:
        e = N.expr(text, where)
    except ClaimsFileError:
        raise
    except DsmError as exc:
        raise ClaimsFileError(f"{where}: {str(exc).splitlines()[0]}") from None
    keep = {d for d in N.definitions if d.name in {v.name for v in box}}
    return N.expand(e.xreplace(lets), where, keep=keep).xreplace(fixed)
