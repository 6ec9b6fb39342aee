"""``dsm hb|cycle|simulate MODEL.toml`` and ``dsm table PAPER`` through the command-line entry point."""

import json
import math

from pathlib import Path

import pytest

from dsm_symbolic.cli import main

ROOT = Path(__file__).resolve().parents[1]
#: the first paper's two loops, as model files
SSM, DSM = str(ROOT / "examples" / "paper_ssm.toml"), str(ROOT / "examples" / "paper_dsm.toml")


def _json(capsys, argv):
    rc = main(argv + ["--json"])
    out = capsys.readouterr().out
    data = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-finite number {c} in the output"))
    return rc, data


def test_hb_of_the_dsm_model_file_is_the_numeric_layers_harmonic_balance(capsys):
    from _example_models import paper_arrays

    from dsm_symbolic.analysis.hb.numeric import harmonic_balance

    rc, d = _json(capsys, ["hb", DSM])
    assert rc == 0 and d["command"] == "hb" and d["model"]["source"] == DSM
    assert d["model"]["values"] == {"K": "1", "f": "-40", "g": "198/5", "h": "-1", "l": "1", "tau": "1/100"}
    (h,) = d["hb"]
    (sol,) = harmonic_balance(*paper_arrays("dynamic"))  # the same loop by the float route
    assert h["frequency"] == pytest.approx(sol.frequency, rel=1e-10)
    assert h["amplitude"] == pytest.approx(sol.amplitude_sigma, rel=1e-10)
    assert h["amplitude_x"] == pytest.approx(sol.amplitude_x, rel=1e-10)
    assert h["stable"] is sol.stable is True


def test_hb_of_the_ssm_model_file_with_set_has_the_closed_form(capsys):
    # the static manifold's closed forms (the test's oracle): w = 1/tau, sigma_hat = 2 K tau/pi
    rc, d = _json(capsys, ["hb", SSM, "--set", "tau=1/10", "--set", "K=3"])
    assert rc == 0 and d["model"]["values"] == {"K": "3", "tau": "1/10"}
    (h,) = d["hb"]
    assert h["frequency"] == pytest.approx(10, rel=1e-12)
    assert h["amplitude"] == pytest.approx(2 * 3 * 0.1 / math.pi, rel=1e-12)


def test_cycle_json_has_stability_and_multipliers(capsys):
    rc, d = _json(capsys, ["cycle", DSM, "--set", "tau=0.1"])
    assert rc == 0
    (c,) = d["cycle"]
    assert c["stable"] is True and len(c["multipliers_abs"]) == 3
    assert c["frequency"] == pytest.approx(28.9327354270793, rel=1e-9)


def test_simulate_json_has_the_measured_amplitudes(capsys):
    rc, d = _json(capsys, ["simulate", SSM, "--t-end", "2"])
    assert rc == 0
    for key in ("frequency", "period", "amplitude_sigma", "amplitude_x", "fundamental_sigma", "status"):
        assert key in d
    rc, e = _json(capsys, ["simulate", SSM, "--t-end", "2", "--method", "euler", "--dt", "1e-4"])
    assert rc == 0 and e["amplitude_sigma"] > d["amplitude_sigma"]


def test_table_text_and_json(capsys):
    # the first paper's Table I from its claims file, as text and as JSON: the printed cells
    # against the recomputed ones, and the reading of g the simulated cells support
    assert main(["table", "proofs/paper/paper.tex"]) == 0
    text = capsys.readouterr().out
    assert "supported" in text and "ssm-0.01" in text and "16 cells, 16 as expected" in text
    rc, d = _json(capsys, ["table", "proofs/paper/paper.tex"])
    assert rc == 0 and d["cells"] == d["as_expected"] == 16
    (supported,) = [r for r in d["readings"]["g"] if r["supported"]]
    assert supported["value"] == "39.6"


