"""Compile a claims file and its paper into a :class:`~dsm_symbolic.verdicts.registry.Registry` and the
context its decisions run in, so that the runner of ``make proofs`` decides them."""

from __future__ import annotations

from pathlib import Path

import sympy as sp

from ...verdicts.registry import Claim, Registry, Verdict
from ...errors import DsmError, LabelNotFound
from . import readings, schema
from .kinds import ALGEBRA
from .locate import anchor_for, locate, row_pieces
from .loopkinds import LOOP_KINDS
from .loops import strings_in
from .errata import with_correction
from .assignment import assignment
from .hbpoly import hb_polynomial
from .hberror import HB_ERROR_KINDS
from .hurwitz import hurwitz, sliding_dynamics
from .mathtext import Notation
from .schema import ClaimsFileError, expect, show


class ClaimsContext:
    """What the decisions of a claims file read: the paper, its notation and its models.

    ``paper_latex(id)`` gives the LaTeX a claim was read from and ``source_file(claim)`` the
    file (``tex``, the paper the file was compiled against) for the runner's JSON and report.
    """

    allow_absent = False
    lazy = False  # compiled with ``compile_file(..., lazy=True)``

    def __init__(self, spec, doc, notation, tex=None):
        self.spec = spec
        self.doc = doc
        self.tex = None if tex is None else Path(tex)
        self.notation = notation
        self.models = {}
        self.definers = {}  # a name a claim ``define``s -> that claim's id
        self.latex = {}
        self._at_values = {}
        self._assume = {}

    def paper_latex(self, label):
        return self.latex.get(label)

    def section_at(self, line):
        """The number of the ``\\section`` the paper's ``line`` stands in (``"2"``), or ``""``
        before the first section or without a line (the claims file may name it: ``section``);
        the sections' lines are found once."""
        import bisect
        import re

        if not line or self.doc is None:
            return ""
        if not hasattr(self, "_section_lines"):
            clean = self.doc.clean
            self._section_lines = [clean.count("\n", 0, m.start()) + 1
                                   for m in re.finditer(r"\\section\s*\{", clean)]
        n = bisect.bisect_right(self._section_lines, line)
        return str(n) if n else ""

    def source_file(self, claim=None):
        """The LaTeX file every claim of the file is read from."""
        return None if self.tex is None else str(self.tex)

    def warm(self):
        """Derive what claims share before the runner forks: each model's transfer function
        and frequency response (the models are composed while compiling)."""
        import importlib

        from . import loops as L

        # modules most decisions import: once here, shared by the forked worker, rather than
        # imported again in each process (flint and the prover for statements and printed
        # values).  NumPy and the orbit code are not: only a table's or an HB error's cells use
        # them, which sit together in a claims file (a row is one unit of the queue), so the one
        # process that decides them imports them while the other goes on deciding
        for mod in ("flint", "dsm_symbolic.decision.prover.core", "dsm_symbolic.decision.exact.intervals"):
            importlib.import_module(mod)
        if sum(c["expected"] in ("REFUTED", "ERRATUM") for c in self.spec.claims) >= 2:
            # the file expects refutations, and each is read a second time (SymPy's grammar,
            # loaded by lark in a tenth of a second): loaded once here for every process.  Only
            # the schedule follows the expectation; what is decided does not
            from ..latex.second_grammar import preload

            preload()
        for name, pm in self.models.items():
            used = {c["kind"] for c in self.spec.claims if c.get("model") == name}
            L.transfer_function(pm)
            try:
                if used & {"describing_function", "hb_amplitude", "table", "hb_error"}:
                    L.describing_function(pm, L._A)
                if used & {"hb_frequency", "hb_amplitude", "table", "hb_error"}:
                    L.frequency_equation(pm, L._W)
                if used & {"table", "hb_error"}:
                    L.hb_values(pm)
            except (L.NoClosedForm, ValueError):
                pass  # decided (UNDECIDED, or an error) by the claims that need it

    def model_at(self, name, values, where):
        """The model ``name`` at other values (a table row), built once per row.

        Only the values change: the composed loop, its symbolic derivations (``store``) and the
        nonlinearity's printed parameters are the base model's; each value is read exactly and
        checked against its symbol's declaration, and the nonlinearity's parameters are
        evaluated at the new values and must stay positive, as the model file requires."""
        import dataclasses

        import sympy as sp

        from ..modelfile.grammar import exact_number
        from .loops import PaperModel

        expect(values, (dict,), f"{where}.values")
        key = (name, tuple(sorted((k, str(v)) for k, v in values.items())))
        if key in self._at_values:
            return self._at_values[key]
        base = self.models[name]
        vals = dict(base.model.values)
        for k, v in values.items():
            sym = self.notation.symbols.get(k)
            if sym is None:
                raise ClaimsFileError(f"{where}.values: {show(k)} is not declared in [symbols]")
            q = exact_number(v, f"{where}.values.{k}")
            for flag, ok in (("positive", q > 0), ("negative", q < 0), ("nonnegative", q >= 0),
                             ("nonpositive", q <= 0), ("nonzero", q != 0)):
                if getattr(sym, f"is_{flag}") and not ok:
                    raise ClaimsFileError(f"{where}.values.{k}: {k}={q} must be {flag}")
            vals[sym] = q
        nl_num = {}
        for f in dataclasses.fields(base.nonlinearity):
            v = getattr(base.nonlinearity, f.name)
            if isinstance(v, sp.Expr):
                v = v.xreplace(vals)
                if v.free_symbols or not v > 0:
                    raise ClaimsFileError(f"{where}: nonlinearity.{f.name}={v} at the row's values "
                                          "must be a positive number")
                nl_num[f.name] = v
        delay = base.model.delay
        if base.delay is not None:  # the delay at the row's values, as the model file checks it
            delay = base.delay.xreplace(vals)
            if delay.free_symbols or not delay >= 0:
                raise ClaimsFileError(f"{where}: loop.delay={delay} at the row's values must be a "
                                      "nonnegative number")
            delay = delay if delay > 0 else None
        model = dataclasses.replace(base.model, values=vals, delay=delay,
                                    nonlinearity=dataclasses.replace(base.model.nonlinearity, **nl_num))
        model._composed = base.model._composed
        try:
            model.check_values()  # a table cell is a number: every parameter needs a value
        except DsmError as exc:
            msg = str(exc).splitlines()[0].replace("(give it in [values])", "(give it an example in "
                                                      "[symbols] or a value in the row)")
            raise ClaimsFileError(f"{where}: {msg}") from None
        pm = PaperModel(name, model, base.nonlinearity, store=base.store, delay=base.delay)
        self._at_values[key] = pm
        return pm


