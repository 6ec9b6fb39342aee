"""The paper's key displays read into the SymPy objects they print, with the canonical symbols."""

from pathlib import Path

import pytest
import sympy as sp

from dsm_symbolic.reading.latex import document as LD
from dsm_symbolic.reading.latex import convert as LC
from dsm_symbolic.errors import LabelNotFound, ParseError
from proofs import symbols as S
from _anchors import PAPER_ANCHORS
from proofs.notation import NOTATION


# the paper's displays are read with the paper's notation (the library's reader, the paper's table)
def parse_math(text, **kw):
    return LC.parse_math(text, symbols=NOTATION, **kw)


def parse_chain(text, **kw):
    return LC.parse_chain(text, symbols=NOTATION, **kw)


def symbol_for(name):
    return NOTATION.symbol_for(name)


def _doc(path):
    return LD.LatexDocument.from_file(path, anchors=PAPER_ANCHORS, notation=NOTATION)


ROOT = Path(__file__).resolve().parents[1]
FULL_PAPER = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"

K, tau, f, g, h, l, s = S.K, S.tau, S.f, S.g, S.h, S.l, S.s
ft, gt, st, w, wt = S.ftilde, S.gtilde, S.stilde, S.omega, S.omegatilde
pi, I = sp.pi, sp.I
real = lambda n: sp.Symbol(n, real=True)  # noqa: E731
pos = lambda n: sp.Symbol(n, positive=True)  # noqa: E731
G_S, G_D, G_Dx, Nf = (sp.Function(n) for n in ("G_S", "G_Dsigma", "G_Dx", "N"))
a1, a2 = real("a1"), real("a2")
P = 2 * ft**2 - 5 * ft + 2

