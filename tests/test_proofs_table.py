"""Table I recomputed: columns, readings of g, explanations, claims, spot checks."""

from fractions import Fraction

import pytest

from proofs.spot import spot_checks
from proofs.table import compute_table, table_sim_claims
from proofs.table import half_unit, rounds_to

#: Table I as printed (exact decimals, printed digits kept): what the reader must find in paper.tex
PAPER_TABLE_I = {
    "ssm-0.01": {"sigma-hb": "0.0064", "sigma-sim": "0.0068", "x-hb": "0.0064", "x-sim": "0.0068"},
    "ssm-0.1": {"sigma-hb": "0.0637", "sigma-sim": "0.0660", "x-hb": "0.0637", "x-sim": "0.0660"},
    "dsm-0.01": {"sigma-hb": "0.0029", "sigma-sim": "0.0029", "x-hb": "0.0031", "x-sim": "0.0032"},
    "dsm-0.1": {"sigma-hb": "0.0024", "sigma-sim": "0.0025", "x-hb": "0.0039", "x-sim": "0.0035"},
}


@pytest.fixture(scope="module")
def table():
    return compute_table()


def test_half_a_unit_in_the_last_printed_digit_is_exact():
    assert half_unit("0.0068") == Fraction(1, 20000)
    assert half_unit("0.0660") == Fraction(1, 20000)  # four printed decimals, trailing zero included
    assert half_unit("0.125") == Fraction(1, 2000)
    assert rounds_to(0.006849, "0.0068") and not rounds_to(0.006851, "0.0068")
    assert rounds_to(0.06583, "0.0658") and not rounds_to(0.06583, "0.0660")


def test_every_scenario_has_all_columns(table):
    ids = {r.scenario for r in table.main_rows()}
    assert ids == set(PAPER_TABLE_I)
    for r in table.main_rows():
        for part in (r.formula, r.hb, r.orbit, r.sim):
            assert part["amplitude_sigma"] > 0 and part["amplitude_x"] > 0
        assert set(r.deviation_percent) >= {"sigma-sim/orbit", "x-sim/orbit", "sigma-hb/formula", "x-hb/formula"}


def test_exact_orbit_column_agrees_with_the_event_driven_simulation(table):
    for r in table.rows:
        assert r.sim["steady_state"]
        assert max(r.orbit_sim_rel.values()) < 1e-6, r.scenario


def test_the_papers_hb_column_is_the_limit_formula(table):
    for r in table.main_rows():
        assert rounds_to(r.formula["amplitude_sigma"], r.paper["sigma-hb"])
        assert rounds_to(r.formula["amplitude_x"], r.paper["x-hb"])


def test_the_printed_g_of_39_6_is_the_reading_the_sim_cells_support(table):
    assert table.supported_reading == "g=39.6"
    rd = table.readings
    assert rd["g=39.6"]["rms_percent"] < rd["g=-0.98f"]["rms_percent"] < rd["g=0.98f"]["rms_percent"]
    assert rd["g=0.98f"]["cells_reproduced"] == 0


def test_an_euler_step_of_1e_4_reproduces_both_static_sim_rows(table):
    assert "euler dt=0.0001" in table.joint_fixed_step["static"]
    assert table.joint_fixed_step["dynamic"] == []


def test_claims_decide_each_sim_cell_from_its_numbers(table):
    claims = table_sim_claims(table)
    assert [c["id"] for c in claims] == [f"table1:{s}:{c}" for s in PAPER_TABLE_I for c in ("sigma-sim", "x-sim")]
    for c in claims:
        within = abs(Fraction(c["paper"]) - Fraction(c["exact"])) <= Fraction(c["abs_tol"])
        assert c["decision"] == ("VERIFIED" if within else "REFUTED")
        assert c["rel_tol"] == pytest.approx(c["abs_tol"] / c["paper_value"])
    verified = {c["id"] for c in claims if c["decision"] == "VERIFIED"}
    assert verified == {"table1:dsm-0.01:x-sim", "table1:dsm-0.1:sigma-sim"}
    inconsistent = {c["id"] for c in claims if not c["consistent"]}
    assert inconsistent == {"table1:dsm-0.1:x-sim"}


def test_every_unreproduced_cell_has_an_explanation_line(table):
    claims = table_sim_claims(table)
    for c in claims:
        if c["decision"] == "REFUTED":
            assert c["explanation"], c["id"]
    assert "nothing here explains it" in table.summary["table1:dsm-0.1:x-sim"]
    assert "limit" in table.summary["table1:dsm-0.01:sigma-sim"]
    assert "euler dt=0.0001" in table.summary["table1:ssm-0.01:sigma-sim"]


def test_table_json_and_text(table):
    import json

    d = table.to_json()
    json.dumps(d, allow_nan=False)
    assert d["supported_reading"] == "g=39.6" and len(d["claims"]) == 8
    text = table.render_text()
    for sid in PAPER_TABLE_I:
        assert sid in text


def test_spot_checks_all_pass():
    checks = spot_checks()
    assert len(checks) >= 30
    failed = [c.id for c in checks if not c.passed]
    assert failed == []
    for c in checks:
        assert c.rel_error <= c.tolerance
        assert c.tolerance in (1e-10, 1e-6)
    ids = {c.id for c in checks}
    assert "spot:dsm-0.01:limit-amplitude-x" in ids and "spot:ssm-0.1:orbit-vs-sim-amplitude-sigma" in ids


def test_the_printed_values_are_read_from_the_papers_latex_and_match_the_built_in_copy(table):
    from proofs.table import PAPER_TEX, read_paper_table

    assert PAPER_TEX.exists()
    assert read_paper_table() == PAPER_TABLE_I
    assert table.settings["paper_values"].startswith("paper/paper.tex")
    assert table.row("ssm-0.1").paper["sigma-sim"] == "0.0660"  # the trailing zero is a printed digit


def test_the_hb_cells_are_exact_values_at_the_rows_numbers(paper_results):
    # the DSM loop's frequency has no closed form the declarations settle symbolically (the sign
    # of a root depends on f, g, l, tau); at a row's numbers it is an exact algebraic number,
    # enclosed by arb against the printed digits, not a floating-point HB solution
    cells = {k: r for k, r in paper_results.items() if k.startswith("table1:") and k.endswith("-hb")}
    assert len(cells) == 8
    for cid, r in cells.items():
        assert r.outcome.method == "exact HB value enclosed by arb vs printed digits", cid
        assert r.verdict is r.claim.expected
