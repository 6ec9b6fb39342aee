"""Models composed from their parts: plant, actuator, sliding manifold, reaching law.

A loop is never typed in.  :func:`compose` takes

* a plant ``x' = A_p x + B_p u`` (e.g. the integrator ``x' = u``),
* an actuator ``xi' = A_a xi + B_a u_a``, ``u = C_a xi`` (e.g. second order with ``tau``),
* a sliding manifold, static ``sigma = c x`` or dynamic ``z' = f z + g y``, ``sigma = h z + l y``
  with ``y = C_p x``,
* the reaching law ``sigma' = -K sign(sigma)``,

derives the control law from the reaching law for the plant *without* the actuator (the
equivalent control plus the switching term), then inserts that law as the
actuator input and replaces ``sign(sigma)`` by the auxiliary input ``u_HB``.  The result is the
partially closed loop ``Sigma: w' = A w + B u_HB, sigma = C w`` with ``w = (z, x, xi)``.

Derivation of the control law: with ``w_m = (z, x)`` the manifold and
plant states, ``sigma = S w_m`` and ``w_m' = F w_m + G u`` (no actuator),

    sigma' = S F w_m + S G u  =  -K sign(sigma)
    =>  u = -(S G)^{-1} (K sign(sigma) + S F w_m),

valid only when ``S G != 0`` (relative degree one; for a dynamic manifold ``S G = l``, so ``l = 0`` is
rejected).  ``u_eq = -(S G)^{-1} S F w_m`` is the equivalent control.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import sympy as sp

from ..decision.exact import ratfunc
from . import symbols as S
from ..errors import ModelError
from ..decision.exact.ratfunc import cancel


def _matrix(name, value, shape=None):
    """Coerce to a SymPy Matrix, checking the shape; the message names the matrix."""
    try:
        M = sp.Matrix(value)
    except Exception as exc:  # noqa: BLE001 - any failure is a malformed matrix
        raise ModelError(f"matrix {name} is malformed: {exc}") from None
    if shape is not None:
        rows, cols = shape
        if (rows is not None and M.rows != rows) or (cols is not None and M.cols != cols):
            want = f"({rows if rows is not None else 'n'}, {cols if cols is not None else 'm'})"
            raise ModelError(f"matrix {name} has shape {M.shape}, expected {want}")
    return M


@dataclass(frozen=True)
class StateSpace:
    """A linear block ``w' = A w + B u``, ``y = C w`` (SISO unless stated)."""

    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    states: tuple = ()
    name: str = ""

    def __post_init__(self):
        n = self.A.rows
        if self.A.cols != n:
            raise ModelError(f"matrix A of {self.name or 'block'} has shape {self.A.shape}, expected ({n}, {n})")
        if self.B.rows != n:
            raise ModelError(f"matrix B of {self.name or 'block'} has shape {self.B.shape}, expected ({n}, m)")
        if self.C.cols != n:
            raise ModelError(f"matrix C of {self.name or 'block'} has shape {self.C.shape}, expected (p, {n})")
        if self.states and len(self.states) != n:
            raise ModelError(f"{self.name or 'block'} names {len(self.states)} states for a {n}-state matrix A")

    @property
    def order(self):
        return self.A.rows

    def transfer_function(self, s=S.s, output=None):
        """``C (sI - A)^{-1} B`` as a cancelled rational function of ``s``.

        Derivation: with ``w(0) = 0`` the Laplace transform of ``w' = A w + B u`` is
        ``(sI - A) W = B U``, so ``W = (sI - A)^{-1} B U`` and ``Y = C W``.  The linear system
        is solved exactly in the field of rational functions (see :func:`resolvent_tf`).
        """
        C = self.C if output is None else _matrix("C_out", output, (1, self.order))
        return resolvent_tf(self.A, self.B, C, s)


def resolvent_tf(A, B, C, s=S.s):
    """Transfer function ``C (sI - A)^{-1} B`` of a SISO triple, cancelled.

    Entries that are rational functions of their symbols: two fraction-free determinants on
    polynomial matrices (the determinant lemma, :func:`dsm_symbolic.decision.exact.ratfunc.siso_resolvent`),
    exact, one gcd at the end.  Others (radicals, functions) fall back to Cramer's rule with
    Berkowitz determinants.
    """
    n = A.rows
    M = s * sp.eye(n) - A
    G = ratfunc.siso_resolvent(A, B, C, s)
    if G is not None:
        return G
    # Cramer: (sI - A)^{-1} B = adj(sI - A) B / det(sI - A).  The Berkowitz determinant and the
    # column-replacement numerators stay polynomial, so no intermediate fractions appear.
    den = sp.expand(M.det(method="berkowitz"))
    num = 0
    for j in range(n):
        if C[0, j] == 0:
            continue
        Mj = M.copy()
        Mj[:, j] = B[:, 0]
        num += C[0, j] * Mj.det(method="berkowitz")
    return cancel(num / den)