#: label -> (relations, parts); a part is compared with cancel(a - b) == 0 (rational functions) or,
#: for symbols and function applications, structurally
EXPECTED = {
    "eq:system": (["="], [real("xdot"), real("u")]),
    "eq:reaching_law": (["="], [real("sigmadot"), -K * sp.sign(real("sigma"))]),
    "eq:SM_static": (["="], [real("sigma_S"), S.x]),
    "eq:SMC_control_law": (["="], [real("u"), -K * sp.sign(real("sigma_S"))]),
    "eq:SMC_SOL_transfer_function": (["="], [G_S(s), -K / (s * (s**2 * tau**2 + 2 * s * tau + 1))]),
    "eq:DF_sign": (["="], [Nf(S.sigmahat), 4 / (pi * S.sigmahat)]),
    "eq:HB_intersection": (["="], [-1 / Nf(S.sigmahat), G_S(I * w)]),
    "ssm:imag": (["=", "="], [sp.im(G_S(I * w), evaluate=False),
                              -K * (w**2 * tau**2 - 1) / (w * (4 * w**2 * tau**2 + (w**2 * tau**2 - 1)**2)), 0]),
    "eq:SMC_periodic_frequency": (["="], [w, 1 / tau]),
    "ssm:real": (["="], [sp.re(G_S(I * w), evaluate=False), 2 * K * tau / (4 * w**2 * tau**2 + (w**2 * tau**2 - 1)**2)]),
    "eq:SMC_transfer_function_real_wp": (["="], [sp.re(G_S(I * w), evaluate=False), K * tau / 2]),
    "eq:SMC_Amp_sigma": (["="], [pos("sigmahat_S"), 2 * K * tau / pi]),
    "eq:SM_dynamic": (["="], [real("sigma_D"), h * S.z + l * S.x]),
    "eq:DSM_control_law": (["="], [real("u"), -(K * sp.sign(real("sigma_D")) + h * f * S.z + h * g * S.x) / l]),
    "dsm:reduced-dynamics": (["="], [real("zdot"), (f - g * h / l) * S.z]),
    "eq:DSM_stability_reduced": (["<"], [f - g * h / l, 0]),
    "eq:DSM_SOL_transfer function": (["="], [G_D(s), -K * (g * h - f * l + l * s)
                                             / (s * (l * tau**2 * s**3 + a2 * s**2 + a1 * s + g * h - f * l))]),
    "dsm:hurwitz-polynomial": ([], [l * tau**2 * s**3 + a2 * s**2 * tau + a1 * s + g * h - f * l]),
    "thm1:scaling-invariance": (["=", "<", "\\Leftrightarrow", "<"],
                                [ft - gt * h / l, (f - g * h / l) * tau, 0, f - g * h / l, 0]),
    "eq:DSM_transfer_function_scaled_subs": (["="], [G_D(st), -K * tau * (ft + gt - st) / (
        st * (-st**3 + (ft - 2) * st**2 + (2 * ft - 1) * st + ft + gt))]),
    "thm1:g-bound": (["<"], [sp.Abs(gt), sp.Abs(ft)]),
    "eq:DSM_SOL_transfer_function_lim": (["="], [G_D(st), -K * tau / (st * (st**2 + (2 - ft) * st - 2 * ft + 1))]),
    "eq:DSM_periodic_frequency": (["="], [wt, sp.sqrt(1 - 2 * ft)]),
    "thm1:real-limit": (["=", "="], [sp.re(G_D(I * wt), evaluate=False),
                                     K * tau * (2 - ft) / ((wt**2 + 2 * ft - 1)**2 + (2 * wt - ft * wt)**2),
                                     K * tau / P]),
    "eq:DSM_magnitude_sigma": (["="], [pos("sigmahat_D"), sp.Abs(-4 * K * tau / (pi * P))]),
    "eq:SMC_magnitude_x": (["=", "="], [pos("xhat_S"), pos("sigmahat_S"), 2 * K * tau / pi]),
    "eq:magnitude_uHB": (["=", "=", "="], [pos("uhat_HB"), pos("sigmahat_D") / sp.Abs(G_D(I * w)),
                                           pos("sigmahat_D") / sp.Abs(sp.re(G_D(I * w), evaluate=False)), 4 / pi]),
    "eq:DSM_SOL_transferfunction_x": (["="], [G_Dx(s), K * (f - s) / (
        s * (l * tau**2 * s**3 + a2 * s**2 + a1 * s + g * h - f * l))]),
    "eq:DSM_SOL_transfer_function_x": (["="], [G_Dx(st), K * tau * (ft - st) / (st**2 * (st**2 + (2 - ft) * st - 2 * ft + 1))]),
    "eq:DSM_magnitude_x": ([], [sp.Abs(4 * K * tau * (ft - 1) / (pi * sp.sqrt(1 - 2 * ft) * P))]),
    "eqn:lars_inequality": ([">"], [P, 2 * (1 - ft)]),
    "thm2:sqrt-bound": ([">"], [sp.sqrt(1 - 2 * ft), 1]),
    "example:f": (["="], [f, -40]),
    "example:g": (["=", "="], [g, sp.Rational(98, 100) * f, sp.Rational(396, 10)]),
    "example:z0": (["="], [real("z0"), real("x0")]),
}


def _same(a, b):
    if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
        return sp.ImmutableMatrix(a).shape == sp.ImmutableMatrix(b).shape and all(
            sp.cancel(x - y) == 0 for x, y in zip(a, b))
    if isinstance(b, (sp.Symbol, sp.core.function.AppliedUndef)) or a.has(sp.re, sp.im) \
            or isinstance(b, sp.Integer):
        return a == b
    return sp.cancel(a - b) == 0


@pytest.fixture(scope="module")
def source():
    docs = [_doc(FULL_PAPER)]

    def display(id):
        for d in docs:
            try:
                return d.display(id)
            except LabelNotFound:
                continue
        raise LabelNotFound(id)

    return display


@pytest.mark.parametrize("id", sorted(EXPECTED))
def test_key_display_reads_as_printed(source, id):
    relations, parts = EXPECTED[id]
    ch = source(id).parts()
    assert ch.relations == relations
    assert len(ch.parts) == len(parts)
    for k, (got, want) in enumerate(zip(ch.parts, parts)):
        assert _same(got, want), f"part {k}: {got} != {want}"