def find_claims_file(tex):
    """The claims file beside a paper: ``<stem>.claims.toml``, else ``claims.toml``, else None."""
    p = Path(tex)
    for cand in (p.with_name(p.stem + ".claims.toml"), p.with_name("claims.toml")):
        if cand.is_file():
            return cand
    return None


def compile_file(tex, claims_path, external=(), lazy=False):
    """``(registry, context)`` for a paper and its claims file; every error is one line.

    ``external``: ids of claims decided elsewhere (a paper's remaining Python claims) that a
    claim of the file may name in ``depends_on``; the runner of the merged registry applies the
    dependency rule to them.

    ``lazy``: a claim that gives its own ``statement`` and ``where`` and defines nothing is
    located and read (its LaTeX parsed) only when it is decided, in whichever process decides
    it, rather than here before the runner forks.  Its errors then surface when it is decided
    (as :class:`~dsm_symbolic.errors.ParseError`, which the runner never turns into a verdict),
    so ``lazy`` is for a claims file known to compile (a paper's own, as ``make proofs`` runs
    it); ``dsm check`` reads a user's file eagerly, every error before any decision.  A table's
    ``forensics`` declaration is then checked when the search is set up (``dsm explain``)."""
    try:
        return _compile(tex, claims_path, external, lazy)
    except LabelNotFound as exc:  # name the file the claim was looked for in
        if str(tex) in str(exc):
            raise
        raise LabelNotFound(f"{tex}: {exc}") from None
    except schema.Refusals as exc:
        if not exc.absent or str(tex) in exc.messages[0]:
            raise
        raise schema.Refusals(exc.messages, absent=True, paper=tex) from None