def same_transfer_function(sys1, sys2):
    """Whether two SISO triples ``(A, B, C)`` (no feedthrough) have the same transfer function.

    ``G1 - G2`` is strictly proper with a denominator of degree at most ``n = n1 + n2``, so
    ``P = D1 D2 (G1 - G2)`` is a polynomial; with the expansion ``G_i = sum_k C_i A_i^k B_i
    s^{-k-1}`` at infinity, equal Markov parameters for ``k < n`` make ``G1 - G2 = O(s^{-n-1})``
    and ``P = O(s^{-1})``, hence ``P = 0``.  So ``n`` matrix-vector products per system decide it
    exactly (in the field of the entries' symbols; no resolvent in ``s`` is formed).
    """
    (A1, B1, C1), (A2, B2, C2) = sys1, sys2
    n = A1.rows + A2.rows
    in_field = ratfunc.matrices_in_field([A1, B1, C1, A2, B2, C2])
    if in_field is None:  # numbers only, or entries outside Q(symbols): the resolvents decide
        s = sp.Dummy("s")
        return cancel(resolvent_tf(A1, B1, C1, s) - resolvent_tf(A2, B2, C2, s)) == 0
    a1, b1, c1, a2, b2, c2 = in_field
    v1, v2 = b1, b2
    for _ in range(n):
        if (c1 * v1).to_list()[0][0] != (c2 * v2).to_list()[0][0]:
            return False
        v1, v2 = a1 * v1, a2 * v2
    return True


# --------------------------------------------------------------------------- parts


def integrator_plant():
    """The integrator plant ``x' = u``."""
    return StateSpace(sp.Matrix([[0]]), sp.Matrix([[1]]), sp.Matrix([[1]]), (S.x,), "plant")


def plant(A, B, C=None, states=None, name="plant"):
    A = _matrix("A_plant", A)
    B = _matrix("B_plant", B, (A.rows, 1))
    C = _matrix("C_plant", C if C is not None else [[1] + [0] * (A.rows - 1)], (1, A.rows))
    if states is None:
        states = (S.x,) if A.rows == 1 else tuple(sp.symbols(f"x1:{A.rows + 1}", real=True))
    return StateSpace(A, B, C, tuple(states), name)


def second_order_actuator(tau=S.tau):
    """The second-order actuator ``1/(tau s + 1)^2`` in the given realization."""
    _check_tau(tau)
    A = sp.Matrix([[0, 1], [-1 / tau**2, -2 / tau]])
    B = sp.Matrix([[0], [1 / tau**2]])
    C = sp.Matrix([[1, 0]])
    return StateSpace(A, B, C, (S.xi1, S.xi2), "actuator")


def actuator_from_tf(num, den, s=S.s, name="actuator"):
    """Controllable canonical realization of a strictly proper ``num(s)/den(s)``.

    With ``den = a_n s^n + ... + a_0`` made monic, the companion matrix has last row
    ``-a_0/a_n ... -a_{n-1}/a_n``, ``B = e_n`` and ``C`` holds the numerator coefficients divided
    by ``a_n``; then ``C (sI - A)^{-1} B = num/den`` (standard, e.g. Kailath, Linear Systems 2.1).
    """
    pn, pd = sp.Poly(num, s), sp.Poly(den, s)
    n = pd.degree()
    if n < 1 or pn.degree() >= n:
        raise ModelError(f"actuator {num}/{den} must be strictly proper with degree >= 1")
    lead = pd.LC()
    a = [c / lead for c in reversed(pd.all_coeffs())]  # a[0] .. a[n]
    b = [c / lead for c in reversed(pn.all_coeffs())] + [0] * n
    A = sp.zeros(n, n)
    for i in range(n - 1):
        A[i, i + 1] = 1
    for j in range(n):
        A[n - 1, j] = -a[j]
    B = sp.zeros(n, 1)
    B[n - 1, 0] = 1
    C = sp.Matrix([[b[j] for j in range(n)]])
    states = tuple(sp.symbols(f"xi1:{n + 1}", real=True))
    return StateSpace(A, B, C, states, name)


