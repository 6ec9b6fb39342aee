"""The Coq text of any exported item: the writer of its class (identities and inequalities,
counterexamples, roundings, numbers, limits, theorems, enclosed constants,
identities with square roots, relations that need a bound on pi)."""

from __future__ import annotations

from .constants import CoqEnclosed, enclosed_text
from .counterexample import CounterexampleWriter
from .emit import ItemWriter
from .items import CoqCounterexample, CoqItem
from .limits import CoqLimit, limit_text
from .numbers import CoqNumeric, CoqRounding, numeric_text, rounding_text
from .prelude import PRELUDE
from .pibound import CoqPiBounded, pi_bounded_text
from .printer import NotExportable
from .squared import CoqSquared, squared_text
from .theorems import CoqTheorem, theorem_text


def item_text(item, name):
    """``(text, main_lemma, lemmas)`` of an item or counterexample; raises NotExportable."""
    if isinstance(item, CoqCounterexample):
        return CounterexampleWriter(item, name).text()
    if isinstance(item, CoqItem):
        return ItemWriter(item, name).text()
    if isinstance(item, CoqRounding):
        return rounding_text(item, name, PRELUDE.splitlines()[0])
    if isinstance(item, CoqNumeric):
        return numeric_text(item, name, PRELUDE.splitlines()[0])
    if isinstance(item, CoqLimit):
        return limit_text(item, name)
    if isinstance(item, CoqPiBounded):
        return pi_bounded_text(item, name)
    if isinstance(item, CoqSquared):
        return squared_text(item, name)
    if isinstance(item, CoqEnclosed):
        return enclosed_text(item, name)
    if isinstance(item, CoqTheorem):
        return theorem_text(item, name)
    raise NotExportable(f"cannot export a {type(item).__name__}")
