"""The documentation stays true to the tree: every ``dsm`` and ``make`` command a page gives exists
with its options, every file it names exists, every link resolves, every Python and TOML sample
parses (and its imports resolve), the module map matches ``dsm_symbolic/``, and the README stays a
page.  (tests/test_docs_samples.py runs the samples that show output.)"""

import ast
import glob
import importlib
import re
import tomllib
from pathlib import Path

import pytest

from _docs import PAGES, ROOT, commands, dotted_names, links, module_files, options, path_names
from _docs import anchors, rel, section, shell_lines, spans, split

README = ROOT / "README.md"
IDS = [rel(p) for p in PAGES]


def _subparsers():
    from dsm_symbolic.cli import build_parser

    parser = build_parser()
    (sub,) = [a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction"]
    return sub.choices


def _make_targets():
    return set(re.findall(r"^([\w-]+):", (ROOT / "Makefile").read_text(), re.M))


def _page_commands(page):
    """Every command of a page: its shell lines and its inline code, with where each stands."""
    blocks, prose = split(page)
    found = [(f"line {b.line}", cmd) for b in blocks for line in shell_lines(b) for cmd in commands(line, True)]
    found += [("inline", cmd) for s in spans(prose) for cmd in commands(s)]
    return found


def _problems_of_dsm(args, parsers):
    if not args or not re.fullmatch(r"[a-z]+(\|[a-z]+)*", args[0]):
        return []  # `dsm` alone, or a placeholder (`dsm COMMAND`)
    out = []
    for name in args[0].split("|"):
        if name not in parsers:
            out.append(f"dsm {name}: no such command")
            continue
        known = {s for a in parsers[name]._actions for s in a.option_strings}
        out += [f"dsm {name} {o}: no such option" for o in options(args[1:]) if o not in known]
    return out


def _problems_of_python(args):
    if not args or not args[0].endswith(".py"):
        return []
    script = ROOT / args[0]
    if not script.exists():
        return [f"python {args[0]}: no such file"]
    text = script.read_text()
    return [f"python {args[0]} {o}: the script defines no such option" for o in options(args[1:])
            if f'"{o}"' not in text and f"'{o}'" not in text]


@pytest.mark.parametrize("page", PAGES, ids=IDS)
def test_every_command_a_page_gives_exists_with_its_options(page):
    parsers, targets = _subparsers(), _make_targets()
    problems = []
    for where, (prog, *args) in _page_commands(page):
        if prog == "dsm":
            found = _problems_of_dsm(args, parsers)
        elif prog == "make":
            found = [f"make {t}: no such target" for t in args if "=" not in t and not t.startswith("-")
                     and t not in targets]
        else:
            found = _problems_of_python(args)
        problems += [f"{where}: {p}" for p in found]
    assert problems == [], f"{rel(page)}: " + "; ".join(problems)


def test_the_pages_commands_are_found():
    # the reader of the pages above must see the commands it checks, or it checks nothing
    found = {(prog, args[0] if args else "") for page in PAGES for _, (prog, *args) in _page_commands(page)}
    assert {("make", "proofs"), ("make", "test"), ("dsm", "init"), ("dsm", "check"), ("dsm", "lint"),
            ("dsm", "analyze"), ("python", "bench/bench_check.py")} <= found
    assert _problems_of_dsm(["check", "--no-such-option"], _subparsers()) != []
    assert _problems_of_dsm(["frobnicate"], _subparsers()) != []


def _names(page):
    """Every piece of text of a page that may name a file: inline code, shell lines, and the
    other code blocks but for samples of other languages (TOML, LaTeX, Python)."""
    blocks, prose = split(page)
    texts = spans(prose)
    for b in blocks:
        texts += shell_lines(b) if b.lang in {"toml", "latex", "tex", "python"} else [b.text]
    return texts


@pytest.mark.parametrize("page", PAGES, ids=IDS)
def test_every_file_a_page_names_exists(page):
    basenames = {p.name for d in ("dsm_symbolic", "proofs", "tests", "bench") for p in (ROOT / d).rglob("*.py")}
    missing = []
    for text in _names(page):
        for name in path_names(text):
            hits = glob.glob(str(ROOT / name.rstrip("/")))
            if not hits:
                missing.append(name)
        missing += [n for n in module_files(text) if n not in basenames]
    assert sorted(set(missing)) == [], f"{rel(page)} names files that do not exist"


def _resolves(name):
    parts = name.split(".")
    for k in range(len(parts), 0, -1):
        stem = ROOT.joinpath(*parts[:k])
        if stem.with_suffix(".py").exists() or (stem / "__init__.py").exists():
            obj = importlib.import_module(".".join(parts[:k]))
            for attr in parts[k:]:
                if not hasattr(obj, attr):
                    return False
                obj = getattr(obj, attr)
            return True
    return False


@pytest.mark.parametrize("page", PAGES, ids=IDS)
def test_every_python_name_a_page_gives_exists(page):
    _, prose = split(page)
    names = {n for s in spans(prose) for n in dotted_names(s)}
    assert sorted(n for n in names if not _resolves(n)) == [], f"{rel(page)}: no such module or attribute"


@pytest.mark.parametrize("page", PAGES, ids=IDS)
def test_every_link_of_a_page_resolves(page):
    _, prose = split(page)
    broken = []
    for target in links(prose):
        if re.match(r"^[a-z]+:", target):
            continue  # http(s), mailto: outside the repository
        path, _, anchor = target.partition("#")
        dest = (page.parent / path).resolve() if path else page
        if not dest.exists():
            broken.append(f"{target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            broken.append(f"{target}: no heading with that anchor")
    assert broken == [], f"{rel(page)}: " + "; ".join(broken)


@pytest.mark.parametrize("page", PAGES, ids=IDS)
def test_every_python_and_toml_sample_parses(page):
    blocks, _ = split(page)
    for b in blocks:
        if b.lang == "toml":
            tomllib.loads(b.text)  # raises, naming the line, if the sample is not TOML
        elif b.lang == "python":
            tree = ast.parse(b.text)
            for node in ast.walk(tree):
                if isinstance(node, ast.ImportFrom) and node.module.split(".")[0] in {"dsm_symbolic", "proofs"}:
                    mod = importlib.import_module(node.module)
                    assert [a.name for a in node.names if not hasattr(mod, a.name)] == [], \
                        f"{rel(page)} line {b.line}: from {node.module} import ..."


def test_the_readme_stays_a_page_of_what_a_new_user_needs_first():
    assert len(README.read_bytes()) <= 12_500
    for heading in ("Two commands", "A real run", "Check your own paper in three steps", "Documentation"):
        assert section(README, heading).strip()
    docs = {(README.parent / t).resolve() for t in links(split(README)[1]) if t.startswith("docs/")}
    unlisted = [rel(p) for p in PAGES[1:] if p.resolve() not in docs]
    assert unlisted == [], "every page of docs/ is linked from the README's list"


def test_the_readme_gives_the_two_commands_that_ci_runs():
    blocks, _ = split(README)
    first = next(b for b in blocks if b.lang == "sh")
    assert [c for line in shell_lines(first) for c in commands(line, True)] == [["make", "proofs"], ["make", "test"]]
    ci = [c for line in (ROOT / ".ci" / "run").read_text().split("\n") for c in commands(line, True)]
    assert ["make", "test"] in ci and ["make", "proofs"] in ci  # .ci/run calls what the README gives


def test_the_module_map_names_every_module_of_the_library_and_nothing_else():
    table = section(ROOT / "docs" / "ARCHITECTURE.md", "Module map")
    rows = re.findall(r"^\| (.*?) \|", table, re.M)
    named = {n.rstrip("/") for row in rows for n in re.findall(r"`([^`]+)`", row)}
    lib = ROOT / "dsm_symbolic"
    actual = {p.name for p in lib.glob("*.py") if p.name != "__init__.py"}
    actual |= {p.parent.name for p in lib.glob("*/__init__.py")}
    assert sorted(named - actual) == [], "the map names modules that do not exist"
    assert sorted(actual - named) == [], "modules of dsm_symbolic/ missing from the map"


def test_a_page_that_names_a_missing_file_or_a_broken_link_is_caught(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("See `examples/no_such.toml` and [this](no_such.md), `dsm_symbolic.no_such`.\n")
    _, prose = split(page)
    assert [n for s in spans(prose) for n in path_names(s)] == ["examples/no_such.toml"] and not glob.glob(str(ROOT / "examples/no_such.toml"))
    assert links(prose) == ["no_such.md"] and not (tmp_path / "no_such.md").exists()
    assert dotted_names("`dsm_symbolic.no_such`") == ["dsm_symbolic.no_such"] and not _resolves("dsm_symbolic.no_such")
    assert _resolves("dsm_symbolic.verdicts.registry.Registry") and not _resolves("dsm_symbolic.verdicts.registry.NoSuchName")
    assert Path(ROOT / "docs").is_dir()
