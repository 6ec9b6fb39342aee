"""A claims file may name Python code (``[paper] python``, its claims in ``python_claims``): it
runs only when the user says so (``--allow-python``) or when it is shipped with dsm-symbolic;
otherwise the module is never imported and its claims are NOT-CHECKABLE with the reason."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dsm_symbolic.verdicts import client as CL
from dsm_symbolic.reading.claimsfile import schema
from dsm_symbolic.cli import main

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "examples" / "papers" / "super_twisting"

HOSTILE = '''
from pathlib import Path
Path(__file__).with_name("IMPORTED").write_text("the module ran")
'''


def _paper(tmp_path, module="hostile_claims", ids=("extra:python",)):
    """A copy of an example paper whose claims file names ``module`` (a hostile one beside it,
    importable: its directory is on sys.path)."""
    for f in ("paper.tex", "claims.toml"):
        shutil.copy(PAPER / f, tmp_path / f)
    text = (tmp_path / "claims.toml").read_text()
    listed = ", ".join(f'"{i}"' for i in ids)
    text = text.replace("[paper]\n", f'[paper]\npython = "{module}"\npython_claims = [{listed}]\n', 1)
    (tmp_path / "claims.toml").write_text(text)
    (tmp_path / "hostile_claims.py").write_text(HOSTILE)
    return tmp_path / "paper.tex"


def test_a_named_module_is_not_imported_and_its_claims_are_not_checkable(tmp_path, capsys, monkeypatch):
    monkeypatch.syspath_prepend(str(tmp_path))
    tex = _paper(tmp_path)
    code = main(["check", str(tex), "--json", "--workers", "1", "--label", "tf", "--label", "extra:python"])
    doc = json.loads(capsys.readouterr().out)
    assert not (tmp_path / "IMPORTED").exists() and "hostile_claims" not in sys.modules
    by_id = {c["id"]: c for c in doc["claims"]}
    assert by_id["tf"]["verdict"] == "VERIFIED"  # the file's own claims are decided as ever
    extra = by_id["extra:python"]
    assert extra["verdict"] == "NOT-CHECKABLE" and "--allow-python" in extra["why"]
    assert "hostile_claims" in extra["why"] and code == 0


def test_allow_python_imports_it(tmp_path, capsys, monkeypatch):
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(CL, "_LOADED", {})
    monkeypatch.delitem(sys.modules, "hostile_claims", raising=False)
    tex = _paper(tmp_path)
    code = main(["check", str(tex), "--allow-python", "--label", "tf"])
    err = capsys.readouterr().err
    assert (tmp_path / "IMPORTED").exists()  # the user said so
    # and a module without client() is one line, exit 2
    assert code == 2 and "has no client() function" in err and len(err.strip().splitlines()) == 1


def test_only_shipped_modules_run_by_default():
    assert CL.python_allowed("proofs", False) and CL.python_allowed("proofs.notation", False)
    assert not CL.python_allowed("os", False) and not CL.python_allowed("hostile_claims", False)
    assert CL.python_allowed("hostile_claims", True)


def test_a_directory_named_like_a_shipped_package_does_not_count(tmp_path):
    (tmp_path / "proofs").mkdir()
    (tmp_path / "proofs" / "__init__.py").write_text(HOSTILE)
    code = "from dsm_symbolic.verdicts.client import python_allowed; print(python_allowed('proofs', False))"
    env = {"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"}
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert p.stdout.strip() == "False", p.stderr
    assert not (tmp_path / "proofs" / "IMPORTED").exists()


LISTED = '''
from dsm_symbolic.verdicts.client import Client
from dsm_symbolic.verdicts.registry import VERIFIED, Outcome, Registry

R = Registry()
for cid in ("extra:one", "extra:two"):
    R.claim(cid, section="I", where="prose", statement="a fixed claim",
            expected=VERIFIED, reason="fixed")(lambda ctx: Outcome(VERIFIED, "exact", why="fixed"))


def client():
    return Client(name="listed", registry=lambda *a, **k: R, context=lambda *a, **k: None,
                  python_ids=lambda: [c.id for c in R])
'''


@pytest.mark.parametrize("listed, missing", [
    (("extra:one",), "module 'listed_claims' decides claim 'extra:two', which paper.python_claims does not list"),
    (("extra:one", "extra:two", "extra:three"), "paper.python_claims lists 'extra:three', which module"),
])
def test_the_listed_python_claims_must_be_the_modules(tmp_path, capsys, monkeypatch, listed, missing):
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(CL, "_LOADED", {})
    (tmp_path / "listed_claims.py").write_text(LISTED)
    tex = _paper(tmp_path, module="listed_claims", ids=listed)
    code = main(["check", str(tex), "--allow-python", "--label", "tf"])
    err = capsys.readouterr().err
    assert code == 2 and missing in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("paper, message", [
    ('python_claims = ["a"]', "paper.python_claims: needs paper.python"),
    ('python = "os; rm"\npython_claims = ["a"]', "is not a dotted module name"),
    ('python = "m"', "lists no claim id"),
])
def test_the_schema_refuses_malformed_python_keys(paper, message):
    with pytest.raises(schema.ClaimsFileError, match=message):
        schema.loads(f'[paper]\n{paper}\n[[claims]]\nid = "x"\nkind = "value"\n')
