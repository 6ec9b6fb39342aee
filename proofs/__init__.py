"""The first paper (arXiv 2603.14990) as a client of the library: its claims, one module per
section, and everything else specific to it.

Each claim carries its expected verdict and a one-line reason: that is the claim's
specification.  The computed verdict comes from the decision function alone.

The claims a claims-file kind expresses (transfer and describing functions, HB frequency and
amplitude, the inequalities of Theorem 2's proof, Table I, ...) are stated in
``paper/claims.toml`` and compiled against the full, unmarked ``paper/paper.tex``
(:func:`claims_file`); the others are Python functions in the section modules.  :func:`load`
merges the two registries in the paper's order (:data:`proofs.order.ORDER`), so ``make proofs``,
its JSON, the report and the Coq records see one registry with the same ids.

Besides the sections, the package holds the paper's canonical symbols (:mod:`.symbols`), its
notation for the LaTeX reader (:mod:`.notation`), its two loops (:mod:`.models`), the context of
derived quantities (:mod:`.context`), the anchors of its unlabeled claims in the full LaTeX
(:mod:`.anchors`), its example as NumPy loops (:mod:`.numeric`), Table I (:mod:`.table`), the
spot checks (:mod:`.spot`), the data of its figures (:mod:`.figdata`), Remark 2's region map
(:mod:`.remark2`) and its Coq statements (:mod:`.coq`).  :func:`client` hands those pieces to
the library's commands (:mod:`dsm_symbolic.client`).
"""

from pathlib import Path

from dsm_symbolic.claims import Registry

REGISTRY = Registry()

SECTIONS = ("proofs.section2", "proofs.section3", "proofs.section4", "proofs.section5")

#: the paper as submitted, and its claims file (the claims a claims-file kind expresses)
PAPER_TEX = Path(__file__).resolve().parent / "paper" / "paper.tex"
CLAIMS_TOML = Path(__file__).resolve().parent / "paper" / "claims.toml"

_MERGED = {}


def claims_file():
    """``(registry, context)`` of the claims file, compiled against the full paper once.

    Lazily (``compile_file(..., lazy=True)``): a claim is read from the LaTeX by the process that
    decides it, so the two processes of ``make proofs`` share that work instead of the parent
    doing it all before the fork.  The file is the project's own and compiles (a test compiles
    it eagerly, where every error would surface at once)."""
    if "file" not in _MERGED:
        from dsm_symbolic.claimsfile import compile_file

        _python()
        _MERGED["file"] = compile_file(PAPER_TEX, CLAIMS_TOML, external=[c.id for c in REGISTRY],
                                       lazy=True)
    return _MERGED["file"]


def _python():
    import importlib

    for name in SECTIONS:
        importlib.import_module(name)
    return REGISTRY


def _in_claims_context(claim, cf_ctx):
    """``claim`` deciding in the claims file's context, whatever context the runner passes (the
    merged run passes the paper's :class:`~proofs.context.PaperContext`).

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
    return dataclasses.replace(claim, decide=lambda _ctx: decide(cf_ctx), label=label)


def load():
    """The paper's registry: the claims file's claims and the Python sections' claims, merged in
    the paper's order (:data:`proofs.order.ORDER`)."""
    if "merged" not in _MERGED:
        from dsm_symbolic.claims import Registry as _R

        from .order import ORDER

        reg, cf_ctx = claims_file()
        wrapped = _R()
        for c in reg:
            wrapped.add(_in_claims_context(c, cf_ctx))
        _MERGED["merged"] = _python().merged(wrapped, order=ORDER)
    return _MERGED["merged"]


def _context(paths=None):
    from .context import PaperContext, paper_source

    return PaperContext(paper_source(paths))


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


def _coq_coverage(results):
    from .coq_items import coverage

    return coverage(results)


def _explain():
    """The forensics setups of the claims file's tables (Table I's Sim cells: ``table1-sim``)."""
    from dsm_symbolic.claimsfile.forensics import setups

    return setups(claims_file()[1])


def _loops():
    from . import numeric

    return numeric


class _Lazy:
    """The numeric loops module, imported on first attribute access (``dsm --help`` stays fast)."""

    def __getattr__(self, name):
        return getattr(_loops(), name)


def client():
    """The first paper as a :class:`dsm_symbolic.client.Client`."""
    from dsm_symbolic.client import Client

    from .notation import LATEX_NAMES

    return Client(name="proofs", registry=load, context=_context, source="proofs/paper/paper.tex", loops=_Lazy(),
                  table=_table, table_data=_table_data, table_layout=_table_layout, table_html=_table_html,
                  region=_region, figures=_figures,
                  coq_items=_coq_items, coq_coverage=_coq_coverage, explain=_explain, latex_names=LATEX_NAMES,
                  claims_file=CLAIMS_TOML)
