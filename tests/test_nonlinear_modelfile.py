"""Model files with the new kinds: every bad key is a one-line error, the CLI exits 2, and
``dsm analyze --json`` on the super-twisting and twisting examples gives the numbers of the
HB equation solved independently (mpmath on the complex equation written out here)."""

import json
from pathlib import Path

import mpmath
import pytest
from _example_models import analysis

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.analysis import analyze as AZ
from dsm_symbolic.errors import DsmError, ModelError

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

LOOP = """
[loop]
transfer_function = "{tf}"
{extra}
[nonlinearity]
{nl}
"""


def load(nl, tf="\\\\frac{1}{s (s + 1)^2}", extra=""):
    return MF.loads_model(LOOP.format(tf=tf, extra=extra, nl=nl), source="m.toml")


@pytest.mark.parametrize("nl,match", [
    ('kind = "super_twisting"\nk1 = 1', "missing key k2"),
    ('kind = "super_twisting"\nk1 = 1\nk2 = -1', "k2=-1 must be positive"),
    ('kind = "super_twisting"\nk1 = 1\nk2 = 1\namplitude = 2', "unknown key nonlinearity.amplitude"),
    ('kind = "super_twisting"\nk1 = 1\nk2 = 1\nk3 = 1', "unknown key nonlinearity.k3"),
    ('kind = "twisting"\nc1 = 1\nc2 = 2', "twisting needs c1 > c2 > 0"),
    ('kind = "twisting"\nc1 = 2', "missing key c2"),
    ('kind = "power_relay"\nexponent = 1', "exponent=1 must be below 1"),
    ('kind = "power_relay"\nexponent = "0"', "exponent=0 must be positive"),
    ('kind = "power_relay"', "missing key exponent"),
    ('kind = "dead_zone_relay"\ndead_zone = "-0.1"', "dead_zone=-1/10 must be positive"),
    ('kind = "dead_zone_relay"\nhysteresis = 1', "unknown key nonlinearity.hysteresis"),
    ('kind = "dead_zone_relay"\ndead_zone = "x"', "unknown symbol x"),
    ('kind = "supertwisting"', "unknown kind 'supertwisting'"),
])
def test_bad_nonlinearity_keys_are_one_line_errors_naming_the_key(nl, match):
    with pytest.raises(DsmError, match=match) as exc:
        load(nl)
    assert "\n" not in str(exc.value)


def test_twisting_through_relative_degree_one_is_refused_with_the_reason():
    with pytest.raises(ModelError, match="relative degree >= 2, got 1"):
        load('kind = "twisting"\nc1 = 2\nc2 = 1', tf="\\\\frac{1}{s + 1}")


@pytest.mark.parametrize("extra,nl,match", [
    ('delay = "-0.1"', 'kind = "relay"', "delay=-1/10 must be nonnegative"),
    ('delay = "0.1"', 'kind = "super_twisting"\nk1 = 1\nk2 = 1', "not supported"),
    ('delay = "q"', 'kind = "relay"', "loop.delay: unknown symbol q"),
    ('delay = [1]', 'kind = "relay"', "expected a string or a number"),
])
def test_bad_delays_are_one_line_errors(extra, nl, match):
    with pytest.raises(DsmError, match=match):
        load(nl, extra=extra)


def test_zero_delay_is_no_delay():
    assert load('kind = "relay"', extra='delay = 0').delay is None


def test_cli_exits_2_on_a_bad_kind_key(tmp_path, capsys):
    from dsm_symbolic.cli import main

    p = tmp_path / "bad.toml"
    p.write_text(LOOP.format(tf="\\\\frac{1}{s^2 (s + 1)}", extra="",
                             nl='kind = "twisting"\nc1 = 1\nc2 = 1'))
    assert main(["analyze", str(p)]) == 2
    err = capsys.readouterr().err
    assert "twisting needs c1 > c2" in err and len(err.strip().splitlines()) == 1


