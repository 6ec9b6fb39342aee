"""Describing functions: the switching element of a loop as one object, with its definition,
its describing function over its whole domain and its exact first harmonic.

:mod:`.base` holds :class:`~.base.Nonlinearity`, :mod:`.family` the registry of kinds; one module
per family (:mod:`.relays`, :mod:`.saturation`, :mod:`.power`, :mod:`.twisting`,
:mod:`.piecewise_kinds`, :mod:`.hysteretic`) derives its describing function; :mod:`.fourier`
computes the first harmonic of a piecewise-polynomial element and :mod:`.domain` where each
formula holds.  Harmonic balance with these elements is :mod:`dsm_symbolic.analysis.hb`.
"""
