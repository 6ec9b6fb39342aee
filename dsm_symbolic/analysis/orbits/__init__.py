"""Orbits and simulation: exact symmetric periodic orbits of the switching loops and their
orbital stability, simulation of the full nonlinear loop (event-driven, fixed-step, adaptive),
and the forensics that find which setup reproduces a printed simulated value.

Every routine takes the loop ``w' = A w + B sign(C w)`` as NumPy arrays ``(A, B, C[, C_x])``;
for a paper or a model file they come from its composed loops, ``Loop.numeric(...)`` (a model
file's: :func:`dsm_symbolic.analysis.analyze.numeric_matrices`), so the symbolic and the
numeric layer describe one system.

Where the entry points live (each imported from its module):

``orbit.limit_cycle(A, B, C, C_x=None)``     :class:`LimitCycle` or :class:`NoPeriodicOrbit`
``simulation.simulate(A, B, C, C_x, w0=..., t_end=..., method="event"|"euler"|"rk4", dt=None)``
(the numeric harmonic balance of the same arrays is
:func:`dsm_symbolic.analysis.hb.numeric.harmonic_balance`)
"""