def test_the_parts_use_the_canonical_symbols_with_their_assumptions(source):
    rhs = source("eq:DSM_SOL_transfer_function_lim").parts().rhs
    assert rhs.free_symbols == {K, tau, ft, st}
    # SymPy's symbols are equal when name and assumptions are; identity is only its LRU cache
    # (evicted after a thousand others), so compare what equality means, assumptions included
    for x, y in zip(sorted(rhs.free_symbols, key=str), sorted([K, tau, ft, st], key=str)):
        assert (x.name, x.assumptions0) == (y.name, y.assumptions0)
    assert K.is_positive and tau.is_positive and ft.is_real


def test_limits_are_recorded_not_evaluated(source):
    ch = source("eq:DSM_SOL_transfer_function_lim").parts()
    assert ch.limits == [(gt, -ft)] and ch.part_limits == {0: ((gt, -ft),)}
    assert not ch.parts[0].has(sp.Limit)
    ch = source("thm1:imag-limit").parts()
    assert sorted(ch.part_limits) == [1, 3] and ch.relations == ["=", "=", "\\Rightarrow", "="]


def test_the_example_numbers_are_exact_rationals(source):
    ch = source("example:g").parts()
    assert not any(p.atoms(sp.Float) for p in ch.parts)
    assert ch.parts[-1] == sp.Rational(198, 5)
    tau_set = source("example:tau").parts().parts[1]
    assert tau_set == sp.FiniteSet(sp.Rational(1, 100), sp.Rational(1, 10))


def test_the_partially_closed_loops_give_their_matrices(source):
    A, B, C = source("eq:SMC_SOL_partially_closed_loop").state_space()
    assert A == sp.Matrix([[0, 1, 0], [0, 0, 1], [0, -1 / tau**2, -2 / tau]])
    assert B == sp.Matrix([0, 0, -K / tau**2]) and C == sp.Matrix([[1, 0, 0]])
    ss = source("eq:DSM_SOL_partially_closed_loop").state_space(full=True)
    assert ss.A == sp.Matrix([[f, g, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1],
                              [-h * f / (l * tau**2), -h * g / (l * tau**2), -1 / tau**2, -2 / tau]])
    assert ss.B == sp.Matrix([0, 0, 0, -K / (l * tau**2)]) and ss.C == sp.Matrix([[h, l, 0, 0]])
    assert list(ss.state) == [S.z, S.x, S.xi1, S.xi2] and ss.inputs == (S.u_HB,)
    assert ss.output == real("sigma_D")


def test_the_actuator_reads_as_a_state_equation_without_output(source):
    A, B, C = source("eq:actuator_SOL").state_space()
    assert A == sp.Matrix([[0, 1], [-1 / tau**2, -2 / tau]]) and B == sp.Matrix([0, 1 / tau**2])
    assert C is None


def test_matrix_products_in_a_display_are_multiplied_out(source):
    ch = source("eq:SMC_SOL_partially_closed_loop").chains()
    assert ch[0].parts[1] == sp.Matrix([S.xi1, S.xi2, -S.xi1 / tau**2 - 2 * S.xi2 / tau - K * S.u_HB / tau**2])
    assert ch[1].parts[1] == S.x  # a row times a column is a scalar


def test_a_chain_statement_conjoins_relations_and_chains_connectives(source):
    st_ = source("thm1:inequality").parts().statement()
    assert isinstance(st_, sp.And) and all(isinstance(a, sp.Equivalent) for a in st_.args)
    inv = source("thm1:scaling-invariance").parts().statement()
    assert isinstance(inv, sp.Equivalent)


# ------------------------------------------------------------------ parse_math


