"""The first paper (arXiv 2603.14990) as a client of the library: its claims, one module per
section, and everything else specific to it.

Each claim carries its expected verdict and a one-line reason: that is the claim's
specification.  The computed verdict comes from the decision function alone.

The claims a claims-file kind expresses (transfer and describing functions, HB frequency and
amplitude, the inequalities of Theorem 2's proof, Table I, ...) are stated in
``paper/claims.toml`` and compiled against the full, unmarked ``paper/paper.tex``, or against
the file ``dsm check`` is given (:func:`claims_file`, once per paper and claims file); the others
are Python functions in the section modules, which read the same file through the context
(:func:`_context`).  :func:`load` merges the two registries in the paper's order
(:data:`proofs.order.ORDER`), so ``make proofs``, its JSON, the report and the Coq records see
one registry with the same ids.

Besides the sections, the package holds the paper's canonical symbols (:mod:`.symbols`), its
notation for the LaTeX reader (:mod:`.notation`), its two loops (:mod:`.models`), the context of
derived quantities (:mod:`.context`), the anchors of its unlabeled claims in the full LaTeX
(:mod:`.anchors`), its example as NumPy loops (:mod:`.numeric`), Table I (:mod:`.table`), the
spot checks (:mod:`.spot`), the data of its figures (:mod:`.figdata`), Remark 2's region map
(:mod:`.remark2`) and its Coq statements (:mod:`.coq`).  :func:`client` hands those pieces to
the library's commands (:mod:`dsm_symbolic.verdicts.client`).
"""

from pathlib import Path

from dsm_symbolic.verdicts.registry import Registry

REGISTRY = Registry()

SECTIONS = ("proofs.section2", "proofs.section3", "proofs.section4", "proofs.section5")

#: the paper as submitted, and its claims file (the claims a claims-file kind expresses)
PAPER_TEX = Path(__file__).resolve().parent / "paper" / "paper.tex"
CLAIMS_TOML = Path(__file__).resolve().parent / "paper" / "claims.toml"

_COMPILED = {}  # (paper, claims file) -> (registry, context) of the claims file
_MERGED = {}    # (paper, claims file) -> the merged registry


def _key(paper=None, claims=None):
    """``(paper, claims file)`` as resolved paths, the shipped ones by default."""
    return (Path(paper).resolve() if paper is not None else PAPER_TEX,
            Path(claims).resolve() if claims is not None else CLAIMS_TOML)


def claims_file(paper=None, claims=None):
    """``(registry, context)`` of a claims file (default :data:`CLAIMS_TOML`), compiled against
    the LaTeX file ``paper`` (default :data:`PAPER_TEX`), once per pair.

    The project's own claims file is compiled lazily (``compile_file(..., lazy=True)``): a claim
    is read from the LaTeX by the process that decides it, so the two processes of ``make
    proofs`` share that work instead of the parent doing it all before the fork.  The file
    compiles against the shipped paper (a test compiles it eagerly, where every error would
    surface at once); against an edited copy, a claim the copy no longer holds raises
    :class:`~dsm_symbolic.errors.LabelNotFound` when it is decided.  Any other claims file (a
    user's copy of it) is compiled eagerly, every error before any decision."""
    key = _key(paper, claims)
    if key not in _COMPILED:
        from dsm_symbolic.reading.claimsfile.build import compile_file
        from dsm_symbolic.reading.claimsfile.schema import Refusals
        from dsm_symbolic.errors import LabelNotFound

        _python()
        tex = key[0] if paper is None else Path(paper)  # named as given (the JSON's source_file)
        try:
            _COMPILED[key] = compile_file(tex, key[1], external=[c.id for c in REGISTRY],
                                          lazy=key[1] == CLAIMS_TOML)
        except (LabelNotFound, Refusals) as exc:
            if (key[1] != CLAIMS_TOML or key[0] == PAPER_TEX
                    or not isinstance(exc, LabelNotFound) and not exc.absent):
                raise
            _COMPILED[key] = _unread(tex, exc)
    return _COMPILED[key]


class _Unread:
    """The context of the paper's claims file where a LaTeX file does not hold what it defines
    (a file with some of the paper's displays): no claim is read, none is decided."""

    def __init__(self, spec, tex):
        self.spec = spec
        self.tex = tex
        self.latex = {}

    def paper_latex(self, label):
        return None

    def source_file(self, claim=None):
        return str(self.tex)


def _unread(paper, exc):
    """``(registry, context)`` of the claims file for a LaTeX file it does not compile against:
    its claims (ids and expectations as the shipped paper compiles them), each raising
    :class:`~dsm_symbolic.errors.LabelNotFound` with the reason when decided."""
    import dataclasses

    from dsm_symbolic.verdicts.registry import Registry as _R
    from dsm_symbolic.errors import LabelNotFound

    reason = f"the claims file does not compile against {paper}: {str(exc).splitlines()[0]}"

    def unread(_ctx):
        raise LabelNotFound(reason)

    base, base_ctx = claims_file()
    reg = _R()
    for c in base:
        reg.add(dataclasses.replace(c, decide=unread))
    return reg, _Unread(base_ctx.spec, paper)


