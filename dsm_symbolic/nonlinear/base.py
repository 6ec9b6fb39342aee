"""The switching element of a loop as one object, and the registry of its kinds.

A :class:`Nonlinearity` is the element ``n`` of the loop ``u = -n(sigma)`` (model-file
convention, :mod:`dsm_symbolic.modelfile`), written as ``n = M n1`` with the *unit* element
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

from .. import symbols as S


@dataclass(frozen=True)
class Family:
    """What one kind of nonlinearity is and what its analysis needs.

    Attributes
    ----------
    kind : str
        The model-file name.
    keys : tuple of (str, str)
        Its parameters ``(key, attribute)``, besides ``kind`` (``amplitude`` is ``M``).
    has_amplitude : bool
        Whether the model file may give ``amplitude`` (``M``).
    describing_function : callable
        ``(nl, a, omega) -> N1`` (SymPy) of the unit element.
    definition : callable
        ``(nl, e) -> SymPy expression`` of ``n1`` (``e`` the input; for ``twisting`` and
        ``super_twisting`` with the derivative / integral written as functions of ``t``).
    latex : str
        ``n1`` in LaTeX, with the parameter names as in the model file.
    depends_on_amplitude, depends_on_frequency : bool
        How ``N1`` depends on ``a`` and ``w``.
    piecewise_linear : bool
        The loop is linear between switches (exact orbit by matrix exponentials) or not
        (orbit by shooting with an integrator).
    switching_surfaces : str
        The surfaces where ``n1`` switches, for the report.
    """

    kind: str
    keys: tuple
    has_amplitude: bool
    describing_function: object
    definition: object
    latex: str
    depends_on_amplitude: bool
    depends_on_frequency: bool
    piecewise_linear: bool
    switching_surfaces: str
    requires: str = ""


FAMILIES: dict = {}


def register(fam: Family) -> Family:
    FAMILIES[fam.kind] = fam
    return fam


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
    _extra: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def family(self) -> Family:
        _load()
        return FAMILIES[self.kind]

    def describing_function(self, a=S.sigmahat, omega=None):
        """``N1(a, w)`` of the unit element ``n1 = n/M``, derived from its Fourier integral.

        ``omega`` defaults to the symbol ``omega``; only ``super_twisting`` depends on it.
        """
        w = S.omega if omega is None else omega
        try:
            hash((a, w))
        except TypeError:  # an array of amplitudes or frequencies: derived for this call alone
            return self.family.describing_function(self, a, w)
        return _describing_function(self, a, w)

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


def _load():
    """Import the family modules (each registers its kinds)."""
    if len(FAMILIES) < 7:
        from . import power, relays, saturation, twisting  # noqa: F401


def kinds():
    """``{kind: Family}`` of every known nonlinearity."""
    _load()
    return dict(FAMILIES)