STATEMENTS = {
    r"f<0": sp.StrictLessThan(f, 0, evaluate=False),
    r"K > 0": sp.StrictGreaterThan(K, 0, evaluate=False),
    r"\tilde{f} \le 0": sp.LessThan(ft, 0, evaluate=False),
    r"\tilde{f} \geq -1": sp.GreaterThan(ft, -1, evaluate=False),
    r"h = -1": sp.Eq(h, -1, evaluate=False),
    r"l \neq 0": sp.Ne(l, 0, evaluate=False),
    r"f<0 \land h=-1": sp.And(sp.Lt(f, 0, evaluate=False), sp.Eq(h, -1, evaluate=False)),
    r"f<0 \wedge l=1": sp.And(sp.Lt(f, 0, evaluate=False), sp.Eq(l, 1, evaluate=False)),
    r"f<0 \Rightarrow f \le 0": sp.Implies(sp.Lt(f, 0, evaluate=False), sp.Le(f, 0, evaluate=False)),
    r"f<0 \Leftrightarrow -f>0": sp.Equivalent(sp.Lt(f, 0, evaluate=False), sp.Gt(-f, 0, evaluate=False)),
    r"0 < \alpha < 1": sp.And(sp.Lt(0, S.alpha, evaluate=False), sp.Lt(S.alpha, 1, evaluate=False)),
}


@pytest.mark.parametrize("text", sorted(STATEMENTS))
def test_parse_math_reads_statements_into_sympy_logic(text):
    assert parse_math(text) == STATEMENTS[text]


def test_parse_math_reads_a_plain_expression():
    e = parse_math(r"\frac{K \tau}{2 \tilde{f}^2 -5 \tilde{f}+2}")
    assert sp.cancel(e - K * tau / P) == 0


def test_parse_math_wraps_a_limit_side_unevaluated():
    e = parse_math(r"\lim\limits_{\tilde{g} \rightarrow -\tilde{f}} \tilde{f}+\tilde{g}")
    assert isinstance(e, sp.Limit) and e.args[1:3] == (gt, -ft)


def test_decimals_are_exact_and_never_floats():
    assert parse_math("0.98") == sp.Rational(49, 50)
    assert parse_math("0.0064") == sp.Rational(64, 10000)
    assert parse_math("39.6") == sp.Rational(198, 5)
    assert parse_math(r"\SI{0.01}{s}") == sp.Rational(1, 100)


@pytest.mark.parametrize("text, name", [
    (r"\tilde{f}", "ftilde"), (r"\tilde{g}", "gtilde"), (r"\tilde{s}", "stilde"),
    (r"\tilde{\omega}_{\mathrm{p}}", "omegatilde"), (r"\tilde{\omega}_{\mathrm{p,D}}", "omegatilde"),
    (r"\omega_{\mathrm{p,S}}", "omega"), (r"\omega_\mathrm{p}", "omega"), (r"\omega", "omega"),
    (r"\sigma_\mathrm{S}", "sigma_S"), (r"u_\mathrm{HB}", "u_HB"), (r"u_{\mathrm{HB}}", "u_HB"),
    (r"\hat{\sigma}_{\mathrm{D}}", "sigmahat_D"), (r"\hat x_{\mathrm{S}}", "xhat_S"),
    (r"\hat{x}_{\mathrm{D}}", "xhat_D"), (r"\hat{u}_{\mathrm{HB}}", "uhat_HB"), (r"\hat{\sigma}", "sigmahat"),
    (r"\dot x", "xdot"), (r"\dot z", "zdot"), (r"\dot \xi_1", "xi1dot"), (r"\dot{\xi_{2}}", "xi2dot"),
    (r"x(t)", "x"), (r"z(t)", "z"), (r"u(t)", "u"), (r"\xi_1(t)", "xi1"), (r"u_\mathrm{a}(t)", "u_a"),
    (r"\sigma_\mathrm{D}(t_0)", "sigma_D0"), (r"x_0", "x0"), (r"a_2", "a2"), (r"\tau", "tau"), ("K", "K"),
])
def test_notation_maps_to_the_canonical_symbol(text, name):
    got = parse_math(text)
    assert got == symbol_for(name) and got.name == name


