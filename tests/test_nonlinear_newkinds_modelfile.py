"""Model files with backlash, the three-level relay, the linear dead zone, asymmetric
saturation and a static piecewise element: reading (every bad entry a one-line error naming
it, the CLI exits 2), the harmonic balance (each solution checked against python-control's
describing function and ``describing_function_response``), and ``dsm analyze`` saying that no
orbit is available for these kinds."""

from pathlib import Path

import control as ct
import numpy as np
import pytest
import sympy as sp

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.analysis import analyze as AZ
from dsm_symbolic.errors import DsmError, ModelError, ParseError
from dsm_symbolic.analysis.describing import fourier

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
R = sp.Rational
X = fourier.X

LOOP = """
[symbols]
K = "positive"
c = "positive"
[values]
K = 5
c = "1/2"
[loop]
transfer_function = "\\\\frac{{K}}{{s (s + 1)}}"
{extra}
[nonlinearity]
{nl}
"""

CUBIC = r"""y = '\begin{cases} -1 & x < -1 \\ \frac{3x - x^3}{2} & -1 \le x \le 1 \\ 1 & x > 1 \end{cases}'"""


def load(nl, extra=""):
    return MF.loads_model(LOOP.format(extra=extra, nl=nl), source="m.toml")


def test_each_kind_is_read_with_its_parameters():
    nl = load('kind = "backlash"\nwidth = "c"\nslope = 2').nonlinearity
    assert (nl.kind, nl.width, nl.slope) == ("backlash", R(1, 2), 2)
    nl = load('kind = "three_level_relay"\namplitude = 3\ndead_zone = "c"\nhysteresis = "0.1"').nonlinearity
    assert (nl.amplitude, nl.dead_zone, nl.hysteresis) == (3, R(1, 2), R(1, 10))
    nl = load('kind = "dead_zone"\nslope = "K"\ndead_zone = "1/4"').nonlinearity
    assert (nl.slope, nl.dead_zone) == (5, R(1, 4))
    nl = load('kind = "asymmetric_saturation"\nslope = 1\nlower = "-c"\nupper = 2').nonlinearity
    assert (nl.lower, nl.upper) == (R(-1, 2), 2)
    nl = load('kind = "static"\n' + CUBIC).nonlinearity
    assert nl.pieces == ((-sp.oo, -1, -1), (-1, 1, (3 * X - X**3) / 2), (1, sp.oo, 1))
    # the input may be named, the coefficients may be declared symbols, |x| is an interval
    nl = load('kind = "static"\ninput = "\\\\sigma"\n'
              r"""y = '\begin{cases} c \sigma & |\sigma| \le 1 \\ 0 & \sigma > 1 \\ 0 & \sigma < -1 \end{cases}'""").nonlinearity
    assert nl.pieces == ((-sp.oo, -1, 0), (-1, 1, X / 2), (1, sp.oo, 0))
    assert load('kind = "static"\ny = "x^3"').nonlinearity.pieces == ((-sp.oo, sp.oo, X**3),)


