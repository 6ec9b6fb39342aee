"""``dsm latex``: every derived expression as a LaTeX display, in the paper's notation.

Writes two files:

``derived.tex``
    the body: one display per exported expression, each carrying the claim's ``\\label`` (the
    paper's label, or the claim id for claims without one; the corrected form of an ERRATUM gets
    ``<label>:corrected``), grouped by section, with the verdict written beside every claim that
    is not VERIFIED.  It defines the paper's macros with ``\\providecommand``, so it can be
    ``\\input`` into any amsmath document (the paper's own definitions win).
``derived-standalone.tex``
    the same body in an ``article`` that compiles on its own with pdflatex.

An *exported expression* (:class:`Exported`) is a SymPy object printed by
:class:`~dsm_symbolic.outputs.printing.PaperLatexPrinter`; :func:`roundtrip` parses each one back
with the project's LaTeX reader and compares it with the object it was printed from
(:func:`same`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from .printing import MACROS, escape_text, paper_latex, statement_latex

#: extra macros of the exported files
EXPORT_MACROS = (
    # scale a display down to the line width when it is wider (graphicx: \width is the natural width)
    r"\providecommand{\dsmfit}[1]{\resizebox{\ifdim\width>\linewidth\linewidth\else\width\fi}{!}{$\displaystyle #1$}}",
    r"\providecommand{\dsmverdict}[1]{\fbox{\textsf{\footnotesize #1}}}",
    r"\providecommand{\dsmid}[1]{\texttt{\small #1}}",
)

STANDALONE_HEAD = r"""\documentclass[10pt]{article}
\usepackage[a4paper,margin=18mm]{geometry}
\usepackage{amsmath}
\usepackage{amssymb}
\usepackage{graphicx}
\allowdisplaybreaks
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.4em}
"""


@dataclass
class Exported:
    """One exported expression: the SymPy object, its LaTeX and the label of its display."""

    claim_id: str
    label: str
    role: str          # "derived", "corrected" or "difference"
    obj: object
    latex: str


def _is_expression(obj):
    """Whether ``obj`` is worth a display (SymPy object that is not a bare truth value)."""
    if obj is None or isinstance(obj, str):
        return False
    if isinstance(obj, sp.logic.boolalg.BooleanAtom):
        return False
    return isinstance(obj, (sp.Basic, sp.MatrixBase))


def _labels(entries):
    """Claim id -> label of its derived display (paper label or claim id), made unique."""
    seen, out = set(), {}
    for e in entries:
        base = e.label or e.id
        lab, k = base, 2
        while lab in seen:
            lab, k = f"{base}:{k}", k + 1
        seen.add(lab)
        out[e.id] = lab
    return out


def exported_expressions(entries, names=None):
    """Every expression the LaTeX export prints, with the label of its display (``names``: the
    paper's spellings of its symbols, :func:`~dsm_symbolic.outputs.printing.paper_latex`)."""
    labels = _labels(entries)
    out = []
    for e in entries:
        lab = labels[e.id]
        if isinstance(e.derived, sp.Tuple):
            # a list of results (roots, ...): one display each, <label>:1, <label>:2, ...
            parts = [d for d in e.derived if _is_expression(d)]
            for k, d in enumerate(parts, 1):
                out.append(Exported(e.id, lab if len(parts) == 1 else f"{lab}:{k}", "derived", d, paper_latex(d, names)))
        elif _is_expression(e.derived):
            out.append(Exported(e.id, lab, "derived", e.derived, paper_latex(e.derived, names)))
        if e.verdict == "ERRATUM" and _is_expression(e.corrected):
            out.append(Exported(e.id, lab + ":corrected", "corrected", e.corrected, paper_latex(e.corrected, names)))
        diff = getattr(e, "differing_term", None)
        if e.verdict in ("ERRATUM", "REFUTED") and _is_expression(diff):
            out.append(Exported(e.id, lab + ":difference", "difference", diff, paper_latex(diff, names)))
    return out


# --------------------------------------------------------------------------- the document


def _sections(entries):
    order, groups = [], {}
    for e in entries:
        if e.section not in groups:
            order.append(e.section)
            groups[e.section] = []
        groups[e.section].append(e)
    return [(s, groups[s]) for s in order]


def _display(x: Exported):
    return "\\begin{equation}\n\\dsmfit{%s}\n\\label{%s}\n\\end{equation}\n" % (x.latex, x.label)


def _counterexample_latex(cx, names=None):
    parts = []
    for k in sorted(cx):
        sym = sp.Symbol(k)
        parts.append(f"{paper_latex(sym, names)} = {escape_text(cx[k])}")
    return ", ".join(parts)


def _claim_block(e, exports, labels, names=None):
    lines = []
    head = f"\\paragraph{{{escape_text(e.where or e.id)}}} \\dsmid{{{escape_text(e.id)}}}"
    if e.verdict != "VERIFIED":
        head += f" \\dsmverdict{{{escape_text(e.verdict)}}}"
    lines.append(head)
    lines.append(statement_latex(e.statement) + ".")
    mine = [x for x in exports if x.claim_id == e.id]
    derived = [x for x in mine if x.role == "derived"]
    if derived:
        lines.append("Derived:")
        lines.extend(_display(x) for x in derived)
    elif e.derived is not None and isinstance(e.derived, sp.logic.boolalg.BooleanAtom):
        lines.append(f"The derived statement evaluates to \\emph{{{str(e.derived).lower()}}}.")
    elif isinstance(e.derived, str):
        lines.append(f"Derived: {escape_text(e.derived)}.")
    elif e.derived_latex and not derived:
        lines.append("Derived (as printed by the run):\n\\begin{equation*}\n\\dsmfit{%s}\n\\end{equation*}" % e.derived_latex)
    note = []
    if e.verdict != "VERIFIED":
        note.append(f"\\textbf{{Verdict: {escape_text(e.verdict)}}}")
        if e.verdict != e.expected:
            note.append(f"(expected {escape_text(e.expected)}: {escape_text(e.expected_reason)})")
    note.append(f"Method: {escape_text(e.method)}.")
    if e.why:
        note.append(escape_text(e.why) + ("" if e.why.endswith(".") else "."))
    if e.note:
        note.append(escape_text(e.note) + ".")
    lines.append("{\\small " + " ".join(note) + "}")
    if e.counterexample:
        lines.append(f"{{\\small Counterexample: ${_counterexample_latex(e.counterexample, names)}$.}}")
    diff = [x for x in mine if x.role == "difference"]
    if diff:
        lines.append("Paper minus derived:")
        lines.append(_display(diff[0]))
    elif e.verdict in ("ERRATUM", "REFUTED") and e.differing_term_latex:
        lines.append("Paper minus derived: $\\displaystyle %s$" % e.differing_term_latex)
    if e.verdict == "ERRATUM":
        corr = [x for x in mine if x.role == "corrected"]
        if corr:
            lines.append("Corrected form:")
            lines.append(_display(corr[0]))
        elif e.corrected_latex:
            lines.append("Corrected form:\n\\begin{equation}\n\\dsmfit{%s}\n\\label{%s:corrected}\n\\end{equation}"
                         % (e.corrected_latex, labels[e.id]))
        elif derived:
            lines.append(f"Corrected form: the derived expression \\eqref{{{derived[0].label}}}.")
    if e.depends_on:
        lines.append("{\\small Rests on: " + ", ".join(f"\\dsmid{{{escape_text(d)}}}" for d in e.depends_on) + ".}")
    return "\n\n".join(lines) + "\n"


def body(entries, *, source="", names=None):
    """The text of ``derived.tex`` (``names``: the paper's spellings of its symbols)."""
    from .source import totals_of

    exports = exported_expressions(entries, names)
    labels = _labels(entries)
    t = totals_of(entries)
    out = [
        "% derived.tex: the derived expressions of every claim, in the paper's notation.",
        "% Written by `dsm latex`" + (f" from {source}" if source else "") + "; do not edit.",
        "% Needs amsmath and graphicx; \\input it into a document, or compile derived-standalone.tex.",
        *MACROS, *EXPORT_MACROS, "",
        "\\section*{Derived expressions}",
        escape_text(f"{t['claims']} claims: " + ", ".join(
            f"{t[v]} {v}" for v in ("VERIFIED", "REFUTED", "ERRATUM", "UNDECIDED", "NOT-CHECKABLE") if t[v])
            + f"; {t['as_expected']} as expected.") + " Every display carries the paper's label, or the claim id "
        "where the paper has none; the verdict stands beside each claim that is not VERIFIED.",
        "",
    ]
    for sec, es in _sections(entries):
        out.append(f"\\subsection*{{Section {escape_text(sec)}}}" if sec else "\\subsection*{Claims}")
        for e in es:
            out.append(_claim_block(e, exports, labels, names))
    return "\n".join(out) + "\n"


def standalone(body_text, *, title="Derived expressions"):
    """A complete document around :func:`body`."""
    return (STANDALONE_HEAD + "\\begin{document}\n"
            + f"{{\\Large {escape_text(title)}}}\n\n" + body_text + "\\end{document}\n")


def write(entries, out, *, standalone_path=None, source="", names=None, title="Derived expressions"):
    """Write ``derived.tex`` (and the standalone file beside it); returns both paths."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    text = body(entries, source=source, names=names)
    out.write_text(text)
    sp_path = Path(standalone_path) if standalone_path else out.with_name(out.stem + "-standalone.tex")
    sp_path.parent.mkdir(parents=True, exist_ok=True)
    sp_path.write_text(standalone(text, title=title))
    return out, sp_path


_DISPLAY = re.compile(r"\\begin\{equation\}\n\\dsmfit\{(?P<math>.*)\}\n\\label\{(?P<label>[^}]*)\}\n\\end\{equation\}")


def displays_in(text):
    """``(label, math)`` of every display written by :func:`body` (for checks on the file)."""
    return [(m.group("label"), m.group("math")) for m in _DISPLAY.finditer(text)]


# --------------------------------------------------------------------------- round trip


@dataclass
class RoundTrip:
    item: Exported
    ok: bool
    parsed: object = None
    reason: str = ""


def _reader():
    try:
        from ..reading.latex.convert import parse_math
    except ImportError as exc:  # the reader is a separate part of the tree
        raise ImportError(f"the LaTeX reader dsm_symbolic.reading.latex.parse_math is not available: {exc}") from exc
    return parse_math


def roundtrip(exports, parse=None):
    """Parse each exported LaTeX back and compare with its object; one :class:`RoundTrip` each.

    An object holding certified roots (:class:`~dsm_symbolic.decision.exact.certroot.CertifiedRoot`,
    printed ``\\operatorname{root}_{k}\\left(P\\right)``) is read back by :func:`_read_roots`."""
    parse = parse or _reader()
    out = []
    for x in exports:
        try:
            back = _read_roots(x, parse)
        except Exception as exc:  # noqa: BLE001 - a failure to read back is a failed round trip
            out.append(RoundTrip(x, False, None, f"reader failed: {type(exc).__name__}: {exc}".splitlines()[0]))
            continue
        try:
            ok, why = same(back, x.obj)
        except Exception as exc:  # noqa: BLE001
            ok, why = False, f"comparison failed: {type(exc).__name__}: {exc}".splitlines()[0]
        out.append(RoundTrip(x, ok, back, why))
    return out


_ROOT_HEAD = re.compile(r"\\operatorname\{root\}_\{(\d+)\}\\left\(")
_LEFT_RIGHT = re.compile(r"\\left(?![A-Za-z])|\\right(?![A-Za-z])")


def _root_spans(text):
    """``(start, stop, index, polynomial text)`` of every ``\\operatorname{root}_{k}\\left(P\\right)``
    (``\\left``/``\\right`` pairs inside ``P`` balanced)."""
    spans, pos = [], 0
    while (m := _ROOT_HEAD.search(text, pos)) is not None:
        depth, k = 1, m.end()
        for tok in _LEFT_RIGHT.finditer(text, m.end()):
            depth += 1 if tok.group(0) == "\\left" else -1
            if depth == 0:
                k = tok.start()
                break
        else:
            raise ValueError("unbalanced \\left/\\right after \\operatorname{root}")
        stop = text.index(")", k) + 1
        spans.append((m.start(), stop, int(m.group(1)), text[m.end():k]))
        pos = stop
    return spans


def _read_roots(x, parse):
    """The exported LaTeX of ``x`` read back.  Without certified roots, by ``parse``.  With
    them (a value at the paper's numbers, no other free symbol), each printed root is read as
    itself: its polynomial ``P`` read back by the library's reader must be the root's polynomial
    (:func:`same`) and its index the root's, and the text around the roots, read with a
    placeholder in their place, must then be the object."""
    from ..decision.exact.certroot import CertifiedRoot

    obj = x.obj
    roots = list(dict.fromkeys(a for a in sp.preorder_traversal(obj) if isinstance(a, CertifiedRoot))) \
        if isinstance(obj, sp.Basic) else []
    if not roots:
        return parse(x.latex)
    if obj.free_symbols - set().union(*(r.free_symbols for r in roots)):
        raise ValueError("certified roots inside an expression of the parameters are not read back")
    plain = _reader()
    text, found = x.latex, {}
    for start, stop, index, inner in reversed(_root_spans(x.latex)):
        poly = plain(inner)
        hit = [r for r in roots if r.index == index and same(poly, r.poly)[0]]
        if not hit:
            raise ValueError(f"root {index} of {inner[:40]!r} is no root of the object")
        name = f"\\vartheta_{{{len(found)}}}"
        found[len(found)] = hit[0]
        text = text[:start] + "{" + name + "}" + text[stop:]
    back = plain(text)
    rep = {s: found[int(s.name[len("vartheta"):].lstrip("_"))] for s in back.free_symbols
           if re.fullmatch(r"vartheta_?\d+", s.name)}
    if len(rep) != len(found) or back.free_symbols - set(rep):
        raise ValueError("the text around the certified roots holds other names")
    return back.xreplace(rep)


# Comparison.  The reader builds symbols from names, so both sides are first brought to the
# same symbols: the library's canonical symbol of a name (dsm_symbolic.reading.latex.names.DEFAULT) where there is one,
# else the symbol of that name in the reference object.  Then
#   expressions   cancel(together(a - b)) == 0 (a canonical form of rational functions); with
#                 radicals or |.|, structural equality or the project's decision (decide.equal);
#   relations     the same relation with the same sides (a > b read as b < a);
#   Booleans      the same connective over the same operands (unordered for And/Or/Equivalent);
#   matrices      same shape, entrywise.


def _unify_symbols(a, b):
    from ..reading.latex.names import DEFAULT

    _CANON = DEFAULT.symbols

    ref = {s.name: s for s in getattr(b, "free_symbols", ())}
    # the reader names a_{2} "a2"; the proofs may have written Symbol("a_2")
    loose = {s.name.replace("_", ""): s for s in getattr(b, "free_symbols", ())}

    def target(s):
        return _CANON.get(s.name) or ref.get(s.name) or loose.get(s.name.replace("_", "")) or s

    def fix(e):
        if not hasattr(e, "free_symbols"):
            return e
        rep = {s: target(s) for s in e.free_symbols if isinstance(s, sp.Symbol) and target(s) is not s}
        return e.xreplace(rep) if rep else e

    return fix(a), fix(b)


def _norm_rel(r):
    if isinstance(r, sp.GreaterThan):
        return sp.LessThan, r.rhs, r.lhs
    if isinstance(r, sp.StrictGreaterThan):
        return sp.StrictLessThan, r.rhs, r.lhs
    return type(r), r.lhs, r.rhs


def same(a, b):
    """``(equal, reason)``: is the parsed object ``a`` the exported object ``b``?"""
    a, b = _unify_symbols(a, b)
    return _same(a, b)


def _same(a, b):
    if isinstance(b, sp.MatrixBase) or isinstance(a, sp.MatrixBase):
        return _same_matrix(a, b)
    if isinstance(b, sp.Tuple):
        if not isinstance(a, (sp.Tuple, tuple, list)) or len(a) != len(b):
            return False, "not a tuple of the same length"
        for x, y in zip(a, b):
            ok, why = _same(x, y)
            if not ok:
                return False, why
        return True, "elementwise equal"
    if isinstance(b, sp.Equality) or isinstance(a, sp.Equality):
        return _same_equality(a, b)
    if isinstance(b, sp.core.relational.Relational) or isinstance(a, sp.core.relational.Relational):
        if not (isinstance(a, sp.core.relational.Relational) and isinstance(b, sp.core.relational.Relational)):
            return False, f"{type(a).__name__} vs {type(b).__name__}"
        ta, la, ra = _norm_rel(a)
        tb, lb, rb = _norm_rel(b)
        if ta is not tb:
            return False, f"relation {ta.__name__} vs {tb.__name__}"
        ok1, w1 = _same(la, lb)
        ok2, w2 = _same(ra, rb)
        return (ok1 and ok2), ("sides equal" if ok1 and ok2 else (w1 if not ok1 else w2))
    if isinstance(b, sp.logic.boolalg.Boolean) and not isinstance(b, sp.Expr):
        return _same_boolean(a, b)
    return _same_expression(a, b)


def _same_matrix(a, b):
    if not (isinstance(a, sp.MatrixBase) and isinstance(b, sp.MatrixBase)):
        return False, f"one side is a matrix: {type(a).__name__} vs {type(b).__name__}"
    if a.shape != b.shape:
        return False, f"shapes {a.shape} vs {b.shape}"
    for i in range(len(b)):
        ok, why = _same(a[i], b[i])
        if not ok:
            return False, f"entry {divmod(i, b.cols)}: {why}"
    return True, "entrywise equal"


def _same_equality(a, b):
    if not (isinstance(a, sp.Equality) and isinstance(b, sp.Equality)):
        return False, f"{type(a).__name__} vs {type(b).__name__}"
    l1, r1 = _same(a.lhs, b.lhs), _same(a.rhs, b.rhs)
    if l1[0] and r1[0]:
        return True, "both sides equal"
    l2, r2 = _same(a.lhs, b.rhs), _same(a.rhs, b.lhs)
    if l2[0] and r2[0]:
        return True, "both sides equal (swapped)"
    return False, "sides differ: " + (l1[1] if not l1[0] else r1[1])


def _same_boolean(a, b):
    if isinstance(b, sp.logic.boolalg.BooleanAtom):
        return (a is b), "truth values"
    if type(a) is not type(b):
        return False, f"connective {type(a).__name__} vs {type(b).__name__}"
    if isinstance(b, (sp.And, sp.Or, sp.Equivalent, sp.Xor)):
        left = list(a.args)
        for y in b.args:
            hit = next((i for i, x in enumerate(left) if _same(x, y)[0]), None)
            if hit is None:
                return False, f"operand {y} not found"
            left.pop(hit)
        return (not left), "operands equal" if not left else "extra operands"
    if len(a.args) != len(b.args):
        return False, "operand count differs"
    for x, y in zip(a.args, b.args):
        ok, why = _same(x, y)
        if not ok:
            return False, why
    return True, "operands equal"


def _same_expression(a, b):
    try:
        a = sp.sympify(a, strict=True) if isinstance(a, (int, float)) else a
        if not isinstance(a, sp.Expr) or not isinstance(b, sp.Expr):
            return (a == b), "structural"
    except Exception:  # noqa: BLE001
        return False, "not an expression"
    if a == b:
        return True, "structurally identical"
    d = sp.cancel(sp.together(a - b))
    if d == 0:
        return True, "cancel(a - b) = 0"
    if d.is_Number and b.has(sp.Float):
        # a floating-point number printed to its 15 digits reads back within its last digits
        scale = max(abs(sp.Float(b.evalf(15))), sp.Float(1e-300))
        if abs(d) <= scale * sp.Float(1e-13):
            return True, f"floats equal to 13 digits (difference {float(d):.1e})"
    from ..decision.exact.decide import _has_radicals

    if not _has_radicals(d):
        return False, f"cancel(a - b) = {d}"
    try:
        from ..verdicts.registry import VERIFIED
        from ..decision.exact.decide import equal

        out = equal(a, b)
        return out.verdict is VERIFIED, f"decide.equal: {out.verdict}"
    except Exception as exc:  # noqa: BLE001 - no prover: undecided is not equal
        return False, f"radical difference, not decided ({type(exc).__name__})"
