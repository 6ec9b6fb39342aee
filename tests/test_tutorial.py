"""The tutorial notebook (docs/tutorial.ipynb) runs top to bottom in a fresh kernel and shows what
its text says: the loop composed, its transfer function, an identity VERIFIED and its mutant
REFUTED, an inequality proved, and the harmonic-balance figure drawn."""

from pathlib import Path

import nbformat
from nbclient import NotebookClient

NOTEBOOK = Path(__file__).resolve().parents[1] / "docs" / "tutorial.ipynb"


def _text(cell):
    out = []
    for o in cell.get("outputs", []):
        if o.get("output_type") == "stream":
            out.append(o["text"])
        elif "data" in o:
            out.append(o["data"].get("text/plain", ""))
    return "".join(out)


def test_the_tutorial_notebook_executes_and_reaches_every_result(tmp_path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbformat.validate(nb)
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert code and all(c.get("execution_count") for c in code), "a cell did not run"
    assert not [o for c in code for o in c.outputs if o.get("output_type") == "error"]
    text = "\n".join(_text(c) for c in code)
    assert "VERIFIED | exact" in text and "REFUTED | differs at" in text
    assert "VERIFIED | prover" in text
    assert "2*K*tau/pi" in text.replace(" ", ""), "the HB amplitude of eq. (12)"
    assert "Nyquist plots" in text, "the HB figure's caption"
    # the notebook is stored without outputs (the test's execution does not write it back)
    stored = nbformat.read(NOTEBOOK, as_version=4)
    assert all(not c.get("outputs") for c in stored.cells if c.cell_type == "code")
