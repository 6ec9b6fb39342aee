"""The switching element of a loop as one object, and the registry of its kinds.

A :class:`Nonlinearity` is the element ``n`` of the loop ``u = -n(sigma)`` (model-file
convention, :mod:`dsm_symbolic.reading.modelfile.read`), written as ``n = M n1`` with the *unit* element
``n1`` and the output level (or gain) ``M`` (``M = 1`` for the second-order algorithms, whose
gains live inside ``n1``).  Each kind is a :class:`Family` defined in one module of this package:

===================  =====================================================  ===================
kind                 ``n1``                                                 module
===================  =====================================================  ===================
relay                ``sign(e)``                                            :mod:`.relays`
relay_hysteresis     ``+1`` after ``e`` rises through ``b``, ``-1`` after   :mod:`.relays`
                     it falls through ``-b``
dead_zone_relay      ``sign(e)`` for ``|e| > delta``, ``0`` inside          :mod:`.relays`
saturation           ``e/d`` for ``|e| <= d``, ``sign(e)`` beyond           :mod:`.saturation`
power_relay          ``|e|^rho sign(e)``, ``0 < rho < 1``                   :mod:`.power`
super_twisting       ``k1 |e|^{1/2} sign(e) + k2 int sign(e) dt``           :mod:`.power`
twisting             ``c1 sign(e) + c2 sign(e')``                           :mod:`.twisting`
===================  =====================================================  ===================

A family gives the definition (LaTeX and SymPy), the describing function ``N1(a, w)``
derived from the Fourier integral, whether it depends on ``a`` and ``w``, and what the
time-domain solver needs: whether the loop is piecewise linear (exact flows between switches)
and its switching surfaces.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from functools import lru_cache

import sympy as sp

from ...loops import symbols as S
from .family import FAMILIES, Family


@dataclass(frozen=True)
class Nonlinearity:
    """The switching element ``n = M n1`` (see the module docstring).

    Attributes
    ----------
    kind : str
        One of :data:`FAMILIES`.
    amplitude : sympy.Rational
        ``M > 0``, the output level (``1`` for ``super_twisting`` and ``twisting``).
    hysteresis : sympy.Rational or None
        ``b > 0`` (``relay_hysteresis``).
    limit : sympy.Rational or None
        ``d > 0``, the end of the linear zone (``saturation``).
    dead_zone : sympy.Rational or None
        ``delta > 0`` (``dead_zone_relay``).
    exponent : sympy.Rational or None
        ``0 < rho < 1`` (``power_relay``).
    k1, k2 : sympy.Rational or None
        Gains of ``super_twisting``.
    c1, c2 : sympy.Rational or None
        Gains of ``twisting``.
    slope, width, upper, lower, pieces : sympy.Rational, tuple or None
        Parameters of the kinds of :mod:`.piecewise_kinds` and :mod:`.hysteretic` (``k``,
        ``b``, the saturation limits, the ``(lo, hi, polynomial)`` pieces of ``static``).
    """

    kind: str = "relay"
    amplitude: sp.Expr = sp.Integer(1)
    hysteresis: sp.Expr | None = None
    limit: sp.Expr | None = None
    dead_zone: sp.Expr | None = None
    exponent: sp.Expr | None = None
    k1: sp.Expr | None = None
    k2: sp.Expr | None = None
    c1: sp.Expr | None = None
    c2: sp.Expr | None = None
    slope: sp.Expr | None = None
    width: sp.Expr | None = None
    upper: sp.Expr | None = None
    lower: sp.Expr | None = None
    pieces: tuple | None = None
    _extra: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def family(self) -> Family:
        _load()
        return FAMILIES[self.kind]

    def describing_function(self, a=S.sigmahat, omega=None):
        """``N1(a, w)`` of the unit element ``n1 = n/M`` over its whole domain.

        The family's formula (:meth:`formula`) where it holds; below the kind's threshold
        ``0``, the linear gain, or a one-line :class:`~dsm_symbolic.errors.DomainError` where
        ``N1`` is undefined (:mod:`.domain`); a ``Piecewise`` for a symbolic amplitude whose
        region the assumptions leave open.  ``a`` and ``omega`` may be SymPy expressions,
        Python or NumPy numbers, or NumPy arrays (then a complex array of the values).
        ``omega`` defaults to the symbol ``omega``; only ``super_twisting`` depends on it.
        """
        from . import domain

        if _is_array(a) or _is_array(omega):
            return _elementwise(self, a, omega)
        a = domain.as_number(a, "amplitude")
        w = S.omega if omega is None else domain.as_number(omega, "frequency")
        return domain.over_domain(self, a, w, self._formula_at)

    def _formula_at(self, a, w):
        # at numbers: the formula derived once at the symbols (positive, as every amplitude
        # and frequency where it holds), then evaluated; SymPy's Fourier integrals and
        # simplify at each number would cost a quarter of a second per amplitude
        # (private symbols: a parameter of the element may be named like the default ones)
        if a.is_number and (w.is_number or not self.family.depends_on_frequency):
            return self.formula(_AMP, _FREQ).xreplace({_AMP: a, _FREQ: w})
        return self.formula(a, w)

    def formula(self, a=S.sigmahat, omega=None):
        """The family's formula of ``N1(a, w)``, derived from the Fourier integral for the
        amplitudes where the input crosses every switching level (``a > delta``, ``a > d``,
        ``a >= b``, ``a > 0``: :func:`.domain.formula_condition`); outside them it is not the
        describing function (:meth:`describing_function` is)."""
        w = S.omega if omega is None else omega
        return _describing_function(self, a, w)

    def domain(self):
        """Where :meth:`formula` holds and what ``N1`` is elsewhere, in words."""
        from . import domain

        return domain.describe(self)

    def definition(self, e=sp.Symbol("e", real=True)):
        """``n1(e)`` as a SymPy expression."""
        return self.family.definition(self, e)

    def latex(self):
        """``n1`` in LaTeX (parameter names as in the model file)."""
        return self.family.latex

    def parameters(self):
        """``{key: value}`` of the kind's parameters (exact)."""
        out = {}
        if self.family.has_amplitude:
            out["amplitude"] = self.amplitude
        for key, attr in self.family.keys:
            out[key] = getattr(self, attr)
        return out

    def to_json(self):
        d = {"kind": self.kind, "amplitude": str(self.amplitude)}
        for f in fields(self):
            if f.name in ("kind", "amplitude", "_extra"):
                continue
            v = getattr(self, f.name)
            if v is not None:
                d[f.name] = str(v)
        fam = self.family
        d.update(definition_latex=fam.latex, depends_on_amplitude=fam.depends_on_amplitude,
                 depends_on_frequency=fam.depends_on_frequency,
                 piecewise_linear=fam.piecewise_linear, switching_surfaces=fam.switching_surfaces)
        return d


