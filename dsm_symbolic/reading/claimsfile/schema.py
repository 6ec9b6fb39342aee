"""The claims file: TOML read with :mod:`tomllib`, every key and type checked.

The schema (documented with a full example in ``docs/CLAIMS_FILE.md``)::

    [paper]            title, imaginary_unit ("i" | "j" | "none"), functions, python, python_claims,
                       assume (optional; assume: standing assumptions, LaTeX, that every claim
                       inherits)
    [symbols]          NAME = "positive" | {assume = "positive", latex = ['\\hat\\sigma'],
                                            example = "0.01"}
    [[definitions]]    latex = '\\tilde f := f\\tau'   or   at = {label | after | ...}
    [models.NAME]      the model-file schema of ``dsm analyze`` ([smc] or [loop], [nonlinearity])
                       without [symbols] (the paper's are used); values = {...} overrides examples
    [[claims]]         id, kind, at, where, statement, model, expected, reason, depends_on,
                       assume, and the keys of the kind (:data:`KINDS`)

This module only reads and validates: strings stay strings (LaTeX is read later by
:mod:`dsm_symbolic.reading.claimsfile.mathtext` through :mod:`dsm_symbolic.reading.latex`).  Every error is one
line naming the key and its value (:class:`ClaimsFileError`, exit code 2 in the CLI).
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from ...errors import DsmError, LabelNotFound

MAX_FILE_BYTES = 512 * 1024
MAX_CLAIMS = 500
MAX_TEXT = 4000

VERDICTS = ("VERIFIED", "REFUTED", "ERRATUM", "UNDECIDED", "NOT-CHECKABLE")
ASSUME = ("positive", "negative", "real", "nonzero", "nonnegative", "nonpositive")

#: keys every claim may carry
COMMON = {"id", "kind", "at", "where", "statement", "expected", "reason", "depends_on", "assume",
          "section"}
#: kind -> (required keys, optional keys) beyond COMMON
KINDS = {
    "identity": ({"at"}, {"side", "equals"}),
    "chain": ({"at"}, {"row", "derive", "conclusion"}),
    "transfer_function": ({"at", "model"}, {"input", "output", "side", "define"}),
    "describing_function": ({"at", "model"}, {"amplitude", "frequency", "side", "define"}),
    "hb_equation": ({"at", "model"}, {"transfer"}),
    "hb_frequency": ({"at", "model"}, {"side", "define", "variable", "only", "scale"}),
    "hb_amplitude": ({"at", "model"}, {"side", "define", "output", "frequency", "branch"}),
    "frequency_response": ({"at", "model"}, {"input", "output", "scale"}),
    "model_equation": ({"at", "model", "quantity"}, {"sliding", "side", "state"}),
    "state_space": ({"at", "model"}, {"part", "output"}),
    "statement": ({"at"}, {"quantifier", "witness", "derive", "hurwitz"}),
    "extremum": ({"at", "of", "over"}, {"find", "side"}),
    "limit": ({"at"}, {"of", "var", "to", "side"}),
    "value": ({"at"}, {"exact", "side", "values", "derive"}),
    "orbit_value": ({"at", "model", "quantity"}, {"output", "values", "side"}),
    "monotone": ({"at", "over"}, {"direction", "derive", "values", "between"}),
    "table": ({"table", "rows", "columns"}, {"model", "cells", "prefix", "forensics"}),
    "hurwitz": ({"at", "model"}, {"polynomial", "condition", "side"}),
    "sliding_dynamics": ({"at", "model", "state"}, {"side"}),
    "assignment": ({"at"}, {"given", "conditions", "hurwitz", "readings"}),
    "hb_polynomial": ({"at", "model", "degree"}, {"positive_roots", "variable"}),
    "hb_error": ({"at", "model", "quantity", "table"}, {"output", "rows", "relation"}),
}
#: kinds that take ``corrected`` (an erratum's corrected LaTeX, :mod:`.errata`)
CORRECTABLE = set(KINDS) - {"table", "hb_error"}
#: location keys (one of the first group, the rest refine it)
AT_MAIN = ("label", "after", "before", "sentence")
AT_KEYS = set(AT_MAIN) | {"row", "equation", "math", "latex", "number"}
#: a claim id: a paper's \label may hold single spaces (``eq:transfer function``), so an id may too,
#: between other characters
ID_RE = re.compile(r"(?=.{1,80}\Z)[A-Za-z0-9](?: ?[A-Za-z0-9_.:\-+])*\Z")
NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}\Z")


class ClaimsFileError(DsmError, ValueError):
    """A claims file that cannot be read or does not fit the schema (one line)."""


class Refusals(ClaimsFileError):
    """Every refusal of one claims file, one line each (``messages``), as a compiler lists its
    errors; its text is the first line and the count of the others."""

    def __init__(self, messages, absent=False, paper=None):
        self.messages = list(messages)
        #: whether a part was refused because the paper does not hold what it names (a label,
        #: a sentence): the file does not compile against this paper, as opposed to being wrong
        self.absent = absent
        self.paper = paper
        more = len(self.messages) - 1
        head = f"{paper}: " if paper is not None else ""  # the paper it was compiled against
        super().__init__(head + self.messages[0] + (f" (and {more} more refusal{'s' * (more > 1)})" if more else ""))


class Collect:
    """Gathers the one-line refusals of independent parts of a file (``with collect.part():``)
    and raises them together (:meth:`done`)."""

    def __init__(self):
        self.messages = []
        self.absent = False

    def part(self):
        return _Part(self)

    def done(self):
        if self.messages:
            raise Refusals(self.messages, absent=self.absent)


class _Part:
    def __init__(self, collect):
        self.collect = collect

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        if exc is None:
            return False
        if isinstance(exc, Refusals):
            self.collect.messages.extend(exc.messages)
            self.collect.absent |= exc.absent
        elif isinstance(exc, DsmError):
            self.collect.absent |= isinstance(exc, LabelNotFound)
            self.collect.messages.append(str(exc).splitlines()[0] if str(exc) else type(exc).__name__)
        elif isinstance(exc, RecursionError):
            self.collect.messages.append("nested too deeply")
        else:
            return False
        return True


def show(value, n=50):
    """A value for a one-line message: short, control characters escaped."""
    t = str(value)
    out = t[:n].encode("unicode_escape").decode("ascii")
    return out + ("..." if len(t) > n else "")


def _type(v):
    return {str: "string", int: "integer", float: "float", bool: "boolean", list: "array",
            dict: "table"}.get(type(v), type(v).__name__)


def fail(where, msg):
    raise ClaimsFileError(f"{where}: {msg}" if where else msg)


def expect(value, types, where):
    if isinstance(value, bool) and bool not in types:
        fail(where, f"expected {' or '.join(_type(t()) for t in types)}, got boolean")
    if not isinstance(value, types):
        fail(where, f"expected {' or '.join(_type(t()) for t in types)}, got {_type(value)}")
    if isinstance(value, str) and len(value) > MAX_TEXT:
        fail(where, f"text longer than {MAX_TEXT} characters")
    return value


def check_keys(table, allowed, where):
    expect(table, (dict,), where)
    unknown = sorted(k for k in table if k not in allowed)
    if unknown:
        fail(where, f"unknown key {show(unknown[0])} (allowed: {', '.join(sorted(allowed))})")


@dataclass
class SymbolSpec:
    name: str
    assume: str
    latex: tuple = ()
    example: object = None       # the TOML value (read exactly later)


@dataclass
class Spec:
    """A validated claims file (strings not yet read as math)."""

    source: str
    title: str = ""
    imaginary_unit: str = "i"
    #: LaTeX names the paper applies as functions (``W``, ``N_1``): ``W(j\omega)`` is W applied
    functions: list = field(default_factory=list)
    #: standing assumptions of the whole paper (LaTeX), put before every claim's own ``assume``
    assume: list = field(default_factory=list)
    symbols: dict = field(default_factory=dict)      # name -> SymbolSpec
    definitions: list = field(default_factory=list)  # (where, {"latex"| "at"})
    models: dict = field(default_factory=dict)       # name -> raw table
    claims: list = field(default_factory=list)       # raw tables, validated
    #: the module whose ``client()`` decides the paper's Python claims (None: no Python), and
    #: the ids of those claims, listed so that a reader sees them without importing anything
    python: str | None = None
    python_claims: list = field(default_factory=list)
    #: ``[[regions]]``: two-parameter region maps (``dsm region``), raw tables, validated
    regions: list = field(default_factory=list)
    #: the figures the paper declares (``[[figures]]``, raw tables; validated by
    #: :mod:`dsm_symbolic.outputs.declared_figures` when they are drawn)
    figures: list = field(default_factory=list)


def load(path):
    """Read and validate a claims file; raises :class:`ClaimsFileError` (one line)."""
    p = Path(path)
    if not p.is_file():
        fail(str(path), "no such claims file")
    if p.stat().st_size > MAX_FILE_BYTES:
        fail(str(path), f"file larger than {MAX_FILE_BYTES} bytes")
    try:
        text = p.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        fail(str(path), f"not UTF-8 (byte {exc.start})")
    return loads(text, source=str(path))


def loads(text, *, source="<claims>"):
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        fail(source, f"malformed TOML: {str(exc).splitlines()[0] if str(exc) else 'syntax error'}")
    except RecursionError:
        fail(source, "malformed TOML: nested too deeply")
    return validate(data, source)


def validate(data, source):
    check_keys(data, {"paper", "symbols", "definitions", "models", "claims", "regions", "figures"}, "")
    spec = Spec(source)
    paper = data.get("paper", {})
    check_keys(paper, {"title", "imaginary_unit", "functions", "python", "python_claims", "assume"},
               "paper")
    _python(spec, paper)
    spec.assume = _texts(paper.get("assume", []), "paper.assume")
    spec.functions = expect(paper.get("functions", []), (list,), "paper.functions")
    for k, f in enumerate(spec.functions):
        expect(f, (str,), f"paper.functions[{k}]")
    spec.title = expect(paper.get("title", ""), (str,), "paper.title")
    spec.figures = expect(data.get("figures", []), (list,), "figures")
    spec.imaginary_unit = expect(paper.get("imaginary_unit", "i"), (str,), "paper.imaginary_unit")
    if spec.imaginary_unit not in ("i", "j", "none"):
        fail("paper.imaginary_unit", f"{show(spec.imaginary_unit)} is not one of i, j, none")
    syms = data.get("symbols", {})
    expect(syms, (dict,), "symbols")
    refusals = Collect()
    for name, v in syms.items():
        with refusals.part():
            _symbol(spec, name, v)
    _definitions_and_models(data, spec, refusals)
    claims = data.get("claims", [])
    expect(claims, (list,), "claims")
    if len(claims) > MAX_CLAIMS:
        fail("claims", f"more than {MAX_CLAIMS} claims")
    seen = set()
    for k, c in enumerate(claims):
        with refusals.part():
            spec.claims.append(validate_claim(c, k, spec, seen))
    for k, r in enumerate(expect(data.get("regions", []), (list,), "regions")):
        with refusals.part():
            spec.regions.append(_region(r, k, {x["id"] for x in spec.regions}))
    refusals.done()
    if not spec.claims:
        fail(source, "no [[claims]]")
    return spec


#: the keys of a ``[[regions]]`` table (:mod:`.regions` reads its math)
REGION_KEYS = {"id", "where", "statement", "box", "let", "values", "predicates"}


def _region(r, k, seen):
    """One ``[[regions]]`` table: its keys and their types (the math is read by :mod:`.regions`)."""
    where = f"regions[{k}]"
    check_keys(r, REGION_KEYS, where)
    for key in ("id", "box", "predicates"):
        if key not in r:
            fail(where, f"missing key {key!r}")
    rid = expect(r["id"], (str,), f"{where}.id")
    if not ID_RE.match(rid) or rid in seen:
        fail(f"{where}.id", f"{show(rid)} is {'used twice' if rid in seen else 'not a valid id'}")
    for key in ("where", "statement"):
        expect(r.get(key, ""), (str,), f"{where}.{key}")
    box = expect(r["box"], (dict,), f"{where}.box")
    if len(box) != 2:
        fail(f"{where}.box", f"a region map is over two parameters, got {len(box)}")
    for name, rng in box.items():
        expect(rng, (list,), f"{where}.box.{name}")
        if len(rng) != 2:
            fail(f"{where}.box.{name}", "expected [LO, HI]")
    for key in ("let", "values", "predicates"):
        for name, text in expect(r.get(key, {}), (dict,), f"{where}.{key}").items():
            if key == "predicates" and isinstance(text, dict):  # { claim = "ID" }
                check_keys(text, {"claim"}, f"{where}.predicates.{name}")
                text = text.get("claim")
            expect(text, (str,), f"{where}.{key}.{name}")
    if not r["predicates"]:
        fail(f"{where}.predicates", "names no predicate")
    return r


#: a dotted module name (``proofs``, ``mypaper.claims``), nothing else
MODULE_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*\Z")


def _python(spec, paper):
    """``[paper] python`` (a module name) and ``python_claims`` (the ids its code decides)."""
    if "python" not in paper:
        if "python_claims" in paper:
            fail("paper.python_claims", "needs paper.python, the module that decides them")
        return
    mod = expect(paper["python"], (str,), "paper.python")
    if not MODULE_RE.match(mod):
        fail("paper.python", f"{show(mod)} is not a dotted module name")
    ids = expect(paper.get("python_claims", []), (list,), "paper.python_claims")
    for k, i in enumerate(ids):
        expect(i, (str,), f"paper.python_claims[{k}]")
    if not ids:
        fail("paper.python_claims", "lists no claim id (name the claims the module decides)")
    spec.python, spec.python_claims = mod, list(ids)


def _symbol(spec, name, v):
    where = f"symbols.{show(name)}"
    if not NAME_RE.match(name):
        fail(where, "a symbol name is a letter followed by letters, digits or _ (at most 32)")
    if isinstance(v, str):
        v = {"assume": v}
    check_keys(v, {"assume", "latex", "example"}, where)
    assume = expect(v.get("assume", "real"), (str,), f"{where}.assume")
    if assume not in ASSUME:
        fail(f"{where}.assume", f"unknown assumption {show(assume)} (one of {', '.join(ASSUME)})")
    latex = v.get("latex", ())
    if isinstance(latex, str):
        latex = (latex,)
    expect(latex, (list, tuple), f"{where}.latex")
    for k, t in enumerate(latex):
        expect(t, (str,), f"{where}.latex[{k}]")
    ex = v.get("example")
    if ex is not None:
        expect(ex, (str, int, float), f"{where}.example")
    spec.symbols[name] = SymbolSpec(name, assume, tuple(latex), ex)


def _definitions_and_models(data, spec, refusals):
    defs = data.get("definitions", [])
    expect(defs, (list,), "definitions")
    for k, d in enumerate(defs):
        with refusals.part():
            _definition(spec, k, d)
    models = data.get("models", {})
    expect(models, (dict,), "models")
    for name, m in models.items():
        with refusals.part():
            if not NAME_RE.match(name):
                fail(f"models.{show(name)}", "a model name is a letter followed by letters, digits or _")
            check_keys(m, {"model", "smc", "loop", "nonlinearity", "values", "signals"}, f"models.{name}")
            spec.models[name] = m


def _definition(spec, k, d):
    where = f"definitions[{k}]"
    if isinstance(d, str):
        d = {"latex": d}
    check_keys(d, {"latex", "at"}, where)
    if ("latex" in d) == ("at" in d):
        fail(where, "give exactly one of latex or at")
    if "latex" in d:
        expect(d["latex"], (str,), f"{where}.latex")
    else:
        check_location(d["at"], f"{where}.at")
    spec.definitions.append((where, d))


def check_location(at, where):
    if isinstance(at, str):
        at = {"label": at}
    check_keys(at, AT_KEYS, where)
    main = [k for k in AT_MAIN if k in at]
    if len(main) != 1:
        fail(where, f"give exactly one of {', '.join(AT_MAIN)}")
    for k, v in at.items():
        if k == "number":
            expect(v, (int,), f"{where}.number")
            if not 1 <= v <= 20:
                fail(f"{where}.number", f"{v} is not a position (1 for the first number after the sentence)")
        elif k in ("row", "equation"):
            expect(v, (int,), f"{where}.{k}")
            if v == 0 or abs(v) > 100:
                fail(f"{where}.{k}", f"{v} is not a position (1, 2, ... or -1 for the last)")
        else:
            expect(v, (str,), f"{where}.{k}")
            if not v.strip():
                fail(f"{where}.{k}", "empty")
    if "number" in at and ("sentence" not in at or "latex" in at):
        fail(where, "number is the k-th printed number after a sentence: give sentence, not latex")
    if "sentence" in at and "latex" not in at and "number" not in at:
        fail(where, "a sentence needs latex = the statement it makes (or number = 1: the number printed after it)")
    if "latex" in at and "sentence" not in at:
        fail(where, "latex is the statement of a sentence: give sentence too")
    if "math" in at and "after" not in at:
        fail(where, "math is searched after a phrase: give after too")
    return at


def validate_claim(c, k, spec, seen):
    where = f"claims[{k}]"
    expect(c, (dict,), where)
    cid = c.get("id")
    if cid is None:
        fail(where, "missing key id")
    expect(cid, (str,), f"{where}.id")
    if not ID_RE.match(cid):
        fail(f"{where}.id", f"{show(cid)} is not an id (letters, digits and _ . : - +, single spaces inside, at most 80)")
    if cid in seen:
        fail(f"{where}.id", f"duplicate claim id {show(cid)}")
    seen.add(cid)
    where = f"claim {cid}"
    kind = c.get("kind")
    if kind is None:
        fail(where, f"missing key kind (one of {', '.join(KINDS)})")
    expect(kind, (str,), f"{where}.kind")
    if kind not in KINDS:
        fail(f"{where}.kind", f"unknown kind {show(kind)} (one of {', '.join(KINDS)})")
    required, optional = KINDS[kind]
    check_keys(c, COMMON | required | optional | ({"corrected"} if kind in CORRECTABLE else set()), where)
    for key in sorted(required):
        if key not in c:
            fail(where, f"missing key {key} (kind {kind})")
    if "at" in c:
        c = dict(c, at=check_location(c["at"], f"{where}.at"))
    for key in ("where", "statement", "reason", "section", "model", "side", "input", "output",
                "amplitude", "transfer", "define", "frequency", "variable", "quantifier", "latex",
                "of", "over", "find", "var", "to", "exact", "table", "prefix", "scale", "sliding",
                "state", "direction", "polynomial", "condition", "corrected", "part", "relation"):
        if key in c:
            expect(c[key], (str,), f"{where}.{key}")
    if "prefix" in c and not ID_RE.match(c["prefix"]):
        fail(f"{where}.prefix", f"{show(c['prefix'])} is not an id")
    if "only" in c:
        expect(c["only"], (bool,), f"{where}.only")
    exp = c.get("expected", "VERIFIED")
    expect(exp, (str,), f"{where}.expected")
    if exp not in VERDICTS:
        fail(f"{where}.expected", f"unknown verdict {show(exp)} (one of {', '.join(VERDICTS)})")
    if exp != "VERIFIED" and not c.get("reason"):
        fail(where, f"expected = {exp} needs a reason")
    if "model" in c and c["model"] not in spec.models:
        fail(f"{where}.model", f"no model named {show(c['model'])} (models: "
                               f"{', '.join(sorted(spec.models)) or 'none'})")
    dep = c.get("depends_on", [])
    expect(dep, (list,), f"{where}.depends_on")
    for j, d in enumerate(dep):
        expect(d, (str,), f"{where}.depends_on[{j}]")
    # the paper's standing assumptions first (``[paper] assume``), then the claim's own
    assume = list(spec.assume) + _texts(c.get("assume", []), f"{where}.assume")
    return dict(c, assume=assume, depends_on=dep, expected=exp)


def _texts(value, where):
    """A string or an array of strings (LaTeX), as a list."""
    if isinstance(value, str):
        value = [value]
    expect(value, (list,), where)
    for j, a in enumerate(value):
        expect(a, (str,), f"{where}[{j}]")
    return list(value)
