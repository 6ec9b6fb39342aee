"""Reading the documentation pages (README.md and docs/*.md) for their tests: fenced code blocks,
inline code, links, and the commands, paths and dotted names they hold."""

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
#: a page's shell lines: a block in one of these languages, or a line after a ``$`` prompt
SHELL = {"sh", "bash", "shell", "console"}
#: first path components of the repository's own files; a path under another (``build/``,
#: ``results/``, a user's ``mypaper/``) names a file a command writes or the reader makes
REPO_DIRS = (".ci", "bench", "docs", "dsm_symbolic", "examples", "proofs", "tests")
PACKAGES = tuple(sorted(p.parent.name for p in (ROOT / "dsm_symbolic").glob("*/__init__.py")))
EXTENSIONS = {"toml", "tex", "json", "py", "md", "png", "html", "ipynb", "txt", "v", "vo", "pdf", "sh"}


@dataclass
class Block:
    page: Path
    line: int  # of the opening fence, 1-based
    lang: str
    text: str


def rel(page):
    return page.relative_to(ROOT).as_posix() if page.is_relative_to(ROOT) else str(page)


def split(page, text=None):
    """``(blocks, prose)``: the page's fenced code blocks and the text outside them (of ``text``,
    a part of the page, if given)."""
    blocks, prose, fence, lang, start, body = [], [], None, "", 0, []
    for n, line in enumerate((page.read_text() if text is None else text).split("\n"), 1):
        if fence is None:
            m = re.match(r"^(```+)\s*([\w-]*)", line)
            if m:
                fence, lang, start, body = m.group(1), m.group(2).lower(), n, []
            else:
                prose.append(line)
        elif line.startswith(fence):
            blocks.append(Block(page, start, lang, "\n".join(body) + "\n"))
            fence = None
            prose.append("")
        else:
            body.append(line)
    where = rel(page) if text is None else f"a part of {rel(page)}"
    assert fence is None, f"{where}: the code block opened on line {start} is not closed"
    return blocks, "\n".join(prose)


def spans(prose):
    """Inline code of the prose, a span across a line break joined into one line."""
    return [s.replace("\n", " ").strip() for s in re.findall(r"`([^`]+)`", prose)]


def shell_lines(block):
    """The command lines of a block: every line of a shell block, else the lines after ``$ ``."""
    out = []
    for line in block.text.split("\n"):
        if line.startswith("$ "):
            out.append(line[2:])
        elif block.lang in SHELL and line.strip() and not line.lstrip().startswith("#"):
            out.append(line)
    return out


def _tokens(text, comments):
    lex = shlex.shlex(text, posix=True, punctuation_chars=False)
    lex.whitespace_split, lex.commenters = True, ("#" if comments else "")
    try:
        return list(lex)
    except ValueError:  # an unbalanced quote in prose: words as they stand
        return text.split()


def commands(text, comments=False):
    """The commands a piece of text runs: ``[program, arg, ...]`` with ``program`` ``dsm``,
    ``make`` or ``python`` (``.venv/bin/dsm``, ``python -m dsm_symbolic.cli`` are ``dsm``), after
    any ``VAR=value``, ``time`` or ``$`` before it; ``&&`` and ``;`` separate commands."""
    out = []
    for part in re.split(r"&&|;|\|\|", text):
        toks = _tokens(part, comments)
        while toks and (re.match(r"^[A-Z_][A-Z0-9_]*=", toks[0]) or toks[0] in {"$", "time", "/usr/bin/time", "env"}):
            toks = toks[1:]
        if not toks:
            continue
        prog = toks[0].rsplit("/", 1)[-1]
        if prog in {"python", "python3"} and toks[1:3] == ["-m", "dsm_symbolic.cli"]:
            out.append(["dsm", *toks[3:]])
        elif prog in {"dsm", "make", "python", "python3"}:
            out.append(["python" if prog.startswith("python") else prog, *toks[1:]])
    return out


def options(args):
    """The long options among a command's arguments, as argparse spells them."""
    out = []
    for a in args:
        a = a.strip("[](),.;:")
        if a.startswith("--") and len(a) > 2:
            out.append(a.split("=", 1)[0])
    return out


def _clean(tok):
    return tok.strip("()[],.;:'\"").rstrip("…")


