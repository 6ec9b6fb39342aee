"""The paper's own macros: ``\\newcommand`` without arguments and ``\\DeclareMathOperator``.

A macro without arguments is expanded textually in math before the reader sees it; its body is
then checked by the reader's allow-list like any other math, so a macro can never smuggle in
anything the reader would refuse.  ``\\DeclareMathOperator{\\X}{name}`` is understood only when
``name`` is an operator the reader knows (``sign``, ``Im``, ``Re``, the imaginary unit ``i``);
any other declared operator, and any macro with arguments, stays unknown notation.

Commands the reader knows but LaTeX does not define (``\\imag``, ``\\Imag``, ``\\Real``) mean
something only where the paper declares them; used without a declaration they are unknown
notation too.  ``\\sign`` and ``\\sgn`` are the sign function, as ``dsm check`` reads them, unless
the paper defines them otherwise (a macro of the paper is expanded first).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

#: commands the reader knows that LaTeX itself does not define: they need the paper's declaration
NONSTANDARD = frozenset({"imag", "Imag", "Real"})

#: operator text of ``\DeclareMathOperator`` -> the reader's command for that operator
OPERATORS = {"sign": "\\sign", "sgn": "\\sign", "Im": "\\Imag", "Re": "\\Real",
             "i": "\\imag", "j": "\\imag"}

#: most expansion passes, longest expanded math text
MAX_PASSES = 8
MAX_EXPANDED = 20_000

_DEFINE = re.compile(
    r"\\(?P<cmd>newcommand|renewcommand|providecommand|DeclareMathOperator)\*?\s*"
    r"(?:\{\s*\\(?P<n1>[A-Za-z]+)\s*\}|\\(?P<n2>[A-Za-z]+))\s*(?P<args>\[\s*[0-9]\s*\])?\s*\{")
_DEF = re.compile(r"\\def\s*\\(?P<name>[A-Za-z]+)\s*(?P<params>[^{]*)\{")
_WORD = re.compile(r"\\([A-Za-z]+)")


@dataclass
class Macros:
    """What the paper defines: ``expand`` (name -> body), ``unknown`` (name -> why)."""

    expand: dict = field(default_factory=dict)
    unknown: dict = field(default_factory=dict)
    declared: set = field(default_factory=set)

    def describe(self) -> list[str]:
        out = [f"\\{k} -> {v.strip()}" for k, v in sorted(self.expand.items())]
        out += [f"\\{k}: declared operator" for k in sorted(self.declared - set(self.expand))]
        out += [f"\\{k}: {v}" for k, v in sorted(self.unknown.items())]
        return out


def _braced(text, i):
    """Contents of the brace group opening at text[i] == '{' and the index after it, or None."""
    depth = 0
    for k in range(i, min(len(text), i + MAX_EXPANDED)):
        ch = text[k]
        if ch == "\\":
            continue
        if ch == "{" and (k == 0 or text[k - 1] != "\\"):
            depth += 1
        elif ch == "}" and text[k - 1] != "\\":
            depth -= 1
            if depth == 0:
                return text[i + 1:k], k + 1
    return None


def events(clean: str) -> list:
    """The definitions of a comment-free LaTeX source in file order: (offset, name, kind, value),
    kind "expand" (value the body), "unknown" (value why) or "declared"."""
    out = []
    for hit in _DEFINE.finditer(clean):
        name = hit.group("n1") or hit.group("n2")
        got = _braced(clean, hit.end() - 1)
        if got is None:
            out.append((hit.start(), name, "unknown", "its definition does not close"))
            continue
        body = got[0]
        if hit.group("cmd") == "DeclareMathOperator":
            op = OPERATORS.get(body.strip())
            if op is None:
                out.append((hit.start(), name, "unknown", f"an operator ({body.strip()!r}) lint does not know"))
            else:
                out.append((hit.start(), name, "declared", op))
            continue
        if hit.group("args"):
            out.append((hit.start(), name, "unknown", "a macro with arguments"))
            continue
        out.append((hit.start(), name, "expand", body))
    for hit in _DEF.finditer(clean):
        name = hit.group("name")
        if hit.group("params").strip():
            out.append((hit.start(), name, "unknown", "a \\def with parameters"))
            continue
        got = _braced(clean, hit.end() - 1)
        if got is None:
            out.append((hit.start(), name, "unknown", "its definition does not close"))
            continue
        out.append((hit.start(), name, "expand", got[0]))
    out.sort(key=lambda e: e[0])
    return out


def apply(m: Macros, event) -> None:
    """Put one definition of :func:`events` in force in ``m`` (a later one replaces it)."""
    _, name, kind, value = event
    if kind == "declared":
        m.declared.add(name)
        m.unknown.pop(name, None)
        if value != "\\" + name:
            m.expand[name] = value
        else:
            m.expand.pop(name, None)
    elif kind == "unknown":
        m.unknown[name] = value
        m.expand.pop(name, None)
    else:
        m.expand[name] = value
        m.unknown.pop(name, None)


_GROUPING = re.compile(r"\\begin\s*\{(?P<b>[^{}]*)\}|\\end\s*\{(?P<e>[^{}]*)\}|\\[{}]|(?P<o>\{)|(?P<c>\})")


def _group_ends(clean: str, offsets: list) -> list:
    """For each offset (sorted), where the innermost brace group or environment holding it ends
    (``document`` not counted), or None at the top level.  One pass over the text."""
    out = [None] * len(offsets)
    stack = []          # [start, indices of the offsets inside, is environment]
    k = 0
    for m in _GROUPING.finditer(clean):
        while k < len(offsets) and offsets[k] < m.start():
            if stack:
                stack[-1][1].append(k)
            k += 1
        if m.group("o") is not None or (m.group("b") is not None and m.group("b").strip() != "document"):
            stack.append([m.start(), []])
        elif (m.group("c") is not None or (m.group("e") is not None and m.group("e").strip() != "document")) \
                and stack:
            _, inside = stack.pop()
            for i in inside:
                out[i] = m.end()
    return out


class Timeline:
    """The macros in force at each point of a file, read in file order (:meth:`at`): a definition
    holds from where it stands to the end of the group or environment it stands in."""

    def __init__(self, clean: str):
        evs = events(clean)
        ends = _group_ends(clean, [e[0] for e in evs])
        self._events = evs
        self._todo = sorted([(e[0], 0, i) for i, e in enumerate(evs)]
                            + [(end, 1, i) for i, end in enumerate(ends) if end is not None])
        self._done = 0
        self._saved: dict = {}
        self.state = Macros()

    def at(self, offset: int) -> Macros:
        """The macros in force at ``offset`` (offsets must not decrease between calls)."""
        st = self.state
        while self._done < len(self._todo) and self._todo[self._done][0] < offset:
            _, end, i = self._todo[self._done]
            self._done += 1
            name = self._events[i][1]
            if not end:
                self._saved[i] = (st.expand.get(name), st.unknown.get(name), name in st.declared)
                apply(st, self._events[i])
                continue
            body, why, declared = self._saved.pop(i)
            for table, value in ((st.expand, body), (st.unknown, why)):
                if value is None:
                    table.pop(name, None)
                else:
                    table[name] = value
            (st.declared.add if declared else st.declared.discard)(name)
        return st


def collect(clean: str) -> Macros:
    """Read the definitions of a comment-free LaTeX source (the last definition of a name wins;
    :func:`events` gives them in order, for a reading at each point of the file)."""
    m = Macros()
    for e in events(clean):
        apply(m, e)
    return m


class NotationError(Exception):
    """Math that uses notation lint does not understand; the message is the reason."""


def expand(text: str, macros: Macros) -> str:
    """``text`` with the paper's argument-free macros expanded.

    Raises
    ------
    NotationError
        A macro with arguments, an undeclared non-standard command, an expansion that does not
        end or grows too large.
    """
    for _ in range(MAX_PASSES):
        words = set(_WORD.findall(text))
        for w in words:
            if w in macros.unknown:
                raise NotationError(f"\\{w} is {macros.unknown[w]}")
            if w in NONSTANDARD and w not in macros.declared and w not in macros.expand:
                raise NotationError(f"\\{w} is not defined in the paper")
        todo = words & set(macros.expand)
        if not todo:
            return text
        text = _WORD.sub(lambda mm: (macros.expand[mm.group(1)] + " ")
                         if mm.group(1) in todo else mm.group(0), text)
        if len(text) > MAX_EXPANDED:
            raise NotationError(f"macro expansion grows beyond {MAX_EXPANDED} characters")
    raise NotationError(f"macro expansion does not end after {MAX_PASSES} passes")
