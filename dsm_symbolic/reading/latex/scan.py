"""Token walking for the converter: bracket pairs, sub-ranges and the flattening of a sequence.

:class:`_Scan` holds the converter's state (tokens, bracket pairs, placeholders) and the walk
that replaces each construct by a placeholder ``\\variable{vN}``; :class:`~.convert._Conv`
inherits it.
"""

from __future__ import annotations

import sympy as sp

from . import names as N
from .tables import (_CALL_FUNCS, _CLOSERS, _DELIMS, _FRACS, _FUNCS, _MULTI_FUNCS, _NOISE, _OPENERS,
                     _RIGHT_DELIMS, MAX_TERMS, SPLITTERS)
from .tokens import MAX_DEPTH, Tok, Where


class _Scan:
    """Converter state and token walking (mixed into :class:`~.convert._Conv`)."""

    def __init__(self, toks: list[Tok], where: Where, table=None):
        self.t = toks
        self.w = where
        self.notation, self.table = N._notation(table)
        self.ph: dict[str, object] = {}
        self.sup = 0
        self.depth = 0
        self.bits = 0
        self.pairs = self._pairs()

    # ---------------------------------------------------------------- helpers
    def err(self, msg, i=None):
        if i is None:
            return self.w.error(msg)
        pos = self.t[i].pos if i < len(self.t) else (self.t[-1].pos + len(self.t[-1].text)
                                                     if self.t else 0)
        return self.w.error(msg, pos)

    def _env_name(self, i):
        """Name of ``\\begin{name}`` / ``\\end{name}`` at token i and the index after it."""
        t = self.t
        if i + 1 >= len(t) or t[i + 1].text != "{":
            raise self.err(f"{t[i].text} needs an environment name in braces", i)
        j, name = i + 2, []
        while j < len(t) and t[j].text != "}":
            if t[j].kind != "letter" and t[j].text != "*":
                raise self.err(f"bad environment name after {t[i].text}", j)
            name.append(t[j].text)
            j += 1
        if j >= len(t):
            raise self.err(f"unclosed environment name after {t[i].text}", i)
        return "".join(name), j + 1

    def _pairs(self):
        """Index of the closing token of every opener, checked for balance."""
        t, pairs, stack = self.t, {}, []
        i, n = 0, len(t)
        while i < n:
            tx = t[i].text
            if tx == "\\begin" or tx == "\\end":
                name, after = self._env_name(i)
                if tx == "\\begin":
                    stack.append((i, "\\begin", name))
                    if len(stack) > MAX_DEPTH:
                        raise self.err(f"nesting deeper than {MAX_DEPTH}", i)
                else:
                    if not stack or stack[-1][1] != "\\begin" or stack[-1][2] != name:
                        raise self.err(f"\\end{{{name}}} does not match "
                                       + (f"'{self._opener_text(stack[-1])}'" if stack else
                                          "any \\begin"), i)
                    pairs[stack.pop()[0]] = i
                i = after
                continue
            if tx in ("\\left", "\\right"):
                if i + 1 >= n or t[i + 1].text not in (_DELIMS if tx == "\\left" else _RIGHT_DELIMS):
                    raise self.err(f"{tx} must be followed by a delimiter", i)
                if tx == "\\left":
                    stack.append((i, "\\left", t[i + 1].text))
                else:
                    if not stack or stack[-1][1] != "\\left":
                        raise self.err("\\right without matching \\left"
                                       + (f" (open '{self._opener_text(stack[-1])}')" if stack else ""), i)
                    pairs[stack.pop()[0]] = i
                i += 2
                continue
            if tx in _OPENERS:
                stack.append((i, tx, None))
                if len(stack) > MAX_DEPTH:
                    raise self.err(f"nesting deeper than {MAX_DEPTH}", i)
            elif tx in _CLOSERS:
                if not stack or stack[-1][1] != _CLOSERS[tx]:
                    want = f" (open '{self._opener_text(stack[-1])}')" if stack else ""
                    raise self.err(f"unbalanced '{tx}'{want}", i)
                pairs[stack.pop()[0]] = i
            i += 1
        if stack:
            j, kind, _ = stack[-1]
            raise self.err(f"'{self._opener_text(stack[-1])}' is never closed", j)
        return pairs

    def _opener_text(self, entry):
        _, kind, extra = entry
        if kind == "\\begin":
            return f"\\begin{{{extra}}}"
        if kind == "\\left":
            return f"\\left{extra}"
        return kind

    def close_of(self, i):
        return self.pairs[i]

    def skip(self, i):
        """Index just after the bracketed construct opened at i (or i + 1 for a plain token)."""
        tx = self.t[i].text
        if tx not in _OPENERS:
            return i + 1
        k = self.pairs[i]
        if tx == "\\left":
            return k + 2
        if tx == "\\begin":
            return self._env_name(k)[1]
        return k + 1

    def placeholder(self, obj):
        name = f"v{len(self.ph)}"
        self.ph[name] = obj
        return "\\variable{" + name + "}"

    # ---------------------------------------------------------------- sequences
    def sub(self, i, j, what="expression"):
        """Convert the whole token range [i, j) to one SymPy object."""
        if i >= j:
            raise self.err(f"empty {what}", i)
        self.depth += 1
        if self.depth > MAX_DEPTH + 20:
            raise self.err(f"nesting deeper than {MAX_DEPTH}", i)
        try:
            obj, k = self.seq(i, j)
        finally:
            self.depth -= 1
        if k != j:  # pragma: no cover - seq only stops early on a closing bar
            raise self.err("unexpected '|'", k)
        return obj

    def raw(self, i, j):
        """The unevaluated skeleton of [i, j) (placeholders kept) for structural reading."""
        if i >= j:
            raise self.err("empty expression", i)
        obj, _ = self.seq(i, j, raw=True)
        return obj

    def seq(self, i, j, bar=False, raw=False):
        """Convert tokens from i up to j (or a closing ``|`` if ``bar``); returns (obj, stop)."""
        t = self.t
        out: list[tuple[str, int]] = []  # (latex2sympy text, token index)
        expect = True
        start = i
        while i < j:
            i0 = i
            tx = t[i].text
            if tx in _NOISE:
                i += 1
                continue
            if tx == "\\label":
                i = self.skip_label(i, j)
                continue
            if tx in ("|", "\\vert") and not expect and bar:
                return self.finish(out, start), i
            if tx in _FRACS or tx == "\\sqrt":
                text, i3 = self.frac_text(i, j) if tx in _FRACS else self.sqrt_text(i, j)
                self.push(out, text, i, expect)
                expect = False
                i = self.postfix(i3, j, out)
                continue
            if tx in ("+", "-", "*", "/", "\\cdot", "\\times"):
                if expect and tx not in ("+", "-"):
                    raise self.err(f"'{tx}' without a left operand", i)
                out.append(({"*": "\\cdot", "\\times": "\\cdot"}.get(tx, tx), i))
                expect = True
                i += 1
                continue
            obj, i = self.operand(i, j)
            self.push(out, self.placeholder(obj), i0, expect)
            expect = False
            i = self.postfix(i, j, out)
        if bar:
            return None, j
        return self.finish(out, start, raw), i

    def skip_label(self, i, j):
        """The index after ``\\label{...}`` at token i."""
        if i + 1 < j and self.t[i + 1].text == "{":
            return self.close_of(i + 1) + 1
        raise self.err("\\label needs a braced argument", i)

    def frac_text(self, i, j):
        """``\\frac{a}{b}`` at token i as latex2sympy text: (text, next index)."""
        tx = self.t[i].text
        a, i2 = self.arg(i + 1, j, tx)
        b, i3 = self.arg(i2, j, tx)
        return f"\\frac{{{self.placeholder(a)}}}{{{self.placeholder(b)}}}", i3

    def sqrt_text(self, i, j):
        """``\\sqrt[n]{a}`` at token i as latex2sympy text: (text, next index)."""
        t = self.t
        idx = None
        i2 = i + 1
        if i2 < j and t[i2].text == "[":
            k = self.close_of(i2)
            idx = self.sub(i2 + 1, k, "root index")
            i2 = k + 1
        a, i3 = self.arg(i2, j, "\\sqrt")
        text = "\\sqrt" + (f"[{self.placeholder(idx)}]" if idx is not None else "") + \
               f"{{{self.placeholder(a)}}}"
        return text, i3

    def operand(self, i, j):
        """The operand that starts at token i (a name, number, group, function, ...): (object,
        next index)."""
        t = self.t
        tk = t[i]
        tx, kind = tk.text, tk.kind
        if tx in ("|", "\\vert"):
            # after an operand outside bars, a bar opens a factor: k_1|\sigma|^{1/2}
            inner, k = self.seq_bar(i + 1, j)
            if k >= j:
                raise self.err("'|' is never closed", i)
            return self.abs_(inner, i), k + 1
        if tx in _CALL_FUNCS and i + 1 < j and t[i + 1].text in ("(", "\\left"):
            return self.function(i, j)
        if kind in ("letter",) or tx in ("\\mathrm", "\\mathit", "\\rm") or tx[1:] in N.GREEK \
                or tx[1:] in N.ACCENTS or tx[1:] in N.FONTS:
            return self.atom_operand(i, j)
        if kind == "num":
            obj, i = self.printed_number(i, j)
            if i < j and t[i].kind == "num":
                raise self.err("two numbers in a row", i)
            return obj, i
        if tx == "\\num":
            return self.num_macro(i, j)
        if tx in ("{", "(", "["):
            k = self.close_of(i)
            if k >= j:  # pragma: no cover - ranges are always closed
                raise self.err(f"'{tx}' is never closed", i)
            return self.sub(i + 1, k, "group"), k + 1
        return self.operand_macro(i, j)

    def num_macro(self, i, j):
        """``\\num{6.31e-4}`` at token i: (value, next index)."""
        t = self.t
        if i + 1 >= j or t[i + 1].text != "{":
            raise self.err("\\num needs a braced number: \\num{6.31e-4}", i)
        k = self.close_of(i + 1)
        obj, end = self.printed_number(i + 2, k) if i + 2 < k and t[i + 2].kind == "num" \
            else (None, None)
        if end != k or obj is None:
            raise self.err("\\num{...} must hold one number such as 6.31e-4", i)
        return obj, k + 1

    def operand_macro(self, i, j):
        """The operand a control word at token i opens: (object, next index)."""
        tk = self.t[i]
        tx = tk.text
        if tx == "\\left":
            return self.delimited(i)
        if tx in ("\\lbrace", "\\{", "\\lvert"):
            k = self.close_of(i)
            if tx == "\\lvert":
                return self.abs_(self.sub(i + 1, k, "absolute value"), i), k + 1
            return self.set_literal(i + 1, k), k + 1
        if tx in _FUNCS:
            return self.function(i, j)
        if tx in _MULTI_FUNCS:
            return self.multi_function(i, j)
        if tx == "\\begin":
            return self.matrix(i)
        if tx == "\\SI":
            return self.si(i, j)
        const = {"\\pi": sp.pi, "\\imag": sp.I, "\\infty": sp.oo}
        if tx in const:
            return const[tx], i + 1
        raise self.err(self._unexpected(tk), i)

    def printed_number(self, i, j):
        """The number at token i with what prints it whole: ``6.31e-4`` written without spaces
        (an exponent), ``12\\%`` (a percentage); (value, next index)."""
        t = self.t
        obj = self.number(i)
        k = i + 1
        if k + 1 < j and t[k].text in ("e", "E") and t[k].pos == t[i].pos + len(t[i].text):
            m = k + 1
            sign = 1
            if t[m].text in ("-", "+") and t[m].pos == t[k].pos + 1 and m + 1 < j:
                sign = -1 if t[m].text == "-" else 1
                m += 1
            if t[m].kind == "num" and "." not in t[m].text and t[m].pos == t[m - 1].pos + len(t[m - 1].text):
                if self.name_symbol(t[k].text) is not sp.E:
                    raise self.err(f"{t[i].text}{t[k].text}... is ambiguous while e is a symbol "
                                   f"(a product with e, or a power of ten): write "
                                   f"{t[i].text}\\cdot10^{{{'-' if sign < 0 else ''}{t[m].text}}}", i)
                if len(t[m].text) > 3:
                    raise self.err(f"exponent {t[m].text} is out of range", m)
                obj = obj * sp.Integer(10) ** (sign * int(t[m].text))
                k = m + 1
        if k < j and t[k].text == "\\%":
            obj, k = obj / 100, k + 1
        return obj, k

    def seq_bar(self, i, j):
        """Contents of ``| ... |`` starting at i: (object, index of the closing bar)."""
        obj, k = self.seq(i, j, bar=True)
        if k >= j:
            return None, k
        if obj is None:
            raise self.err("empty absolute value", i)
        return obj, k

    def _unexpected(self, tk):
        tx = tk.text
        if tx in SPLITTERS or tx in (":",):
            return f"relation {tx} inside a group (relations may only separate the sides of a chain)"
        if tx in ("\\lim",):
            return "\\lim must begin a side of a relation"
        if tx in ("\\limits", "\\nolimits", "\\to", "\\rightarrow"):
            return f"{tx} outside the subscript of \\lim"
        if tx == "\\\\":
            return "line break '\\\\' inside an expression"
        if tx in ("\\text",):
            return ("\\text{...} (prose) inside math is not supported (between relations write "
                    "\\quad or a comma; a claim in words is at = { sentence = ..., latex = ... })")
        if tx == "^":
            return "superscript without a base"
        if tx == "_":
            return "subscript on something that is not a symbol"
        if tx in (",", ".", ";"):
            return (f"unexpected '{tx}' (several equations in one row are read when each piece "
                    "between the separators is a relation; a list of values is no expression)")
        if tx in ("\\pm", "\\mp"):
            return (f"{tx} stands for two cases: write each case (with + and with -) as its own "
                    "relation (a sign as a whole subscript, A_\\pm, is a name)")
        if tx == "\\top":
            return "\\top outside a superscript"
        return f"unexpected {tx!r}"

    def push(self, out, text, i, expect):
        if len(out) > 2 * MAX_TERMS:
            raise self.err(f"more than {MAX_TERMS} terms in one group; use parentheses", i)
        out.append((text, i))
