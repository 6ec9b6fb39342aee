"""The paper's closed forms in floats: the SSM's HB and the DSM's limit ``g -> -f``.

Used by Table I (:mod:`.table`), the spot checks (:mod:`.spot`) and ``dsm hb`` (:func:`reference`).
"""

from __future__ import annotations

import math

from dsm_symbolic.errors import NumericError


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