@pytest.mark.parametrize("nl,match", [
    ('kind = "backlash"\nwidth = -1\nslope = 1', "nonlinearity.width: backlash width b=-1 must be positive"),
    ('kind = "backlash"\nwidth = 0\nslope = 1', "width b=0 must be positive"),
    ('kind = "backlash"\nwidth = 1\nslope = 0', "nonlinearity.slope: backlash slope k=0 must be positive"),
    ('kind = "backlash"\nwidth = 1\nslope = "-c"', "slope k=-1/2 must be positive"),
    ('kind = "backlash"\nwidth = 1', "missing key slope"),
    ('kind = "backlash"\nwidth = 1\nslope = 1\namplitude = 2', "unknown key nonlinearity.amplitude"),
    ('kind = "three_level_relay"\ndead_zone = "0.1"\nhysteresis = "0.1"', "must be below dead_zone=1/10"),
    ('kind = "three_level_relay"\ndead_zone = "0.1"\nhysteresis = 0', "h = 0 is kind dead_zone_relay"),
    ('kind = "three_level_relay"\ndead_zone = "0.1"\nhysteresis = "0.01"\namplitude = -1', "amplitude=-1 must be positive"),
    ('kind = "dead_zone"\nslope = 1\ndead_zone = 0', "dead_zone=0 must be positive"),
    ('kind = "dead_zone"\nslope = -1\ndead_zone = 1', "slope k=-1 must be positive"),
    ('kind = "asymmetric_saturation"\nslope = 1\nlower = 1\nupper = 2', "lower=1 must be negative"),
    ('kind = "asymmetric_saturation"\nslope = 1\nlower = -1\nupper = "-c"', "upper=-1/2 must be positive"),
    ('kind = "static"', "missing key y"),
    ('kind = "static"\ny = 3', "nonlinearity.y: expected a string, got integer"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > 0 \\\\ -1 & x < 0\'', "without a closing"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > 0 \\\\ -1 \\end{cases}\'', "row 2 '-1' is not 'value & condition'"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > 1 \\\\ -1 & x < 0 \\end{cases}\'',
     "do not cover the real line: nothing for 0 < x < 1"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > 0 \\\\ -1 & x < 1 \\end{cases}\'', "overlap on 0 < x < 1"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > 0 \\\\ -1 & -1 < x < 0 \\end{cases}\'',
     "nothing for x < -1"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > 0 \\\\ \\frac{1}{x} & x < 0 \\end{cases}\'',
     "row 2: piece 1/x is not a polynomial in x"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > K s \\\\ 0 & x < 0 \\end{cases}\'', r"interval end K\*s is not a rational number"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x = 0 \\\\ 0 & x < 0 \\end{cases}\'', "not an interval"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > \\sqrt{2} \\\\ 0 & x < 0 \\end{cases}\'', "row 1"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & 2 < x < 1 \\\\ 0 & x < 0 \\end{cases}\'', "empty or a single point"),
    ('kind = "static"\ny = \'\\begin{cases} x^9 & x > 0 \\\\ 0 & x < 0 \\end{cases}\'', "degree 9"),
    ('kind = "static"\ny = \'x + q\'', "unknown symbol q"),
    ('kind = "static"\ninput = "K"\ny = \'K\'', r"input K is declared in \[symbols\]"),
    ('kind = "static"\ninput = "x1"\ny = \'x\'', "is not a one-letter or Greek name"),
])
def test_bad_entries_are_one_line_errors(nl, match):
    with pytest.raises(DsmError, match=match) as exc:
        load(nl)
    assert "\n" not in str(exc.value)
    assert isinstance(exc.value, (ModelError, ParseError))


def test_new_kinds_refuse_an_input_delay():
    with pytest.raises(ModelError, match="an input delay with kind backlash is not supported"):
        load('kind = "backlash"\nwidth = 1\nslope = 1', extra='delay = "0.1"')


@pytest.mark.parametrize("nl,needle", [
    ('kind = "backlash"\nwidth = -1\nslope = 1', "width b=-1 must be positive"),
    ('kind = "static"\ny = \'\\begin{cases} 1 & x > 1 \\\\ -1 & x < 0 \\end{cases}\'', "do not cover"),
])
def test_cli_exits_2_with_one_line(tmp_path, capsys, nl, needle):
    from dsm_symbolic.cli import main

    p = tmp_path / "bad.toml"
    p.write_text(LOOP.format(extra="", nl=nl))
    assert main(["analyze", str(p)]) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


# --------------------------------------------------------------------------- harmonic balance


def P_of(model):
    num, den = sp.fraction(sp.cancel(model.loop_tf.xreplace(model.values)))
    return ct.tf([float(c) for c in sp.Poly(num, sp.Symbol("s")).all_coeffs()],
                 [float(c) for c in sp.Poly(den, sp.Symbol("s")).all_coeffs()])


def residual(P, N, w, a):
    """``|P(i w) N(a) + 1|``: the textbook HB equation ``P = -1/N`` (the file's convention)."""
    return abs(complex(P(1j * w)) * N(a) + 1)


