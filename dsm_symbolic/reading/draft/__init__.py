"""``dsm init``: a claims-file draft from a paper's LaTeX.

>>> from dsm_symbolic.reading.draft import draft_file      # doctest: +SKIP
>>> text = draft_file("paper.tex").toml()          # doctest: +SKIP

The draft is read by the project's readers (:mod:`.scan`: ``dsm lint``'s reader and the
document reader), its loops recognised from the paper's equations (:mod:`.models`), its claims
matched to kinds (:mod:`.claims` for displays, :mod:`.inline`, :mod:`.stability`,
:mod:`.prose` for comparisons in words, :mod:`.responses`, :mod:`.tables`; shared pieces in
:mod:`.common`) and written as TOML (:mod:`.writer`).  An equation a model was read from is that
model's definition, so a claim on it is drafted as not checked (:mod:`.circular`).  The
draft is then compiled as ``dsm check`` compiles a claims file, and an entry the compiler
refuses is taken out and listed with the refusal (:mod:`.prune`), so the file it writes always
compiles.  A drafted claim expects VERIFIED: a REFUTED claim of the draft is a finding to read.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from . import circular as CI
from . import claims as C
from . import common as CM
from . import models as M
from . import odes as OD
from . import scan as SC
from . import tables as T
from . import writer as W

__all__ = ["Draft", "draft_file"]

#: what SymPy raises on math the draft does not expect: the part is left out and listed
_UNREAD = (ArithmeticError, TypeError, ValueError, AttributeError, NotImplementedError, RecursionError)


@dataclass
class Draft:
    file: str
    title: str = ""
    symbols: dict = field(default_factory=dict)
    definitions: list = field(default_factory=list)
    models: list = field(default_factory=list)
    claims: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    imaginary_unit: str = "i"
    unchecked: list = field(default_factory=list)   # claims on a model's own definition (:mod:`.circular`)
    functions: list = field(default_factory=list)   # [paper] functions: applied, defined by no claim

    def toml(self) -> str:
        return W.write(self)


def draft_file(path, *, prune=True) -> Draft:
    """The draft of one paper (a one-line :class:`~dsm_symbolic.errors.ParseError` if ``path``
    is missing or not LaTeX)."""
    from ...errors import ParseError

    p = Path(path)
    if not p.is_file():
        raise ParseError(f"{path}: no such file")
    sc = SC.read(p)
    try:
        models, notes = M.recognise(sc)
    except _UNREAD as exc:
        models, notes = [], [f"the loop's equations could not be read ({type(exc).__name__})"]
    try:
        models = OD.ode_models(sc, models)
    except _UNREAD as exc:
        notes = notes + [f"the loop's differential equations could not be read ({type(exc).__name__})"]
    found = C.match(sc, models)
    T.match_tables(sc, models, found)
    loop_notes = [n if isinstance(n, tuple) else (0, "loop", n) for n in notes]
    said = {(n[0], n[1]) for n in loop_notes}  # (a law the loop reader names is not listed twice)
    d = Draft(file=str(path), title=_title(sc.doc.clean) or p.stem, definitions=found.definitions,
              models=models, claims=found.claims,
              notes=loop_notes + [n for n in found.notes if (n[0], n[1]) not in said], imaginary_unit=sc.imaginary_unit,
              unchecked=found.unchecked, functions=CI.functions(found))
    d.symbols = _symbols(sc, d, found)
    if prune:
        from .prune import prune as _prune

        _prune(d, p)
    return d


def _table_value(d, name):
    """``(value, line)``: the value a drafted table's first row gives ``name``, or None."""
    for c in d.claims:
        if c.kind == "table" and c.keys["rows"] and name in c.keys["rows"][0]["values"]:
            return c.keys["rows"][0]["values"][name], c.line
    return None


def _title(text):
    m = re.search(r"\\title\s*\{([^{}]*)\}", text)
    return " ".join(m.group(1).split()) if m else ""


