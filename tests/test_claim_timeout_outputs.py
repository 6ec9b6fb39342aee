"""The commands that decide a paper's claims besides ``dsm check`` (``dsm table``, ``dsm latex``,
``dsm coq``) take its per-claim time budget: a claim out of time is UNDECIDED with the reason,
never waited out, and a bad budget is one line, exit 2."""

import json
from pathlib import Path

import pytest

from dsm_symbolic.cli import main

ROOT = Path(__file__).resolve().parents[1]
SMC = ROOT / "examples" / "papers" / "smc_third_order" / "paper.tex"


@pytest.mark.parametrize("cmd", [["table"], ["latex"], ["coq", "--export-only"]])
@pytest.mark.parametrize("bad", ["-1", "nan"])
def test_a_bad_budget_is_one_line(cmd, bad, capsys, tmp_path):
    extra = ["--out", str(tmp_path / "out")] if cmd[0] == "coq" else []
    assert main(cmd + [str(SMC), "--claim-timeout", bad] + extra) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "claim-timeout=" in err and "must be positive" in err


def test_a_table_cell_out_of_time_is_undecided_with_the_reason(capsys):
    assert main(["table", str(SMC), "--claim-timeout", "0.0001", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    cells = [c for t in doc["tables"] for row in t["rows"] for c in row["cells"].values()]
    assert cells and all(c["verdict"] == "UNDECIDED" and c["method"] == "out of time" for c in cells)
    assert all("time budget of 0.0001 s ran out" in c["why"] for c in cells)


def test_coq_export_of_claims_out_of_time_has_no_lemma(tmp_path, capsys):
    code = main(["coq", str(SMC), "--export-only", "--claim-timeout", "0.0001", "--out", str(tmp_path)])
    assert code == 0
    items = json.loads((tmp_path / "manifest.json").read_text())["items"]
    # a budget of 0.1 ms: the claims run out of time (one that finishes first, on a loaded
    # machine, may still be decided), and no claim out of time has a lemma
    undecided = [i for i in items.values() if (i["reason"] or "").startswith("UNDECIDED")]
    assert len(undecided) >= 0.8 * len(items), [i["reason"] for i in items.values()]
    assert not any(i["exportable"] for i in undecided)
