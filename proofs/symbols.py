"""The first paper's canonical symbols: the library's (:mod:`dsm_symbolic.loops.symbols`) and its own.

The paper scales the manifold parameters by the actuator time constant (``f~ = f tau``,
``g~ = g tau``) and, in Remark 2, writes ``g~ = -alpha f~``; those symbols are the paper's
notation, not the library's, so they are defined here.  ``from proofs import symbols as S`` gives
both sets under one name.
"""

import sympy as sp

from dsm_symbolic.loops.symbols import (  # noqa: F401 - re-exported: one namespace for the claims
    K, f, g, h, l, omega, omegatilde, s, sigmahat, stilde, t, tau, u_HB, x, xi1, xi2, z)
from dsm_symbolic.loops.symbols import ALL as _LIBRARY

#: scaled manifold parameters f~ = f*tau, g~ = g*tau
ftilde, gtilde = sp.symbols("ftilde gtilde", real=True)
#: Remark 2's family g~ = -alpha f~
alpha = sp.Symbol("alpha", real=True)

#: every canonical symbol of the paper
ALL = _LIBRARY + (ftilde, gtilde, alpha)
