"""The numeric layer: harmonic balance, exact periodic orbits, simulation, Table I.

Every routine takes the loop ``w' = A w + B sign(C w)`` as NumPy arrays ``(A, B, C[, C_x])``;
for the paper they come from ``paper_*_loop().numeric(...)`` (see :mod:`.paper`), so the
symbolic and the numeric layer describe one system.

Public API (imported lazily, so ``import dsm_symbolic.numeric`` is cheap):

``harmonic_balance(A, B, C, C_x=None)``      list of :class:`HBSolution`
``dsm_limit(tau, K, f)``, ``ssm_formulas(tau, K)``   the paper's formulas
``limit_cycle(A, B, C, C_x=None)``           :class:`LimitCycle` or :class:`NoPeriodicOrbit`
``simulate(A, B, C, C_x, w0=..., t_end=..., method="event"|"euler"|"rk4", dt=None)``
``compute_table()`` -> :class:`Table`, ``table_sim_claims()``, ``spot_checks()``
``paper_loop(manifold, **params)``, ``paper_initial_state(manifold, x0)``
"""

from importlib import import_module

_EXPORTS = {
    "harmonic_balance": ".hb", "HBSolution": ".hb", "dsm_limit": ".hb", "ssm_formulas": ".hb",
    "principal_solution": ".hb", "frequency_response": ".hb", "transfer_polynomials": ".hb",
    "imag_numerator": ".hb", "CONVENTION": ".hb", "STABILITY_CRITERION": ".hb",
    "limit_cycle": ".orbit", "LimitCycle": ".orbit", "NoPeriodicOrbit": ".orbit",
    "switching_function": ".orbit",
    "simulate": ".simulation", "SimulationResult": ".simulation", "fundamental": ".simulation",
    "compute_table": ".table", "Table": ".table", "table_sim_claims": ".table",
    "PAPER_TABLE_I": ".table", "G_READINGS": ".table",
    "spot_checks": ".spot", "SpotCheck": ".spot",
    "paper_loop": ".paper", "paper_initial_state": ".paper", "EXAMPLE": ".paper",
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