@pytest.mark.parametrize("argv,match", [
    (["hb", SSM, "--set", "tau=0"], "tau=0"),
    (["cycle", SSM, "--set", "tau=-1/100"], "tau=-1/100"),
    (["hb", DSM, "--set", "K=0"], "K=0"),
    (["cycle", DSM, "--set", "l=0"], "l=0"),
    (["simulate", SSM, "--method", "euler"], "dt"),
    (["hb", DSM, "--set", "g=nan"], "'nan'"),
    (["simulate", SSM, "--t-end", "-1"], "t_end"),
])
def test_bad_input_exits_2_with_one_line(capsys, argv, match):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and match in err and err.startswith(f"dsm {argv[0]}: error:")


@pytest.mark.parametrize("command", ["hb", "cycle"])
def test_without_a_model_file_the_usage_error_asks_for_one(capsys, command):
    with pytest.raises(SystemExit) as exc:
        main([command])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and err.count("\n") == 1
    assert err.startswith(f"dsm {command}: error: the following arguments are required: MODEL.toml")
    assert f"dsm {command} examples/paper_dsm.toml" in err and (ROOT / "examples" / "paper_dsm.toml").is_file()


@pytest.mark.parametrize("option", ["--manifold=static", "--tau=0.1", "--K=2", "--f=-10", "--g=9", "--h=-1",
                                    "--l=1", "--waveform=8"])
@pytest.mark.parametrize("command", ["hb", "cycle"])
def test_an_option_of_the_old_paper_loop_is_a_usage_error_that_names_it(capsys, command, option):
    # with the model file and without it (then argparse takes the option's value for no file)
    for argv in ([command, DSM, option], [command, *option.split("=")]):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        err = capsys.readouterr().err
        assert exc.value.code == 2 and err.count("\n") == 1, argv
        assert f"unrecognized arguments: {option.split('=')[0]}" in err and "--set" in err, argv


def test_a_loop_without_oscillation_has_no_balance_and_no_orbit(capsys, tmp_path):
    # a first-order loop under the relay: Im G(iw) = 0 nowhere for w > 0, and no switching orbit
    model = tmp_path / "lag.toml"
    model.write_text('[model]\nname = "lag"\n\n[loop]\ntransfer_function = \'\\frac{1}{s + 1}\'\n\n'
                     '[nonlinearity]\nkind = "relay"\namplitude = "1"\n')
    rc, d = _json(capsys, ["hb", str(model)])
    assert rc == 1 and d["hb"] == []
    assert main(["hb", str(model)]) == 1
    assert "harmonic balance: no solution" in capsys.readouterr().out
    rc, d = _json(capsys, ["cycle", str(model)])
    assert rc == 0 and d["cycle"] == [] and "no periodic orbit" in d["cycle_note"]


def test_quiet_prints_nothing(capsys):
    assert main(["cycle", DSM, "--quiet"]) == 0
    assert capsys.readouterr().out == ""


def test_the_dsm_program_runs_one_blas_thread_and_a_larger_sympy_cache_unless_told_otherwise():
    """``entry`` (the ``dsm`` program) sets OpenBLAS to one thread before NumPy loads (a loop's
    matrices are a few rows: threads only compete for the cores) and SymPy's cache size before
    SymPy loads, and keeps a value the environment gives; no module the program imports at
    start loads NumPy or SymPy before that."""
    import os
    import subprocess
    import sys

    script = ("import sys, os\n"
              "import dsm_symbolic.cli as c\n"
              "assert 'numpy' not in sys.modules\n"
              "assert 'sympy' not in sys.modules\n"
              "c.main = lambda argv=None: print(os.environ.get('OPENBLAS_NUM_THREADS'), "
              "os.environ.get('MKL_NUM_THREADS'), os.environ.get('SYMPY_CACHE_SIZE')) or 0\n"
              "c.entry()\n")
    env = {k: v for k, v in os.environ.items()
           if k not in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "SYMPY_CACHE_SIZE")}
    out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["1", "1", "10000"]
    out = subprocess.run([sys.executable, "-c", script], env={**env, "OPENBLAS_NUM_THREADS": "4"},
                         capture_output=True, text=True)
    assert out.stdout.split() == ["4", "1", "10000"]
