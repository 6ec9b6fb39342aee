"""Table I of the first paper as a search space for ``dsm explain``.

The eight Sim cells of Table I (tab:compare_magnitudes) are printed amplitudes of simulations
of the paper's loops.  Their stated setup (Section V): ``K = 1``, ``h = -1``, ``l = 1``,
``f = -40``, ``g = 39.6`` (printed as "g = 0.98 f = 39.6"), ``tau`` of the row, initial state
``z0 = x0 = 0.1`` with the actuator at rest, the amplitude ``max |.|`` of the named signal in
steady state.  The printed ``g`` is ambiguous: ``0.98 f = -39.2`` as computed, ``-0.98 f =
39.2`` (the limit ``g -> -f``), or ``39.6`` as printed; and ``39.6`` is itself a rounded
decimal, so a grid within its rounding is searched too.

The search itself (:mod:`dsm_symbolic.numeric.explain`) knows no paper; this module only
declares the cells, the scenarios and the space.
"""

from __future__ import annotations

from dsm_symbolic.numeric.explain import Cell, Scenario, Space
from proofs.numeric import EXAMPLE, paper_initial_state, symbolic_loop
from proofs.table import G_READINGS, SCENARIOS, paper_values

#: initial x = z of the paper's simulations (Sec. V: z0 = x0; the value is the one the
#: project's table uses)
X0 = 0.1
#: the Sim columns: column -> (signal, measure the column names)
SIM_COLUMNS = {"sigma-sim": "sigma", "x-sim": "x"}
#: the printed chain "g = 0.98 f = 39.6": label -> value (G_READINGS less the printed value)
READINGS = {"g": {"as computed, 0.98 f": G_READINGS["g=0.98f"], "limit g -> -f, -0.98 f": G_READINGS["g=-0.98f"]}}


def _printed(v):
    return format(float(v), "g")


def scenarios():
    """``{scenario id: Scenario}`` of Table I."""
    out = {}
    for sid, (manifold, tau) in SCENARIOS.items():
        loop = symbolic_loop(manifold)
        names = {p.name for p in loop.parameters()}
        params = {k: _printed(v) for k, v in EXAMPLE.items() if k in names}
        params["tau"] = tau
        if "g" in names:
            params["g"] = G_READINGS["g=39.6"]
        w0 = paper_initial_state(manifold, X0)
        out[sid] = Scenario(sid, loop, params, {str(s): float(v) for s, v in zip(loop.states, w0)}, output="x")
    return out


def cells():
    """Every Sim cell of Table I with its printed digits (read from the paper's LaTeX)."""
    printed, _ = paper_values()
    return [Cell(f"table1:{sid}:{col}", sid, sig, printed[sid][col])
            for sid in SCENARIOS for col, sig in SIM_COLUMNS.items()]


def space():
    """The hypotheses searched for Table I.

    Only ``g`` is a rounded decimal (a product printed to one decimal); ``tau``, ``K``, ``f``,
    ``h``, ``l`` are stated exactly.  No actuator variant is declared: eq. (3) fixes the
    actuator's matrices and its output ``u = xi_1``; the exact and the fixed-step integrators
    are invariant under a change of state coordinates (``T (I + dt A) T^-1`` is the Euler step
    of ``T A T^-1``), so another realisation of the same ``1/(tau s + 1)^2`` changes only the
    adaptive runs, through their componentwise error norm.
    """
    return Space(readings=READINGS, rounded=("g",))


def setup():
    """``(cells, scenarios, space)`` for :func:`dsm_symbolic.numeric.explain.explain`."""
    return cells(), scenarios(), space()
