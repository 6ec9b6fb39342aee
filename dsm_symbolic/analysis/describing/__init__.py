"""Nonlinearities of sliding-mode loops as objects: definition, describing function, analysis.

:mod:`.base` holds :class:`Nonlinearity`, :mod:`.family` the registry of kinds; one module per family
(:mod:`.relays`, :mod:`.saturation`, :mod:`.power`, :mod:`.twisting`) derives its describing
function; :mod:`.balance` solves the harmonic-balance equation for every kind (with Loeb's
test), :mod:`.delay` with an input delay, and :mod:`.analysis` assembles ``dsm analyze``.
"""

from .base import Nonlinearity, kinds
from .family import FAMILIES, Family

__all__ = ["FAMILIES", "Family", "Nonlinearity", "kinds"]
