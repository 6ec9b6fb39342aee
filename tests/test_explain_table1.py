"""`dsm explain` on the six Table I Sim cells that the exact relay orbits refute."""

from fractions import Fraction
from pathlib import Path

import pytest

from dsm_symbolic.cli import main
from dsm_symbolic.analysis.orbits.explain import explain, half_unit

REFUTED = ("table1:ssm-0.01:sigma-sim", "table1:ssm-0.01:x-sim", "table1:ssm-0.1:sigma-sim",
           "table1:ssm-0.1:x-sim", "table1:dsm-0.01:sigma-sim", "table1:dsm-0.1:x-sim")
SSM = REFUTED[:4]
EULER_1E4 = "integrator: euler, dt = 0.0001, relay held over the step"


PAPER = str(Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex")


@pytest.fixture(scope="module")
def results():
    from dsm_symbolic.commands.explain import paper_setups
    from dsm_symbolic.reading.claimsfile.paper import for_paper

    (cells, scenarios, space), = paper_setups(for_paper(PAPER))  # the claims file's table1-sim declaration
    return explain(cells, scenarios, space, claim_ids=list(REFUTED), limit=1000)


@pytest.mark.parametrize("cid", REFUTED)
def test_each_refuted_cell_gets_ranked_hypotheses_or_none_in_the_space(results, cid):
    r = results[cid]
    assert r["stated"]["reproduces"] is False  # the exact orbit does not give the printed digits
    if not r["hypotheses"]:
        assert r["verdict"].startswith("none in the space")
        return
    n = [len(h["changes"]) for h in r["hypotheses"]]
    assert n == sorted(n) and n[0] >= 1
    for h in r["hypotheses"]:
        assert set(h) >= {"changes", "signal", "parameters", "integrator", "step", "measure", "value", "reproduces"}
        assert abs(Fraction(r["printed"]) - Fraction(h["value"])) <= half_unit(r["printed"])
        assert cid in h["reproduces"]


@pytest.mark.parametrize("cid", SSM)
def test_the_ssm_rows_are_reproduced_first_by_euler_with_the_relay_held_over_1e_4(results, cid):
    top = results[cid]["hypotheses"][0]
    assert top["changes"] == [EULER_1E4]
    assert top["step"] == {"dt": 1e-4} and top["measure"] == "peak" and top["window"] == "steady state"
    assert set(SSM) <= set(top["reproduces"])  # one change explains both SSM rows


def test_the_dsm_tau_0_1_x_cell_is_measured_against_the_exact_orbit_0_00431(results):
    r = results["table1:dsm-0.1:x-sim"]
    assert r["printed"] == "0.0035"
    assert r["stated"]["value"] == pytest.approx(0.004310, abs=5e-7)


def test_explain_names_an_unknown_claim_in_one_line_and_exits_2(capsys):
    assert main(["explain", PAPER, "table1:nope:x-sim"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "table1:nope:x-sim" in err[0]


def test_explain_refuses_a_claim_that_is_not_a_simulated_cell(capsys):
    assert main(["explain", PAPER, "table1:ssm-0.01:sigma-hb"]) == 2
    assert "not a simulated table cell" in capsys.readouterr().err
    assert main(["explain", PAPER, "eq:system"]) == 2
