"""The composed loops, checked against independent routes."""

import random

import pytest
import sympy as sp
from _example_models import paper_loop

from dsm_symbolic.loops import symbols as S
from dsm_symbolic.errors import ModelError
from dsm_symbolic.loops.models import (DynamicManifold, ReachingLaw, StaticManifold, actuator_from_tf,
                                       compose, integrator_plant, plant, second_order_actuator)


def paper_static_loop():
    """The first paper's static-manifold loop, from its model file ``examples/paper_ssm.toml``."""
    return paper_loop("static")


def paper_dynamic_loop():
    """The first paper's dynamic-manifold loop, from its model file ``examples/paper_dsm.toml``."""
    return paper_loop("dynamic")


def laplace_tf_by_elimination(A, B, C):
    """Independent route: solve (sI - A) W = B U by Gaussian elimination (LUsolve), Y = C W."""
    n = A.rows
    W = (S.s * sp.eye(n) - A).LUsolve(B)
    return sp.cancel((C * W)[0, 0])


def test_static_loop_matches_sympy_control_statespace():
    from sympy.physics.control.lti import StateSpace

    L = paper_static_loop()
    from sympy.physics.control.lti import TransferFunction

    for loop in (L, paper_dynamic_loop()):
        tf = StateSpace(loop.A, loop.B, loop.C, sp.zeros(1, 1)).rewrite(TransferFunction)[0][0]
        G = tf.to_expr().subs(tf.var, S.s)
        assert sp.cancel(G - loop.transfer_function) == 0


def test_dynamic_loop_matches_gaussian_elimination():
    L = paper_dynamic_loop()
    assert sp.cancel(laplace_tf_by_elimination(L.A, L.B, L.C) - L.transfer_function) == 0
    assert sp.cancel(laplace_tf_by_elimination(L.A, L.B, L.C_x) - L.transfer_function_x) == 0


def test_dynamic_loop_solves_the_odes_by_laplace_transform():
    # Independent route: write the ODEs of plant, actuator and manifold with the control law, take
    # Laplace transforms with zero initial state and eliminate.
    Z, X, U = sp.symbols("Z X U")
    f, g, h, l, K, tau, s = S.f, S.g, S.h, S.l, S.K, S.tau, S.s
    Ua = -(K * U + h * f * Z + h * g * X) / l          # eq. (14) with sign -> u_HB
    Xi1 = Ua / (tau * s + 1) ** 2                      # actuator 1/(tau s + 1)^2
    sol = sp.solve([sp.Eq(s * Z, f * Z + g * X), sp.Eq(s * X, Xi1)], [Z, X], dict=True)[0]
    G_sigma = sp.cancel((h * sol[Z] + l * sol[X]) / U)
    G_x = sp.cancel(sol[X] / U)
    L = paper_dynamic_loop()
    assert sp.cancel(G_sigma - L.transfer_function) == 0
    assert sp.cancel(G_x - L.transfer_function_x) == 0


def test_equivalent_control_vanishes_for_the_static_manifold_and_not_for_the_dynamic_one():
    assert paper_static_loop().equivalent_control == 0
    u_eq = paper_dynamic_loop().equivalent_control
    assert sp.expand(u_eq + (S.h * S.f * S.z + S.h * S.g * S.x) / S.l) == 0


def test_third_order_actuator_loop_has_the_transfer_function_of_the_series_connection():
    act = actuator_from_tf(1, (S.tau * S.s + 1) ** 3)
    assert sp.cancel(act.transfer_function() - 1 / (S.tau * S.s + 1) ** 3) == 0
    L = compose(integrator_plant(), act, StaticManifold(), ReachingLaw())
    assert sp.cancel(L.transfer_function + S.K / (S.s * (S.tau * S.s + 1) ** 3)) == 0


