"""The first paper's two loops, composed from the library's parts (never typed in).

``Sigma_S``: integrator plant, second-order actuator, static manifold ``sigma = x``, reaching law
``sigma' = -K sign(sigma)``.  ``Sigma_D``: the same with the dynamic manifold ``z' = f z + g x``,
``sigma = h z + l x``.
"""

from dsm_symbolic.loops import symbols as S
from dsm_symbolic.loops.models import (DynamicManifold, ReachingLaw, StaticManifold, compose, integrator_plant,
                                       second_order_actuator)


def paper_static_loop(tau=S.tau, K=S.K):
    """``Sigma_S`` of the paper, composed from its parts."""
    return compose(integrator_plant(), second_order_actuator(tau), StaticManifold(), ReachingLaw(K))


def paper_dynamic_loop(tau=S.tau, K=S.K, f=S.f, g=S.g, h=S.h, l=S.l):
    """``Sigma_D`` of the paper, composed from its parts."""
    return compose(integrator_plant(), second_order_actuator(tau), DynamicManifold(f, g, h, l),
                   ReachingLaw(K))
