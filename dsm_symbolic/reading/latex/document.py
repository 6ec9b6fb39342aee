"""A LaTeX file as a set of displays addressable by ``\\label`` or anchor."""

from __future__ import annotations

import re
from pathlib import Path

import sympy as sp

from ...errors import LabelNotFound, ParseError
from .anchors import Anchor
from .display import Display, _blank, _split_commas
from .source import MATH_ENVS, NESTED_ENVS, scan, split_rows
from .tokens import Where

#: largest LaTeX file read
MAX_FILE_BYTES = 5_000_000

_SYSTEM_PREFIX = re.compile(r"^\s*(?:(?P<name>.*?)\s*:)?\s*\\left\s*(?:\\lbrace|\\\{)\s*$", re.DOTALL)
_SYSTEM_SUFFIX = re.compile(r"^\s*\\right\s*\.\s*[.,]?\s*$")
_TABLE_RULES = re.compile(r"\\(?:hline|toprule|midrule|bottomrule)\b|\\cline\s*\{[^{}]*\}")
_NUMBER_CELL = re.compile(r"^\s*\$?\s*(?P<sign>[-+]?)\s*(?P<int>[0-9]+)(?:\.(?P<frac>[0-9]+))?\s*\$?\s*$")


def _flex(snippet):
    """Regex matching ``snippet`` with every run of whitespace optional."""
    chunks = snippet.split()
    return re.compile(r"\s*".join(re.escape(c) for c in chunks))


def read_rational(cell: str, *, source=None, label=None) -> sp.Rational:
    """A table cell such as ``$0.0064$`` as an exact ``Rational`` (never a float).

    Raises
    ------
    ParseError
        If the cell is not a plain decimal number.
    """
    m = _NUMBER_CELL.match(cell) if isinstance(cell, str) else None
    if m is None:
        raise ParseError(f"table cell {str(cell)[:60]!r} is not a plain number", file=source,
                         label=label)
    frac = m.group("frac") or ""
    value = sp.Rational(int(m.group("int") + frac), 10 ** len(frac))
    return -value if m.group("sign") == "-" else value