def _compile(tex, claims_path, external, lazy):
    from ..latex.document import LatexDocument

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
    ctx = ClaimsContext(spec, doc, notation, tex=tex)
    ctx.lazy = lazy
    # every refusal of the file at once, as a compiler lists its errors: each definition, model
    # and claim is read on its own and what it refuses is collected
    refusals = schema.Collect()
    for where, d in spec.definitions:
        with refusals.part():
            if "latex" in d:
                notation.add_definition(d["latex"], where)
            else:
                rows = _definition_rows(doc, where, schema.check_location(d["at"], where))
                for k, row in enumerate(rows):
                    # a row of several definitions: \tilde\omega := \omega\mu, \qquad \tilde k := k\mu.
                    pieces = row_pieces(row)
                    for j, piece in enumerate(pieces if len(pieces) > 1 else [row]):
                        notation.add_definition(piece, f"{where}, row {k + 1}"
                                                + (f", equation {j + 1}" if len(pieces) > 1 else ""))
    ctx.examples = _examples(spec, notation)
    if spec.assume:
        refusals.done()  # a standing assumption may use the definitions: they come first
        _standing_assumptions(spec, notation)
    from .loops import build_model
    from .signals import read_signals

    for name, table in spec.models.items():
        with refusals.part():
            pm = build_model(name, table, notation, ctx.examples)
            pm.signals = read_signals(pm, table, notation)  # the paper's names for its signals
            ctx.models[name] = pm
    failed_models = set(spec.models) - set(ctx.models)
    with refusals.part():
        _implicit_quantities(spec, notation)
    reg = Registry()
    for c in spec.claims:
        if c.get("model") in failed_models:
            continue  # its model's refusal is listed
        with refusals.part():
            _compile_claim(c, ctx, reg)
    if not refusals.messages:
        for c in reg:
            for d in c.depends_on:
                if d not in reg and d not in external:
                    refusals.messages.append(f"claim {c.id}.depends_on: no claim {show(d)}")
    refusals.done()
    return reg, ctx


def _implicit_quantities(spec, notation):
    """The symbols the file uses for a root of an HB frequency equation without a closed form:
    an equation claim's ``variable``, an amplitude claim's ``frequency`` symbol.  A limit of an
    expression that still holds one (no ``define`` gave it a value) is not taken over a free
    symbol (:meth:`.mathtext.Notation.implicit_in`)."""
    for k, c in enumerate(spec.claims):
        where = f"claim {c['id']}"
        sym = None
        if c.get("kind") == "hb_frequency" and isinstance(c.get("variable"), str):
            sym = notation.symbols.get(c["variable"])
        elif c.get("kind") == "hb_amplitude" and isinstance(c.get("frequency"), str):
            sym = notation.expr(c["frequency"], f"{where}.frequency")
        if isinstance(sym, sp.Symbol):
            notation.implicit.setdefault(sym, f"a root of model {c.get('model')}'s HB frequency "
                                              f"equation, {where}")


def _standing_assumptions(spec, notation):
    """``[paper] assume``: read once (a refusal here is one line, not one per claim), and refused
    when, with the declarations of the symbols, it leaves no point at all (every claim would
    hold vacuously)."""
    from ...decision.exact.decide import _no_point

    rels = [notation.expand(notation.expr(t, f"paper.assume[{k}]"), f"paper.assume[{k}]")
            for k, t in enumerate(spec.assume)]
    for k, r in enumerate(rels):
        if r is sp.false:
            raise ClaimsFileError(f"paper.assume[{k}]: {show(spec.assume[k])} is false by the "
                                  "declarations of its symbols")
    if _no_point(rels, {"timeout": 20}):
        raise ClaimsFileError(f"paper.assume: {show(', '.join(spec.assume), 80)} leaves no point with "
                              "the declarations of the symbols (every claim would hold vacuously)")


def _definition_rows(doc, where, at):
    """The LaTeX rows a definition's location points to (read after its new names exist)."""
    from ...errors import LabelNotFound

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
    from ..modelfile.grammar import exact_number

    values, assume = {}, {}
    for name, sy in spec.symbols.items():
        assume[name] = sy.assume
        if sy.example is not None:
            values[name] = str(exact_number(sy.example, f"symbols.{name}.example"))
    return {"values": values, "assume": assume}


