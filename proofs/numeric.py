"""The paper's loops as NumPy arrays, always taken from the symbolic composition (with
:func:`reference`, the ``loops`` piece of the paper's client, used by ``dsm hb|cycle|simulate``).

``paper_loop`` calls :func:`proofs.models.paper_static_loop` /
:func:`~proofs.models.paper_dynamic_loop` (composed once, cached) and
``Loop.numeric(**values)``; no matrix of the paper is written here.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from dsm_symbolic.errors import ModelError

MANIFOLDS = ("static", "dynamic")

#: the paper's example (Section V): K = 1, f = -40, h = -1, l = 1, tau in {0.01, 0.1};
#: g = 39.6 as printed (see ``table.G_READINGS`` for the other readings of "g = 0.98 f")
EXAMPLE = {"tau": 0.01, "K": 1.0, "f": -40.0, "g": 39.6, "h": -1.0, "l": 1.0}


#: the paper's initial state x0 = z0 (Section V)
X0 = 0.1

_COMPOSED = {}


def register(manifold: str, loop) -> None:
    """Use an already composed paper loop (``Context`` composes them once for ``make proofs``)."""
    if manifold not in MANIFOLDS:
        raise ModelError(f"manifold={manifold!r} must be 'static' or 'dynamic'")
    _COMPOSED[manifold] = loop


@lru_cache(maxsize=None)
def symbolic_loop(manifold: str):
    """The composed symbolic loop (cached: composing is symbolic work)."""
    from .models import paper_dynamic_loop, paper_static_loop

    if manifold in _COMPOSED:
        return _COMPOSED[manifold]
    if manifold == "static":
        return paper_static_loop()
    if manifold == "dynamic":
        return paper_dynamic_loop()
    raise ModelError(f"manifold={manifold!r} must be 'static' or 'dynamic'")


def loop_values(manifold, **params):
    """The parameter values the loop depends on (``static`` uses ``tau`` and ``K`` only)."""
    loop = symbolic_loop(manifold)
    names = {p.name for p in loop.parameters()}
    vals = {k: float(v) for k, v in params.items() if k in names and v is not None}
    return vals


def paper_loop(manifold="dynamic", **params):
    """``(A, B, C, C_x)`` float arrays of the paper's loop at the given parameters.

    Parameters not used by the manifold (``f g h l`` for the static one) are ignored; missing
    ones default to :data:`EXAMPLE`.  Invalid values raise :class:`ModelError` (from
    ``Loop.numeric``).
    """
    full = dict(EXAMPLE)
    full.update({k: v for k, v in params.items() if v is not None})
    for name in ("tau", "K"):
        if not float(full[name]) > 0:
            raise ModelError(f"{name}={full[name]!r} must be positive")
    if manifold == "dynamic" and float(full["l"]) == 0:
        raise ModelError("l=0: the dynamic manifold needs l != 0")
    return symbolic_loop(manifold).numeric(**loop_values(manifold, **full))


def paper_initial_state(manifold="dynamic", x0=0.1):
    """The paper's initial state: ``z0 = x0`` (on ``sigma_D = 0`` for ``h = -l``), actuator at
    rest.  The positions come from the loop's state tuple, not from a typed-in layout."""
    from dsm_symbolic.loops import symbols as S

    loop = symbolic_loop(manifold)
    return np.array([float(x0) if st in (S.x, S.z) else 0.0 for st in loop.states])


def reference(manifold, params):
    """The paper's closed forms beside a numeric HB (:func:`proofs.formulas.reference`)."""
    from .formulas import reference as _reference

    return _reference(manifold, params)
