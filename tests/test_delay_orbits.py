"""The relay with an input delay: exact orbits of every harmonic-balance branch against closed
forms, their stability against an exact event-driven simulation written out here, and the
stability labels of the balances.

First-order plant ``P = K e^{-theta s}/(T s + 1)``, ideal relay of height ``d``,
``u(t) = -d sign(x(t - theta))``.  Between switches ``x = K u + (x0 - K u) e^{-t/T}``.

* Slow orbit: ``x`` rises through 0 at ``t = 0`` under ``u = +d`` until ``theta``:
  ``x(theta) = K d (1 - e^{-theta/T})`` (the peak), then falls towards ``-K d`` and crosses 0
  after ``T ln(2 - e^{-theta/T})``: half period ``h = T ln(2 e^{theta/T} - 1)``.
* Fast orbits: with ``theta = j h + phi`` (``0 < phi < h``) the input on the half period is
  ``u(t) = -d (-1)^j sign(x(t - phi))``; ``x`` must rise after ``t = 0``, so ``j = 2 m`` is even,
  and the same computation with ``phi`` for ``theta`` gives ``h = T ln(2 e^{phi/T} - 1)`` and
  the peak ``K d (1 - e^{-phi/T})``, where ``phi`` solves ``phi + 2 m T ln(2 e^{phi/T} - 1) =
  theta`` (increasing in ``phi``, negative at 0: one root for every ``m``).
"""

import math

import mpmath
import pytest

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.analysis import analyze as AZ

FIRST_ORDER = """
[model]
name = "first-order plant with delay"
[loop]
transfer_function = '\\frac{{{K}}}{{{T} s + 1}}'
delay = "{theta}"
[nonlinearity]
kind = "relay"
amplitude = "{d}"
"""


def closed_form(K, T, theta, d, m):
    """``(h, peak)`` of the orbit with ``2 m`` pending crossings (module docstring), mpmath."""
    K, T, theta, d = (mpmath.mpf(x) for x in (K, T, theta, d))
    with mpmath.workdps(40):
        if m == 0:
            phi = theta
        else:
            g = lambda p: p + 2 * m * T * mpmath.log(2 * mpmath.exp(p / T) - 1) - theta  # noqa: E731
            phi = mpmath.findroot(g, (mpmath.mpf(0), theta), solver="anderson")
        h = T * mpmath.log(2 * mpmath.exp(phi / T) - 1)
        return float(h), float(K * d * (1 - mpmath.exp(-phi / T)))


def analysed(K, T, theta, d):
    text = FIRST_ORDER.format(K=K, T=T, theta=theta, d=d)
    return AZ.analyze(MF.loads_model(text))


CASES = [("2", "0.5", "0.3", "1.5"), ("1", "1", "0.05", "1"), ("5", "0.1", "1", "0.4"),
         ("1", "0.01", "0.001", "1")]


@pytest.mark.parametrize("K, T, theta, d", CASES)
def test_first_order_orbits_are_the_closed_forms_and_only_the_slow_one_is_stable(K, T, theta, d):
    r = analysed(K, T, theta, d)
    hb, cycles = r["hb"], r["cycle"]
    assert len(hb) >= 2 and len(cycles) == len(hb)
    for m, (bal, orb) in enumerate(zip(hb, cycles)):
        h, peak = closed_form(*(float(sp_frac(x)) for x in (K, T, theta, d)), m)
        assert orb["half_period"] == pytest.approx(h, rel=1e-11)
        assert orb["amplitude"] == pytest.approx(peak, rel=1e-9)
        assert orb["pending_crossings"] == 2 * m
        assert orb["stable"] is (m == 0) and bal["stable"] is (m == 0)
        assert bal["criterion"].startswith("exact orbit: Poincare multipliers")
        # Loeb's test would call every branch stable: d arg L/dw = -T/(1 + w^2 T^2) - theta < 0
        assert bal["loeb"] > 0
    assert cycles[0]["multipliers_abs"] == []  # one state on the section: nothing to perturb
    assert all(max(c["multipliers_abs"]) > 1 for c in cycles[1:])
    text = AZ.render(r)
    assert "stable (exact orbit multipliers)" in text and "unstable (exact orbit multipliers)" in text