@lru_cache(maxsize=256, typed=True)
def _describing_function(nl, a, w):
    # N1 is a pure function of the element and the symbols (or values) a, w, and SymPy
    # expressions are immutable: one derivation (a Fourier integral and a simplify, up to a
    # second each) serves every later call with the same arguments (``dsm analyze`` asks for
    # it in the report, its LaTeX and the harmonic balance's Loeb test).
    return nl.family.describing_function(nl, a, w)


_AMP = sp.Dummy("a", positive=True)
_FREQ = sp.Dummy("omega", positive=True)


def _is_array(x):
    # a NumPy array of one or more dimensions (a NumPy scalar is a number)
    return getattr(x, "ndim", 0) > 0 and not isinstance(x, sp.Basic)


def _elementwise(nl, a, omega):
    """``N1`` at every entry of the arrays ``a``, ``omega`` (broadcast), as complex doubles;
    each entry decided exactly as a scalar would be."""
    import numpy as np

    A, W = np.broadcast_arrays(np.asarray(a, dtype=object),
                               np.asarray(0 if omega is None else omega, dtype=object))
    out = np.empty(A.shape, dtype=complex)
    for idx in np.ndindex(A.shape):
        w = None if omega is None else W[idx]
        out[idx] = complex(sp.N(nl.describing_function(A[idx], w), 20))
    return out


def _load():
    """Import the family modules (each registers its kinds in :mod:`.family`; they import
    that registry, never this module)."""
    from . import hysteretic, piecewise_kinds, power, relays, saturation, twisting  # noqa: F401


def kinds():
    """``{kind: Family}`` of every known nonlinearity."""
    _load()
    return dict(FAMILIES)