def _assumptions(c, ctx, where):
    texts = c.get("assume", [])
    n = len(ctx.spec.assume)  # the paper's standing assumptions come first (schema.validate_claim)
    rels = [ctx.notation.expr(t, f"paper.assume[{k}]" if k < n else f"{where}.assume[{k - n}]")
            for k, t in enumerate(texts)]

    def assume(ctx_):
        return tuple(ctx.notation.expand(r, where) for r in rels)

    return assume


class _Deferred:
    """A claim compiled when it is first decided (``compile_file(..., lazy=True)``)."""

    def __init__(self, make, where):
        self._make = make
        self._where = where
        self._compiled = None

    def decide(self, ctx):
        from ...errors import ParseError

        if self._compiled is None:
            try:
                self._compiled = self._make()
            except ParseError:
                raise
            except DsmError as exc:  # never a verdict: the file does not compile
                raise ParseError(str(exc).splitlines()[0]) from None
            except RecursionError:
                raise ParseError(f"{self._where}: nested too deeply") from None
        return self._compiled.decide(ctx)


def _compile_claim(c, ctx, reg):
    cid, kind = c["id"], c["kind"]
    where = f"claim {cid}"

    def add(id_, decide, statement, place, expected, reason, label=None, line=None):
        if id_ in reg:
            raise ClaimsFileError(f"{where}: claim id {show(id_)} is given twice")
        section = c.get("section") or ctx.section_at(line)
        reg.add(Claim(id_, section, place, c.get("statement", statement), Verdict(expected),
                      reason or "as printed", decide, label, tuple(c["depends_on"]), kind,
                      uses_lazy=lambda: _uses(c, ctx, id_)))

    if kind == "table":
        from .tables import compile_table

        compile_table(c, ctx, where, add)
        return
    fn = ALGEBRA.get(kind) or LOOP_KINDS.get(kind) or HB_ERROR_KINDS.get(kind) or {"hurwitz": hurwitz, "sliding_dynamics": sliding_dynamics,
                                                         "assignment": assignment, "hb_polynomial": hb_polynomial}[kind]

    def make():
        assume = _assumptions(c, ctx, where)
        loc = locate(ctx.doc, ctx.notation, cid, c["at"], kind)
        ctx.latex[cid] = loc.latex
        base = fn(c, ctx, loc, where, assume)
        if kind in readings.MODEL_KINDS and len(ctx.models) > 1 and readings.drafted(c):
            base.decide = readings.other_models(base.decide, lambda: _for_other_models(c, ctx, loc, where,
                                                                                       assume, fn))
        compiled = with_correction(c, ctx, loc, where, assume, fn, base)
        compiled.decide = readings.guard(compiled.decide, lambda: loc.latex, ctx, lambda: loc.chains)
        compiled.decide = readings.with_paper_values(compiled.decide, ctx, lambda: loc.line)
        return loc, compiled

    if ctx.lazy and "define" not in c and "statement" in c and "where" in c:
        add(cid, _Deferred(lambda: make()[1], where).decide, c["statement"], c["where"], c["expected"],
            c.get("reason", ""), label=cid)
        return
    loc, compiled = make()
    if "define" in c:
        if compiled.derived is None:
            raise ClaimsFileError(f"{where}.define: kind {kind} derives no quantity to name")
        name = c["define"]
        if name in ctx.notation.symbols:
            ctx.notation.define_lazy(name, compiled.derived, where)
            ctx.definers[name] = cid
        elif kind in ("transfer_function", "describing_function") and \
                schema.NAME_RE.match(fname := ctx.notation.function_define_name(name)):
            var = ctx.notation.laplace if kind == "transfer_function" else compiled.variable
            ctx.notation.define_function(fname, compiled.derived, var, where)
        else:
            raise ClaimsFileError(f"{where}.define: {show(name)} is not declared in [symbols] "
                                  "(a function name, such as G, is for transfer and describing functions)")
    add(cid, compiled.decide, compiled.statement, c.get("where", loc.where), c["expected"],
        c.get("reason", ""), label=cid, line=getattr(loc, "line", None))