def _check_tau(tau):
    if tau.is_number and not (tau > 0):
        raise ModelError(f"tau={tau} must be positive")


@dataclass(frozen=True)
class StaticManifold:
    """``sigma = c x`` (default ``c = 1``: ``sigma = x``)."""

    c: sp.Matrix = field(default_factory=lambda: sp.Matrix([[1]]))
    kind: str = "static"


@dataclass(frozen=True)
class DynamicManifold:
    """``z' = f z + g y``, ``sigma = h z + l y`` with ``y`` the plant output."""

    f: sp.Expr = S.f
    g: sp.Expr = S.g
    h: sp.Expr = S.h
    l: sp.Expr = S.l
    kind: str = "dynamic"

    def __post_init__(self):
        if self.l == 0:
            raise ModelError("l=0: the dynamic manifold needs l != 0 (relative degree one from x to sigma)")


@dataclass(frozen=True)
class ReachingLaw:
    """The reaching law ``sigma' = -K sign(sigma)``."""

    K: sp.Expr = S.K

    def __post_init__(self):
        if self.K.is_number and not (self.K > 0):
            raise ModelError(f"K={self.K} must be positive")


@dataclass
class Loop:
    """A composed sliding-mode loop and everything derived from it.

    Attributes
    ----------
    A, B, C : sympy.Matrix
        The partially closed loop ``w' = A w + B u_HB``, ``sigma = C w``.
    C_x : sympy.Matrix
        Output row of the plant output ``x``.
    states : tuple of Symbol
        ``w``: manifold states (if any), plant states, actuator states.
    control_law : sympy.Expr
        ``u`` in terms of the manifold/plant states and ``sign(sigma)`` (the ideal design).
    equivalent_control : sympy.Expr
        ``control_law`` with the switching term removed.
    """

    plant: StateSpace
    actuator: StateSpace | None
    manifold: object
    reaching_law: ReachingLaw
    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    C_x: sp.Matrix
    states: tuple
    control_law: sp.Expr
    equivalent_control: sp.Expr
    sigma: sp.Expr
    sliding_variable: sp.Symbol

    @cached_property
    def transfer_function(self):
        """``G_sigma(s)``: from ``u_HB`` to ``sigma``."""
        return resolvent_tf(self.A, self.B, self.C)

    @cached_property
    def transfer_function_x(self):
        """``G_x(s)``: from ``u_HB`` to the plant output ``x``."""
        return resolvent_tf(self.A, self.B, self.C_x)

    @cached_property
    def characteristic_polynomial(self):
        return sp.expand((S.s * sp.eye(self.A.rows) - self.A).det(method="berkowitz"))

    def parameters(self):
        """The symbols of ``A, B, C`` and of ``C_x``: a plant given as a transfer function has
        its gain in ``C_x`` alone (``b/s^2`` is realized with ``C_p = (b, 0)``), and the numeric
        matrices need its value too."""
        syms = set()
        for M in (self.A, self.B, self.C, self.C_x):
            syms |= M.free_symbols
        return sorted(syms, key=lambda x: x.name)

    def numeric(self, **values):
        """``(A, B, C, C_x)`` as float NumPy arrays at the given parameter values.

        The numeric layer takes its matrices from here, lambdified from the symbolic loop, so
        both layers describe the same system.  Every free parameter needs a value.
        """
        import numpy as np

        params = self.parameters()
        missing = [p.name for p in params if p.name not in values]
        if missing:
            raise ModelError(f"parameter without a value: {', '.join(missing)}")
        unknown = sorted(set(values) - {p.name for p in params})
        if unknown:
            raise ModelError(f"unknown parameter: {', '.join(unknown)}")
        for name in ("tau", "K"):
            if name in values and not values[name] > 0:
                raise ModelError(f"{name}={values[name]!r} must be positive")
        if "l" in values and values["l"] == 0:
            raise ModelError("l=0: the dynamic manifold needs l != 0")
        fn = self._lambdified()
        args = [float(values[p.name]) for p in params]
        flat = fn(*args)
        out, k = [], 0
        for M in (self.A, self.B, self.C, self.C_x):
            n = M.rows * M.cols
            out.append(np.array(flat[k:k + n], dtype=float).reshape(M.rows, M.cols))
            k += n
        return tuple(out)

    def _lambdified(self):
        # Entry by entry with the "math" module: lambdify's "numpy" namespace star-imports numpy,
        # which loads numpy.f2py (~0.1 s) for nothing.
        if getattr(self, "_fn", None) is None:
            entries = [e for M in (self.A, self.B, self.C, self.C_x) for e in M]
            self._fn = sp.lambdify(self.parameters(), entries, "math")
        return self._fn


