"""A missing decision procedure is one line naming the tool and how to install it (exit 2)."""

import sys

import pytest
import sympy as sp

from dsm_symbolic.cli import main
from dsm_symbolic.errors import ProverError
from dsm_symbolic.decision.prover.core import prove

x, y, z = sp.symbols("x y z", real=True)
STATEMENT = x**2 + y**2 + z**2 >= x * y + y * z + z * x


def test_qepcad_z3_and_cvc5_are_installed_where_the_tests_run():
    import shutil

    import cvc5  # noqa: F401 - the packages the pyproject names
    import z3  # noqa: F401

    assert shutil.which("qepcad"), "qepcad is not on PATH: apt-get install -y qepcad"


def test_qepcad_missing_from_path_is_one_line_naming_it_and_its_package(monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(ProverError) as exc:
        prove(STATEMENT, methods=("qepcad",))
    msg = str(exc.value)
    assert "qepcad" in msg and "apt-get install -y qepcad" in msg and "\n" not in msg


def test_z3_missing_is_one_line_naming_the_pip_package(monkeypatch):
    monkeypatch.setitem(sys.modules, "z3", None)  # import z3 raises ImportError
    with pytest.raises(ProverError) as exc:
        prove(STATEMENT, methods=("z3",))
    msg = str(exc.value)
    assert "z3-solver" in msg and "pip install" in msg and "\n" not in msg


def test_the_cli_asked_for_qepcad_without_it_exits_2_with_that_line(monkeypatch, tmp_path, capsys):
    monkeypatch.setenv("PATH", str(tmp_path))
    code = main(["prove", r"x^2 + y^2 + z^2 \ge x y + y z + z x", "--method", "qepcad"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and err[0].startswith("dsm prove: error:") and "apt-get install -y qepcad" in err[0]


def test_the_two_variable_methods_need_neither_tool(monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.setitem(sys.modules, "z3", None)
    assert prove(x**2 + y**2 >= 2 * x * y).verdict == "VERIFIED"


def test_a_qepcad_run_out_of_cells_is_repeated_with_more(monkeypatch, qepcad_runs):
    from dsm_symbolic.decision.prover import qepcad

    text = ("[ t ]\n(x,y,z)\n0\n(A x)(A y)(A z)[ x^4 y^2 + z^3 x - 3 x y z + 1 > 0 \\/ "
            "x^2 + y^2 + z^2 - 1 < 0 ].\nfinish\n")
    monkeypatch.setattr(qepcad, "CELL_LADDER", (20_000, 40_000, 2_000_000))
    status, formula, _ = qepcad.run_qepcad(text, cells=20_000)
    sizes = [cells for _, cells in qepcad_runs]
    # 20000 cells (QEPCAD's least) are too few for this sentence, 2M are plenty
    assert status == "ok" and formula == "FALSE"
    assert sizes[0] == 20_000 and sizes[-1] in (40_000, 2_000_000) and sizes == sorted(sizes)
    qepcad_runs.clear()
    assert qepcad.run_qepcad(text)[0] == "ok" and qepcad_runs == [(text, qepcad.CELLS)]  # enough at the default


@pytest.fixture
def qe_install(tmp_path, monkeypatch):
    """A QEPCAD installation directory (``$qe``) with its help text and Debian's rc file naming
    Singular, the user's cache under ``tmp_path``, Singular not asked for, no cached home."""
    from dsm_symbolic.decision.prover import qepcad

    qe = tmp_path / "qe"
    (qe / "bin").mkdir(parents=True)
    (qe / "bin" / "qepcad.help").write_text("help\n")
    (qe / "default.qepcadrc").write_text("SINGULAR /usr/bin\n")
    monkeypatch.setenv("qe", str(qe))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.delenv(qepcad.SINGULAR_ENV, raising=False)
    monkeypatch.setattr(qepcad, "_QE_HOMES", {})
    return qe


def test_qepcad_runs_without_singular_unless_asked(tmp_path, monkeypatch, qe_install):
    from dsm_symbolic.decision.prover import qepcad

    home = qepcad.qepcad_env()["qe"]
    assert home.startswith(str(tmp_path / "cache"))
    assert "SINGULAR" not in (tmp_path / home / "default.qepcadrc").read_text()
    assert (tmp_path / home / "bin" / "qepcad.help").read_text() == "help\n"
    monkeypatch.setenv(qepcad.SINGULAR_ENV, "1")
    assert qepcad.qepcad_env()["qe"] == str(qe_install)  # the installation's own setting


def test_qepcad_without_its_help_text_is_left_as_installed(tmp_path, monkeypatch, qe_install):
    from dsm_symbolic.decision.prover import qepcad

    monkeypatch.setenv("qe", str(tmp_path / "nowhere"))
    assert qepcad.qepcad_env()["qe"] == str(tmp_path / "nowhere")


def test_a_qepcad_home_open_to_others_is_not_used(tmp_path, monkeypatch, qe_install):
    from dsm_symbolic.decision.prover import qepcad

    home = qepcad.qepcad_env()["qe"]
    (tmp_path / home).chmod(0o777)  # another user could replace its rc file
    qepcad._QE_HOMES.clear()
    assert qepcad.qepcad_env()["qe"] == str(qe_install)


def test_without_a_home_directory_qepcad_runs_as_installed(tmp_path, monkeypatch, qe_install):
    from dsm_symbolic.decision.prover import qepcad

    monkeypatch.setenv("XDG_CACHE_HOME", "relative/cache")
    monkeypatch.chdir(tmp_path)
    assert qepcad.qepcad_env()["qe"] == str(qe_install)
    assert not (tmp_path / "relative").exists()
