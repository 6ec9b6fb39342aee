"""Canonical symbols of the paper, with their assumptions.

One place for every symbol, so the LaTeX reader, the models and the proofs talk about the same
objects.  Names use SymPy's modifier suffixes (``ftilde`` prints as ``\\tilde{f}``).

Assumptions are the paper's: ``tau > 0`` (time constant), ``K > 0`` (reaching-law gain); the
manifold parameters ``f, g, h, l`` are real and carry no sign, since the sign conditions are the
claims under test.
"""

import sympy as sp

#: Laplace variable (complex) and its scaled twin s~ = s*tau.
s = sp.Symbol("s")
stilde = sp.Symbol("stilde")
#: time
t = sp.Symbol("t", real=True)

tau = sp.Symbol("tau", positive=True)
K = sp.Symbol("K", positive=True)

f, g, h, l = sp.symbols("f g h l", real=True)
#: scaled manifold parameters f~ = f*tau, g~ = g*tau
ftilde, gtilde = sp.symbols("ftilde gtilde", real=True)
alpha = sp.Symbol("alpha", real=True)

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
