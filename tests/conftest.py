"""Suite-wide pytest configuration.

Skips under CI.  CI (``.ci/run``) installs every tool a test needs, so with ``CI`` set (``true``,
``1``, ``yes``) a skipped test fails instead, unless its reason names a tool on
:data:`CI_CANNOT_HAVE` (a tool that no CI image can install).  Outside CI a skip stays a skip, and
``-rs`` (in ``addopts``) lists each with its reason.
"""

import os
import sys

# One test process per core (pytest-xdist): a BLAS thread pool inside each would only compete
# for the same cores (OpenBLAS spins while it waits: one 4x4 scipy expm took ~15 ms instead of
# 0.02 ms on a loaded machine).  Set before NumPy is first imported; the environment may override.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
NUMPY_BEFORE_CONFTEST = "numpy" in sys.modules  # tests/test_ci_skips.py checks it stays False

import pytest  # noqa: E402
from pathlib import Path  # noqa: E402

#: tools CI cannot have; a skip whose reason names one of them is allowed under CI.  Every tool
#: the suite uses today (pdflatex, Chromium, coqc) is installed by ``.ci/run``, so none is listed.
CI_CANNOT_HAVE: tuple[str, ...] = ()


def _under_ci():
    return os.environ.get("CI", "").strip().lower() in {"1", "true", "yes"}


def _skip_reason(report):
    longrepr = report.longrepr
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2])
    return str(longrepr)


def skip_allowed_under_ci(reason):
    """True when a skip with this reason may stand under CI (it names a tool CI cannot have)."""
    return any(tool.lower() in reason.lower() for tool in CI_CANNOT_HAVE)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if not (report.skipped and _under_ci()) or hasattr(report, "wasxfail"):
        return
    reason = _skip_reason(report)
    if not skip_allowed_under_ci(reason):
        report.outcome = "failed"
        report.longrepr = (f"skipped under CI, where every tool a test needs is installed: {reason} "
                           f"(install the tool in .ci/run, or name a tool CI cannot have in "
                           f"tests/conftest.py CI_CANNOT_HAVE)")


def pytest_sessionfinish(session, exitstatus):
    # a skip at collection (a module-level skip) has no test report to turn into a failure
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is None or not _under_ci():
        return
    bad = [r for r in reporter.stats.get("skipped", []) if not skip_allowed_under_ci(_skip_reason(r))
           and not hasattr(r, "wasxfail")]
    if bad and session.exitstatus == 0:
        reporter.write_line(f"CI: {len(bad)} skipped (not allowed under CI): "
                            + "; ".join(_skip_reason(r) for r in bad[:5]), red=True)
        session.exitstatus = 1


# --------------------------------------------------------------------------- one worker per file
#: files that read the same session-scoped derivations (below) run in one worker, so each is
#: derived once per run rather than once per worker that runs one of them
SHARED_SESSION = {"paper": ("test_proofs.py", "test_coq_stale.py", "test_proofs_table.py",
                            "test_mutants_sample.py", "test_docs_proofs.py")}
_GROUP_OF = {name: group for group, names in SHARED_SESSION.items() for name in names}


def pytest_collection_modifyitems(config, items):
    """Every test's ``xdist_group`` is its file (or its file's group in :data:`SHARED_SESSION`):
    with ``--dist loadgroup`` (``make test``) a file's tests run in one worker, as with
    ``--dist loadfile``, and the files of a group in the same worker (one derivation each)."""
    for item in items:
        item.add_marker(pytest.mark.xdist_group(_GROUP_OF.get(item.path.name, item.path.name)))


# --------------------------------------------------------------------------- shared derivations
# Session scope: each test process (each xdist worker) derives these once, for every module
# that asks.  Tests read them and never change them.


@pytest.fixture(scope="session")
def paper_compiled():
    """The first paper compiled as ``dsm check proofs/paper/paper.tex`` compiles it (its claims
    file against its LaTeX): ``(registry, context)``."""
    from dsm_symbolic.reading.claimsfile.build import compile_file

    root = Path(__file__).resolve().parents[1] / "proofs" / "paper"
    return compile_file(root / "paper.tex", root / "claims.toml")


@pytest.fixture(scope="session")
def paper_context(paper_compiled):
    """The first paper's context (its claims file's, with the loops' derived quantities cached)."""
    return paper_compiled[1]


@pytest.fixture(scope="session")
def paper_results(paper_compiled):
    """Every claim of the paper decided as ``make proofs`` does (one process): ``{id: Result}``."""
    from dsm_symbolic.verdicts import registry as C

    registry, ctx = paper_compiled
    return {r.claim.id: r for r in C.run(registry, ctx)}


@pytest.fixture
def qepcad_runs(monkeypatch):
    """Every QEPCAD process the test starts, as ``(input text, cells)``, in order."""
    from dsm_symbolic.decision.prover import qepcad

    runs = []
    real = qepcad._run_qepcad_once

    def counted(text, timeout, cells):
        runs.append((text, cells))
        return real(text, timeout, cells)

    monkeypatch.setattr(qepcad, "_run_qepcad_once", counted)
    return runs