def test_public_names_are_importable_from_the_module_where_they_live():
    import importlib

    homes = {"dsm_symbolic.reading.modelfile.read": ("model_from_dict", "load_model", "loads_model", "Model"),
             "dsm_symbolic.reading.modelfile.grammar": ("parse_expression", "exact_number"),
             "dsm_symbolic.analysis.analyze": ("analyze", "render", "numeric_matrices"),
             "dsm_symbolic.analysis.describing.base": ("Nonlinearity",),
             "dsm_symbolic.analysis.orbits.pwl": ("hysteresis_cycle", "saturation_cycle"),
             "dsm_symbolic.analysis.hb.balance": ("hb_solutions",),
             "dsm_symbolic.analysis.stability.loop": ("stability",)}
    for mod, names in homes.items():
        m = importlib.import_module(mod)
        for name in names:
            assert getattr(m, name).__module__ == mod, (mod, name)
    nl = MF.load_model(EXAMPLES / "super_twisting.toml").nonlinearity
    N = complex(nl.describing_function(a=1, omega=2))
    assert N.imag == pytest.approx(-4 * 1.1 / (float(mpmath.pi) * 2), rel=1e-15)


# --------------------------------------------------------------------------- the two examples

KAPPA = 2 * mpmath.gamma(mpmath.mpf(5) / 4) / (mpmath.sqrt(mpmath.pi) * mpmath.gamma(mpmath.mpf(7) / 4))


def independent_hb(P, N, a0, w0):
    def eqs(a, w):
        r = P(1j * w) * N(a, w) + 1
        return [mpmath.re(r), mpmath.im(r)]

    with mpmath.workdps(30):
        a, w = mpmath.findroot(eqs, (mpmath.mpf(a0), mpmath.mpf(w0)))
    return float(w), float(a)


def cli_json(name, capsys):
    from dsm_symbolic.cli import main

    assert main(["analyze", str(EXAMPLES / name), "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_cli_json_on_super_twisting_prints_hb_closed_form_and_the_orbit(capsys):
    doc = cli_json("super_twisting.toml", capsys)
    (h,) = doc["hb"]
    w, a = independent_hb(lambda z: 1 / (z * (0.01 * z + 1) ** 2),
                          lambda a, w: 1.5 * KAPPA / mpmath.sqrt(a) - 1j * 4 * 1.1 / (mpmath.pi * a * w),
                          6e-4, 57)
    assert (h["frequency"], h["amplitude"]) == pytest.approx((w, a), rel=1e-12)
    assert "gamma(5/4)" in h["frequency_exact"] and "gamma(7/4)" in h["amplitude_exact"]
    (c,) = doc["cycle"]
    assert c["stable"] is True and c["frequency_error"] < 1e-6 * c["frequency"]
    # the true orbit is close to, and distinct from, the first-harmonic estimate
    assert c["frequency"] == pytest.approx(w, rel=0.02) and c["frequency"] != pytest.approx(w, rel=1e-4)
    assert doc["nonlinearity"]["depends_on_frequency"] is True


def test_cli_json_on_twisting_prints_hb_closed_form_and_the_exact_orbit(capsys):
    doc = cli_json("twisting.toml", capsys)
    (h,) = doc["hb"]
    w, a = independent_hb(lambda z: 1 / (z**2 * (0.01 * z + 1) ** 2),
                          lambda a, w: 4 * (2 + 1j) / (mpmath.pi * a), 5e-3, 23)
    assert (h["frequency"], h["amplitude"]) == pytest.approx((w, a), rel=1e-12)
    assert h["frequency_exact"] == "-200 + 100*sqrt(5)"
    (c,) = doc["cycle"]
    assert c["stable"] is True and len(c["multipliers_abs"]) == 3
    assert c["frequency"] == pytest.approx(w, rel=0.05)


@pytest.mark.parametrize("name", ["dead_zone_relay.toml", "power_relay.toml", "relay_delay.toml"])
def test_every_new_example_analyses_with_a_balance_and_an_orbit(name):
    _, r = analysis(name)  # analysed once per test process (tests/_example_models.py)
    assert r["hb"] and r["cycle"] and not r["cycle_note"]
    assert any(h["stable"] for h in r["hb"])
    text = AZ.render(r)
    assert "HB: w =" in text and "orbit" in text


@pytest.mark.parametrize("name", ["super_twisting.toml", "relay_delay.toml", "saturation.toml"])
def test_cli_figure_writes_a_png_with_the_nyquist_plot_and_the_orbit(name, tmp_path, capsys):
    from dsm_symbolic.cli import main

    out = tmp_path / "fig" / "nyquist.png"
    assert main(["analyze", str(EXAMPLES / name), "--figure", str(out), "--quiet"]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
