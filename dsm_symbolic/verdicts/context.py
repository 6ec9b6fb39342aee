"""What the decisions of a paper's claims share: the paper's LaTeX and the derived quantities.

:class:`PaperSource` reads one or more LaTeX files of a paper (with its notation and its anchors);
:class:`Context` holds the source and memoises derived quantities.  A paper subclasses
:class:`Context` with its own derived quantities, computed lazily from its composed models, never
typed in (a claims file's is built by ``dsm_symbolic.reading.claimsfile.build.compile_file``).
"""

from __future__ import annotations

from pathlib import Path

import sympy as sp

from ..errors import LabelNotFound, ParseError


def canon(expr, notation=None):
    """Replace symbols by the canonical ones of the same name in ``notation`` (default: the
    library's, :data:`dsm_symbolic.reading.latex.names.DEFAULT`), assumptions included."""
    if not isinstance(expr, sp.Basic):
        return expr
    if notation is None:
        from ..reading.latex.names import DEFAULT as notation
    return notation.canon(expr)


class PaperSource:
    """A paper's side: one or more LaTeX files searched in order for a label or marker.

    Parameters
    ----------
    paths : iterable of path
        The LaTeX files.
    notation : dsm_symbolic.reading.latex.names.Notation, optional
        The paper's notation (default: the library's).
    anchors : dict, optional
        Id -> :class:`~dsm_symbolic.reading.latex.anchors.Anchor`: where the unlabelled claims sit.
    """

    def __init__(self, paths, *, notation=None, anchors=None):
        from ..reading.latex.document import LatexDocument

        self.paths = [Path(p) for p in paths]
        self.notation = notation
        self.docs = [LatexDocument.from_file(p, anchors=anchors, notation=notation) for p in self.paths]
        self._cache = {}

    @classmethod
    def from_dir(cls, directory, **kw):
        """Every ``*.tex`` file of ``directory``, in name order."""
        directory = Path(directory)
        files = sorted(directory.glob("*.tex"))
        if not files:
            raise ParseError(f"no .tex files in {directory}")
        return cls(files, **kw)

    def display(self, label):
        if label in self._cache:
            return self._cache[label]
        errors = []
        for doc in self.docs:
            try:
                d = doc.display(label)
            except LabelNotFound as exc:
                errors.append(exc)
                continue
            self._cache[label] = d
            return d
        where = ", ".join(str(p) for p in self.paths)
        raise LabelNotFound(f"label {label!r} not found in {where}")

    def file_of(self, label=None):
        """The file the LaTeX of ``label`` is read from; without a label, or for one no file
        holds, the source's files (one path, or the paths joined by ``", "``)."""
        if label is not None:
            for path, doc in zip(self.paths, self.docs):
                try:
                    doc.display(label)
                except (LabelNotFound, ParseError):
                    continue
                return str(path)
        return ", ".join(str(p) for p in self.paths)

    def has(self, label):
        try:
            self.display(label)
            return True
        except LabelNotFound:
            return False
        except ParseError as exc:
            if "not on a display" in str(exc):  # a theorem's label: it is in the file, no display
                return True
            raise

    def chain(self, label):
        """The display's parts (SymPy, canonical symbols) and relations."""
        key = ("chain", label)
        if key not in self._cache:
            ch = self.display(label).parts()
            ch.parts = [canon(p, self.notation) for p in ch.parts]
            self._cache[key] = ch
        return self._cache[key]

    def latex(self, label):
        return self.display(label).latex

    def table(self, label):
        for doc in self.docs:
            try:
                return doc.table(label)
            except LabelNotFound:
                continue
        raise LabelNotFound(f"table {label!r} not found")


class Context:
    """Shared state of one run: the paper source and the derived quantities (memoised)."""

    def __init__(self, paper: PaperSource):
        self.paper = paper

    def warm(self):
        """Derive the quantities most claims share (before a fork, so workers inherit them)."""
        return self

    def memo(self, key, compute):
        """Compute a derived quantity once per run."""
        store = self.__dict__.setdefault("_memo", {})
        if key not in store:
            store[key] = compute()
        return store[key]

    def paper_latex(self, label):
        try:
            return self.paper.latex(label)
        except LabelNotFound:
            return None

    def source_file(self, claim):
        """The LaTeX file ``claim`` is read from (the JSON's ``source_file``; None without a
        paper)."""
        return None if self.paper is None else self.paper.file_of(claim.label)
