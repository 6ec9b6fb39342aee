"""The exports' input: one :class:`Entry` per decided claim, from a run or from its JSON.

Two sources give the same records:

* :func:`entries_from_results` takes the runner's :class:`~dsm_symbolic.verdicts.registry.Result` objects
  (SymPy objects for the paper's side, the derived side and the corrected form);
* :func:`entries_from_json` reads ``results/proofs.json`` (written by ``dsm proofs``).  Its
  ``paper_expr`` and ``derived_expr`` fields are ``sympy.srepr`` strings; they are rebuilt by
  :func:`from_srepr`, a reader for that grammar with an allow-list of SymPy constructors that
  never evaluates Python (the project's rule: file text never reaches ``eval``/``sympify``).
  The JSON holds the corrected form only as LaTeX, so ``Entry.corrected`` is ``None`` there and
  ``Entry.corrected_latex`` carries it.

:func:`read_results` reads such a JSON for a command and :func:`paper_of_results` finds the
paper it names, whose claims file gives the notation the exports print in.
"""

from __future__ import annotations

import ast
import json
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from ..errors import DsmError

# --------------------------------------------------------------------------- srepr reader

#: SymPy names ``srepr`` prints that the reader accepts (called with the parsed arguments).
_CALLABLE = {
    "Symbol", "Dummy", "Integer", "Rational", "Float", "Add", "Mul", "Pow", "Abs", "sign", "re",
    "im", "exp", "log", "sin", "cos", "tan", "sqrt", "Max", "Min", "Piecewise", "ExprCondPair",
    "Equality", "Unequality", "StrictLessThan", "LessThan", "StrictGreaterThan", "GreaterThan",
    "And", "Or", "Not", "Implies", "Equivalent", "Xor", "ITE", "Tuple", "Interval", "FiniteSet",
    "Union", "Intersection", "Complement", "ImmutableDenseMatrix", "MutableDenseMatrix",
    "ImmutableMatrix", "Matrix", "Function", "Lambda", "Limit", "Derivative", "Integral",
    "conjugate", "arg", "floor", "ceiling", "Mod", "AlgebraicNumber", "CRootOf", "ComplexRootOf",
    "PurePoly", "Poly", "Order", "Contains", "Reals", "UnevaluatedExpr", "CertifiedRoot",
}
#: bare names ``srepr`` prints for singletons
_NAMES = {
    "pi": sp.pi, "I": sp.I, "E": sp.E, "oo": sp.oo, "zoo": sp.zoo, "nan": sp.nan,
    "true": sp.true, "false": sp.false, "EulerGamma": sp.EulerGamma, "Reals": sp.S.Reals,
    "Integers": sp.S.Integers, "Naturals": sp.S.Naturals, "Complexes": sp.S.Complexes,
    "EmptySet": sp.S.EmptySet, "None": None, "True": True, "False": False,
}
_EXTRA = {"Reals": sp.S.Reals}


class SreprError(DsmError, ValueError):
    """A string that is not ``srepr`` output the reader accepts."""


def from_srepr(text):
    """Rebuild a SymPy object from ``sympy.srepr`` output, without evaluating Python.

    The text is parsed with :func:`ast.parse` and walked: only calls of the allow-listed SymPy
    constructors (``_CALLABLE``), calls of an undefined ``Function('name')``, the singleton names
    (``_NAMES``), literals, lists and keyword arguments with literal values are accepted.

    Raises
    ------
    SreprError
        naming the first node that is not part of that grammar.
    """
    if not isinstance(text, str):
        raise SreprError(f"srepr text must be a string, got {type(text).__name__}")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        raise SreprError(f"srepr text does not parse: {exc.msg} in {text[:60]!r}") from None
    return _build(tree.body)


