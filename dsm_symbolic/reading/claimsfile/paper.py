"""A paper and what decides its claims, found by one rule for every paper: the claims file
given, else the one beside the paper, and the Python code that file names, imported only when
:func:`dsm_symbolic.verdicts.client.python_allowed` says so.  Every command that takes a paper starts
here."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ...verdicts.client import Client, claims_client
from ...errors import DsmError


@dataclass(frozen=True)
class PaperClaims:
    """A paper and what decides its claims: the claims file (``claims``, its validated ``spec``)
    and, when the file names Python code that may run, the ``client`` holding it (else None).
    ``own``: the claims file is the client's own (its registry already holds the file's claims,
    read from ``tex``); otherwise a copy, compiled against ``tex`` beside the client's Python
    claims."""

    tex: Path
    claims: Path
    spec: object
    client: Client | None = None
    own: bool = False

    @property
    def refused_python(self):
        """The module a claims file names that was not imported (None: none, or imported)."""
        return self.spec.python if self.spec.python and self.client is None else None


def for_paper(paper, claims=None, *, allow_python=False) -> PaperClaims:
    """The claims of ``paper``: the claims file ``claims``, else the one beside the paper
    (``<stem>.claims.toml``, then ``claims.toml``), and the client of the Python code it names
    (:func:`claims_client`).  Every paper is found by these rules, the first paper too."""
    from . import schema

    tex, path = claims_path(paper, claims)
    spec = schema.load(path)
    client = claims_client(spec, allow_python)
    own = (client is not None and client.claims_file is not None
           and path.resolve() == Path(client.claims_file).resolve())
    return PaperClaims(tex, path, spec, client, own)


def claims_path(paper, claims=None):
    """``(paper, claims file)`` as paths: ``claims`` if given, else the file beside the paper
    (``<stem>.claims.toml``, then ``claims.toml``); a one-line error for a missing paper or file."""
    from .build import find_claims_file

    tex = Path(paper)
    if not tex.is_file():
        raise DsmError(f"{tex}: no such file")
    path = Path(claims) if claims else find_claims_file(tex)
    if path is None:
        raise DsmError(f"{tex}: no claims file beside it (claims.toml or {tex.stem}.claims.toml): "
                       f"draft one with `dsm init {tex}`, or give --claims FILE.toml")
    return tex, path
