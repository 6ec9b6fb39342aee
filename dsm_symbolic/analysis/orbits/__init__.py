"""The numeric layer: harmonic balance, exact periodic orbits, simulation.

Every routine takes the loop ``w' = A w + B sign(C w)`` as NumPy arrays ``(A, B, C[, C_x])``;
for a paper they come from its composed loops, ``Loop.numeric(...)`` (the first paper's:
``proofs.numeric``), so the symbolic and the numeric layer describe one system.

Public API (imported lazily, so ``import dsm_symbolic.analysis.orbits`` is cheap):

``harmonic_balance(A, B, C, C_x=None)``      list of :class:`HBSolution`
``limit_cycle(A, B, C, C_x=None)``           :class:`LimitCycle` or :class:`NoPeriodicOrbit`
``simulate(A, B, C, C_x, w0=..., t_end=..., method="event"|"euler"|"rk4", dt=None)``
"""

from importlib import import_module

_EXPORTS = {
    "harmonic_balance": ".hb", "HBSolution": ".hb",
    "principal_solution": ".hb", "frequency_response": ".hb", "transfer_polynomials": ".hb",
    "imag_numerator": ".hb", "CONVENTION": ".hb", "STABILITY_CRITERION": ".hb",
    "limit_cycle": ".orbit", "LimitCycle": ".orbit", "NoPeriodicOrbit": ".orbit",
    "switching_function": ".orbit",
    "simulate": ".simulation", "SimulationResult": ".simulation", "fundamental": ".simulation",
    "as_loop": "._linear", "RelayLoop": "._linear", "expm_small": "._linear",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    mod = _EXPORTS.get(name)
    if mod is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(mod, __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