def test_the_paper_s_parameters_are_the_objects_of_dsm_symbolic_symbols():
    for text, sym in [("K", K), (r"\tau", tau), ("f", f), ("g", g), ("h", h), ("l", l), ("s", s),
                      (r"\tilde{f}", ft), (r"\omega", w), (r"\tilde{\omega}_{\mathrm{p}}", wt)]:
        assert parse_math(text) is sym


@pytest.mark.parametrize("text, name", [
    (r"G_{\mathrm{S}}(s)", "G_S"), (r"G_{\mathrm{D},\sigma}(s)", "G_Dsigma"), (r"G_{\mathrm{D,\sigma}}(s)", "G_Dsigma"),
    (r"G_{\mathrm{D,x}}(s)", "G_Dx"), (r"G_{\mathrm{D},x}(s)", "G_Dx"), (r"N(\hat{\sigma})", "N"),
])
def test_transfer_functions_are_applied_undefined_functions(text, name):
    e = parse_math(text)
    assert isinstance(e, sp.core.function.AppliedUndef) and e.func.__name__ == name


def test_imag_and_real_parts_are_sympy_im_and_re_left_unevaluated():
    e = parse_math(r"\Imag \lbrace \frac{1}{\imag \omega + 1} \rbrace")
    assert isinstance(e, sp.im)
    assert sp.cancel(e.doit() - sp.im(1 / (I * w + 1))) == 0
    assert isinstance(parse_math(r"\Real\lbrace G_{\mathrm{S}}(\imag\omega)\rbrace"), sp.re)


def test_the_usual_notation_reads_as_expected():
    assert parse_math(r"l^{-1}") == 1 / l
    assert parse_math(r"(1-2\tilde{f})^{1/2}") == sp.sqrt(1 - 2 * ft)
    assert parse_math(r"\left| -\frac{2 K \tau}{\pi} \right|") == 2 * K * tau / pi
    assert parse_math(r"\sign{\left(\sigma\right)}") == sp.sign(real("sigma"))
    assert parse_math(r"s {\left(s^2 \tau^2 +2 s \tau +1\right)}") == s * (s**2 * tau**2 + 2 * s * tau + 1)
    assert parse_math(r"f (t)") == f * S.t  # a parameter is not a signal
    assert parse_math(r"\begin{pmatrix} 1 & 2 \end{pmatrix}^\top") == sp.Matrix([1, 2])


def test_a_continuation_row_cannot_stand_alone_as_a_statement():
    with pytest.raises(ParseError, match="starts with the relation"):
        parse_math(r"&= x")
    ch = parse_chain(r"&= x")
    with pytest.raises(ParseError, match="continues the previous"):
        ch.statement()


def test_parse_errors_name_the_source_and_the_position():
    with pytest.raises(ParseError, match=r"^model\.toml:1:3: unknown control sequence \\bogus \(not in the "
                                         r"reader's notation, see docs/CLAIMS_FILE\.md, 'The notation the reader takes'\)$"):
        parse_math(r"x \bogus", source="model.toml")
    with pytest.raises(ParseError, match=r"label 'eq:q'"):
        parse_math(r"\frac{1}{", source="f.tex", label="eq:q")


def test_the_mapping_table_is_produced_by_the_reader_itself():
    from dsm_symbolic.reading.latex.convert import mapping_table
    from proofs.notation import EXAMPLES

    rows = {tex: (name, flags) for tex, name, flags in mapping_table(EXAMPLES, NOTATION)}
    assert rows[r"\dot \xi_1"] == ("xi1dot", "real")
    assert rows[r"\hat{\sigma}_{\mathrm{D}}"] == ("sigmahat_D", "positive")
    assert rows[r"\tilde{\omega}_{\mathrm{p,D}}"] == ("omegatilde", "positive")
    assert rows[r"G_{\mathrm{D,x}}(s)"] == ("G_Dx(...)", "undefined function")


def test_state_space_of_a_display_that_is_not_a_state_equation_is_a_parse_error(source):
    with pytest.raises(ParseError, match=r"label .eq:SMC_SOL_transfer_function.: expected X. = A X"):
        source("eq:SMC_SOL_transfer_function").state_space()
