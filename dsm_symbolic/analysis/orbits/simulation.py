"""Simulation of the full nonlinear relay loop ``w' = A w + B sign(C w)``.

Two kinds of integration:

``method="event"``
    Exact between switches: with the input held at ``u`` the state is
    ``w(t_k + d) = e^{A d} w_k + Gamma(d) u`` (augmented exponential, see ``_linear``).  The time
    axis after a switch is scanned in steps ``h`` (default ``0.5 / rho(A)``, ``rho`` the spectral
    radius, so a step never spans more than half a radian of the fastest mode); a sign change of
    ``sigma`` at a step end, or a dip of ``sigma`` towards zero inside a step (``sigma'``
    pointing to zero at the start and away from it at the end, with the cubic Hermite
    interpolant below a quarter of the end values; then the exact minimum is computed), brackets
    the switch, which is located by safeguarded Newton on the exact expression
    ``u C (e^{A d} w_k + Gamma(d) u)`` with ``|error| <= 1e-14 (d + h)``.  At a switch the new
    input is the one consistent with ``u = sign(sigma)`` (first non-vanishing derivative of
    ``sigma``, :meth:`RelayLoop.consistent_inputs`): a normal crossing flips ``u``, a graze
    keeps it, and no consistent input means a Filippov sliding mode, where the run stops with
    ``status="sliding"``.  Intervals shorter than ``1e-12 (1 + t)`` three times in a row stop it
    with ``status="zeno"`` (accumulating switches).

``method="euler"`` / ``method="rk4"``
    Fixed step ``dt`` with the relay output ``sign(sigma_k)`` (``numpy.sign``, so ``0`` at
    ``sigma_k = 0``) held over the step, as a fixed-step block-diagram simulation does.  For
    ``w' = A w + B u`` with ``u`` held one step is ``w+ = Phi w + Gamma u`` with
    ``Phi = I + dt A``, ``Gamma = dt B`` (Euler) or ``Phi = sum_{k<=4} (dt A)^k / k!``,
    ``Gamma = dt sum_{k<=3} (dt A)^k / (k+1)! B`` (classical RK4 applied to a linear system).
    Steps are advanced in blocks of ``L`` with the stacked powers ``Phi^j`` (the same recurrence,
    evaluated by matrix products; the result differs from the step-by-step loop only by
    rounding).

Steady state: the half periods ``H_k`` between switches; the run is steady from the first ``k``
after which every ``|H_k - H_{k-1}| <= steady_rtol H_k`` and (event mode) the switch states are
antisymmetric, ``|w_{k+1} + w_k| <= steady_rtol |w_k|`` componentwise, as on the symmetric orbit
(a slow mode such as a decaying offset of ``x`` hardly changes the half periods, but breaks
the antisymmetry); fixed step: half periods within ``1.5 dt``.  The
amplitudes are measured over the last ``window_periods`` full periods (or the whole steady
part if shorter): the peak ``max |sigma|``, ``max |x|`` (exact extrema in the event mode, the
largest sample in the fixed-step modes), half the peak-to-peak value, and the fundamental
``2 |X_m| / N`` of the FFT over exactly those ``m`` periods.
"""

from __future__ import annotations

import math

import numpy as np

from ...errors import NumericError
from ._linear import RelayLoop, as_loop
from .sim_event import _event
from .sim_fixed import _fixed
from .sim_measure import _event_measure, _fixed_measure
from .sim_result import SimulationResult

METHODS = ("event", "euler", "rk4")


# --------------------------------------------------------------------------- API


