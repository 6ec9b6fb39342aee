"""Scanning a LaTeX file: comments, braces, environments, math regions, labels.

The scanner never interprets the prose.  It removes comments (replacing them by spaces, so every
offset stays the offset of the original file), checks that braces and environments balance, and
records every environment, inline math region and ``\\label`` with its offsets.  A comment is
never read: a claim is located in the paper as written (labels, or the anchors of
:mod:`.anchors` that a claims file's ``at`` builds).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ...errors import ParseError
from .tokens import Where

#: display environments whose rows are math
MATH_ENVS = frozenset({
    "align", "align*", "equation", "equation*", "gather", "gather*", "multline", "multline*",
    "flalign", "flalign*", "eqnarray", "eqnarray*", "displaymath", "math"})
#: environments nested in a display that group several rows (a system of equations)
NESTED_ENVS = frozenset({"aligned", "gathered", "split", "alignedat", "cases"})
#: environments whose content is not LaTeX
RAW_ENVS = frozenset({"verbatim", "verbatim*", "comment", "lstlisting", "minted", "Verbatim"})

_SCAN = re.compile(r"""
  (?P<verb>\\verb\*?(?P<vdelim>[^A-Za-z\s*]).*?(?P=vdelim))
| (?P<begin>\\begin\s*\{(?P<bname>[^{}]*)\})
| (?P<end>\\end\s*\{(?P<ename>[^{}]*)\})
| (?P<label>\\label\s*\{(?P<lname>[^{}]*)\})
| (?P<linebreak>\\\\)
| (?P<dmath_open>\\\[)
| (?P<dmath_close>\\\])
| (?P<imath_open>\\\()
| (?P<imath_close>\\\))
| (?P<cmd>\\[A-Za-z@]+)
| (?P<esc>\\.)
| (?P<open>\{)
| (?P<close>\})
| (?P<ddollar>\$\$)
| (?P<dollar>\$)
""", re.VERBOSE | re.DOTALL)


@dataclass
class Env:
    """One environment: ``\\begin{name}`` at ``begin``; content ``[start, stop)``; ``\\end`` at stop."""

    name: str
    begin: int
    start: int
    stop: int = -1
    end: int = -1
    parent: int | None = None
    index: int = 0


@dataclass
class Inline:
    """Inline math ``$...$`` (or ``\\(...\\)``) opened at ``begin``, content ``[start, stop)``."""

    begin: int
    start: int
    stop: int
    env: int | None = None


@dataclass
class Scan:
    """Everything the scanner found in one file."""

    text: str
    clean: str
    where: Where
    envs: list = field(default_factory=list)
    inlines: list = field(default_factory=list)
    labels: dict = field(default_factory=dict)      # name -> (offset, env index or None)


def strip_comments(text: str) -> str:
    """``text`` with comments blanked; offsets and line breaks are preserved."""
    out = []
    for line in text.splitlines(keepends=True):
        cut = _comment_start(line)
        if cut is None:
            out.append(line)
        else:
            body = line[cut:]
            stripped = body.rstrip("\r\n")
            out.append(line[:cut] + " " * len(stripped) + body[len(stripped):])
    return "".join(out)


def _comment_start(line):
    """Index of the first unescaped '%' in a line, or None."""
    i = line.find("%")
    while i >= 0:
        k = i - 1
        backslashes = 0
        while k >= 0 and line[k] == "\\":
            backslashes += 1
            k -= 1
        if backslashes % 2 == 0:
            return i
        i = line.find("%", i + 1)
    return None


#: the dotless letters, read as the letters: ``\\jmath\\Omega`` is ``j\\Omega`` (the imaginary unit
#: where the paper uses ``j`` so); blanked to the same length, so offsets stay the file's
_DOTLESS = re.compile(r"\\([ij])math(?![A-Za-z])")


def dotless(text):
    """``text`` with ``\\imath``/``\\jmath`` as ``i``/``j`` padded with spaces (offsets kept)."""
    return _DOTLESS.sub(lambda m: m.group(1) + " " * 5, text) if "math" in text else text


def scan(text: str, where: Where) -> Scan:
    """Scan a whole file; raises :class:`ParseError` (file:line:column) when it does not balance."""
    clean = dotless(strip_comments(text))
    sc = Scan(text, clean, where)
    stack: list[tuple] = []  # ("brace", pos) | ("env", index) | ("inline", pos, delim)
    pos = 0
    search = _SCAN.search
    while True:
        m = search(clean, pos)
        if m is None:
            break
        kind = _kind(m)
        at = m.start()
        pos = m.end()
        if kind == "begin":
            name = m.group("bname").strip()
            parent = _innermost_env(stack)
            env = Env(name, at, pos, parent=parent, index=len(sc.envs))
            sc.envs.append(env)
            if name in RAW_ENVS:
                close = re.compile(r"\\end\s*\{" + re.escape(name) + r"\}").search(clean, pos)
                if close is None:
                    raise where.error(f"\\begin{{{name}}} is never closed", at)
                env.stop, env.end = close.start(), close.end()
                pos = close.end()
                continue
            stack.append(("env", env.index))
        elif kind == "end":
            name = m.group("ename").strip()
            if not stack or stack[-1][0] != "env" or sc.envs[stack[-1][1]].name != name:
                raise _error_with_label(sc, stack, f"\\end{{{name}}} does not match "
                                        f"{_describe(sc, stack)}", at)
            env = sc.envs[stack.pop()[1]]
            env.stop, env.end = at, pos
        elif kind == "open":
            stack.append(("brace", at))
        elif kind == "close":
            if not stack or stack[-1][0] != "brace":
                raise where.error(f"unbalanced '}}' ({_describe(sc, stack)} is open)"
                                  if stack else "unbalanced '}'", at)
            stack.pop()
        elif kind in ("dollar", "ddollar", "imath_open", "imath_close", "dmath_open", "dmath_close"):
            delim = {"dollar": "$", "ddollar": "$$", "imath_open": "\\(", "imath_close": "\\(",
                     "dmath_open": "\\[", "dmath_close": "\\["}[kind]
            closing = kind in ("imath_close", "dmath_close") or (
                kind in ("dollar", "ddollar") and stack and stack[-1][0] == "inline"
                and stack[-1][2] == delim)
            if closing:
                if not stack or stack[-1][0] != "inline" or stack[-1][2] != delim:
                    raise where.error(f"'{m.group()}' without an opening delimiter", at)
                _, start, _ = stack.pop()
                if delim in ("$$", "\\["):
                    env = Env("displaymath", start - len(delim), start, at, pos,
                              parent=_innermost_env(stack), index=len(sc.envs))
                    sc.envs.append(env)
                else:
                    sc.inlines.append(Inline(start - len(delim), start, at, _innermost_env(stack)))
            else:
                stack.append(("inline", pos, delim))
        elif kind == "label":
            name = m.group("lname")
            if name in sc.labels:
                raise where.error(f"label {name!r} is defined twice", at)
            sc.labels[name] = (at, _innermost_env(stack))
    if stack:
        top = stack[-1]
        at = top[1] if top[0] != "env" else sc.envs[top[1]].begin
        if top[0] == "inline":
            at -= len(top[2])
        raise _error_with_label(sc, stack, f"{_describe(sc, stack)} is never closed", at)
    return sc


def _error_with_label(sc, stack, message, at):
    """A scan error; names the label of the display the unbalanced text belongs to, if any."""
    opened = [e for e in stack if e[0] != "env"]
    since = opened[0][1] if opened else None
    env_i = _innermost_env(stack)
    label = None
    if since is not None:
        env = sc.envs[env_i] if env_i is not None else None
        lo = min(since, env.begin) if env is not None else since
        found = [name for name, (pos, _) in sc.labels.items() if pos >= lo]
        label = found[0] if found else None
    line, col = sc.where.line_col(at)
    return ParseError(message, file=sc.where.file or "<string>", label=label, line=line, column=col)


_KINDS = frozenset(("verb", "begin", "end", "label", "linebreak", "dmath_open", "dmath_close",
                    "imath_open", "imath_close", "cmd", "esc", "open", "close", "ddollar", "dollar"))


def _kind(m):
    # each alternative of _SCAN is one outer named group, which closes last: m.lastgroup
    k = m.lastgroup
    return k if k in _KINDS else None  # pragma: no cover


def _innermost_env(stack):
    for entry in reversed(stack):
        if entry[0] == "env":
            return entry[1]
    return None


def _describe(sc, stack):
    if not stack:
        return "any \\begin"
    top = stack[-1]
    if top[0] == "env":
        env = sc.envs[top[1]]
        line, col = sc.where.line_col(env.begin)
        return f"\\begin{{{env.name}}} at {line}:{col}"
    if top[0] == "brace":
        line, col = sc.where.line_col(top[1])
        return f"'{{' at {line}:{col}"
    line, col = sc.where.line_col(top[1] - len(top[2]))
    return f"'{top[2]}' at {line}:{col}"


_ROWSCAN = re.compile(r"""
  (?P<begin>\\begin\s*\{[^{}]*\})
| (?P<end>\\end\s*\{[^{}]*\})
| (?P<linebreak>\\\\\*?(?:\s*\[[^\]]*\])?)
| (?P<esc>\\[^A-Za-z\\]|\\[A-Za-z@]+)
| (?P<open>\{)
| (?P<close>\})
""", re.VERBOSE)


def split_rows(clean: str, start: int, stop: int):
    """Rows of ``clean[start:stop]`` split at top-level ``\\\\``: list of (start, stop) offsets.

    Whitespace-only rows (a trailing ``\\\\``) are dropped.
    """
    rows = []
    depth = 0
    row_start = start
    pos = start
    while True:
        m = _ROWSCAN.search(clean, pos, stop)
        if m is None:
            break
        kind = m.lastgroup
        if kind in ("begin", "open"):
            depth += 1
        elif kind in ("end", "close"):
            depth -= 1
        elif kind == "linebreak" and depth == 0:
            rows.append((row_start, m.start()))
            row_start = m.end()
        pos = m.end()
    rows.append((row_start, stop))
    return [(a, b) for a, b in rows if clean[a:b].strip()]