def sp_frac(x):
    from fractions import Fraction

    return Fraction(x)


def simulate(K, T, theta, d, x0, u0, queue, t_end):
    """Exact event-driven simulation of ``x' = (-x + K u)/T``, ``u(t) = -d sign(x(t - theta))``:
    events are the zero crossings of ``x`` (closed form) and the input switches they schedule
    ``theta`` later.  ``queue``: pending ``(time, new u)``.  Returns the crossing times."""
    t, x, u = 0.0, x0, u0
    queue = sorted(queue)
    crossings = []
    while t < t_end:
        # x(t + tau) = K u + (x - K u) e^{-tau/T} = 0 at tau = T ln(1 - x/(K u)) if x, K u differ in sign
        ku = K * u
        tau_c = T * math.log(1 - x / ku) if x * ku < 0 else math.inf
        t_s = queue[0][0] if queue else math.inf
        if t + tau_c < t_s:
            t_new = t + tau_c
            crossings.append(t_new)
            queue.append((t_new + theta, d if x > 0 else -d))  # x leaves the sign it had
            queue.sort()
            x, t = 0.0, t_new  # on the switching line; x leaves it towards K u
        else:
            x = ku + (x - ku) * math.exp(-(t_s - t) / T)
            t, u = t_s, queue.pop(0)[1]
    return crossings


def orbit_start(h, theta, d, m, shift):
    """The state just after the rising crossing at ``t = 0`` of the orbit with ``2 m`` pending
    crossings, the earliest pending one moved by ``shift``."""
    queue = [(theta - k * h, (-d if k % 2 == 0 else d)) for k in range(2 * m + 1)]
    queue[-1] = (queue[-1][0] + shift, queue[-1][1])
    return 1e-300, d, queue


@pytest.mark.parametrize("K, T, theta, d", CASES[:2])
def test_a_perturbed_fast_orbit_leaves_for_the_slow_one_which_attracts(K, T, theta, d):
    K, T, theta, d = (float(sp_frac(x)) for x in (K, T, theta, d))
    h_slow, _ = closed_form(K, T, theta, d, 0)
    h_fast, _ = closed_form(K, T, theta, d, 1)
    x0, u0, queue = orbit_start(h_fast, theta, d, 1, 1e-9 * h_fast)
    cr = simulate(K, T, theta, d, x0, u0, queue, 400 * h_fast + 60 * h_slow)
    halves = [b - a for a, b in zip(cr[:-1], cr[1:])]
    assert halves[0] == pytest.approx(h_fast, rel=1e-6)  # it starts on the fast orbit
    assert halves[-1] == pytest.approx(h_slow, rel=1e-9) and halves[-2] == pytest.approx(h_slow, rel=1e-9)
    x0, u0, queue = orbit_start(h_slow, theta, d, 0, 0.0)
    cr = simulate(K, T, theta, d, x0 + 1e-9, u0, queue, 40 * h_slow)
    halves = [b - a for a, b in zip(cr[:-1], cr[1:])]
    assert all(v == pytest.approx(h_slow, rel=1e-8) for v in halves)


