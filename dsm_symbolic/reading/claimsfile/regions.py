"""The ``[[regions]]`` section of a claims file: the region maps of ``dsm region``.

A region is a two-parameter plane of the paper (a box, its two ranges exact numbers) and named
predicates in those two parameters, each LaTeX (relations, joined by ``\\land``, ``\\lor``):
"where is the loop Hurwitz", "where is the new design's amplitude below the old one's".  ``let``
names sub-expressions (a root, a ratio), each LaTeX that may use the earlier ones; ``values``
fixes other declared symbols at exact numbers.  Nothing else of the file enters a predicate: the
paper's ``[[definitions]]`` are not substituted, so a defined name (``\\tilde f``) may be a
parameter of the box.  The classifier is :func:`dsm_symbolic.decision.prover.region.region_document`.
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


def regions(spec):
    """Every ``[[regions]]`` table of the validated claims file ``spec``, read (one-line
    :class:`ClaimsFileError` naming the key on bad math)."""
    return [read_region(spec, r, k) for k, r in enumerate(spec.regions)]


def region_named(spec, name=None):
    """The region ``name`` (default: the file's only one)."""
    found = regions(spec)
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


def read_region(spec, raw, k):
    """The :class:`Region` of the ``k``-th ``[[regions]]`` table ``raw``."""
    from ..modelfile.grammar import exact_number
    from .mathtext import Notation

    where = f"regions[{k}] ({raw['id']})"
    N = Notation(spec)
    box = {}
    for name, (lo, hi) in raw["box"].items():
        var = sp.Symbol(name, real=True)
        lo_v = exact_number(lo, f"{where}.box.{name}[0]")
        hi_v = exact_number(hi, f"{where}.box.{name}[1]")
        if not lo_v < hi_v:
            raise ClaimsFileError(f"{where}.box.{name}: [{lo}, {hi}] is empty (LO must be below HI)")
        box[var] = (sp.Rational(lo_v), sp.Rational(hi_v))
        _name(N, name, var)
    fixed = {}
    for name, v in raw.get("values", {}).items():
        sym = N.symbols.get(name)
        if sym is None or sym in box:
            raise ClaimsFileError(f"{where}.values.{name}: not a declared symbol outside the box")
        fixed[sym] = exact_number(v, f"{where}.values.{name}")
    lets = {}
    for name, text in raw.get("let", {}).items():
        sym = sp.Symbol(name)
        if name in N.symbols or sym in lets or any(v.name == name for v in box):
            raise ClaimsFileError(f"{where}.let.{name}: the name is declared or used already")
        lets[sym] = _read(N, text, f"{where}.let.{name}", lets, fixed)
        _name(N, name, sym)
    preds = {}
    for name, text in raw["predicates"].items():
        p = _read(N, text, f"{where}.predicates.{name}", lets, fixed)
        if not isinstance(p, sp.logic.boolalg.Boolean) or p in (sp.true, sp.false):
            raise ClaimsFileError(f"{where}.predicates.{name}: {show(text)} is not a relation in "
                                  f"{', '.join(v.name for v in box)}")
        extra = sorted(x.name for x in p.free_symbols if x not in box)
        if extra:
            raise ClaimsFileError(f"{where}.predicates.{name}: symbol {show(extra[0])} is neither a "
                                  f"parameter of the box nor fixed by values")
        preds[name] = p
    return Region(raw["id"], raw.get("where", ""), raw.get("statement", ""), box, preds)


def _name(N, name, sym):
    """Let the reader of ``N`` read ``name`` as ``sym`` (a box parameter or a ``let`` name)."""
    N.table[name] = sym
    N.allowed.add(sym)


def _read(N, text, where, lets, fixed):
    """``text`` read by ``N``, the ``let`` names (each already free of earlier ones) and the
    fixed ``values`` substituted."""
    from ...errors import DsmError

    try:
        e = N.expr(text, where)
    except ClaimsFileError:
        raise
    except DsmError as exc:
        raise ClaimsFileError(f"{where}: {str(exc).splitlines()[0]}") from None
    return e.xreplace(lets).xreplace(fixed)