def path_names(text):
    """The repository paths a piece of text names: ``docs/X.md``, ``examples/*.toml``, and a
    package's own ``numeric/fixedstep.py`` (under ``dsm_symbolic/``)."""
    out = []
    for tok in re.split(r"[\s,;|]+", text):
        tok = _clean(tok)
        first = tok.split("/", 1)[0]
        if "/" in tok and re.fullmatch(r"[\w.*?-]+(/[\w.*?-]+)*/?", tok):
            if first in REPO_DIRS:
                out.append(tok)
            elif first in PACKAGES:
                out.append("dsm_symbolic/" + tok)
    return out


def module_files(text):
    """Bare module file names (``scope.py``) a piece of text names."""
    return [t for t in (_clean(t) for t in re.split(r"[\s,;|]+", text)) if re.fullmatch(r"\w+\.py", t)]


def dotted_names(text):
    """Dotted Python names of the project a piece of inline code names: ``dsm_symbolic.x.y``,
    ``proofs.client``, or ``hb.hb_amplitude`` of a module of ``dsm_symbolic`` (a call's
    arguments and an alternative after ``/`` left off)."""
    top = {p.stem for p in (ROOT / "dsm_symbolic").glob("*.py")} | set(PACKAGES)
    out = []
    for m in re.finditer(r"(?<![\w./\[-])([A-Za-z_]\w*(?:\.[A-Za-z_]\w*)+)", text):
        name = m.group(1)
        parts = name.split(".")
        if parts[-1] in EXTENSIONS or text[m.end():m.end() + 1] in {"/", "-"} or any(p.isupper() for p in parts):
            continue  # a file, a path, a TOML table ``[models.NAME]`` or a placeholder
        if parts[0] in {"dsm_symbolic", "proofs"}:
            out.append(name)
        elif parts[0] in top:
            out.append("dsm_symbolic." + name)
    return out


def links(prose):
    """The targets of the prose's Markdown links and images."""
    return re.findall(r"!?\[[^\]]*\]\(([^)\s]+)\)", prose)


def slug(heading):
    """GitHub's anchor of a heading."""
    return re.sub(r"\s", "-", re.sub(r"[^\w\s-]", "", heading.strip().lower()))


def anchors(page):
    _, prose = split(page)
    return {slug(m) for m in re.findall(r"^#{1,6}\s+(.*)$", prose, re.M)}


def section(page, heading):
    """The text of a page from the heading ``heading`` to the next heading of its level or above
    (a ``#`` line inside a code block is no heading)."""
    lines, level, out, fence = page.read_text().split("\n"), None, [], False
    for line in lines:
        if line.startswith("```"):
            fence = not fence
        m = None if fence else re.match(r"^(#+) (.*?)\s*$", line)
        if level is None:
            level = len(m.group(1)) if m and m.group(2) == heading else None
        elif m and len(m.group(1)) <= level:
            break
        else:
            out.append(line)
    assert level is not None, f"{rel(page)} has no heading {heading!r}"
    return "\n".join(out)


def blocks_of(text, lang=None):
    """The fenced blocks of a piece of a page, ``(lang, body)``, those of one language if given."""
    blocks, _ = split(ROOT / "README.md", text)
    return [(b.lang, b.text) for b in blocks if lang is None or b.lang == lang]


def row_fields(line):
    """A table row's id, where, verdict, method (the coq and s columns dropped; the prover's
    list of agreeing methods too: QEPCAD B joins where it is installed)."""
    cells = re.split(r"\s{2,}", line.strip())
    if len(cells) > 3 and cells[3].startswith("<--"):  # "REFUTED  <-- expected VERIFIED"
        cells[2:4] = [cells[2] + "  " + cells[3]]
    row = cells[:3] + cells[4:5]
    return [re.sub(r"prover: [\w+]+", "prover: *", c) for c in row]


def table_rows(text):
    """The rows of a run's table in a sample (``...`` lines skipped) and the lines after it."""
    lines = text.strip("\n").split("\n")
    start = next(i for i, line in enumerate(lines) if line.startswith("---")) + 1
    end = lines.index("", start) if "" in lines[start:] else len(lines)
    return [line for line in lines[start:end] if line != "..."], lines[end + 1:]


def in_order(sample, actual):
    """Every sample row is an actual row, in the actual order."""
    pos = 0
    for row in sample:
        while pos < len(actual) and row_fields(actual[pos]) != row_fields(row):
            pos += 1
        assert pos < len(actual), f"not in the run, or out of order: {row}"
        pos += 1