def _python():
    import importlib

    for name in SECTIONS:
        importlib.import_module(name)
    return REGISTRY


def _in_claims_context(claim, cf_ctx):
    """``claim`` deciding in the claims file's context ``cf_ctx``, the one the paper's
    :class:`~proofs.context.PaperContext` the runner passes reads its claims file in (the same
    paper and claims file); a context of another paper is refused, never decided in.

    A claim the file locates by a sentence or by math after a phrase keeps its id as label only
    if the paper's source knows it (a ``\\label`` or an anchor of :mod:`.anchors`): ``dsm check``
    runs the labelled claims whose label the checked file holds, and the claims without a label."""
    import dataclasses

    from .anchors import PAPER_ANCHORS

    decide = claim.decide
    at = {c["id"]: c.get("at") for c in cf_ctx.spec.claims}.get(claim.id)
    label = claim.label
    if isinstance(at, dict) and "label" not in at and label not in PAPER_ANCHORS:
        label = None

    def in_file(ctx):
        theirs = getattr(ctx, "claims_file", cf_ctx)
        if theirs is not cf_ctx:
            raise RuntimeError(f"claim {claim.id} is read from {cf_ctx.tex}, the run reads "
                               f"{getattr(theirs, 'tex', None)}")
        return decide(cf_ctx)

    return dataclasses.replace(claim, decide=in_file, label=label)


def load(paper=None, claims=None):
    """The paper's registry: the claims of the claims file ``claims`` (default
    :data:`CLAIMS_TOML`) read from the LaTeX file ``paper`` (default :data:`PAPER_TEX`), and the
    Python sections' claims, merged in the paper's order (:data:`proofs.order.ORDER`).

    Its claims decide in a :class:`~proofs.context.PaperContext` of the same paper and claims
    file (:func:`_context` with ``paths=[paper]``); a claim of another claims file replaces the
    Python claim of its id."""
    key = _key(paper, claims)
    if key not in _MERGED:
        from dsm_symbolic.verdicts.registry import Registry as _R

        from .order import ORDER

        reg, cf_ctx = claims_file(paper, claims)
        wrapped = _R()
        for c in reg:
            wrapped.add(_in_claims_context(c, cf_ctx))
        python = _R()
        for c in _python():
            if c.id not in reg:
                python.add(c)
        order = [i for i in ORDER if i in python or i in wrapped]
        _MERGED[key] = python.merged(wrapped, order=order)
    return _MERGED[key]


def _context(paths=None, claims=None):
    """A :class:`~proofs.context.PaperContext` reading ``paths`` (default the shipped displays);
    the claims file ``claims`` (default :data:`CLAIMS_TOML`) is read from the one file of
    ``paths`` (default :data:`PAPER_TEX`)."""
    from .context import PaperContext, paper_source

    paths = None if paths is None else list(paths)
    tex = PAPER_TEX if paths is None else (paths[0] if len(paths) == 1 else None)
    return PaperContext(paper_source(paths), tex=tex, claims=claims)


def _table(x0=None, search=True):
    from .numeric import X0
    from .table import compute_table

    return compute_table(X0 if x0 is None else x0, search=search)


def _table_data():
    from .figdata import table_data

    return table_data()


def _table_layout():
    from .table import report_layout

    return report_layout()


def _table_html(doc):
    from .table import report_html

    return report_html(doc)


def _region():
    from .context import PaperContext
    from .remark2 import DOMAIN, predicates

    ctx = PaperContext.__new__(PaperContext)  # derived quantities only; no paper needed
    return predicates(ctx), dict(DOMAIN)


def _figures():
    from .figures import figures

    return figures()


def _coq_items(ids=None):
    from .coq_items import coq_items

    return coq_items(ids)


def _coq_digests():
    from .coq_items import DIGESTS

    return dict(DIGESTS)


def _coq_coverage(results):
    from .coq_items import coverage

    return coverage(results)


def _explain(paper=None):
    """The forensics setups of the claims file's tables (Table I's Sim cells: ``table1-sim``),
    read from ``paper`` (default :data:`PAPER_TEX`)."""
    from dsm_symbolic.reading.claimsfile.forensics import setups

    return setups(claims_file(paper)[1])


def _loops():
    from . import numeric

    return numeric


def _python_ids():
    """The ids of the claims stated as Python functions (the section modules)."""
    return [c.id for c in _python()]


class _Lazy:
    """The numeric loops module, imported on first attribute access (``dsm --help`` stays fast)."""

    def __getattr__(self, name):
        return getattr(_loops(), name)


def client():
    """The first paper as a :class:`dsm_symbolic.verdicts.client.Client`."""
    from dsm_symbolic.verdicts.client import Client

    from .notation import LATEX_NAMES

    return Client(name="proofs", registry=load, context=_context, source="proofs/paper/paper.tex", loops=_Lazy(),
                  table=_table, table_data=_table_data, table_layout=_table_layout, table_html=_table_html,
                  region=_region, figures=_figures,
                  coq_items=_coq_items, coq_digests=_coq_digests, coq_coverage=_coq_coverage, explain=_explain, latex_names=LATEX_NAMES,
                  claims_file=CLAIMS_TOML, python_ids=_python_ids)