def _build(node):
    if isinstance(node, ast.Constant):
        if isinstance(node.value, (int, float, str, bool)) or node.value is None:
            return node.value
        raise SreprError(f"literal {node.value!r} is not allowed")
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and isinstance(node.operand, ast.Constant):
        v = _build(node.operand)
        if isinstance(v, (int, float)):
            return -v
        raise SreprError("unary minus on a non-number")
    if isinstance(node, (ast.List, ast.Tuple)):
        return [_build(e) for e in node.elts]
    if isinstance(node, ast.Name):
        if node.id in _NAMES:
            return _NAMES[node.id]
        raise SreprError(f"name {node.id!r} is not allowed")
    if isinstance(node, ast.Call):
        args = [_build(a) for a in node.args]
        kwargs = {}
        for kw in node.keywords:
            if kw.arg is None:
                raise SreprError("**kwargs are not allowed")
            kwargs[kw.arg] = _build(kw.value)
        if isinstance(node.func, ast.Call):
            # Function('G_c')(...): an applied undefined function
            inner = node.func
            if not (isinstance(inner.func, ast.Name) and inner.func.id == "Function"):
                raise SreprError("only Function('name')(...) may be called on a call")
            fn = _build(inner)
            return fn(*args)
        if not isinstance(node.func, ast.Name):
            raise SreprError("only named constructors may be called")
        name = node.func.id
        if name not in _CALLABLE:
            raise SreprError(f"constructor {name!r} is not allowed")
        if name == "Function":
            if len(args) != 1 or not isinstance(args[0], str):
                raise SreprError("Function takes one name")
            return sp.Function(args[0], **kwargs)
        if name in ("Symbol", "Dummy"):
            if not args or not isinstance(args[0], str):
                raise SreprError(f"{name} takes a name")
            kwargs.pop("dummy_index", None)
            # a Dummy comes back as a Symbol of the same name and assumptions
            return sp.Symbol(args[0], **{k: v for k, v in kwargs.items() if isinstance(v, bool)})
        if name == "CertifiedRoot":
            return _certified_root(args, kwargs)
        if name == "Float":
            if kwargs.get("precision") is not None:
                kwargs["precision"] = int(kwargs["precision"])
            return sp.Float(*args, **kwargs)
        ctor = getattr(sp, name, None) or _EXTRA.get(name)
        if ctor is None:
            raise SreprError(f"constructor {name!r} is not available")
        if name in ("Tuple", "FiniteSet"):
            return ctor(*args)
        return ctor(*args, **kwargs)
    raise SreprError(f"syntax {type(node).__name__} is not allowed")


def _certified_root(args, kwargs):
    """A real root of a polynomial with constant coefficients (:mod:`dsm_symbolic.decision.exact.certroot`),
    rebuilt from its polynomial, variable and index; anything else is refused."""
    from ..decision.exact.certroot import CertifiedRoot

    ok = (len(args) == 3 and not kwargs and isinstance(args[1], sp.Symbol)
          and isinstance(args[2], sp.Integer) and isinstance(args[0], sp.Expr)
          and args[0].free_symbols <= {args[1]} and args[0].is_polynomial(args[1]))
    if not ok:
        raise SreprError("CertifiedRoot takes a polynomial in one variable, the variable and an index")
    return CertifiedRoot(*args)


# --------------------------------------------------------------------------- entries


@dataclass
class Entry:
    """One claim as the exports see it.

    ``paper``, ``derived`` and ``corrected`` are SymPy objects (or ``None``); the ``*_latex``
    fields are the strings of the run (``paper_latex`` is the paper's own LaTeX of the display).
    """

    id: str
    label: str | None
    section: str
    where: str
    kind: str
    statement: str
    verdict: str
    decision: str
    expected: str
    expected_reason: str
    method: str
    why: str
    note: str
    paper_latex: str | None = None
    paper: object = None
    derived: object = None
    derived_latex: str | None = None
    corrected: object = None
    corrected_latex: str | None = None
    differing_term: object = None
    differing_term_latex: str | None = None
    assumptions: list = field(default_factory=list)
    counterexample: dict | None = None
    certificate: dict | None = None
    depends_on: list = field(default_factory=list)
    seconds: float | None = None
    extra: dict = field(default_factory=dict)
    kernel: dict | None = None

    @property
    def coq(self):
        """The kernel column: ``accepted``, ``rejected``, ``stale`` (coqc checked another
        statement: the claim was decided otherwise since ``dsm coq``) or ``none``."""
        k = self.kernel or {}
        if k.get("kernel") != "coq":
            return "none"
        return ("stale" if k.get("stale") else "accepted" if k.get("accepted")
                else "not proved" if k.get("unproved") else "rejected")

    @property
    def ok(self):
        return self.verdict == self.expected

    @property
    def anchor(self):
        """An HTML id made of the claim id (letters, digits, ``-``, ``_``, ``.``, ``:``)."""
        return "claim-" + "".join(ch if ch.isalnum() or ch in "-_.:" else "_" for ch in self.id)


def _maybe_basic(obj):
    """Lists and tuples of SymPy objects become a ``Tuple``; everything else is kept."""
    if isinstance(obj, (list, tuple)):
        try:
            return sp.Tuple(*obj)
        except Exception:  # noqa: BLE001 - not sympifiable: keep as is
            return obj
    return obj


