"""``dsm hb MODEL.toml`` and ``dsm cycle MODEL.toml``: the harmonic balance and the periodic orbit
of any loop a model file describes, the same numbers as ``dsm analyze`` gives for it."""

import json
from pathlib import Path

import pytest

from dsm_symbolic.analysis.analyze import analyze
from dsm_symbolic.cli import main
from dsm_symbolic.reading.modelfile.read import load_model

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.mark.parametrize("part", ["hb", "cycle"])
def test_a_model_files_part_is_the_analysis_of_that_loop(part, capsys):
    path = EXAMPLES / "relay_hysteresis.toml"
    assert main([part, str(path), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    want = analyze(load_model(str(path)), orbit=part == "cycle")[part]
    assert got["command"] == part and got[part] and len(got[part]) == len(want)
    for g, w in zip(got[part], want):
        assert g["frequency"] == pytest.approx(w["frequency"], rel=1e-12)
        assert g["amplitude"] == pytest.approx(w["amplitude"], rel=1e-12)


def test_set_overrides_a_value_of_the_model(capsys):
    path = str(EXAMPLES / "relay_hysteresis.toml")
    main(["hb", path, "--json"])
    base = json.loads(capsys.readouterr().out)["hb"][0]["amplitude"]
    name = next(iter(load_model(path).values)).name
    value = load_model(path).values[next(iter(load_model(path).values))]
    main(["hb", path, "--json", "--set", f"{name}={2 * value}"])
    assert json.loads(capsys.readouterr().out)["hb"][0]["amplitude"] != base


def test_an_option_of_no_model_is_a_usage_error_that_names_it_and_shows_set(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["cycle", str(EXAMPLES / "relay_hysteresis.toml"), "--tau", "0.1"])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and len(err.strip().splitlines()) == 1
    assert err.startswith("dsm cycle: error: unrecognized arguments: --tau 0.1") and "--set" in err
