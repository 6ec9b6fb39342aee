"""Anchors: where an unlabelled claim's math sits in a paper as written.

A paper is never annotated for the checker; an :class:`Anchor` finds a claim's math in the
original text, by one of

- ``before_label``: the display environment immediately before the one carrying ``label``;
- ``containing_label``: the whole display environment carrying ``label`` (all rows);
- ``after_text``: the first display environment after the prose ``text``;
- ``inline``: each LaTeX snippet in ``math``, searched (whitespace-insensitively) inside math
  after the prose ``text``; several snippets give a display with one row each.

Prose and snippets are matched with every run of whitespace optional, so line breaks and
indentation in the source do not matter; the prose must occur exactly once.  A paper's table of
anchors (id -> :class:`Anchor`) lives with the paper and is passed to
:class:`~dsm_symbolic.reading.latex.LatexDocument` as ``anchors=``; :class:`LatexDocument` resolves them.
"""

from __future__ import annotations

from dataclasses import dataclass

KINDS = ("before_label", "containing_label", "after_text", "inline")


@dataclass(frozen=True)
class Anchor:
    kind: str
    label: str | None = None
    text: str | None = None
    math: tuple[str, ...] = ()


def before(label):
    """The display environment immediately before the one carrying ``label``."""
    return Anchor("before_label", label=label)


def containing(label):
    """The whole display environment carrying ``label``."""
    return Anchor("containing_label", label=label)


def after(text):
    """The first display environment after the prose ``text``."""
    return Anchor("after_text", text=text)


def inline(*math, after=None):
    """Each LaTeX snippet of ``math`` inside math after the prose ``after``."""
    return Anchor("inline", text=after, math=tuple(math))
