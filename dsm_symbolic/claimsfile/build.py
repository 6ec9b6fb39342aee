"""Compile a claims file and its paper into a :class:`~dsm_symbolic.claims.Registry` and the
context its decisions run in, so that the runner of ``make proofs`` decides them."""

from __future__ import annotations

from pathlib import Path

from ..claims import Claim, Registry, Verdict
from ..errors import DsmError
from . import schema
from .kinds import ALGEBRA
from .locate import AnchorSpec, anchor_for, locate
from .loopkinds import LOOP_KINDS
from .mathtext import Notation
from .schema import ClaimsFileError, show


class ClaimsContext:
    """What the decisions of a claims file read: the paper, its notation and its models.

    ``paper_latex(id)`` gives the LaTeX a claim was read from (the runner's JSON and report).
    """

    allow_absent = False

    def __init__(self, spec, doc, notation):
        self.spec = spec
        self.doc = doc
        self.notation = notation
        self.models = {}
        self.latex = {}
        self._at_values = {}
        self._assume = {}

    def paper_latex(self, label):
        return self.latex.get(label)

    def warm(self):
        """Derive what claims share before the runner forks: each model's transfer function
        and frequency response (the models are composed while compiling)."""
        from . import loops as L

        for pm in self.models.values():
            try:
                L.frequency_equation(pm, L._W)
            except L.NoClosedForm:
                pass

    def model_at(self, name, values, where):
        """The model ``name`` with some example values replaced (tables), built once."""
        from .loops import build_model

        key = (name, tuple(sorted((k, str(v)) for k, v in values.items())))
        if key not in self._at_values:
            table = dict(self.spec.models[name])
            table["values"] = {**(table.get("values") or {}), **values}
            try:
                pm = build_model(name, table, self.notation, self.examples)
            except ClaimsFileError as exc:
                raise ClaimsFileError(f"{where}: {str(exc).splitlines()[0]}") from None
            pm.store = self.models[name].store  # the symbolic derivations do not depend on values
            self._at_values[key] = pm
        return self._at_values[key]


def find_claims_file(tex):
    """The claims file beside a paper: ``<stem>.claims.toml``, else ``claims.toml``, else None."""
    p = Path(tex)
    for cand in (p.with_name(p.stem + ".claims.toml"), p.with_name("claims.toml")):
        if cand.is_file():
            return cand
    return None


def compile_file(tex, claims_path):
    """``(registry, context)`` for a paper and its claims file; every error is one line."""
    from ..latex import LatexDocument

    spec = schema.load(claims_path)
    anchors = {}
    for c in spec.claims:
        a = anchor_for(c["at"]) if "at" in c else None
        if a is not None:
            anchors[c["id"]] = a
    for where, d in spec.definitions:
        if "at" in d:
            a = anchor_for(schema.check_location(d["at"], where))
            if a is not None:
                anchors[where] = a
    doc = LatexDocument.from_file(tex, anchors=anchors)
    notation = Notation(spec)
    ctx = ClaimsContext(spec, doc, notation)
    for where, d in spec.definitions:
        if "latex" in d:
            notation.add_definition(d["latex"], where)
        else:
            rows = _definition_rows(doc, where, schema.check_location(d["at"], where))
            for k, row in enumerate(rows):
                notation.add_definition(row, f"{where}, row {k + 1}")
    ctx.examples = _examples(spec, notation)
    from .loops import build_model

    for name, table in spec.models.items():
        ctx.models[name] = build_model(name, table, notation, ctx.examples)
    reg = Registry()
    for c in spec.claims:
        _compile_claim(c, ctx, reg)
    for c in reg:
        for d in c.depends_on:
            if d not in reg:
                raise ClaimsFileError(f"claim {c.id}.depends_on: no claim {show(d)}")
    return reg, ctx


def _definition_rows(doc, where, at):
    """The LaTeX rows a definition's location points to (read after its new names exist)."""
    from ..errors import LabelNotFound

    if "sentence" in at:
        raise ClaimsFileError(f"{where}.at: a definition stands in math (label or after)")
    try:
        disp = doc.display(at.get("label") or where)
    except LabelNotFound:
        raise LabelNotFound(f"{where}: {show(at.get('label') or at.get('math') or at.get('after'))} "
                            "is not in the paper") from None
    rows = list(disp.environment.rows) if "row" in at else list(disp.rows)
    if "row" in at:
        k = at["row"]
        if not (1 <= abs(k) <= len(rows)):
            raise ClaimsFileError(f"{where}.at.row: {k} is not a row ({len(rows)} rows)")
        rows = [rows[k - 1 if k > 0 else k]]
    return rows


def _examples(spec, notation):
    from ..modelfile import exact_number

    values, assume = {}, {}
    for name, sy in spec.symbols.items():
        assume[name] = sy.assume
        if sy.example is not None:
            values[name] = str(exact_number(sy.example, f"symbols.{name}.example"))
    return {"values": values, "assume": assume}


def _assumptions(c, ctx, where):
    texts = c.get("assume", [])
    rels = [ctx.notation.expr(t, f"{where}.assume[{k}]") for k, t in enumerate(texts)]

    def assume(ctx_):
        return tuple(ctx.notation.expand(r, where) for r in rels)

    return assume


def _compile_claim(c, ctx, reg):
    cid, kind = c["id"], c["kind"]
    where = f"claim {cid}"
    assume = _assumptions(c, ctx, where)

    def add(id_, decide, statement, place, expected, reason, label=None):
        reg.add(Claim(id_, c.get("section", ""), place, c.get("statement", statement), Verdict(expected),
                      reason or "as printed", decide, label, tuple(c["depends_on"]), kind))

    if kind == "table":
        from .tables import compile_table

        compile_table(c, ctx, where, add)
        return
    loc = locate(ctx.doc, ctx.notation, cid, c["at"])
    ctx.latex[cid] = loc.latex
    fn = ALGEBRA.get(kind) or LOOP_KINDS.get(kind)
    compiled = fn(c, ctx, loc, where, assume)
    if "define" in c:
        if compiled.derived is None:
            raise ClaimsFileError(f"{where}.define: kind {kind} derives no quantity to name")
        ctx.notation.define_lazy(c["define"], compiled.derived, where)
    add(cid, compiled.decide, compiled.statement, c.get("where", loc.where), c["expected"],
        c.get("reason", ""), label=cid)


def run_check(tex, claims_path, args):
    """``dsm check PAPER --claims FILE``: compile, then the runner and output of ``make proofs``."""
    from ..commands.proofs import run_with_context

    try:
        reg, ctx = compile_file(tex, claims_path)
    except RecursionError:
        raise ClaimsFileError(f"{claims_path}: nested too deeply") from None
    only = getattr(args, "label", None)
    ids = None
    if only:
        unknown = [i for i in only if i not in reg]
        if unknown:
            raise DsmError(f"unknown claim id {unknown[0]!r}")
        ids = list(only)
    return run_with_context(lambda: ctx, args, source=str(tex), ids=ids, registry=reg)
