"""docs/PACKAGES.md maps every module of the package (its "Every module" list), as the package
docstring says: a module added without its line fails here."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_module_is_listed_under_its_package():
    doc = (ROOT / "docs" / "PACKAGES.md").read_text(encoding="utf-8")
    every = doc.split("## Every module", 1)[1].split("\n## ", 1)[0]
    listed, section = set(), None
    for line in every.splitlines():
        m = re.match(r"### `(.*)`$", line)
        if m:
            section = m.group(1)
        m = re.match(r"- `([A-Za-z_0-9]+\.py)`:", line)
        if m and section is not None:
            listed.add((section, m.group(1)))
    pkg = ROOT / "dsm_symbolic"
    modules = {(("." if f.parent == pkg else f.parent.relative_to(pkg).as_posix()), f.name)
               for f in pkg.rglob("*.py") if f.name != "__init__.py" and "__pycache__" not in f.parts}
    assert sorted(modules - listed) == []
    assert sorted(listed - modules) == []