def simulate(A, B, C, C_x=None, w0=None, t_end=None, method="event", dt=None, *,
             relay_amplitude=1.0, steady_rtol=1e-6, window_periods=5, scan_step=None,
             max_switches=1_000_000, dense_dt=None, stop_when_steady=False, store_from=0.0,
             fundamentals=True):
    """Simulate ``w' = A w + B M sign(C w)`` from ``w0`` over ``[0, t_end]``.

    Parameters
    ----------
    A, B, C, C_x : array_like
        The loop; ``C_x`` the plant-output row (default ``C``).
    w0 : array_like
        Initial state (``dsm simulate`` builds one from a model file:
        :func:`dsm_symbolic.commands.simulate.initial_state`).
    t_end : float
        Final time (> 0).
    method : {"event", "euler", "rk4"}
        Exact event-driven integration or a fixed step with the relay output held.
    dt : float, optional
        Step of the fixed-step methods (required there); for ``"event"`` the spacing of the
        dense output (default ``scan step / 4``).
    relay_amplitude : float
        ``M`` (default 1).
    steady_rtol : float
        Agreement of successive half periods that counts as steady.
    window_periods : int
        Number of full periods the amplitudes are measured over.
    scan_step : float, optional
        Event mode: step of the sign scan (default ``0.5 / rho(A)``).
    max_switches : int
        Stop after this many switches.
    fundamentals : bool
        Compute the fundamental amplitudes (one DFT bin over the window; skip it in sweeps).
    store_from : float
        Fixed step: keep the samples from this time on only (long runs; the measuring window
        must lie after it).
    stop_when_steady : bool
        Event mode: stop as soon as ``2 window_periods + 4`` successive half periods agree
        (``t_end`` is then an upper bound).

    Returns
    -------
    SimulationResult
    """
    loop, w0, t_end = _checked_run(A, B, C, C_x, w0, t_end, method, relay_amplitude, window_periods)
    if method == "event":
        return _simulate_event(loop, w0, t_end, dt, scan_step, max_switches, stop_when_steady,
                               int(window_periods), steady_rtol, fundamentals)
    return _simulate_fixed(loop, w0, t_end, method, dt, store_from, int(window_periods), steady_rtol,
                           fundamentals)


def _checked_run(A, B, C, C_x, w0, t_end, method, relay_amplitude, window_periods):
    """The loop (input scaled by the relay amplitude), ``w0`` and ``t_end`` of a run, checked."""
    if method not in METHODS:
        raise NumericError(f"method={method!r} must be one of {', '.join(METHODS)}")
    if w0 is None:
        raise NumericError("simulate needs an initial state w0")
    if t_end is None or not (float(t_end) > 0) or not math.isfinite(float(t_end)):
        raise NumericError(f"t_end={t_end!r} must be a positive finite time")
    t_end = float(t_end)
    Mr = float(relay_amplitude)
    if not Mr > 0:
        raise NumericError(f"relay_amplitude={relay_amplitude!r} must be positive")
    loop = as_loop(A, B, C, C_x)
    if Mr != 1.0:
        loop = RelayLoop(loop.A, loop.B * Mr, loop.C, loop.C_x)
    w0 = np.array(w0, dtype=float).reshape(-1)
    if w0.size != loop.n or not np.all(np.isfinite(w0)):
        raise NumericError(f"w0 has {w0.size} entries (finite) expected {loop.n}")
    if int(window_periods) < 1:
        raise NumericError(f"window_periods={window_periods!r} must be at least 1")
    return loop, w0, t_end


def _simulate_event(loop, w0, t_end, dt, scan_step, max_switches, stop_when_steady, window_periods,
                    steady_rtol, fundamentals):
    if dt is not None and not float(dt) > 0:
        raise NumericError(f"dt={dt!r} must be positive")
    u0, sw_t, sw_w, sw_u, t_stop, w_end, status, message = _event(
        loop, w0, t_end, scan_step, max_switches,
        stop_run=(2 * window_periods + 4) if stop_when_steady else None, rtol=steady_rtol)
    rho = loop.spectral_radius()
    h = float(scan_step) if scan_step else (0.5 / rho if rho > 0 else t_end / 16)
    res = SimulationResult(
        "event", t_end, None, status, message, loop, w0,
        np.array(sw_t), np.array(sw_w).reshape(len(sw_t), loop.n), np.array(sw_u), u0, t_stop, w_end,
        dense_dt=float(dt) if dt else min(h, t_end) / 4)
    _event_measure(res, window_periods, steady_rtol, fundamentals)
    return res


def _simulate_fixed(loop, w0, t_end, method, dt, store_from, window_periods, steady_rtol, fundamentals):
    if dt is None or not float(dt) > 0:
        raise NumericError(f"method={method!r} needs a positive step dt (got {dt!r})")
    dt = float(dt)
    if dt > t_end:
        raise NumericError(f"dt={dt!r} exceeds t_end={t_end!r}")
    u0, sw_idx, times, sig, xs, w_end, k0 = _fixed(loop, w0, t_end, dt, method, store_from=float(store_from))
    res = SimulationResult(
        method, t_end, dt, "ok", "", loop, w0, sw_idx * dt, np.zeros((0, loop.n)),
        np.array([]), u0, float(times[-1]), w_end, fixed_times=times, fixed_sigma=sig, fixed_x=xs,
        extra={"first_stored_step": int(k0)})
    _fixed_measure(res, sw_idx, window_periods, steady_rtol, fundamentals)
    return res
