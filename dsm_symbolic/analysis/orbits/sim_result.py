"""The outcome of a relay-loop simulation (:class:`SimulationResult`): switch times and states,
the measured orbit, dense samples and its JSON form."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ...errors import NumericError
from ._json import clean
from ._linear import RelayLoop


@dataclass
class SimulationResult:
    """Outcome of :func:`simulate` (see the module docstring for the definitions).

    ``frequency`` etc. are ``None`` when fewer than two full periods were seen (``status``
    then says why); they are never NaN.
    """

    method: str
    t_end: float
    dt: float | None
    status: str
    message: str
    loop: RelayLoop
    w0: np.ndarray
    switch_times: np.ndarray
    switch_states: np.ndarray
    switch_inputs: np.ndarray
    u0: float
    t_stop: float
    w_end: np.ndarray
    steady: bool = False
    steady_from: float | None = None
    window: tuple | None = None
    frequency: float | None = None
    period: float | None = None
    amplitude_sigma: float | None = None
    amplitude_x: float | None = None
    amplitude_sigma_p2p: float | None = None
    amplitude_x_p2p: float | None = None
    fundamental_sigma: float | None = None
    fundamental_x: float | None = None
    mean_x: float | None = None
    fixed_times: np.ndarray | None = None
    fixed_sigma: np.ndarray | None = None
    fixed_x: np.ndarray | None = None
    dense_dt: float | None = None
    extra: dict = field(default_factory=dict)

    # -- samples -------------------------------------------------------------------------------

    @cached_property
    def _samples(self):
        if self.method != "event":
            return self.fixed_times, None, self.fixed_sigma, self.fixed_x
        n = max(2, int(math.ceil(self.t_stop / self.dense_dt)) + 1)
        times = np.linspace(0.0, self.t_stop, n)
        W = self.sample(times)
        return times, W, W @ self.loop.C, W @ self.loop.C_x

    @property
    def times(self):
        """Sample times (event mode: a uniform grid of step ``dense_dt``; fixed step: every step)."""
        return self._samples[0]

    @property
    def sigma(self):
        return self._samples[2]

    @property
    def x(self):
        return self._samples[3]

    @property
    def states(self):
        """States at :attr:`times` (event mode only)."""
        if self.method != "event":
            raise NumericError("the fixed-step result stores sigma and x only")
        return self._samples[1]

    def sample(self, times):
        """Exact states at sorted ``times`` within ``[0, t_stop]`` (event mode)."""
        if self.method != "event":
            raise NumericError("sample() needs method='event'")
        times = np.asarray(times, dtype=float)
        starts = np.concatenate([[0.0], self.switch_times])
        states = np.vstack([self.w0[None, :], self.switch_states]) if len(self.switch_times) else self.w0[None, :]
        inputs = np.concatenate([[self.u0], self.switch_inputs])
        idx = np.searchsorted(starts, times, side="right") - 1
        idx = np.clip(idx, 0, len(starts) - 1)
        out = np.empty((len(times), self.loop.n))
        cache = {}
        for j, (t, k) in enumerate(zip(times, idx)):
            d = t - starts[k]
            if len(times) > 1 and j > 0 and idx[j - 1] == k:
                step = t - times[j - 1]
                key = (round(step, 15), inputs[k])
                if key not in cache:
                    cache[key] = self.loop.exp_parts(step)
                E, G = cache[key]
                out[j] = E @ out[j - 1] + G * inputs[k]
            else:
                out[j] = self.loop.flow(states[k], inputs[k], d) if d > 0 else states[k]
        return out

    def to_json(self, samples: bool = False):
        d = {
            "method": self.method, "t_end": self.t_end, "dt": self.dt, "status": self.status,
            "message": self.message, "steady_state": self.steady, "steady_from": self.steady_from,
            "window": list(self.window) if self.window else None,
            "frequency": self.frequency, "period": self.period,
            "amplitude_sigma": self.amplitude_sigma, "amplitude_x": self.amplitude_x,
            "amplitude_sigma_p2p": self.amplitude_sigma_p2p, "amplitude_x_p2p": self.amplitude_x_p2p,
            "fundamental_sigma": self.fundamental_sigma, "fundamental_x": self.fundamental_x,
            "mean_x": self.mean_x, "switches": int(len(self.switch_times)),
            "initial_state": self.w0, "t_stop": self.t_stop, **self.extra,
        }
        if samples:
            d["samples"] = {"times": self.times, "sigma": self.sigma, "x": self.x}
        return clean(d)
