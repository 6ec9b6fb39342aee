"""The paper's claims, one module per section.

Each claim carries its expected verdict and a one-line reason: that is the claim's
specification.  The computed verdict comes from the decision function alone.
"""

from dsm_symbolic.claims import Registry

REGISTRY = Registry()

SECTIONS = ("proofs.section2", "proofs.section3", "proofs.section4", "proofs.section5")

#: modules declaring the numeric cells `dsm explain` searches (each has setup())
EXPLAIN = ("proofs.explain_table1",)


def load():
    """Import every section module (registering its claims) and return the registry."""
    import importlib

    for name in SECTIONS:
        importlib.import_module(name)
    return REGISTRY
