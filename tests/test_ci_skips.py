"""Under CI a skipped test fails (tests/conftest.py), unless its reason names a tool CI cannot
have; outside CI a skip stays a skip.  Checked on a two-test suite run in a subprocess."""

import os
import subprocess
import sys
from pathlib import Path

CONFTEST = Path(__file__).with_name("conftest.py")

SUITE = '''
import pytest


def test_passes():
    assert True

def test_needs_a_tool():
    pytest.skip("SKIPPED LOUDLY: frobnicator is not installed")
'''


def _run(tmp_path, ci, allowed=()):
    d = tmp_path / ("ci" if ci else "local")
    d.mkdir()
    text = CONFTEST.read_text()
    if allowed:
        text = text.replace("CI_CANNOT_HAVE: tuple[str, ...] = ()", f"CI_CANNOT_HAVE = {tuple(allowed)!r}")
        assert f"CI_CANNOT_HAVE = {tuple(allowed)!r}" in text
    (d / "conftest.py").write_text(text)
    (d / "test_suite.py").write_text(SUITE)
    env = {k: v for k, v in os.environ.items() if k not in {"CI", "PYTEST_ADDOPTS", "PYTEST_XDIST_WORKER"}}
    if ci:
        env["CI"] = "true"
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "no:xdist", "-rs",
                           str(d)], cwd=d, env=env, capture_output=True, text=True, timeout=120)


def test_a_skip_outside_ci_stays_a_skip(tmp_path):
    proc = _run(tmp_path, ci=False)
    assert proc.returncode == 0, proc.stdout
    assert "1 passed, 1 skipped" in proc.stdout


def test_a_skip_under_ci_fails_and_says_how_to_fix_it(tmp_path):
    proc = _run(tmp_path, ci=True)
    assert proc.returncode == 1, proc.stdout
    assert "1 failed, 1 passed" in proc.stdout
    assert "skipped under CI" in proc.stdout and "frobnicator" in proc.stdout


def test_a_skip_naming_a_tool_ci_cannot_have_stands_under_ci(tmp_path):
    proc = _run(tmp_path, ci=True, allowed=("frobnicator",))
    assert proc.returncode == 0, proc.stdout
    assert "1 passed, 1 skipped" in proc.stdout


def test_no_tool_that_ci_installs_is_allowed_to_skip():
    # pdflatex, Chromium and coqc are installed by .ci/run: their skips may not stand in CI
    from conftest import CI_CANNOT_HAVE, skip_allowed_under_ci

    run = (CONFTEST.parents[1] / ".ci" / "run").read_text()
    for pkg in ("texlive-latex-base", "chromium", "coq"):
        assert pkg in run, pkg
    for reason in ("SKIPPED LOUDLY: pdflatex is not installed", "Chromium is not installed",
                   "DSM_ALLOW_NO_COQ=1 and coqc not found"):
        assert not skip_allowed_under_ci(reason), (reason, CI_CANNOT_HAVE)


def test_the_blas_thread_setting_is_made_before_numpy_is_imported():
    # tests/conftest.py sets OPENBLAS_NUM_THREADS & co. (one thread per test process); the
    # setting counts only if NumPy was not loaded before it
    import conftest

    assert conftest.NUMPY_BEFORE_CONFTEST is False
