"""``dsm simulate MODEL.toml``: the relay loop of any model file, its values from the file or
``--set``, its initial state from ``--x0`` or ``--state``; bad input is one line, exit 2."""

import json
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
DSM, SSM = str(EXAMPLES / "paper_dsm.toml"), str(EXAMPLES / "paper_ssm.toml")


def _json(capsys, argv):
    assert main(argv + ["--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_the_event_driven_run_ends_on_the_exact_orbit_of_the_model(capsys):
    # the exact symmetric orbit of the same file (dsm cycle) is what a long event run settles on
    assert main(["cycle", SSM, "--json"]) == 0
    orbit = json.loads(capsys.readouterr().out)["cycle"][0]
    d = _json(capsys, ["simulate", SSM, "--t-end", "3"])
    assert d["status"] == "ok" and d["steady_state"] is True
    assert d["frequency"] == pytest.approx(orbit["frequency"], rel=1e-6)
    assert d["amplitude_sigma"] == pytest.approx(orbit["amplitude"], rel=1e-6)
    assert d["model"]["name"] == "paper SSM" and d["values"] == {"K": "1", "tau": "1/100"}


def test_set_changes_the_loop_and_the_initial_state_follows_the_rule(capsys):
    base = _json(capsys, ["simulate", SSM, "--t-end", "3"])
    slow = _json(capsys, ["simulate", SSM, "--t-end", "30", "--set", "tau=1/10"])
    # the SSM's orbit frequency scales as 1/tau: ten times slower, ten times the amplitude
    assert slow["frequency"] == pytest.approx(base["frequency"] / 10, rel=1e-6)
    assert slow["amplitude_sigma"] == pytest.approx(10 * base["amplitude_sigma"], rel=1e-6)
    # the plant's output and the dynamic manifold's z at x0, the actuator at rest
    dyn = _json(capsys, ["simulate", DSM, "--t-end", "0.5", "--x0", "0.25"])
    assert sorted(dyn["initial_state"]) == [0.0, 0.0, 0.25, 0.25]
    # a plant of two states starts at position x0, at rest (the least-norm state with x = x0)
    double = _json(capsys, ["simulate", str(EXAMPLES / "double_integrator.toml"), "--t-end", "0.5", "--x0", "0.3"])
    assert double["initial_state"] == [0.3, 0.0, 0.0, 0.0]
    given = _json(capsys, ["simulate", SSM, "--t-end", "0.5", "--state", "0.2,0,0"])
    assert given["initial_state"] == [0.2, 0.0, 0.0]


def test_a_loop_model_starts_from_the_least_norm_state_with_the_given_output(capsys):
    d = _json(capsys, ["simulate", str(EXAMPLES / "textbook_relay.toml"), "--t-end", "60", "--x0", "1"])
    assert d["status"] == "ok" and d["steady_state"] is True
    assert d["frequency"] == pytest.approx(1.380594869, rel=1e-5)  # the orbit dsm cycle gives


@pytest.mark.parametrize("argv, words", [
    (["simulate", "absent.toml"], ["absent.toml", "cannot read"]),
    (["simulate", SSM, "--t-end", "0"], ["t_end=0.0"]),
    (["simulate", SSM, "--set", "tau=-1"], ["tau=-1"]),
    (["simulate", SSM, "--set", "tau"], ["--set", "NAME=VALUE"]),
    (["simulate", SSM, "--state", "1,2"], ["--state='1,2'", "3 states"]),
    (["simulate", SSM, "--state", "a,b,c"], ["--state='a,b,c'"]),
    (["simulate", SSM, "--x0", "nan"], ["--x0=nan"]),
    (["simulate", str(EXAMPLES / "saturation.toml")], ["kind='saturation'", "ideal relay"]),
    (["simulate", str(EXAMPLES / "relay_delay.toml")], ["delay=1/500"]),
])
def test_bad_input_is_one_line_naming_it(capsys, argv, words):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("dsm simulate: error:")
    for w in words:
        assert w in err