def test_the_map_on_pending_crossings_reduces_to_the_generic_saltation_map_without_them():
    """On the slow branch (no pending crossing) the multipliers equal those of the generic
    switching solver with a fixed time event (:mod:`dsm_symbolic.analysis.orbits.switching`)."""
    from pathlib import Path

    from dsm_symbolic.analysis.orbits.switching import Segment, _loop, symmetric_orbit

    m = MF.load_model(Path(__file__).resolve().parent.parent / "examples" / "relay_delay.toml")
    r = AZ.analyze(m)
    (slow,) = [c for c in r["cycle"] if c["pending_crossings"] == 0]
    A, B, C, Cx = AZ.numeric_matrices(m)
    loop = _loop(A, B, C, Cx, 1.0)
    th = 0.002
    segs = [Segment(-1.0, ("time", th), [(loop.C, 0.0, 1)]),
            Segment(1.0, ("state", loop.C, 0.0), [(loop.C, 0.0, 1)])]
    generic = symmetric_orbit(loop, segs, [[slow["half_period"] - th]])
    assert generic["half_period"] == pytest.approx(slow["half_period"], rel=1e-12)
    assert generic["multipliers_abs"] == pytest.approx(slow["multipliers_abs"], rel=1e-8)
    assert [c["stable"] for c in r["cycle"]] == [True] + [False] * (len(r["cycle"]) - 1)


TEXTBOOK = """
[model]
name = "textbook relay loop with delay"
[loop]
transfer_function = '\\frac{{1}}{{s(s+1)(s+2)}}'
delay = "{theta}"
[nonlinearity]
kind = "relay"
"""


@pytest.mark.parametrize("theta", ["1/2000", "1/1000000000"])
def test_small_delays_label_the_slow_balance_stable_and_no_tiny_fast_one_stable(theta):
    r = AZ.analyze(MF.loads_model(TEXTBOOK.format(theta=theta)))
    slow, fast = r["hb"][0], r["hb"][1:]
    assert slow["frequency"] == pytest.approx(2**0.5, rel=2e-3)
    assert slow["stable"] is True and slow["criterion"].startswith("exact orbit")
    assert fast and all(h["amplitude"] < 1e-10 for h in fast)
    assert all(h["stable"] is not True for h in fast)
    (observed,) = [c for c in r["cycle"] if c["stable"]]
    assert observed["frequency"] == pytest.approx(slow["frequency"], rel=0.05)


@pytest.mark.parametrize("K, T, theta, d", CASES[:2])
def test_the_fast_orbit_departs_at_the_rate_of_its_largest_multiplier(K, T, theta, d):
    """A deviation ``e`` of the earliest pending crossing grows like ``|lambda|^k`` over ``k``
    half periods: three decades more of initial deviation cost ``ln 1000/ln |lambda|`` fewer
    half periods before the simulation leaves the orbit by ``1e-3`` of a half period."""
    lam = max(analysed(K, T, theta, d)["cycle"][1]["multipliers_abs"])
    K, T, theta, d = (float(sp_frac(x)) for x in (K, T, theta, d))
    h, _ = closed_form(K, T, theta, d, 1)

    def departure(shift):
        x0, u0, queue = orbit_start(h, theta, d, 1, shift)
        cr = simulate(K, T, theta, d, x0, u0, queue, 400 * h)
        halves = [b - a for a, b in zip(cr[:-1], cr[1:])]
        return next(i for i, v in enumerate(halves) if abs(v - h) > 1e-3 * h)

    k9, k12 = departure(1e-9 * h), departure(1e-12 * h)
    assert abs((k12 - k9) - math.log(1000) / math.log(lam)) <= 3
    assert 0.8 < k9 / (math.log(1e6) / math.log(lam)) < 1.1


CLAIMS_PAPER = r"""\documentclass{article}
\begin{document}
\begin{table}
\begin{tabular}{lcccc}
 & $\omega$ HB & $\hat\sigma$ HB & $\omega$ orbit & $\hat\sigma$ orbit \\
delay & 216.4 & 0.002468 & 205.1 & 0.002683 \\
\end{tabular}
\label{tab:d}
\end{table}
\end{document}
"""

CLAIMS_FILE = r"""
[symbols]
T = { assume = "positive", example = "0.01" }

[models.d]
loop = { transfer_function = '\frac{1}{s(T s + 1)}', delay = "0.002" }
nonlinearity = { kind = "relay" }

[[claims]]
id = "t"
kind = "table"
table = "tab:d"
rows = [ { row = 2, name = "d", model = "d" } ]
columns = [
  { column = 2, name = "w-hb", quantity = "hb_frequency" },
  { column = 3, name = "a-hb", quantity = "hb_amplitude" },
  { column = 4, name = "w-orbit", quantity = "orbit_frequency" },
  { column = 5, name = "a-orbit", quantity = "orbit_amplitude" },
]
"""


