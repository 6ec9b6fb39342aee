"""The paper's loops as NumPy arrays, always taken from the symbolic composition, and its
closed forms in floats (the ``loops`` piece of the paper's client, used by ``dsm hb|cycle|simulate``).

``paper_loop`` calls :func:`proofs.models.paper_static_loop` /
:func:`~proofs.models.paper_dynamic_loop` (composed once, cached) and
``Loop.numeric(**values)``; no matrix of the paper is written here.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from dsm_symbolic.errors import ModelError, NumericError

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
    from dsm_symbolic import symbols as S

    loop = symbolic_loop(manifold)
    return np.array([float(x0) if st in (S.x, S.z) else 0.0 for st in loop.states])


# --------------------------------------------------------------------------- the paper's formulas


def ssm_formulas(tau, K):
    """The paper's closed forms for the static manifold (eq:SMC_periodic_frequency,
    eq:SMC_Amp_sigma, eq:SMC_magnitude_x): ``w_p = 1/tau``, ``sigma_hat = x_hat = 2 K tau/pi``."""
    tau, K = float(tau), float(K)
    if not tau > 0:
        raise NumericError(f"tau={tau!r} must be positive")
    if not K > 0:
        raise NumericError(f"K={K!r} must be positive")
    a = 2 * K * tau / math.pi
    return {"frequency": 1 / tau, "period": 2 * math.pi * tau, "amplitude_sigma": a, "amplitude_x": a,
            "source": "eq:SMC_periodic_frequency, eq:SMC_Amp_sigma, eq:SMC_magnitude_x"}


def dsm_limit(tau, K, f):
    """The paper's limit formulas for ``g -> -f`` with ``h = -1``, ``l = 1`` (ft = f tau):

    ``w_lim = sqrt(1 - 2 ft)/tau`` (eq:DSM_periodic_frequency),
    ``sigma_lim = 4 K tau / (pi (2 ft^2 - 5 ft + 2))`` (eq:DSM_magnitude_sigma),
    ``x_lim = 4 K tau (1 - ft) / (pi (1 - 2 ft)^{3/2} (2 - ft))`` (eq:DSM_magnitude_x; the paper's
    ``|4 K tau (ft - 1) / (pi (1 - 2 ft)^{1/2} (2 ft^2 - 5 ft + 2))|`` with
    ``2 ft^2 - 5 ft + 2 = (1 - 2 ft)(2 - ft)``).
    """
    tau, K, f = float(tau), float(K), float(f)
    if not tau > 0:
        raise NumericError(f"tau={tau!r} must be positive")
    if not K > 0:
        raise NumericError(f"K={K!r} must be positive")
    ft = f * tau
    if not ft < 0.5:
        raise NumericError(f"f*tau={ft!r} must be below 1/2 for the limit formulas (1 - 2 f tau > 0)")
    q = 2 * ft * ft - 5 * ft + 2
    if ft >= 0 and abs(2 - ft) < 1e-300:
        raise NumericError(f"f*tau={ft!r}: the limit formulas divide by zero")
    w = math.sqrt(1 - 2 * ft) / tau
    return {
        "ftilde": ft, "frequency": w, "period": 2 * math.pi / w,
        "amplitude_sigma": 4 * K * tau / (math.pi * q),
        "amplitude_x": 4 * K * tau * (1 - ft) / (math.pi * (1 - 2 * ft) ** 1.5 * (2 - ft)),
        "assumes": "h = -1, l = 1, g -> -f",
        "source": "eq:DSM_periodic_frequency, eq:DSM_magnitude_sigma, eq:DSM_magnitude_x",
    }


def reference(manifold, params):
    """The paper's closed forms beside a numeric HB: ``(payload, lines)`` for ``dsm hb``.

    Static manifold: ``w = 1/tau``, ``sigma_hat = x_hat = 2 K tau/pi``; dynamic: the limit
    ``g -> -f`` (which assumes ``h = -1``, ``l = 1``), or why it does not apply.
    """
    lines = []
    if manifold == "dynamic":
        try:
            lim = dict(dsm_limit(params["tau"], params["K"], params["f"]), applicable=True)
        except NumericError as exc:  # e.g. f tau >= 1/2: the formulas do not apply, the HB stands
            lim = {"applicable": False, "reason": str(exc)}
        if lim["applicable"]:
            lines.append(f"limit g -> -f ({lim['assumes']}): w = {lim['frequency']:.10g} rad/s  "
                         f"sigma_hat = {lim['amplitude_sigma']:.6g}  x_hat = {lim['amplitude_x']:.6g}")
        else:
            lines.append(f"limit g -> -f: not applicable ({lim['reason']})")
        if not (params.get("h") == -1 and params.get("l") == 1):
            lines.append("  note: the limit formulas assume h = -1, l = 1")
        return {"limit": lim}, lines
    cf = ssm_formulas(params["tau"], params["K"])
    lines.append(f"closed form: w = 1/tau = {cf['frequency']:.10g} rad/s  "
                 f"sigma_hat = x_hat = 2 K tau/pi = {cf['amplitude_sigma']:.6g}")
    return {"closed_form": cf}, lines