def test_backlash_example_balances_match_python_control():
    m = MF.load_model(EXAMPLES / "backlash.toml")
    res = AZ.analyze(m)
    sols = res["hb"]
    assert len(sols) == 2 and [s["stable"] for s in sols] == [False, True]
    P = P_of(m)
    F = ct.friction_backlash_nonlinearity(0.2)
    for s in sols:
        assert residual(P, lambda a: complex(ct.describing_function(F, a)), s["frequency"], s["amplitude"]) < 1e-10
    r = ct.describing_function_response(P, F, np.linspace(0.1001, 2, 400), np.logspace(-3, 3, 200),
                                        warn_nyquist=False)
    for a, w in r.intersections:  # python-control's intersections (the first one an estimate)
        assert any(abs(w - s["frequency"]) < 0.02 * w and abs(a - s["amplitude"]) < 0.01 * a for s in sols)
    assert res["cycle"] == [] and res["cycle_note"].startswith("not available: no exact orbit")


def test_static_example_balance_matches_python_control():
    m = MF.load_model(EXAMPLES / "static_piecewise.toml")
    sols = AZ.analyze(m, orbit=False)["hb"]
    assert len(sols) == 1 and sols[0]["frequency_exact"] == "sqrt(2)" and sols[0]["stable"]

    def F(x):
        return -1.0 if x < -1 else (1.0 if x > 1 else (3 * x - x**3) / 2)
    N = lambda a: complex(np.asarray(ct.describing_function(F, a, num_points=20000)).ravel()[0])  # noqa: E731
    s = sols[0]
    assert residual(P_of(m), N, s["frequency"], s["amplitude"]) < 1e-6
    # exactly: P(i sqrt 2) = -K/6, so the balance is N(a) = 6/K = 1/2
    exact = sp.N(m.nonlinearity.describing_function(sp.Float(s["amplitude"], 30)), 30)
    assert abs(exact - R(1, 2)) < 1e-15  # the amplitude reported as a double


@pytest.mark.parametrize("nl,pc", [
    ('kind = "dead_zone"\nslope = 2\ndead_zone = "0.1"',
     lambda x: 2 * (x - 0.1 * np.sign(x)) if abs(x) > 0.1 else 0.0),
    ('kind = "asymmetric_saturation"\nslope = 1\nlower = -1\nupper = "0.5"',
     lambda x: min(max(x, -1.0), 0.5)),
])
def test_single_valued_balances_match_python_control(nl, pc):
    # a third-order loop (a crossing of the real axis): 12/(s (s + 1)(s + 2)), or an unstable one
    m = MF.loads_model(LOOP.format(extra="", nl=nl)
                       .replace("\\\\frac{K}{s (s + 1)}", "\\\\frac{12}{s (s + 1)(s + 2)}"))
    res = AZ.analyze(m)
    sols = res["hb"]
    assert len(sols) == 1 and sols[0]["frequency_exact"] == "sqrt(2)"
    N = lambda a: complex(np.asarray(ct.describing_function(pc, a, num_points=20000)).ravel()[0])  # noqa: E731
    assert residual(P_of(m), N, sols[0]["frequency"], sols[0]["amplitude"]) < 1e-4
    if "asymmetric" in nl:
        assert "not odd" in sols[0]["note"] and "bias" in res["nonlinearity"]
        assert "note: the element is not odd" in AZ.render(res)


def test_three_level_balance_matches_python_control():
    from test_nonlinear_newkinds_df import ThreeLevel

    m = MF.loads_model(LOOP.format(extra="", nl='kind = "three_level_relay"\ndead_zone = "0.1"\n'
                                                'hysteresis = "0.05"')
                       .replace("\\\\frac{K}{s (s + 1)}", "\\\\frac{12}{s (s + 1)(s + 2)}"))
    sols = AZ.analyze(m, orbit=False)["hb"]
    assert len(sols) == 1 and sols[0]["stable"]

    def N(a):
        return complex(np.asarray(ct.describing_function(ThreeLevel(0.1, 0.05), a, num_points=40000,
                                                         try_method=False)).ravel()[0])
    assert residual(P_of(m), N, sols[0]["frequency"], sols[0]["amplitude"]) < 1e-3
    nl = m.nonlinearity
    exact = complex(sp.N(nl.describing_function(sp.Float(sols[0]["amplitude"], 30))))
    assert residual(P_of(m), lambda a: exact, sols[0]["frequency"], None) < 1e-10


def test_cli_analyze_on_the_examples(capsys):
    from dsm_symbolic.cli import main

    for name in ("backlash.toml", "static_piecewise.toml"):
        assert main(["analyze", str(EXAMPLES / name)]) == 0
        out = capsys.readouterr().out
        assert "HB: w = " in out and "orbit: not available" in out