def _linear_coefficients(rows, states, *inputs):
    """``(C, D)``: the coefficients of ``states`` and of ``inputs`` in the entries of ``rows``
    (``sympy.linear_eq_to_matrix``, which reads them off the expanded sums; the jacobian's
    symbolic derivatives cost four times as much).  The caller checks that ``rows`` is exactly
    ``C w + D u``; a term nonlinear in them is an error here already."""
    from sympy.solvers.solveset import NonlinearError

    try:
        M, _ = sp.linear_eq_to_matrix(list(rows), list(states) + list(inputs))
    except NonlinearError:
        raise ModelError("the composed loop is not linear in its states and u_HB") from None
    n = len(states)
    return M[:, :n], M[:, n:]


def compose(plant_block, actuator, manifold, reaching_law):
    """Build the partially closed loop from its parts (see the module docstring).

    Raises
    ------
    ModelError
        if the sliding variable does not have relative degree one in the plant input.
    """
    u, sgn = sp.Symbol("u"), sp.Symbol("sgn")
    xp = sp.Matrix(plant_block.states)
    # Manifold + plant without actuator: w_m' = F w_m + G u.
    if isinstance(manifold, StaticManifold):
        c = _matrix("manifold row", manifold.c, (1, plant_block.order))
        zs = ()
        F = plant_block.A
        G = plant_block.B
        Srow = c
    elif isinstance(manifold, DynamicManifold):
        zs = (S.z,)
        n = plant_block.order
        Cp = plant_block.C
        F = sp.zeros(n + 1, n + 1)
        F[0, 0] = manifold.f
        F[0, 1:] = manifold.g * Cp
        F[1:, 1:] = plant_block.A
        G = sp.zeros(n + 1, 1)
        G[1:, 0] = plant_block.B
        Srow = sp.Matrix([[manifold.h] + list(manifold.l * Cp)])
    else:
        raise ModelError(f"unknown manifold {manifold!r}")
    wm = sp.Matrix(list(zs) + list(xp))
    sigma = (Srow * wm)[0, 0]
    SG = sp.simplify((Srow * G)[0, 0])
    if SG == 0:
        raise ModelError("the sliding variable has relative degree != 1 in the plant input (S*G = 0)")
    sigma_dot = (Srow * (F * wm + G * u))[0, 0]
    # sigma' = -K sgn  solved for u (sigma' is affine in u with slope S G).
    # sigma_dot = SG*u + drift is affine in u, so the solution is unique.
    drift = sp.expand(sigma_dot.subs(u, 0))
    law = sp.expand((-reaching_law.K * sgn - drift) / SG)
    check = sp.expand(sigma_dot.subs(u, law) + reaching_law.K * sgn)
    if cancel(check) != 0:
        raise ModelError("the reaching law cannot be solved for the control input")
    u_eq = law.subs(sgn, 0)

    # Insert the law as actuator input, sign(sigma) -> u_HB.
    law_hb = law.subs(sgn, S.u_HB)
    if actuator is None:
        states = tuple(wm)
        rhs = F * wm + G * law_hb
    else:
        xi = sp.Matrix(actuator.states)
        states = tuple(wm) + tuple(xi)
        plant_in = (actuator.C * xi)[0, 0]
        rhs_m = F * wm + G * plant_in
        rhs_a = actuator.A * xi + actuator.B * law_hb
        rhs = sp.Matrix.vstack(rhs_m, rhs_a)
    wvec = sp.Matrix(states)
    A, B = _linear_coefficients(rhs, states, S.u_HB)
    rest = sp.expand(rhs - A * wvec - B * S.u_HB)
    if any(e != 0 for e in rest):
        raise ModelError("the composed loop is not linear in its states and u_HB")
    A = A.applyfunc(cancel)
    B = B.applyfunc(cancel)
    Cs, _ = _linear_coefficients(sp.Matrix([sigma]), states)
    Cx, _ = _linear_coefficients(plant_block.C * xp, states)
    return Loop(plant_block, actuator, manifold, reaching_law, A, B, Cs, Cx, states,
                law.subs(sgn, sp.sign(sp.Symbol("sigma"))), u_eq, sigma, sp.Symbol("sigma"))
