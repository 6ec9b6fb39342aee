"""The library's symbols, with their assumptions.

One place for every symbol the library's models and harmonic balance use by default, so the
LaTeX reader, the models and a paper's claims talk about the same objects.  Names use SymPy's
modifier suffixes (``omegatilde`` prints as ``\\tilde{\\omega}``).

Assumptions: ``tau > 0`` (actuator time constant), ``K > 0`` (reaching-law gain); the dynamic
manifold's parameters ``f, g, h, l`` are real and carry no sign, since sign conditions are what a
paper claims.  A paper's own symbols (scaled parameters, a family parameter) live with the paper:
the first paper's are in ``proofs/symbols.py``.
"""

import sympy as sp

#: Laplace variable (complex) and its scaled twin s~ = s*tau.
s = sp.Symbol("s")
stilde = sp.Symbol("stilde")
#: time
t = sp.Symbol("t", real=True)

tau = sp.Symbol("tau", positive=True)
K = sp.Symbol("K", positive=True)

#: parameters of the dynamic manifold z' = f z + g y, sigma = h z + l y (models.DynamicManifold)
f, g, h, l = sp.symbols("f g h l", real=True)

#: frequency (rad/s) and scaled frequency omega~ = omega*tau
omega = sp.Symbol("omega", positive=True)
omegatilde = sp.Symbol("omegatilde", positive=True)

#: HB amplitude of the relay input
sigmahat = sp.Symbol("sigmahat", positive=True)

#: the auxiliary HB input
u_HB = sp.Symbol("u_HB", real=True)

#: states
x, z = sp.symbols("x z", real=True)
xi1, xi2 = sp.symbols("xi1 xi2", real=True)

#: every symbol above, in one tuple (the LaTeX reader's default table)
ALL = (s, stilde, t, tau, K, f, g, h, l, omega, omegatilde, sigmahat, u_HB, x, z, xi1, xi2)
