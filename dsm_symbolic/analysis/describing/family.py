"""The registry of nonlinearity kinds: what a :class:`Family` is, and :data:`FAMILIES`.

Each module of a kind (:mod:`.relays`, :mod:`.saturation`, ...) defines its families and
registers them here; :class:`~dsm_symbolic.analysis.describing.base.Nonlinearity` looks kinds up here after
importing those modules.  This module imports none of them."""

from __future__ import annotations

from dataclasses import dataclass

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
    threshold_key : str or None
        The attribute holding the threshold ``a0`` below which ``describing_function`` does
        not hold (:mod:`.domain`); ``None``: ``a0 = 0``.
    threshold_closed : bool
        The formula holds at ``a = a0`` too (hysteresis).
    below : str
        ``N1`` for ``a < a0``: ``"zero"``, ``"linear"`` (``linear_gain``) or ``"undefined"``.
    linear_gain : callable or None
        ``nl -> N1`` below the threshold when ``below == "linear"``.
    threshold_of : callable or None
        ``nl -> a0`` when the threshold is no single attribute (backlash: ``b/2``; the
        three-level relay: ``delta + h``); takes precedence over ``threshold_key``.
    threshold_name : str
        ``a0`` in words for the messages (``"b/2"``); empty: from ``threshold_key``.
    zero_reason : str
        Why ``N1`` is undefined at ``a = 0`` when ``a0 = 0`` (the report's words).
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
    threshold_key: str | None = None
    threshold_closed: bool = False
    below: str = "undefined"
    linear_gain: object = None
    threshold_of: object = None
    threshold_name: str = ""
    zero_reason: str = "the element has infinite gain at the origin"


FAMILIES: dict = {}


def register(fam: Family) -> Family:
    FAMILIES[fam.kind] = fam
    return fam