def entries_from_results(results):
    """:class:`Entry` records from the runner's results (SymPy objects kept)."""
    out = []
    for r in results:
        j = r.to_json()
        o = r.outcome
        e = _entry_from_json(j)
        e.paper = _maybe_basic(o.paper)
        e.derived = _maybe_basic(o.derived)
        e.corrected = None if isinstance(o.corrected, str) else _maybe_basic(o.corrected)
        e.differing_term = None if isinstance(o.differing_term, str) else o.differing_term
        out.append(e)
    return out


def _entry_from_json(j):
    return Entry(
        id=j["id"], label=j.get("label"), section=j.get("section", ""), where=j.get("where", ""),
        kind=j.get("kind", ""), statement=j.get("statement", ""), verdict=j.get("verdict", ""),
        decision=j.get("decision", j.get("verdict", "")), expected=j.get("expected", ""),
        expected_reason=j.get("expected_reason", ""), method=j.get("method", ""),
        why=j.get("why", "") or "", note=j.get("note", "") or "", paper_latex=j.get("paper_latex"),
        derived_latex=j.get("derived_latex"), corrected_latex=j.get("corrected"),
        differing_term_latex=j.get("differing_term"), assumptions=list(j.get("assumptions") or []),
        counterexample=j.get("counterexample"), certificate=j.get("certificate"),
        depends_on=list(j.get("depends_on") or []), seconds=j.get("seconds"),
        extra=dict(j.get("extra") or {}), kernel=j.get("kernel"),
    )


def entries_from_json(doc):
    """:class:`Entry` records from the JSON of ``dsm proofs`` (a dict or its text)."""
    if isinstance(doc, str):
        try:
            doc = json.loads(doc)
        except json.JSONDecodeError as exc:
            raise DsmError(f"results JSON does not parse: {exc.msg} at line {exc.lineno}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("claims"), list):
        raise DsmError("results JSON has no 'claims' list")
    out = []
    for j in doc["claims"]:
        if not isinstance(j, dict) or "id" not in j:
            raise DsmError("results JSON has a claim without an 'id'")
        e = _entry_from_json(j)
        for attr, key in (("paper", "paper_expr"), ("derived", "derived_expr")):
            text = j.get(key)
            if text is None:
                continue
            try:
                setattr(e, attr, _maybe_basic(from_srepr(text)))
            except SreprError:
                setattr(e, attr, text)  # a plain string side (prose): kept as text
        out.append(e)
    return out


def read_json(path, option, hint=""):
    """The JSON of the file ``path`` that ``option`` names, or a one-line error naming both for
    a missing file or one that is not JSON (``hint``: how to make one)."""
    p = Path(path)
    if not p.is_file():
        raise DsmError(f"{option} {p}: no such file{hint}")
    try:
        return json.loads(p.read_text())
    except json.JSONDecodeError as exc:
        raise DsmError(f"{option} {p}: not JSON ({exc.msg} at line {exc.lineno})") from None


def read_results(path):
    """The JSON of a run (``dsm check PAPER --out FILE``) as a dict; a one-line error for a
    missing file or one that is not such JSON."""
    p = Path(path)
    doc = read_json(p, "--results", " (write one with dsm check PAPER --out FILE)")
    if not isinstance(doc, dict) or not isinstance(doc.get("claims"), list):
        raise DsmError(f"--results {p}: no 'claims' list (not the JSON of dsm check)")
    return doc


def paper_of_results(doc):
    """The LaTeX file a run's JSON names: its top-level ``paper``, else the one ``source_file``
    all its claims were read from; ``None`` when it names none, or more than one file."""
    top = doc.get("paper")
    if isinstance(top, str) and top:
        return Path(top)
    files = {c.get("source_file") for c in doc.get("claims", []) if isinstance(c, dict)}
    if len(files) == 1:
        (only,) = files
        if isinstance(only, str) and only:
            return Path(only)
    return None


def totals_of(entries):
    """Counts per verdict and the mismatches, from entries (the runner's ``totals`` shape)."""
    from ..verdicts.registry import Verdict

    out = {"claims": len(entries), "as_expected": sum(e.ok for e in entries)}
    for v in Verdict:
        out[v.value] = sum(e.verdict == v.value for e in entries)
    out["mismatches"] = [e.id for e in entries if not e.ok]
    return out
