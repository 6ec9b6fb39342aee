"""A paper, as the library sees it: the client interface.

The library knows no paper.  A paper is checked through its claims file; Python code a claims
file names (``[paper] python``, run only with ``--allow-python``) is a *client*: a package that
exposes ``client() -> Client``, whose pieces (its claims, and optionally its table, figures and
Coq lemmas) the commands take for that paper; every piece but the claims and the context is
optional, and a command whose piece is missing says so (:class:`ClientError`).  No command
asks for a client by default: the first paper is a claims-file paper like any other.  This
module is the only place in the library that imports a client.

Pieces (all callables, so that nothing heavy is imported before a command needs it):

``registry()``
    The :class:`~dsm_symbolic.verdicts.registry.Registry` of the paper's claims.  A client with a
    ``claims_file`` takes ``registry(paper=None, claims=None)``: its claims file's claims read
    from the LaTeX file ``paper`` (default the paper's own), with the claims file ``claims``
    (default its own, ``claims_file``), so that ``dsm check COPY.tex`` reads every claim from
    the copy.
``context(paths=None)``
    A fresh :class:`~dsm_symbolic.verdicts.context.Context` (the paper's subclass) reading ``paths`` (LaTeX
    files; default the paper's own files).  A client with a ``claims_file`` takes
    ``context(paths=None, claims=None)``, the context ``registry(paper, claims)``'s claims decide
    in when ``paths`` is ``[paper]``.  ``source_file(claim)``, if the context has it, names the
    file each claim was read from (the JSON's ``source_file``).
``source``
    How the proofs table names the default source (``"proofs/paper/paper.tex"``).
``table(x0, search)``
    For ``dsm table``: an object with ``to_json()`` and ``render_text()`` (``x0=None``: the
    paper's initial state).
``table_data()``
    For ``dsm report``: the computed table as JSON, or ``None``.
``table_layout()``
    For ``dsm report``: where the printed table's cells are among the claims, a
    :class:`~dsm_symbolic.outputs.report.TableLayout`.
``table_html(doc)``
    For ``dsm report``: the paper's own HTML of its computed table (``""`` if it has none).
``figures()``
    For ``dsm figures``/``dsm report``: ``{figure id: (data(), figure(data), numbers(data), title)}``
    in the order the figures are made; the figure builders are generic
    (:mod:`dsm_symbolic.outputs.figures`), the data and captions the paper's.
``coq_items(ids=None)``
    For ``dsm coq``: the list of export items (:class:`~dsm_symbolic.outputs.coq.CoqItem` and the other
    kinds of :mod:`dsm_symbolic.outputs.coq`), restricted to the claims ``ids`` (and their parts, named
    ``id + coq_part + part``) when given.
``coq_digests()``
    For ``dsm coq``: ``{claim id: digest}`` of the decisions the last ``coq_items`` call exported
    (:func:`dsm_symbolic.outputs.coq.digest.claim_digest`); recorded beside coqc's results so that a
    later check shows a kernel result only for the statement it was about.
``coq_part``
    The separator of a claim id and the name of one of its lemmas (default ``"#"``).
``coq_coverage(results)``
    For ``dsm coq``: the kernel coverage of coqc's results ``{id: result}`` as a dict, or None.
``latex_names``
    A dict symbol or function name -> LaTeX, the paper's way of printing its own names
    (:func:`dsm_symbolic.outputs.notation.symbol_latex`).
``python_ids()``
    The ids of the claims the client's Python code decides (those its registry holds beside its
    claims file's): a claims file naming the client (``[paper] python``) lists the same ids in
    ``python_claims``, so that a reader of the file sees them without importing anything.
``claims_file``
    The path of the paper's own claims file, whose claims ``registry()`` already holds (merged
    with the Python ones): ``dsm check`` on the paper beside it then runs the client's registry.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..errors import DsmError

class ClientError(DsmError):
    """The client is missing, or lacks the piece a command needs."""


@dataclass(frozen=True)
class Client:
    """The pieces of one paper the commands use (see the module docstring)."""

    name: str
    registry: Callable
    context: Callable
    source: str = ""
    table: Callable | None = None
    table_data: Callable | None = None
    table_layout: Callable | None = None
    table_html: Callable | None = None
    figures: Callable | None = None
    coq_items: Callable | None = None
    coq_digests: Callable | None = None
    coq_part: str = "#"
    coq_coverage: Callable | None = None
    latex_names: dict | None = None
    claims_file: object = None
    python_ids: Callable | None = None

    def need(self, piece: str):
        """The piece ``piece``, or :class:`ClientError` naming the client and the piece."""
        value = getattr(self, piece, None)
        if value is None:
            raise ClientError(f"client {self.name!r} provides no {piece!r}")
        return value


_LOADED: dict[str, Client] = {}


def load_client(module: str) -> Client:
    """Import ``module`` and return its ``client()`` (once per process)."""
    if module not in _LOADED:
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name == module:
                raise ClientError(f"client module {module!r} is not installed") from None
            raise
        make = getattr(mod, "client", None)
        if not callable(make):
            raise ClientError(f"client module {module!r} has no client() function")
        cl = make()
        if not isinstance(cl, Client):
            raise ClientError(f"client module {module!r}: client() returned {type(cl).__name__}, not a Client")
        _LOADED[module] = cl
    return _LOADED[module]


#: top-level packages shipped with dsm-symbolic: a claims file may name their code without
#: ``--allow-python`` (a module installed with the toolkit is the toolkit's own)
SHIPPED = ("dsm_symbolic", "proofs")


def python_allowed(module: str, allow: bool) -> bool:
    """Whether a claims file's ``[paper] python = module`` may be imported: the user said so
    (``--allow-python``), or the module is one of :data:`SHIPPED`, found where this package is
    installed (a directory of the same name beside the paper does not count).  Nothing is
    imported to decide it."""
    if allow:
        return True
    import importlib.util

    top = module.split(".")[0]
    if top not in SHIPPED:
        return False
    spec = importlib.util.find_spec(top)
    import dsm_symbolic

    home = Path(dsm_symbolic.__file__).resolve().parents[1]  # where the toolkit is installed
    origin = getattr(spec, "origin", None) if spec is not None else None
    return origin is not None and Path(origin).resolve().parent.parent == home


def claims_client(spec, allow: bool):
    """The client of a claims file that names Python code (``spec.python``), imported only when
    :func:`python_allowed`; ``None`` when the file names none or it may not be imported.  The
    module's Python claims must be the ones the file lists (``python_claims``)."""
    if spec.python is None or not python_allowed(spec.python, allow):
        return None
    client = load_client(spec.python)
    theirs = list(client.need("python_ids")())
    listed = set(spec.python_claims)
    extra = [i for i in theirs if i not in listed]
    if extra:
        raise ClientError(f"{spec.source}: module {spec.python!r} decides claim {extra[0]!r}, "
                          "which paper.python_claims does not list")
    missing = [i for i in spec.python_claims if i not in theirs]
    if missing:
        raise ClientError(f"{spec.source}: paper.python_claims lists {missing[0]!r}, which module "
                          f"{spec.python!r} does not decide")
    return client
