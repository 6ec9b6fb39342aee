"""``dsm hb|cycle|simulate|table`` through the command-line entry point."""

import json
import math

from pathlib import Path

import pytest

from dsm_symbolic.cli import main

SSM = str(Path(__file__).resolve().parents[1] / "examples" / "paper_ssm.toml")


def _json(capsys, argv):
    rc = main(argv + ["--json"])
    out = capsys.readouterr().out
    data = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-finite number {c} in the output"))
    return rc, data


def test_hb_json_reports_the_paper_example_and_the_limit(capsys):
    rc, d = _json(capsys, ["hb"])
    assert rc == 0
    assert d["parameters"] == {"K": 1.0, "f": -40.0, "g": 39.6, "h": -1.0, "l": 1.0, "tau": 0.01}
    for key in ("frequency", "period", "amplitude_sigma", "amplitude_x", "limit", "convention"):
        assert key in d
    assert d["period"] == pytest.approx(2 * math.pi / d["frequency"])
    assert d["limit"]["amplitude_sigma"] == pytest.approx(4 * 0.01 / (math.pi * 4.32), rel=1e-12)


def test_hb_static_has_the_closed_form_and_no_limit(capsys):
    rc, d = _json(capsys, ["hb", "--manifold", "static", "--tau", "0.1"])
    assert rc == 0 and "limit" not in d
    assert d["amplitude_sigma"] == pytest.approx(0.2 / math.pi, rel=1e-12)


def test_cycle_json_has_stability_and_multipliers(capsys):
    rc, d = _json(capsys, ["cycle", "--tau", "0.1"])
    assert rc == 0
    assert d["stable"] is True and len(d["multipliers"]) == 3
    assert d["frequency"] == pytest.approx(28.9327354270793, rel=1e-9)


def test_simulate_json_has_the_measured_amplitudes(capsys):
    rc, d = _json(capsys, ["simulate", SSM, "--t-end", "2"])
    assert rc == 0
    for key in ("frequency", "period", "amplitude_sigma", "amplitude_x", "fundamental_sigma", "status"):
        assert key in d
    rc, e = _json(capsys, ["simulate", SSM, "--t-end", "2", "--method", "euler", "--dt", "1e-4"])
    assert rc == 0 and e["amplitude_sigma"] > d["amplitude_sigma"]


def test_table_text_and_json(capsys, monkeypatch):
    # both outputs are written from one computation of the table (the second command would
    # recompute the same deterministic table): the text and the JSON paths of `dsm table` run
    import dataclasses
    import functools

    from dsm_symbolic.verdicts import client as CL

    once = dataclasses.replace(CL.default_client(), table=functools.cache(CL.default_client().table))
    monkeypatch.setattr(CL, "default_client", lambda: once)
    assert main(["table", "proofs/paper/paper.tex"]) == 0
    text = capsys.readouterr().out
    assert "supported" in text and "ssm-0.01" in text
    rc, d = _json(capsys, ["table", "proofs/paper/paper.tex"])
    assert rc == 0 and d["supported_reading"] == "g=39.6"


@pytest.mark.parametrize("argv,match", [
    (["hb", "--tau", "0"], "tau"),
    (["cycle", "--tau", "-0.01"], "tau"),
    (["hb", "--K", "0"], "K"),
    (["cycle", "--l", "0"], "l=0"),
    (["simulate", SSM, "--method", "euler"], "dt"),
    (["hb", "--g", "nan"], "g=nan"),
    (["simulate", SSM, "--t-end", "-1"], "t_end"),
])
def test_bad_input_exits_2_with_one_line(capsys, argv, match):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and match in err and err.startswith(f"dsm {argv[0]}: error:")


def test_limit_formulas_outside_their_domain_are_marked_not_applicable(capsys):
    # f tau = 2 >= 1/2: sqrt(1 - 2 f tau) is not real; the finite-parameter HB still stands
    rc, d = _json(capsys, ["hb", "--f", "200", "--g", "0"])
    assert rc == 0 and d["limit"]["applicable"] is False and "f*tau" in d["limit"]["reason"]
    assert d["frequency"] > 0


def test_a_loop_without_oscillation_is_an_error_not_nan(capsys, monkeypatch):
    # the dynamic loop with h = 0, l = 1 is the static one; make it a first-order loop instead by
    # asking the command for a loop without any crossing: K > 0 but sigma = x with a pure
    # integrator and no actuator cannot be built from the CLI, so patch the loop builder.
    import numpy as np

    from dsm_symbolic.commands import cycle, hb

    loop = (np.array([[-1.0]]), np.array([[-1.0]]), np.array([[1.0]]), np.array([[1.0]]))
    monkeypatch.setattr(hb, "loop_arrays", lambda args: loop)
    monkeypatch.setattr(cycle, "loop_arrays", lambda args: loop)
    assert main(["hb"]) == 2
    err = capsys.readouterr().err
    assert "no harmonic-balance solution" in err and "nan" not in err.lower()
    assert main(["cycle"]) == 2
    err = capsys.readouterr().err
    assert "no periodic orbit" in err


def test_quiet_prints_nothing(capsys):
    assert main(["cycle", "--quiet"]) == 0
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
