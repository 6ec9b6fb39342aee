"""The constructs of the paper's notation, each converted on its own to a SymPy object.

Atoms and subscripts, function applications, groups and delimiters, ``|..|``, set literals,
matrices and ``\\SI``: :class:`_Constructs` holds these converter steps;
:class:`~.convert._Conv` inherits them.
"""

from __future__ import annotations

import sympy as sp

from . import names as N
from .tables import _CALL_FUNCS, _DELIMS, _FUNCS, _MATRIX_ENVS, _MULTI_FUNCS, _NOISE, _TOP
from .tokens import MAX_EXPONENT_DIGITS


class _Constructs:
    """Converter steps for single constructs (mixed into :class:`~.convert._Conv`)."""

    # ---------------------------------------------------------------- constructs
    def postfix(self, i, j, out):
        t = self.t
        if i < j and t[i].text == "^":
            end = self._transpose(i + 1, j)
            if end:
                out.append(("^{" + self.placeholder(_TOP) + "}", i))
                i = end
            else:
                self.sup += 1
                try:
                    ex, i = self.arg(i + 1, j, "^")
                finally:
                    self.sup -= 1
                out.append(("^{" + self.placeholder(ex) + "}", i))
            if i < j and t[i].text == "^":
                raise self.err("double superscript", i)
        if i < j and t[i].text == "_":
            raise self.err("subscript on something that is not a symbol", i)
        return i

    def _transpose(self, i, j):
        """The end of a transpose sign at token i, a superscript's contents (``\\top``,
        ``\\mathsf{T}``, ``\\mathsf T``, either braced), else 0."""
        t = self.t
        if i < j and t[i].text == "{":
            k = self.close_of(i)
            return k + 1 if self._transpose(i + 1, k) == k else 0
        if i < j and t[i].text == "\\top":
            return i + 1
        if i + 1 < j and t[i].text == "\\mathsf":
            if t[i + 1].text == "T":
                return i + 2
            if t[i + 1].text == "{" and i + 3 < j and t[i + 2].text == "T" and t[i + 3].text == "}":
                return i + 4
        return 0

    def arg(self, i, j, what):
        """A macro argument: a braced group or a single token (TeX rules)."""
        t = self.t
        while i < j and t[i].text in _NOISE:
            i += 1
        if i >= j:
            raise self.err(f"{what} is missing an argument", i - 1 if i else 0)
        tk = t[i]
        if tk.text == "{":
            k = self.close_of(i)
            return self.sub(i + 1, k, f"argument of {what}"), k + 1
        if tk.kind == "num":
            if len(tk.text) > 1:
                raise self.err(f"ambiguous argument {tk.text!r} of {what}: TeX takes one digit; "
                               "use braces", i)
            return self.number(i), i + 1
        if tk.kind == "letter" or tk.text[1:] in N.GREEK:
            return self.name_symbol(self.base_name(i)), i + 1
        if tk.text == "\\pi":
            return sp.pi, i + 1
        raise self.err(f"{what} is missing an argument", i)

    def number(self, i):
        tx = self.t[i].text
        if self.sup and len(tx.replace(".", "")) > MAX_EXPONENT_DIGITS:
            raise self.err(f"exponent {tx} has more than {MAX_EXPONENT_DIGITS} digits", i)
        if "." in tx:
            a, b = tx.split(".")
            return sp.Rational(int(a + b), 10 ** len(b))
        return sp.Integer(int(tx))

    def base_name(self, i):
        tk = self.t[i]
        return tk.text if tk.kind == "letter" else tk.text[1:]

    def name_symbol(self, name):
        return self.notation.symbol_for(name, self.table)

    def atom(self, i, j):
        """Read one atom of notation; returns ([base, num, accents, text], next index)."""
        t = self.t
        tk = t[i]
        tx = tk.text
        if tk.kind == "letter" or tx[1:] in N.GREEK:
            word, i = self.word(i, j)
            parts = [word, "", "", ""]
        elif tx in ("\\mathrm", "\\mathit", "\\rm"):
            if i + 1 >= j or t[i + 1].text != "{":
                raise self.err(f"{tx} needs a braced argument", i)
            k = self.close_of(i + 1)
            letters = [x.text for x in t[i + 2:k]]
            if not letters or not all(x.kind in ("letter", "num") for x in t[i + 2:k]) \
                    or t[i + 2].kind != "letter":
                raise self.err(f"{tx}{{...}} must contain a name", i)
            parts = ["".join(letters), "", "", ""]
            i = k + 1
        elif tx[1:] in N.FONTS:
            parts, i = self.font_letter(i, j)
        elif tx[1:] in N.ACCENTS:
            acc = N.ACCENTS[tx[1:]]
            i += 1
            while i < j and t[i].text in _NOISE:
                i += 1
            if i >= j:
                raise self.err(f"{tx} is missing an argument", i - 1)
            if t[i].text == "{":
                k = self.close_of(i)
                if k == i + 1:
                    raise self.err(f"{tx} of an empty group", i)
                parts, end = self.atom(i + 1, k)
                if end != k:
                    raise self.err(f"{tx}{{...}} must contain a single symbol", end)
                i = k + 1
            elif t[i].kind == "letter" or t[i].text[1:] in N.GREEK or t[i].text[1:] in N.ACCENTS \
                    or t[i].text[1:] in N.FONTS:
                parts, i = self.atom(i, j) if t[i].text[1:] in N.ACCENTS else \
                    self.font_letter(i, j) if t[i].text[1:] in N.FONTS else \
                    ([self.base_name(i), "", "", ""], i + 1)
            else:
                raise self.err(f"{tx} must be applied to a symbol", i)
            parts = list(parts)
            parts[2] += acc
        else:  # e.g. \hat{1}
            raise self.err(f"not a symbol: {tx!r}", i)
        deco, i = self.decorations(i, j)
        parts[2] += deco
        sign, i = self.sign_subscript(i, j)
        parts[2] += sign
        if i < j and t[i].text == "_":
            if parts[1] or parts[3] or sign:
                raise self.err("double subscript", i)
            sub, i = self.subscript(i + 1, j)
            if sub.isdigit():
                parts[1] = sub
            else:
                parts[3] = sub
            if i < j and t[i].text == "_":
                raise self.err("double subscript", i)
        deco, i = self.decorations(i, j)
        parts[2] += deco
        return parts, i

    def font_letter(self, i, j):
        """A letter in a math alphabet at token i (``\\mathcal{W}``, ``\\mathbf x``,
        ``\\boldsymbol{\\sigma}``): ([base, "", alphabet suffix, ""], next index).  The letter
        is a name of its own (:data:`~.names.FONTS`), never the plain letter."""
        t = self.t
        tx = t[i].text
        k = self.past_noise(i + 1, j)
        if k < j and t[k].text == "{":
            inner, after = [x for x in t[k + 1:self.close_of(k)] if x.text not in _NOISE], self.close_of(k) + 1
        else:
            inner, after = t[k:k + 1] if k < j else [], k + 1
        if len(inner) != 1 or not (inner[0].kind == "letter" or inner[0].text[1:] in N.GREEK):
            raise self.err(f"{tx} must be applied to one letter, such as {tx}{{W}}", i)
        base = inner[0].text if inner[0].kind == "letter" else inner[0].text[1:]
        return [base, "", N.FONTS[tx[1:]], ""], after

    def past_noise(self, k, j):
        """The first token at or after ``k`` (before ``j``) that is no spacing."""
        while k < j and self.t[k].text in _NOISE:
            k += 1
        return k

    def word(self, i, j):
        """The base name at letter or Greek token i: a multi-letter name of the notation's
        ``words`` written as adjacent plain letters (``eps``) is that name, else one letter."""
        t = self.t
        words = getattr(self.notation, "words", ())
        if t[i].kind == "letter" and words:
            k = i + 1
            while k < j and t[k].kind == "letter" and t[k].pos == t[k - 1].pos + 1:
                k += 1
            run = "".join(x.text for x in t[i:k])
            if k - i > 1 and run in words:
                return run, k
        return self.base_name(i), i + 1

    def decorations(self, i, j):
        """A superscript that names rather than raises (``^\\star``, ``^*``, ``^{\\min}``,
        ``^{\\mathrm{T}}``, ``^\\prime``) and primes ``'``: (suffix for the name, next index);
        ("", i) when what follows is a power or nothing."""
        t = self.t
        out = ""
        while i < j:
            if t[i].text == "'":
                out, i = out + "prime", i + 1
                continue
            if t[i].text != "^" or i + 1 >= j:
                break
            a, b = i + 1, i + 2
            if t[a].text == "{":
                a, b = a + 1, self.close_of(a)
            name = self._decoration(a, b)
            if name is None:
                break
            out += name
            i = b + 1 if t[i + 1].text == "{" else b
        return out, i

    _DECORATIONS = {"\\star": "star", "*": "star", "\\ast": "star", "\\prime": "prime", "\\min": "min",
                    "\\max": "max", "\\dagger": "dagger", "\\ddagger": "ddagger", "\\sharp": "sharp",
                    "\\flat": "flat"}

    def _decoration(self, a, b):
        """The name of the decoration in tokens [a, b) or None (a power)."""
        t = self.t
        if b == a + 1 and t[a].text in self._DECORATIONS:
            return self._DECORATIONS[t[a].text]
        if t[a].text in ("\\mathrm", "\\rm") and a + 1 < b and t[a + 1].text == "{" \
                and self.close_of(a + 1) == b - 1:
            inner = t[a + 2:b - 1]
            text = "".join(x.text for x in inner)
            # an upright word labels (A^{\mathrm{T}}, x^{\mathrm{ref}}); an upright digit
            # (x^{\mathrm{2}}) and the upright constants e, i, j are powers
            if inner and inner[0].kind == "letter" and all(x.kind in ("letter", "num") for x in inner) \
                    and text not in ("i", "j", "e"):
                return text
        return None

    #: a sign as the whole subscript names a branch: ``A_+`` is ``Aplus``, ``\\omega_{\\pm}`` is
    #: ``omegapm`` (one symbol, as a decoration)
    _SIGN_SUBSCRIPTS = {"+": "plus", "-": "minus", "\\pm": "pm", "\\mp": "mp"}

    def sign_subscript(self, i, j):
        """``_+``, ``_-``, ``_\\pm``, ``_\\mp`` (braced or not) at token i: (suffix, next index);
        ("", i) for any other subscript or none."""
        t = self.t
        if i + 1 >= j or t[i].text != "_":
            return "", i
        if t[i + 1].text in self._SIGN_SUBSCRIPTS:
            return self._SIGN_SUBSCRIPTS[t[i + 1].text], i + 2
        if t[i + 1].text == "{" and i + 3 < j and t[i + 2].text in self._SIGN_SUBSCRIPTS \
                and t[i + 3].text == "}":
            return self._SIGN_SUBSCRIPTS[t[i + 2].text], i + 4
        return "", i

    def subscript(self, i, j):
        """Text of a subscript: letters, digits and Greek names, ``\\mathrm`` and commas dropped."""
        t = self.t
        if i >= j:
            raise self.err("subscript is missing", i - 1)
        tk = t[i]
        if tk.text == "{":
            k = self.close_of(i)
            text = self._subscript_text(i + 1, k)
            return text, k + 1
        if tk.text in ("\\mathrm", "\\mathit", "\\rm", "\\text"):
            if i + 1 >= j or t[i + 1].text != "{":
                raise self.err(f"{tk.text} needs a braced argument", i)
            k = self.close_of(i + 1)
            return self._subscript_text(i + 2, k), k + 1
        if tk.kind == "num":
            if len(tk.text) > 1:
                raise self.err(f"ambiguous subscript {tk.text!r}: TeX takes one digit; use braces", i)
            return tk.text, i + 1
        if tk.kind == "letter" or tk.text[1:] in N.GREEK:
            return self.base_name(i), i + 1
        if tk.text in ("\\min", "\\max"):
            return tk.text[1:], i + 1
        raise self.err(f"unsupported subscript {tk.text!r} (write a letter, a digit or a braced "
                       "name such as _{\\mathrm{p}})", i)

    def _subscript_text(self, i, k):
        t = self.t
        out = []
        while i < k:
            tk = t[i]
            if tk.text in ("\\mathrm", "\\mathit", "\\rm", "\\text"):
                if i + 1 >= k or t[i + 1].text != "{":
                    raise self.err(f"{tk.text} needs a braced argument", i)
                kk = self.close_of(i + 1)
                out.append(self._subscript_text(i + 2, kk))
                i = kk + 1
                continue
            if tk.kind in ("letter", "num"):
                if "." in tk.text:
                    raise self.err("decimal number in a subscript", i)
                out.append(tk.text)
            elif tk.text[1:] in N.GREEK or tk.text in ("\\min", "\\max"):
                out.append(tk.text[1:])
            elif tk.text in (",",) or tk.text in _NOISE:
                pass
            else:
                raise self.err(f"unsupported {tk.text!r} in a subscript", i)
            i += 1
        text = "".join(out)
        if not text:
            raise self.err("empty subscript", i)
        return text

    def atom_operand(self, i, j):
        """An atom as an operand: the symbol, a signal without ``(t)``, or a function call."""
        parts, i = self.atom(i, j)
        base, num, acc, text = parts
        name = base + num + acc + (("_" + text) if text else "")
        if i < j and self._is_open_paren(i):
            fb = self.notation.function_bases
            # G_c(s) is G's; \mathcal{W}_a(s) is Wcal's (a letter in an alphabet is a base)
            plain = not acc or acc in N.FONTS.values()
            if (plain and base + acc in fb and not num) or name in fb:
                k, inner = self._paren_range(i)
                args = self.arguments(inner[0], inner[1], name)
                return N.function_for(name)(*args), k + 1
            if self.notation.canonical_name(name) not in self.notation.parameters:
                suffix, k = self._time_argument(i, j)
                if suffix is not None:
                    return self.name_symbol(name + suffix), k
        return self.name_symbol(name), i

    def _is_open_paren(self, i):
        t = self.t
        return t[i].text == "(" or (t[i].text == "\\left" and i + 1 < len(t) and t[i + 1].text == "(")

    def _paren_range(self, i):
        """For ``(`` or ``\\left(`` at i: (index of the last closing token, (start, end) inside)."""
        t = self.t
        if t[i].text == "(":
            k = self.close_of(i)
            return k, (i + 1, k)
        k = self.close_of(i)  # the \right
        if t[k + 1].text != ")":
            raise self.err("\\left( closed by a different delimiter", k)
        return k + 1, (i + 2, k)

    def _time_argument(self, i, j):
        """``(t)`` -> "" and ``(t_0)`` -> "0" after a signal; (None, i) if it is something else."""
        t = self.t
        end, (a, b) = self._paren_range(i)
        inner = [x.text for x in t[a:b]]
        if inner == ["t"]:
            return "", end + 1
        if inner in (["t", "_", "0"], ["t", "_", "{", "0", "}"]):
            return "0", end + 1
        return None, i

    def arguments(self, a, b, what):
        """Comma-separated arguments in [a, b)."""
        if a >= b:
            raise self.err(f"{what}() without arguments", a - 1)
        args, start = [], a
        i = a
        while i <= b:
            if i == b or self.t[i].text == ",":
                args.append(self.sub(start, i, f"argument of {what}"))
                start = i + 1
                i += 1
                continue
            i = self.skip(i)
        return args

    def delimited(self, i):
        """``\\left<d> ... \\right<d>`` at i."""
        t = self.t
        k = self.close_of(i)
        open_d, close_d = t[i + 1].text, t[k + 1].text
        inside = (i + 2, k)
        if open_d == "." and close_d in ("|", "\\vert"):
            return self.evaluated(i, k)
        if open_d == ".":
            raise self.err("\\left. is only allowed around a system of equations", i)
        if _DELIMS[open_d] != close_d and not (open_d == "|" and close_d in ("|", "\\vert")):
            raise self.err(f"\\left{open_d} closed by \\right{close_d}", k)
        if open_d in ("(", "["):
            obj = self.sub(*inside, "group")
        elif open_d in ("|", "\\vert", "\\lvert"):
            obj = self.abs_(self.sub(*inside, "absolute value"), i)
        else:
            obj = self.set_literal(*inside)
        return obj, k + 2

    def evaluated(self, i, k):
        """``\\left. X \\right|_{x = a}`` at i (``\\right`` at k): ``X`` with ``x`` replaced by ``a``
        (the evaluation bar), and the index after the subscript."""
        t = self.t
        if not (k + 3 < len(t) and t[k + 2].text == "_" and t[k + 3].text == "{"):
            raise self.err("an evaluation bar \\left. ... \\right| needs its point: \\right|_{x = a}", k)
        end = self.close_of(k + 3)
        eqs = [m for m in range(k + 4, end) if t[m].text == "="]
        if len(eqs) != 1:
            raise self.err("an evaluation bar's point is one equation: \\right|_{x = a}", k + 3)
        var = self.sub(k + 4, eqs[0], "variable of the evaluation bar")
        at = self.sub(eqs[0] + 1, end, "point of the evaluation bar")
        if not isinstance(var, sp.Symbol) or not isinstance(at, sp.Expr):
            raise self.err("an evaluation bar's point is a name set to an expression: \\right|_{x = a}", k + 3)
        inner = self.sub(i + 2, k, "evaluated expression")
        if not isinstance(inner, (sp.Expr, sp.MatrixBase)):
            raise self.err("an evaluation bar around something that is not an expression", i)
        return inner.xreplace({var: at}), end + 1

    def abs_(self, inner, i):
        if isinstance(inner, sp.MatrixBase):
            raise self.err("absolute value of a matrix", i)
        if not isinstance(inner, sp.Expr):
            raise self.err("absolute value of something that is not an expression", i)
        return sp.Abs(inner)

    def set_literal(self, a, b):
        if a >= b:
            return sp.S.EmptySet
        return sp.FiniteSet(*self.arguments(a, b, "set"))

    def frac_operand(self, i, j):
        """``\\frac{a}{b}`` at ``i`` as an operand: (value, next index)."""
        tx = self.t[i].text
        a, i2 = self.arg(i + 1, j, tx)
        b, i3 = self.arg(i2, j, tx)
        if not (isinstance(a, sp.Expr) and isinstance(b, sp.Expr)):
            raise self.err(f"{tx} of something that is not an expression", i)
        if b == 0:
            raise self.err("a fraction over 0", i)
        return a / b, i3

    def function(self, i, j):
        t = self.t
        tx = t[i].text
        fn = _FUNCS[tx] if tx in _FUNCS else _CALL_FUNCS[tx]
        i += 1
        power = None
        if i < j and t[i].text == "^":
            self.sup += 1
            try:
                power, i = self.arg(i + 1, j, "^")
            finally:
                self.sup -= 1
        while i < j and t[i].text in _NOISE:
            i += 1
        if i >= j:
            raise self.err(f"{tx} is missing its argument", i - 1)
        a = t[i].text
        if a in ("(", "[", "{", "\\lbrace", "\\{"):
            k = self.close_of(i)
            arg = self.sub(i + 1, k, f"argument of {tx}")
            i = k + 1
        elif a == "\\left":
            arg, i = self.delimited(i)
            if isinstance(arg, sp.FiniteSet):  # \Imag\left\lbrace X \right\rbrace
                if len(arg) != 1:
                    raise self.err(f"{tx} takes one argument", i)
                arg = next(iter(arg))
        elif a in ("\\frac", "\\dfrac", "\\tfrac"):
            arg, i = self.frac_operand(i, j)  # \sin\frac{a}{b} is sin(a/b)
        elif t[i].kind in ("letter", "num") or a == "\\pi" or a[1:] in N.GREEK or a[1:] in N.ACCENTS \
                or a[1:] in N.FONTS:
            arg, i = self.bare_argument(i, j, tx)
        else:
            raise self.err(f"{tx} is missing its argument", i)
        if isinstance(arg, sp.MatrixBase):
            raise self.err(f"{tx} of a matrix", i - 1)
        if not isinstance(arg, sp.Expr):
            raise self.err(f"{tx} of something that is not an expression", i - 1)
        obj = fn(arg)
        if power is not None:
            obj = self.power(obj, power, i - 1)
        return obj, i

    def _name_start(self, i):
        t = self.t
        return t[i].kind == "letter" or t[i].text == "\\pi" or t[i].text[1:] in N.GREEK or t[i].text[1:] in N.ACCENTS \
            or t[i].text[1:] in N.FONTS

    def bare_argument(self, i, j, tx):
        """The argument of ``tx`` written without parentheses, from token i: a number or a name
        and the names juxtaposed after it, as papers write them (``\\sin\\omega t`` is
        ``sin(omega t)``, ``\\sin 2x`` is ``sin(2 x)``, ``\\ln 2\\pi f`` is ``ln(2 pi f)``).  It ends
        at an operator, a relation, a space (``\\,``), a group, another function, a decorated name
        (``\\cos\\theta\\dot\\theta`` is ``cos(theta) thetadot``), or a name applied to a parenthesis (``\\sin x\\,W(s)``, ``\\cos\\theta\\,x(t)``: ``W(s)``, ``x(t)`` are
        factors of their own); a power inside it is ambiguous."""
        t = self.t
        factors = []
        while True:
            if not factors and t[i].kind == "num":
                f, k = self.number(i), i + 1
            elif t[i].text == "\\pi":
                f, k = sp.pi, i + 1
            else:
                f, k = self.atom_operand(i, j)
                if factors and (not isinstance(f, sp.Symbol) or any(t[m].text in ("(", "\\left") for m in range(i, k))
                                or (k < j and self._is_open_paren(k))):
                    break  # a function value or a signal of time: a factor after the argument
            if k < j and t[k].text == "^":
                raise self.err(f"ambiguous: write {tx}(x^n) or {tx}^n x", k)
            factors.append(f)
            i = k
            if not (i < j and self._name_start(i)) or t[i].text[1:] in N.ACCENTS:
                # a decorated name after the argument (\cos\theta\dot\theta) is a factor of its own
                # as papers mean it, a derivative or an estimate beside the function: the argument ends
                break
        return sp.Mul(*factors), i

    def multi_function(self, i, j):
        """``\\max(a, b)``, ``\\min\\{a, b\\}``, ``\\max\\left(a, b\\right)``: SymPy's Min/Max."""
        t = self.t
        tx = t[i].text
        k = self.past_noise(i + 1, j)
        if k < j and t[k].text == "_":
            raise self.err(f"{tx} with a subscript (an extremum over a set) is no expression; "
                           "state it as a claim of kind extremum", k)
        if k >= j or t[k].text not in ("(", "\\{", "\\lbrace", "\\left"):
            raise self.err(f"{tx} needs its arguments in parentheses: {tx}(a, b)", i)
        if t[k].text == "\\left":
            end = self.close_of(k)
            a, b, after = k + 2, end, end + 2
        else:
            end = self.close_of(k)
            a, b, after = k + 1, end, end + 1
        args = self.arguments(a, b, tx)
        for x in args:
            if isinstance(x, sp.MatrixBase) or not isinstance(x, sp.Expr):
                raise self.err(f"{tx} of something that is not an expression", i)
        return _MULTI_FUNCS[tx](*args), after

    def matrix(self, i):
        t = self.t
        name, body = self._env_name(i)
        k = self.close_of(i)
        if name not in _MATRIX_ENVS:
            raise self.err(f"environment {name!r} is not allowed in an expression "
                           f"(only {', '.join(sorted(_MATRIX_ENVS))})", i)
        rows, row, start = [], [], body
        p = body
        while p <= k:
            tx = t[p].text if p < k else None
            if p == k or tx in ("&", "\\\\"):
                if p > start:
                    row.append(self.sub(start, p, "matrix entry"))
                elif tx == "&" or row:
                    raise self.err("empty matrix entry", p)
                if tx != "&":
                    if row:
                        rows.append(row)
                    row = []
                start = p + 1
                p += 1
                continue
            p = self.skip(p)
        if not rows:
            raise self.err("empty matrix", i)
        if len({len(r) for r in rows}) != 1:
            raise self.err("matrix rows have different lengths", i)
        for r in rows:
            for e in r:
                if isinstance(e, sp.MatrixBase) or not isinstance(e, sp.Expr):
                    raise self.err("matrix entries must be expressions", i)
        _, after = self._env_name(k)
        return sp.ImmutableMatrix(rows), after

    def si(self, i, j):
        t = self.t
        if i + 1 >= j or t[i + 1].text != "{":
            raise self.err("\\SI needs {number}{unit}", i)
        k = self.close_of(i + 1)
        inner = t[i + 2:k]
        sign = 1
        if inner and inner[0].text == "-":
            sign, inner = -1, inner[1:]
        if len(inner) != 1 or inner[0].kind != "num":
            raise self.err("\\SI{...} must contain a plain number", i)
        value = sign * self.number(i + 2 + (sign == -1))
        if k + 1 >= j or t[k + 1].text != "{":
            raise self.err("\\SI needs {number}{unit}", k)
        k2 = self.close_of(k + 1)
        if not all(x.kind == "letter" for x in t[k + 2:k2]):
            raise self.err("\\SI unit must be letters", k + 1)
        return value, k2 + 1