def test_table_cells_of_a_delayed_relay_take_the_one_stable_branch(tmp_path):
    """Three HB branches and three orbits; the cells are decided on the stable one (the
    numbers of examples/relay_delay.toml, the same loop)."""
    from dsm_symbolic.verdicts import registry as C
    from dsm_symbolic.reading.claimsfile.build import compile_file

    (tmp_path / "paper.tex").write_text(CLAIMS_PAPER)
    (tmp_path / "claims.toml").write_text(CLAIMS_FILE)
    reg, ctx = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml")
    got = {r.claim.id: str(r.verdict) for r in C.run(reg, ctx)}
    assert got == {"t:d:w-hb": "VERIFIED", "t:d:a-hb": "VERIFIED", "t:d:w-orbit": "VERIFIED",
                   "t:d:a-orbit": "VERIFIED"}


def test_other_kinds_with_a_delay_are_undecided_and_say_why():
    from pathlib import Path

    text = (Path(__file__).resolve().parent.parent / "examples" / "relay_hysteresis.toml").read_text()
    r = AZ.analyze(MF.loads_model(text.replace("[loop]", '[loop]\ndelay = "0.05"')))
    assert r["hb"] and all(h["stable"] is None and "Loeb's test is not a criterion" in h["criterion"]
                           for h in r["hb"])
    assert "stability undecided" in AZ.render(r) and "(Loeb)" not in AZ.render(r)


@pytest.mark.parametrize("value, message", [("-0.001", "values.theta: theta=-1/1000 must be positive"),
                                            ("0", "values.theta: theta=0 must be positive")])
def test_a_nonpositive_delay_is_a_one_line_error_with_exit_code_2(value, message, tmp_path, capsys):
    from dsm_symbolic.cli import main

    f = tmp_path / "m.toml"
    f.write_text(TEXTBOOK.format(theta="\\\\theta").replace("[loop]", '[symbols]\ntheta = "positive"\n'
                                                              '[values]\ntheta = "1/2000"\n[loop]'))
    rc = main(["analyze", str(f), "--set", f"theta={value}"])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and err.endswith(message) and "\n" not in err


def test_a_tiny_fast_orbit_agrees_with_a_60_digit_computation():
    """theta = 1e-9 on 1/(s (s+1) (s+2)): the first fast orbit (one pending crossing, sigma of
    order 1e-29) in floats against the same switching condition in mpmath at 60 digits
    (mpmath's expm of the augmented matrix, its LU solve and findroot)."""
    r = AZ.analyze(MF.loads_model(TEXTBOOK.format(theta="1/1000000000")))
    fast = r["cycle"][1]
    assert fast["pending_crossings"] == 1 and fast["stable"] is False
    assert r["hb"][1]["stable"] is False
    with mpmath.workdps(60):
        A = mpmath.matrix([[0, 1, 0, 0], [0, 0, 1, 0], [0, -2, -3, -1], [0, 0, 0, 0]])  # [[A, B], [0, 0]]
        th = mpmath.mpf(1) / 10**9

        def parts(t):
            E = mpmath.expm(A * t)
            return E[0:3, 0:3], E[0:3, 3]

        def sigma0(h):  # C w0 with w0 = -(I + E2 E1)^{-1} (-s E2 G1 + s G2), s = -1, phi = theta - h
            E1, G1 = parts(th - h)
            E2, G2 = parts(2 * h - th)
            return mpmath.lu_solve(mpmath.eye(3) + E2 * E1, -(E2 * G1 - G2))[0]

        h = mpmath.findroot(sigma0, mpmath.mpf(fast["half_period"]))
    assert fast["half_period"] == pytest.approx(float(h), rel=1e-13)
