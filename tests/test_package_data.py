"""The wheel carries every file the package reads: each non-Python file inside a package is
matched by ``[tool.setuptools.package-data]``, each package by ``packages.find``, and the licence
metadata is the PEP 639 form (an SPDX string and existing ``license-files``).

``.ci/run`` builds the real wheel and runs the installed ``dsm`` from a temporary directory
(``.ci/wheel``); these checks read the configuration only, so they cost milliseconds."""

import fnmatch
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = tomllib.loads((ROOT / "pyproject.toml").read_text())
SETUPTOOLS = CONFIG["tool"]["setuptools"]
TOP_LEVEL = ("dsm_symbolic", "proofs")
IGNORED_PARTS = {"__pycache__"}
IGNORED_SUFFIXES = {".py", ".pyc"}


def _packages():
    """Every directory holding an ``__init__.py`` under the top-level packages, dotted."""
    out = []
    for top in TOP_LEVEL:
        for init in sorted((ROOT / top).rglob("__init__.py")):
            if IGNORED_PARTS.isdisjoint(init.parts):
                out.append(".".join(init.parent.relative_to(ROOT).parts))
    return out


def _owner(path):
    """The innermost package holding ``path`` (the one whose package-data entry applies)."""
    d = path.parent
    while not (d / "__init__.py").exists():
        d = d.parent
    return ".".join(d.relative_to(ROOT).parts), path.relative_to(d).as_posix()


def _data_files():
    for top in TOP_LEVEL:
        for p in sorted((ROOT / top).rglob("*")):
            if p.is_file() and p.suffix not in IGNORED_SUFFIXES and IGNORED_PARTS.isdisjoint(p.parts):
                yield p


def _matched(package, rel):
    # setuptools applies the patterns of the package itself and of "" / "*" (every package)
    patterns = []
    for key in (package, "", "*"):
        patterns += SETUPTOOLS.get("package-data", {}).get(key, [])
    return any(fnmatch.fnmatchcase(rel, pat) for pat in patterns)


def test_every_package_is_found_by_the_packages_find_include_patterns():
    include = SETUPTOOLS["packages"]["find"]["include"]
    pkgs = _packages()
    assert "proofs" in pkgs and "dsm_symbolic" in pkgs
    missed = [p for p in pkgs if not any(fnmatch.fnmatchcase(p, pat) for pat in include)]
    assert not missed, f"packages left out of the wheel: {missed}"


def test_every_non_python_file_inside_a_package_is_listed_as_package_data():
    files = list(_data_files())
    assert any(p.name == "paper.tex" for p in files), "the paper's LaTeX is not inside a package"
    missed = [str(p.relative_to(ROOT)) for p in files if not _matched(*_owner(p))]
    assert not missed, f"files the wheel would leave out (add them to package-data): {missed}"


def test_the_paper_and_its_claims_file_lie_inside_the_proofs_package():
    # an installed package reads them from site-packages/proofs/paper/, not from a source tree
    import proofs

    paper = Path(proofs.__file__).resolve().parent / "paper"
    assert (paper / "paper.tex").stat().st_size > 10_000
    for p in [paper / "paper.tex", paper / "claims.toml", paper / "LICENSE.md"]:
        assert _matched(*_owner(p)), p


def test_the_licence_is_an_spdx_string_with_existing_licence_files():
    project = CONFIG["project"]
    assert isinstance(project["license"], str) and "MIT" in project["license"].split()
    assert project["license-files"], "license-files is empty"
    for name in project["license-files"]:
        assert (ROOT / name).is_file(), name
    # PEP 639 needs setuptools >= 77 (77.0.3 without its first releases' regressions)
    requires = CONFIG["build-system"]["requires"]
    assert any(r.replace(" ", "").startswith("setuptools>=77") for r in requires), requires