def _symbols(sc, d, found):
    """Every name the math uses (the reader's name, which is how the claims file's notation looks
    a printed name up), with its stated condition and example value."""
    params = set().union(*(m.params for m in d.models)) if d.models else set()
    claimed = set(found.defined) | set(found.variables) | {n for _, n, _ in d.definitions}
    lag = {str(x) for m in d.models for x in m.loop_tf.free_symbols} - {"s"}
    switch = {}
    for m in d.models:
        for k, v in list(m.nonlin.items()) + [("gain", m.gain)]:
            for x in getattr(v, "free_symbols", ()):
                switch.setdefault(str(x), f"{m.kind} {k}")
    used = set(params) | {n for c in d.claims for n in c.names} | claimed
    for _, n, v in d.definitions:
        used |= {str(x) for x in v.free_symbols}
    out = {}
    # (a loop's parameter is given); the frequency and amplitude of harmonic balance are derived by it
    derived = {n: f"the paper derives it at line {line}" for n, line in SC.derived(sc).items() if n not in params}
    derived.update({n: f"{why}, which harmonic balance derives" for n, why in found.positive.items()
                    if n not in params and n not in derived})
    every = (sc.names | {n for n in found.names if SC._NAME_OK.match(n)}) - W._RESERVED - set(found.functions) - set(found.restated)
    for name in sorted(every & used):
        spec = {"assume": sc.assume.get(name, "real")}
        why = sc.why.get(name, "")
        if name not in sc.assume and name in found.positive:
            spec["assume"] = "positive"
            why = found.positive[name] + ", positive by construction"
        elif name not in sc.assume and name in switch:
            spec["assume"] = "positive"
            why = f"a parameter of the switch ({switch[name]}), positive by its kind"
        elif name not in sc.assume and name in lag and sc.stated(name) and all(v.value > 0 for v in sc.stated(name)):
            spec["assume"] = "positive"
            why = "a parameter of the loop (plant or actuator), positive in every value the paper gives it (no condition stated: check)"
        v = sc.example(name) if name not in claimed and name not in derived else None
        row = _table_value(d, name) if v is None and name not in claimed and name not in derived else None
        if name in derived and name not in claimed and sc.example(name) is not None:
            why = (why + "; " if why else "") + (f"no example: {derived[name]}, "
                                                 f"so its number at line {sc.example(name).line} is a result")
        if v is not None:
            spec["example"] = CM._exact(v.value)
            why = (why + "; " if why else "") + f"example from line {v.line}"
        elif row is not None:
            spec["example"], line = row
            why = (why + "; " if why else "") + f"example from the first row of the table at line {line}"
        elif name in params:
            why = (why + "; " if why else "") + "no example value found"
        spec["why"] = why
        out[name] = spec
    if sc.laplace != "s":  # the paper's Laplace letter, read as s: a located G(p) = ... prints it
        out[sc.laplace.lstrip("\\")] = {"assume": "real", "why": (
            f"the paper's Laplace variable, printed {sc.laplace} (read as s: a transfer_function claim reads the "
            f"argument of a located G({sc.laplace}) = ... as s); declared so that those equations read")}
    return out


def default_out(tex):
    t = Path(tex)
    return t.with_name(t.stem + ".claims.draft.toml")


def write_draft(tex, out, *, force=False, quiet=False):
    """Draft ``tex`` into ``out``: ``(path written, Draft)``."""
    from ...errors import DsmError

    out = Path(out) if out else default_out(tex)
    if out.exists() and not force:
        raise DsmError(f"{out}: exists, perhaps edited (give --force to overwrite it)")
    d = draft_file(tex)
    out.write_text(d.toml())
    if not quiet:
        sys.stderr.write(f"wrote {out}: {len(d.symbols)} symbols, {len(d.models)} models, "
                         f"{len(d.claims)} claims, {len(d.notes)} not placed"
                         + (f", {len(d.unchecked)} not checked" if d.unchecked else "") + "\n")
        sys.stderr.write("".join(f"  {line}\n" for line in CI.summary(d)))
    return out, d