def test_double_integrator_plant_with_a_dynamic_manifold_is_checked_at_random_rational_points():
    p = plant([[0, 1], [0, 0]], [[0], [1]], [[1, 0]])
    c1 = sp.Symbol("c1", real=True)
    L = compose(p, second_order_actuator(), StaticManifold(sp.Matrix([[c1, 1]])), ReachingLaw())
    # sigma = c1 x1 + x2, sigma' = c1 x2 + u: u = -K sgn - c1 x2; loop G = -K (c1 + s)/(s^2 (tau s + 1)^2)
    # + the equivalent-control feedback; check against elimination at random rational points.
    rng = random.Random(7)
    for _ in range(5):
        pt = {S.tau: sp.Rational(rng.randint(1, 9), 10), S.K: rng.randint(1, 5), c1: rng.randint(1, 5),
              S.s: sp.Rational(rng.randint(1, 30), 7)}
        A, B, C = (M.subs(pt) for M in (L.A, L.B, L.C))
        ref = laplace_tf_by_elimination(A.subs(S.s, pt[S.s]), B, C).subs(S.s, pt[S.s])
        assert L.transfer_function.subs(pt) == ref


def test_l_equal_zero_is_rejected_with_the_parameter_named():
    with pytest.raises(ModelError, match="l=0"):
        DynamicManifold(S.f, S.g, S.h, 0)


def test_nonpositive_tau_is_rejected():
    with pytest.raises(ModelError, match="tau=-1"):
        second_order_actuator(sp.Integer(-1))


def test_numeric_matrices_come_from_the_symbolic_loop():
    L = paper_dynamic_loop()
    A, B, C, Cx = L.numeric(tau=0.1, K=1, f=-40, g=39.6, h=-1, l=1)
    assert A.shape == (4, 4) and B.shape == (4, 1)
    assert A[3, 0] == pytest.approx(-(-1) * (-40) / (1 * 0.01))
    with pytest.raises(ModelError, match="parameter without a value: f"):
        L.numeric(tau=0.1, K=1, g=1, h=-1, l=1)
    with pytest.raises(ModelError, match="tau=0"):
        L.numeric(tau=0, K=1, f=-40, g=39.6, h=-1, l=1)


def test_dimension_mismatch_names_the_matrix_and_both_shapes():
    with pytest.raises(ModelError, match=r"B_plant has shape \(1, 1\), expected \(2, 1\)"):
        plant([[0, 1], [0, 0]], [[1]])


def test_two_realisations_have_the_same_transfer_function_exactly_when_the_resolvents_agree():
    from dsm_symbolic.loops.models import same_transfer_function

    tau, K, a = sp.symbols("tau K a", positive=True)
    A = sp.Matrix([[0, 1, 0], [0, 0, 1], [-1 / tau**3, -3 / tau**2, -3 / tau]])
    B, C = sp.Matrix([0, 0, K / tau**3]), sp.Matrix([[1, 0, 0]])
    T = sp.Matrix([[1, a, 0], [0, 1, 2], [tau, 0, 1]])  # any invertible change of state
    Ti = T.inv()
    same = (Ti * A * T, Ti * B, C * T)
    # a minimal and a non-minimal realisation of the same function (an unobservable mode added)
    bigger = (sp.diag(A, -a), B.col_join(sp.Matrix([1])), C.row_join(sp.Matrix([[0]])))
    assert same_transfer_function((A, B, C), tuple(sp.simplify(M) for M in same))
    assert same_transfer_function((A, B, C), bigger)
    for k, (i, j) in enumerate([(2, 0), (2, 2), (1, 2)]):
        A2 = A.copy()
        A2[i, j] += a ** (k + 1)
        assert not same_transfer_function((A, B, C), (A2, B, C))
        assert laplace_tf_by_elimination(A, B, C) != laplace_tf_by_elimination(A2, B, C)
    # numbers only: the resolvents decide
    assert same_transfer_function((sp.Matrix([[-2]]), sp.Matrix([3]), sp.Matrix([[1]])),
                                  (sp.Matrix([[-2]]), sp.Matrix([1]), sp.Matrix([[3]])))
    assert not same_transfer_function((sp.Matrix([[-2]]), sp.Matrix([3]), sp.Matrix([[1]])),
                                      (sp.Matrix([[-1]]), sp.Matrix([3]), sp.Matrix([[1]])))
