"""The prover: decide ``for all x in D: P(x)`` over the reals.

In one or two variables (after the reductions), by default, two independent methods that must
agree:

* ``exact`` -- reduction to polynomial sign conditions (denominators with their signs, ``|.|``
  split into cases, square roots eliminated with side conditions), decided by exact real-root
  isolation in rationals; in two variables a cylindrical decomposition with exact fibres;
* ``interval`` -- rigorous ``arb`` branch and bound over a compactified domain, with ends where
  both sides meet closed by an exact local argument.

In any number of variables (the default beyond two), two decision procedures on the polynomial
form (:mod:`.polyform`), which must agree as well: ``qepcad`` (QEPCAD B, :mod:`.qepcad`) and
``z3`` (nlsat, :mod:`.z3nlsat`); :mod:`.qe` runs them as methods and computes regions.

Public API::

    from dsm_symbolic.decision.prover import prove, ProofResult, classify_region, RegionMap
    res = prove(statement, assumptions=(), methods=None, max_depth=None, timeout=None)

The submodules are imported on first use, so ``import dsm_symbolic.decision.prover`` stays light.
"""

from __future__ import annotations

__all__ = ["prove", "ProofResult", "MethodResult", "classify_region", "RegionMap"]

_WHERE = {
    "prove": ("core", "prove"),
    "ProofResult": ("result", "ProofResult"),
    "MethodResult": ("result", "MethodResult"),
    "classify_region": ("region", "classify_region"),
    "RegionMap": ("region", "RegionMap"),
}


def __getattr__(name):
    if name in _WHERE:
        import importlib

        mod, attr = _WHERE[name]
        value = getattr(importlib.import_module(f"{__name__}.{mod}"), attr)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
