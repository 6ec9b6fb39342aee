"""The library knows no paper: a paper reaches the commands only through its client."""

import ast
import re
from pathlib import Path

import pytest

from dsm_symbolic.verdicts import client as CL
from dsm_symbolic.cli import main

LIBRARY = Path(__file__).resolve().parents[1] / "dsm_symbolic"


def _sources():
    return sorted(LIBRARY.rglob("*.py"))


def test_no_library_module_imports_the_first_paper_and_only_the_loader_imports_a_client():
    offenders = []
    for path in _sources():
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module or ""]
            if any(n == "proofs" or n.startswith("proofs.") for n in names):
                offenders.append(str(path.relative_to(LIBRARY)))
    assert offenders == []
    loaders = [str(p.relative_to(LIBRARY)) for p in _sources() if "import_module(module" in p.read_text()]
    assert loaders == ["verdicts/client.py"]


def test_no_label_claim_id_or_anchor_of_the_first_paper_occurs_in_the_library():
    from proofs import load
    from _anchors import PAPER_ANCHORS

    reg = load()
    names = {c.id for c in reg} | {c.label for c in reg if c.label} | set(PAPER_ANCHORS)
    names |= {"tab:compare_magnitudes", "remark2", "39.6", "ftilde", "gtilde"}
    text = {str(p.relative_to(LIBRARY)): p.read_text() for p in _sources()}
    # the plain substring test first: the pattern (a look-behind before the name) gives the
    # regex engine no literal to skip to, so it would try every offset of every file
    found = sorted((n, f) for n in names for f, t in text.items()
                   if n in t and re.search(r"(?<![\w:])" + re.escape(n) + r"(?![\w:])", t))
    assert found == []


def test_no_command_asks_for_a_default_client():
    assert not hasattr(CL, "default_client") and not hasattr(CL, "DEFAULT_CLIENT")
    assert [str(p.relative_to(LIBRARY)) for p in _sources() if "DSM_CLIENT" in p.read_text()] == []


def test_a_missing_client_module_is_an_error_naming_it(monkeypatch):
    monkeypatch.setattr(CL, "_LOADED", {})
    with pytest.raises(CL.ClientError, match="client module 'no_such_client_module' is not installed"):
        CL.load_client("no_such_client_module")


def test_a_module_without_a_client_function_is_rejected(monkeypatch):
    monkeypatch.setattr(CL, "_LOADED", {})
    with pytest.raises(CL.ClientError, match="has no client"):
        CL.load_client("json")


def test_dsm_table_without_a_paper_is_a_one_line_usage_error(capsys):
    # the table is a paper's (its claims file's table claims)
    assert main(["table"]) == 2
    err = capsys.readouterr().err
    assert err.strip() == "dsm table: error: give the paper: dsm table PAPER.tex [--claims FILE.toml]"


def test_another_client_runs_its_own_claims(monkeypatch, tmp_path):
    import argparse
    import json

    from dsm_symbolic.commands.proofs import run_with_context

    monkeypatch.setattr(CL, "_LOADED", {})
    out = tmp_path / "r.json"
    client = CL.load_client("_samples")
    args = argparse.Namespace(json=False, quiet=True, out=str(out), workers=1)
    assert run_with_context(client.context, args, source=client.source, client=client) == 0
    from _samples import sample_registry

    ids = [c["id"] for c in json.loads(out.read_text())["claims"]]
    assert ids == [c.id for c in sample_registry(extra=True)] and "sample:extra" in ids


def test_a_reader_that_stops_early_gets_no_traceback_and_the_sigpipe_status():
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[1]
    p = subprocess.Popen([sys.executable, "-m", "dsm_symbolic.cli", "lint", "--json",
                          str(root / "examples" / "papers" / "smc_third_order" / "paper.tex")],
                         cwd=root, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()  # like `| head -0`: the JSON (about 10 kB) meets a closed pipe
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 141
    assert "Traceback" not in err and "BrokenPipe" not in err