def run_check(tex, claims_path, args, refused_python=None):
    """``dsm check PAPER --claims FILE``: compile, then the runner and output of ``make proofs``.

    ``refused_python``: the validated claims file when it names Python code that may not run
    (:func:`dsm_symbolic.verdicts.client.python_allowed`): its listed Python claims are NOT-CHECKABLE,
    with the reason, and the module is never imported."""
    from ...commands.proofs import run_with_context

    external = refused_python.python_claims if refused_python is not None else ()
    try:
        reg, ctx = compile_file(tex, claims_path, external=external)
    except RecursionError:
        raise ClaimsFileError(f"{claims_path}: nested too deeply") from None
    if refused_python is not None:
        _python_not_run(reg, refused_python)
    only = getattr(args, "label", None)
    ids = None
    if only:
        unknown = [i for i in only if i not in reg]
        if unknown:
            raise DsmError(f"--label {unknown[0]!r}: unknown claim id (the file's ids: "
                           f"{', '.join(c.id for c in list(reg)[:12])}{', ...' if len(reg) > 12 else ''})")
        ids = list(only)
    return run_with_context(lambda: ctx, args, source=str(tex), ids=ids, registry=reg, paper=tex)


def _not_run(why, ctx):
    from ...verdicts.registry import NOT_CHECKABLE, Outcome

    return Outcome(NOT_CHECKABLE, "Python code not run", why=why)


def _python_not_run(reg, spec):
    """Add the claims file's Python claims, each NOT-CHECKABLE: their code was not imported."""
    import functools

    from ...verdicts.registry import NOT_CHECKABLE, Claim

    why = (f"decided by Python code of module {spec.python!r}, which the claims file names; "
           "it is not run without --allow-python")
    for cid in spec.python_claims:
        if cid in reg:
            raise ClaimsFileError(f"{spec.source}: claim {cid!r} is both in [[claims]] and in "
                                  "paper.python_claims")
        reg.add(Claim(cid, "", "Python claim", "a claim decided by the paper's Python code", NOT_CHECKABLE,
                      why, functools.partial(_not_run, why), kind="python"))


def _for_other_models(c, ctx, loc, where, assume, fn):
    """``(name, decide)`` of claim ``c`` compiled for each other model of the file (those it
    cannot be compiled for, an output the model lacks, are left out)."""
    out = []
    for name in ctx.models:
        if name == c.get("model"):
            continue
        try:
            out.append((name, fn(dict(c, model=name), ctx, loc, where, assume).decide))
        except DsmError:
            continue
    return out



def _uses(c, ctx, cid):
    """The claims whose ``define``d quantities claim ``c`` names (its LaTeX strings read by the
    file's notation, or a spelling of the name): its refutation means nothing unless they are
    VERIFIED (the runner's dependency rule); a name the claim's own ``derive`` gives is not one.
    Asked after the whole file is compiled (every definer known, wherever it stands in the
    file), and only of a claim that needs it."""
    import re

    if not ctx.definers:
        return ()
    text = list(strings_in({k: v for k, v in c.items() if k not in ("id", "reason", "where", "define")}))
    named = set()
    for t in text:
        for piece in re.split(r"=|<|>|\\le|\\ge", t):
            try:
                named |= {x.name for x in ctx.notation.expr(piece, "uses", check=False).free_symbols}
            except (DsmError, RecursionError, ValueError, TypeError, AttributeError):
                continue
    own = set(c.get("derive") or ()) if isinstance(c.get("derive"), dict) else set()
    out = []
    for name, definer in ctx.definers.items():
        if name in own:
            continue  # the claim derives it itself, from the model: no other claim's quantity
        sy = ctx.spec.symbols.get(name)
        spelled = [re.compile(r"(?<![A-Za-z\\])" + re.escape(x) + r"(?![A-Za-z])") for x in (sy.latex if sy else ())]
        if definer != cid and (name in named or any(p.search(t) for p in spelled for t in text)):
            out.append(definer)
    return tuple(out)