class LatexDocument:
    """A LaTeX file read for its math.

    Use :meth:`from_file` or :meth:`from_string`; then :meth:`display` finds a labeled row, a
    ``subequations`` group, or the math an :class:`~dsm_symbolic.reading.latex.anchors.Anchor` of
    ``anchors`` (id -> anchor) points to, in the paper as written.  ``notation`` (a
    :class:`~dsm_symbolic.reading.latex.names.Notation`) is the paper's; default the library's.
    """

    def __init__(self, text: str, name: str = "<string>", anchors=None, notation=None):
        if not isinstance(text, str):
            raise ParseError(f"LaTeX text must be a string, got {type(text).__name__}", file=name)
        self.name = str(name)
        self.text = text
        self.where = Where(file=self.name, text=text)
        nul = text.find("\x00")
        if nul >= 0:
            raise self.where.error("NUL byte: not a text file", nul)
        self.anchors = {} if anchors is None else anchors
        self.notation = notation
        sc = scan(text, self.where)
        self.clean = sc.clean
        self._envs = sc.envs
        self._inlines = sc.inlines
        self.labels = {k: v[0] for k, v in sc.labels.items()}
        self._label_env = {k: v[1] for k, v in sc.labels.items()}
        self._cache = {}

    # ---------------------------------------------------------------- construction
    @classmethod
    def from_string(cls, text: str, name: str = "<string>", *, anchors=None, notation=None) -> "LatexDocument":
        """Read LaTeX from a string; ``name`` is used in error messages."""
        return cls(text, name, anchors, notation)

    @classmethod
    def from_file(cls, path, *, anchors=None, notation=None) -> "LatexDocument":
        """Read a LaTeX file (UTF-8).

        Raises
        ------
        ParseError
            The file is missing, unreadable, too large, binary (NUL bytes) or not UTF-8, or its
            braces and environments do not balance (with file:line:column).
        """
        p = Path(path)
        name = str(path)
        if not p.exists():
            raise ParseError(f"LaTeX file {name} does not exist", file=name)
        if not p.is_file():
            raise ParseError(f"{name} is not a file", file=name)
        try:
            size = p.stat().st_size
            if size > MAX_FILE_BYTES:
                raise ParseError(f"LaTeX file is {size} bytes, more than {MAX_FILE_BYTES}", file=name)
            data = p.read_bytes()
        except OSError as exc:
            raise ParseError(f"cannot read LaTeX file {name}: {exc.strerror or exc}", file=name) from None
        nul = data.find(b"\x00")
        if nul >= 0:
            line = data.count(b"\n", 0, nul) + 1
            raise ParseError(f"binary file (NUL byte at offset {nul}), not LaTeX", file=name,
                             line=line, column=nul - (data.rfind(b"\n", 0, nul) + 1) + 1)
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = data.count(b"\n", 0, exc.start) + 1
            raise ParseError(f"not UTF-8 text (byte {data[exc.start]:#04x} at offset {exc.start})",
                             file=name, line=line,
                             column=exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1) from None
        return cls(text, name, anchors, notation)

    # ---------------------------------------------------------------- queries
    def ids(self) -> list[str]:
        """Every label of the file, sorted."""
        return sorted(self.labels)

    def has(self, id: str) -> bool:
        try:
            self.display(id)
            return True
        except LabelNotFound:
            return False

    def display(self, id: str) -> Display:
        """The math addressed by ``id`` (a label, or an anchor's id).

        Raises
        ------
        LabelNotFound
            If ``id`` is no label of this file and no anchor finds it.
        ParseError
            If ``id`` labels something that is not math (a table, a figure, a section).
        """
        if not isinstance(id, str):
            raise LabelNotFound(f"id must be a string, got {type(id).__name__}", file=self.name)
        d = self._cache.get(id)
        if d is None:
            d = self._cache[id] = self._resolve(id)
        return d

    def displays(self) -> list[Display]:
        """Every top-level display environment of the file, in order (ids ``display@LINE``
        unless a single label names it)."""
        out = []
        for env in self._top_math_envs():
            line, _ = self.where.line_col(env.begin)
            out.append(self._env_display(f"display@{line}", env))
        return out

    def inline_math(self) -> list[tuple[str, int, int]]:
        """(latex, line, column) of every inline math region."""
        out = []
        for r in self._inlines:
            line, col = self.where.line_col(r.start)
            out.append((self.clean[r.start:r.stop], line, col))
        return out

    # ---------------------------------------------------------------- resolution
    def _resolve(self, id):
        if id in self.labels:
            return self._label_display(id)
        anchor = self.anchors.get(id)
        if anchor is not None:
            return self._anchor_display(id, anchor)
        raise LabelNotFound(f"no \\label or anchor with id {id!r}",
                            file=self.name, label=id)

    def _env_of(self, pos):
        """Innermost environment containing offset pos."""
        best = None
        for env in self._envs:
            if env.begin <= pos < env.end and (best is None or env.begin >= best.begin):
                best = env
        return best

    def _math_ancestor(self, env):
        """The outermost math environment that is env or contains it, or None."""
        found = None
        while env is not None:
            if env.name in MATH_ENVS:
                found = env
            env = self._envs[env.parent] if env.parent is not None else None
        return found

    def _top_math_envs(self):
        return [e for e in self._envs if e.name in MATH_ENVS and self._math_ancestor(e) is e]

    def _env_rows(self, env):
        """Rows of a math environment as (start, stop, group, system).

        A row that is a nested ``aligned``/``split``/... block is replaced by the block's rows
        (``group`` is then the block).  If the block stands in ``NAME: \\left\\lbrace ...
        \\right.`` it is a system of equations and ``system`` is its name (``""`` if unnamed);
        otherwise ``system`` is None.
        """
        rows = []
        for a, b in split_rows(self.clean, env.start, env.stop):
            nested = [e for e in self._envs if e.parent == env.index and e.name in NESTED_ENVS
                      and a <= e.begin and e.end <= b]
            if len(nested) == 1:
                sub = nested[0]
                before = _blank(self.clean[a:sub.begin])
                after = _blank(self.clean[sub.end:b])
                pre, post = _SYSTEM_PREFIX.match(before), _SYSTEM_SUFFIX.match(after)
                system = None
                if pre and post:
                    system = (pre.group("name") or "").strip()
                elif before.strip() or after.strip(" \t\r\n.,"):
                    rows.append((a, b, env.index, None))  # the converter reports the block
                    continue
                for sa, sb in split_rows(self.clean, sub.start, sub.stop):
                    rows.append((sa, sb, sub.index, system))
                continue
            rows.append((a, b, env.index, None))
        return rows

    def _env_display(self, id, env, kind="display"):
        rows = self._env_rows(env)
        if not rows:
            raise ParseError("empty display", file=self.name, label=id,
                             line=self.where.line_col(env.begin)[0])
        systems = {r[3] for r in rows if r[3] is not None}
        return Display(self, id, kind, [(a, b, g) for a, b, g, _ in rows], env=env.name,
                       system=next(iter(systems)) if len(systems) == 1 else None)

    def _group_display(self, id, group_env):
        spans = []
        for env in self._envs:
            if env.name in MATH_ENVS and group_env.begin < env.begin and env.end <= group_env.end \
                    and self._math_ancestor(env) is env:
                spans += [(a, b, g) for a, b, g, _ in self._env_rows(env)]
        if not spans:
            raise ParseError("subequations without math", file=self.name, label=id)
        return Display(self, id, "group", spans, env="subequations")

    def _label_display(self, label):
        pos = self.labels[label]
        env_i = self._label_env[label]
        env = self._envs[env_i] if env_i is not None else None
        if env is None:
            raise ParseError("the label is not on a display (outside any environment)",
                             file=self.name, label=label, **self._lc(pos))
        if env.name == "subequations":
            return self._group_display(label, env)
        top = self._math_ancestor(env)
        if top is None:
            if any(e.name == "tabular" for e in self._descendants(env)) or env.name in ("table", "tabular"):
                raise ParseError("the label is on a table; use table()", file=self.name,
                                 label=label, **self._lc(pos))
            raise ParseError(f"the label is on a {env.name} environment, not on a display",
                             file=self.name, label=label, **self._lc(pos))
        whole = self._env_display(label, top)
        rows = self._env_rows(top)
        hit = [r for r in rows if r[0] <= pos <= r[1]]
        if not hit:  # the label stands outside the rows (after a split block): the whole display
            return whole
        a, b, grp, system = hit[0]
        if system is not None:
            # a system block: the whole block, state and output equations
            block = [(ra, rb, g) for ra, rb, g, s in rows if g == grp]
            return Display(self, label, "system", block, env=self._envs[grp].name, system=system,
                           whole=whole)
        if len(rows) == 1:
            return Display(self, label, "display", [(a, b, grp)], env=top.name)
        return Display(self, label, "row", [(a, b, grp)], env=top.name, whole=whole)

    def _descendants(self, env):
        return [e for e in self._envs if env.begin < e.begin and e.end <= env.end]

    def _lc(self, pos):
        line, col = self.where.line_col(pos)
        return {"line": line, "column": col}

    def _next_region(self, pos):
        """The first math region (display env, subequations or inline) starting at or after pos."""
        best = None
        for env in self._envs:
            if env.begin >= pos and (env.name in MATH_ENVS or env.name == "subequations") \
                    and (env.name == "subequations" or self._math_ancestor(env) is env):
                if best is None or env.begin < best[0]:
                    best = (env.begin, "env", env)
        for r in self._inlines:
            if r.begin >= pos and (best is None or r.begin < best[0]):
                best = (r.begin, "inline", r)
        return best

    # ---------------------------------------------------------------- anchors
    def _prose(self, id, text):
        """Offset just after the unique occurrence of ``text``."""
        hits = list(_flex(text).finditer(self.clean))
        # ``id`` is what the anchor locates (a claim id, a definition), not a \label
        if not hits:
            raise LabelNotFound(f"{id}: anchor text {text!r} not found", file=self.name)
        if len(hits) > 1:
            line, _ = self.where.line_col(hits[1].start())
            raise ParseError(f"{id}: anchor text {text!r} is not unique (also at line {line}): "
                             "give more of the sentence", file=self.name)
        return hits[0].end()

    def _top_env_of_label(self, id, label):
        if label not in self.labels:
            raise LabelNotFound(f"anchor label {label!r} not found", file=self.name, label=id)
        env_i = self._label_env[label]
        top = self._math_ancestor(self._envs[env_i]) if env_i is not None else None
        if top is None:
            raise LabelNotFound(f"anchor label {label!r} is not on a display", file=self.name,
                                label=id)
        return top

    def _anchor_display(self, id, anchor: Anchor):
        if anchor.kind == "containing_label":
            return self._env_display(id, self._top_env_of_label(id, anchor.label))
        if anchor.kind == "before_label":
            top = self._top_env_of_label(id, anchor.label)
            before = [e for e in self._top_math_envs() if e.end <= top.begin]
            if not before:
                raise LabelNotFound(f"no display before {anchor.label!r}", file=self.name, label=id)
            return self._env_display(id, before[-1])
        if anchor.kind == "after_text":
            pos = self._prose(id, anchor.text)
            region = self._next_region(pos)
            if region is None or region[1] != "env":
                raise LabelNotFound(f"no display after {anchor.text!r}", file=self.name, label=id)
            env = region[2]
            if env.name == "subequations":
                return self._group_display(id, env)
            return self._env_display(id, env)
        if anchor.kind == "inline":
            pos = self._prose(id, anchor.text) if anchor.text else 0
            spans = []
            for snippet in anchor.math:
                m = self._find_in_math(_flex(snippet), pos)
                if m is None:
                    raise LabelNotFound(f"anchor math {snippet!r} not found", file=self.name,
                                        label=id)
                spans += [(a, b, ("inline", m.start())) for a, b in
                          _split_commas(self.clean, m.start(), m.end())]
                pos = m.end()
            return Display(self, id, "inline", spans)
        raise ParseError(f"unknown anchor kind {anchor.kind!r}", label=id)  # pragma: no cover

    def _find_in_math(self, rx, pos):
        regions = [(r.start, r.stop) for r in self._inlines] + \
                  [(e.start, e.stop) for e in self._top_math_envs()]
        for m in rx.finditer(self.clean, pos):
            if any(a <= m.start() and m.end() <= b for a, b in regions):
                return m
        return None

    # ---------------------------------------------------------------- tables
    def table(self, label: str) -> list[list[str]]:
        """The rows of the ``tabular`` the label belongs to, each a list of cell strings.

        Rules (``\\hline`` ...) are dropped, cells are stripped; the header row is kept.

        Raises
        ------
        LabelNotFound
            If the label is not in the file.
        ParseError
            If the label is not on a table.
        """
        if label not in self.labels:
            raise LabelNotFound("no such table label", file=self.name, label=label)
        pos = self.labels[label]
        env_i = self._label_env[label]
        env = self._envs[env_i] if env_i is not None else None
        if env is None:
            raise ParseError("the label is not on a table", file=self.name, label=label, **self._lc(pos))
        if env.name == "tabular":
            tab = env
        else:
            tabs = [e for e in self._descendants(env) if e.name in ("tabular", "tabular*", "tabularx")]
            if len(tabs) != 1:
                raise ParseError("the label is not on a table" if not tabs else
                                 "the label's environment holds several tables",
                                 file=self.name, label=label, **self._lc(pos))
            tab = tabs[0]
        start = self._skip_args(tab.start, tab.stop)
        rows = []
        for a, b in split_rows(self.clean, start, tab.stop):
            text = _blank(self.clean[a:b], _TABLE_RULES)
            cells = [c.strip() for c in _split_cells(text)]
            if any(cells):
                rows.append(cells)
        return rows

    def table_rational(self, label: str, row: int, column: int) -> sp.Rational:
        """The cell (row, column) of :meth:`table` as an exact Rational."""
        rows = self.table(label)
        try:
            cell = rows[row][column]
        except IndexError:
            raise ParseError(f"table has no cell ({row}, {column})", file=self.name,
                             label=label) from None
        return read_rational(cell, source=self.name, label=label)

    def _skip_args(self, pos, stop):
        """Skip the ``[pos]{colspec}`` arguments after ``\\begin{tabular}``."""
        clean = self.clean
        i = pos
        while i < stop and clean[i].isspace():
            i += 1
        if i < stop and clean[i] == "[":
            i = clean.index("]", i) + 1
        while i < stop and clean[i].isspace():
            i += 1
        if i < stop and clean[i] == "{":
            depth = 0
            while i < stop:
                if clean[i] == "{":
                    depth += 1
                elif clean[i] == "}":
                    depth -= 1
                    if depth == 0:
                        return i + 1
                i += 1
        return pos


def _split_cells(text):
    cells, depth, a = [], 0, 0
    i = 0
    while i < len(text):
        ch = text[i]
        if ch == "\\":
            i += 2
            continue
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        elif ch == "&" and depth == 0:
            cells.append(text[a:i])
            a = i + 1
        i += 1
    cells.append(text[a:])
    return cells
