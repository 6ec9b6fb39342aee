"""The paper's notation: declared symbols, the paper's definitions, and math read from LaTeX.

Every piece of math of a claims file or of the paper goes through :func:`dsm_symbolic.reading.latex.
parse_chain` with the declared symbols as its name table; nothing reaches ``eval``, ``sympify``
or ``parse_expr``.  Two rules keep the reading sound:

* every symbol of a parsed expression must be declared in ``[symbols]`` (or be the Laplace
  variable ``s``, or the left side of a definition): an undeclared name is an error, so a symbol
  can never pick up assumptions the paper did not state;
* ``\\Gamma(...)`` is Euler's Gamma function.  The reader takes a Greek capital followed by a
  parenthesis as a product (``\\Gamma (5/4) / \\Gamma (7/4)`` would cancel to ``5/7``), so each
  ``\\Gamma(x)`` is replaced by a placeholder symbol before reading and by ``gamma(x)`` after.
"""

from __future__ import annotations

import re

import sympy as sp

from ...errors import DsmError, ParseError
from .schema import ClaimsFileError, show

_GAMMA = re.compile(r"\\Gamma(?![A-Za-z])\s*(\\left\s*)?\(")
_PLACEHOLDER = "dsmgamma"


def _letters(k):
    out = ""
    k += 1
    while k:
        k, r = divmod(k - 1, 26)
        out = chr(65 + r) + out
    return out


def _close(text, i, left):
    """Index of the ``)`` (or ``\\right)``) that closes the ``(`` just before ``i``."""
    depth = 1
    j = i
    while j < len(text):
        if text.startswith("\\right", j):
            k = j + 6
            while k < len(text) and text[k].isspace():
                k += 1
            if k < len(text) and text[k] == ")" and left and depth == 1:
                return j, k + 1
            j = k
            continue
        ch = text[j]
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return j, j + 1
        j += 1
    return None


class _Probe(dict):
    """A name table that records the names the reader looks up and holds none of them."""

    def __init__(self):
        super().__init__({"\x00": None})  # not empty, so that the reader consults it
        self.asked = []

    def __contains__(self, key):
        self.asked.append(key)
        return False


class Notation:
    """Declared symbols, definitions and a reader bound to them.

    Parameters
    ----------
    spec : Spec
        The validated claims file (:mod:`.schema`).
    """

    def __init__(self, spec):
        from ..latex.convert import parse_math
        from ..modelfile.read import ASSUMPTIONS, RESERVED

        self.symbols = {}
        self.table = {}
        for name, sy in spec.symbols.items():
            if name in RESERVED:
                raise ClaimsFileError(f"symbols.{name}: {name} is reserved ({RESERVED[name]})")
            sym = sp.Symbol(name, **ASSUMPTIONS[sy.assume])
            self.symbols[name] = sym
            self.table[name] = sym
        # The reader folds some names onto one (its alias table: every omega_... is omega).
        # Here a name means only what the file declares: each alias is its own, undeclared
        # symbol unless a declaration's latex spells it.
        from ..latex import names as reader_names

        for alias in reader_names.DEFAULT.aliases:
            if alias not in self.table:
                self.table[alias] = sp.Symbol(alias)
        # the paper's spellings: the name the reader builds for each (before any alias)
        self.latex_spellings = {name: tuple(sy.latex) for name, sy in spec.symbols.items()}
        for name, sy in spec.symbols.items():
            for k, tex in enumerate(sy.latex):
                spelled = self._single_name(tex, f"symbols.{name}.latex[{k}]", "a single symbol")
                self.table[spelled] = self.symbols[name]
        self.laplace = parse_math("s", symbols={})
        self.table["s"] = self.laplace
        if spec.imaginary_unit != "none":
            self.table[spec.imaginary_unit] = sp.I
        if "e" not in self.table:  # e^{-\theta s}, \mathrm{e}^{x}: Euler's number, unless declared
            self.table["e"] = sp.E
        self.allowed = set(self.symbols.values()) | {self.laplace}
        self.definitions = {}   # Symbol -> expression (from the paper's definitions)
        self.derived = {}       # Symbol -> expression (a claim's derived quantity, ``define``)
        self.lazy = {}          # Symbol -> thunk computing a claim's derived quantity
        self.functions = {}     # name -> (thunk, variable): a claim's derived function, G(s)
        # names that a transfer or describing function claim defines (define = "W"): the reader
        # takes them as functions from the start, the defining display included
        defines = [c["define"] for c in spec.claims
                   if c.get("kind") in ("transfer_function", "describing_function")
                   and isinstance(c.get("define"), str) and c["define"] not in spec.symbols]
        # the function names as the file writes them (N_0, N_{0}, \hat G), braces and spaces out
        self.function_texts = frozenset(re.sub(r"[\s{}]", "", t)
                                        for t in (*defines, *getattr(spec, "functions", ())))
        self.function_names = frozenset(self.function_define_name(d) for d in defines) \
            | frozenset(self._function_name(tex, f"paper.functions[{k}]")
                        for k, tex in enumerate(getattr(spec, "functions", ())))
        # declared names of several plain letters (eps): printed as adjacent letters they are
        # the one symbol, never the product e*p*s
        self.words = frozenset(n for n in spec.symbols if len(n) > 1 and n.isascii() and n.isalpha())
        self.implicit = {}      # Symbol -> what it stands for: a root of an HB equation
        self._function_values = {}

    @staticmethod
    def function_define_name(name):
        """The reader's name of a function a claim ``define``-s: the name as given (``W``,
        ``G_S``), or, written as LaTeX (``N_0``, ``N_{1}``), the name the reader gives it
        (``N0``), so that the defining display's ``N_0(A)`` is that function applied."""
        try:
            return Notation._function_name(name, "define")
        except DsmError:
            return name

    @staticmethod
    def _function_name(tex, where):
        """The reader's name of a function the paper applies (``[paper] functions``): ``W``,
        ``N_1`` (read ``N1``), ``\\hat G``."""
        return Notation._single_name(tex, where, "a single name (write W or N_1)")

    @staticmethod
    def _single_name(tex, where, what):
        """The reader's name for ``tex``, which must read as one symbol (else ``what`` it is not)."""
        from ..latex.convert import parse_math

        probe = _Probe()
        try:
            obj = parse_math(tex, source=where, symbols=probe)
        except ParseError as exc:
            raise ClaimsFileError(f"{where}: {str(exc).splitlines()[0]}") from None
        if not isinstance(obj, sp.Symbol) or len(probe.asked) < 1:
            raise ClaimsFileError(f"{where}: {show(tex)} is not {what}")
        return probe.asked[0]

    # ------------------------------------------------------------------ reading
    def _rewrite(self, text, where):
        """``\\Gamma(x)`` -> placeholder symbols; returns (text, {placeholder name: x text})."""
        found = {}
        out = text
        k = 0
        while True:
            m = _GAMMA.search(out)
            if m is None:
                return out, found
            end = _close(out, m.end(), bool(m.group(1)))
            if end is None:
                raise ClaimsFileError(f"{where}: \\Gamma( without its closing parenthesis")
            inner = out[m.end():end[0]]
            name = f"{_PLACEHOLDER}{_letters(k)}"
            found[f"Gamma_{name}"] = inner
            out = out[:m.start()] + f"\\Gamma_{{\\mathrm{{{name}}}}}" + out[end[1]:]
            k += 1
            if k > 50:
                raise ClaimsFileError(f"{where}: more than 50 Gamma functions")

    def chain(self, text, where, *, check=True):
        """One relation chain (:class:`~dsm_symbolic.reading.latex.Chain`), symbols checked."""
        from ..latex.convert import parse_chain

        text, gammas = self._rewrite(text, where)
        try:
            ch = parse_chain(text, source=where, symbols=self.reader_notation())
        except DsmError as exc:
            raise ParseError(str(exc).splitlines()[0]) from None
        if gammas:
            reps = {}
            for pname, inner in gammas.items():
                reps[sp.Symbol(pname)] = sp.gamma(self.expr(inner, where, check=False))
            ch.parts = [p.xreplace(reps) for p in ch.parts]
        if check:
            for p in ch.parts:
                self.check(p, where)
        return ch

    def reader_notation(self):
        """The reader's notation: the declared names (each alias its own name, as in
        ``table``), and as functions the reader's own (``G``, ``N``) and every name a claim has
        ``define``-d as a transfer or describing function (``W``, ``P``, ``N_1``)."""
        from ..latex.names import DEFAULT, Notation as ReaderNotation

        return ReaderNotation({**DEFAULT.symbols, **self.table}, {}, DEFAULT.parameters,
                              DEFAULT.function_bases | self.function_names | frozenset(self.functions),
                              self.words)

    def expr(self, text, where, *, check=True):
        """One expression or statement (relations joined as :meth:`Chain.statement` does)."""
        ch = self.chain(text, where, check=check)
        if ch.leading is not None:
            raise ClaimsFileError(f"{where}: math starts with the relation {ch.leading}")
        if not ch.relations:
            return ch._side(0)
        return ch.statement()

    def check(self, e, where):
        """Every symbol of ``e`` is declared (or defined, or ``s``)."""
        if not hasattr(e, "free_symbols"):
            return e
        bad = sorted((x.name for x in e.free_symbols
                      if x not in self.allowed and not x.name.startswith(f"Gamma_{_PLACEHOLDER}")),
                     key=str)
        if bad:
            tex = _printed(bad[0])
            listed, spelled = (f"'{tex}'", f" ({tex})") if tex != bad[0] else ("it", "")
            hint = (f" (or, if the paper applies {tex} as a function, {tex}(j\\omega), list {listed} in "
                    "[paper] functions)") if bad[0][:1].isupper() else ""
            raise ClaimsFileError(f"{where}: symbol {show(bad[0])}{spelled} is not declared in [symbols]{hint}")
        return e

    # ------------------------------------------------------------------ definitions
    def define(self, sym, value, where, *, derived=False):
        """Record ``sym := value`` (a paper definition, or a claim's derived quantity)."""
        if not isinstance(sym, sp.Symbol):
            raise ClaimsFileError(f"{where}: the left side of a definition must be a symbol, got "
                                  f"{show(sym)}")
        if sym in self.definitions or sym in self.derived or sym in self.lazy:
            raise ClaimsFileError(f"{where}: {sym.name} is defined twice")
        target = self.derived if derived else self.definitions
        target[sym] = value
        self.allowed.add(sym)

    def define_lazy(self, name, thunk, where):
        """``name`` stands for a claim's derived quantity, computed by ``thunk()`` when first
        used (in whichever process decides a claim that needs it)."""
        sym = self.symbols.get(name)
        if sym is None:
            raise ClaimsFileError(f"{where}.define: {show(name)} is not declared in [symbols]")
        if sym in self.definitions or sym in self.lazy:
            raise ClaimsFileError(f"{where}.define: {name} is defined twice")
        self.lazy[sym] = thunk

    def define_function(self, name, thunk, var, where):
        """``name(x)`` stands for a claim's derived function of ``var`` (``G(s)`` from a transfer
        function claim, ``N(a)`` from a describing function claim), substituted by
        :meth:`expand`; ``Re``/``Im`` of ``G(i w)``, ``w`` real, by the exact frequency response."""
        if name in self.functions or name in self.symbols:
            raise ClaimsFileError(f"{where}.define: {show(name)} is defined twice")
        self.functions[name] = (thunk, var)

    def implicit_in(self, e):
        """The implicitly defined quantities ``e`` holds (symbols standing for a root of an HB
        frequency equation, :attr:`implicit`), as ``"name (what)"`` strings."""
        free = getattr(e, "free_symbols", set())
        return sorted(f"{k.name} ({v})" for k, v in self.implicit.items() if k in free)

    def scaled(self, e):
        """The paper's defined symbols (``\\tilde f := f\\tau``) that ``e`` holds, directly or
        through other definitions, and that carry a declaration of their own (a sign): a
        statement in them may be decided with them as variables (see ``kinds.chain``)."""
        out = set()
        for sym in getattr(e, "free_symbols", set()):
            if sym in self.definitions and any(sym.assumptions0.get(k) for k in
                                               ("positive", "negative", "nonzero", "nonnegative",
                                                "nonpositive")):
                out.add(sym)
        return out

    def _function(self, name):
        if name not in self._function_values:
            self._function_values[name] = self.functions[name][0]()
        return self._function_values[name]

    def _apply_functions(self, e):
        """``e`` with every defined function applied (see :meth:`define_function`)."""
        from ...analysis.hb import derive as hb

        undef = sp.core.function.AppliedUndef
        reps = {}
        for node in e.atoms(sp.re, sp.im):
            arg = node.args[0]
            if isinstance(arg, undef) and str(arg.func) in self.functions and len(arg.args) == 1 \
                    and self.functions[str(arg.func)][1] == self.laplace:
                x = sp.cancel(arg.args[0] / sp.I)
                if x.is_real:
                    # G(i x) = R(x) + i J(x) with R, J real rational functions of x (hb.py)
                    w = sp.Dummy("w", real=True)
                    re_, im_ = hb.frequency_response(self._function(str(arg.func)), self.laplace, w)
                    reps[node] = (re_ if isinstance(node, sp.re) else im_).xreplace({w: x})
        e = e.xreplace(reps)
        apps = {a: self._function(str(a.func)).xreplace({self.functions[str(a.func)][1]: a.args[0]})
                for a in e.atoms(undef) if str(a.func) in self.functions and len(a.args) == 1}
        e = e.xreplace(apps)
        # what is left of Re/Im is over explicit expressions now: let SymPy evaluate it
        return e.replace(lambda n: isinstance(n, (sp.re, sp.im)), lambda n: n.func(n.args[0]))

    def add_definition(self, text, where):
        """``A := B`` or ``A = B`` read from LaTeX; ``A`` may be a new name."""
        from ..latex.convert import parse_chain

        try:
            head = parse_chain(self._rewrite(text, where)[0], source=where, symbols=self.reader_notation())
        except DsmError as exc:
            raise ParseError(str(exc).splitlines()[0]) from None
        if len(head.parts) != 2 or head.relations[0] not in (":=", "=", "\\equiv"):
            raise ClaimsFileError(f"{where}: a definition is NAME := expression, got {show(text)}")
        lhs = head.parts[0]
        if isinstance(lhs, sp.Symbol) and lhs not in self.allowed:
            # a new name, without assumptions (declare it in [symbols] to give it some)
            lhs = sp.Symbol(lhs.name)
            self.table[lhs.name] = lhs
            self.allowed.add(lhs)
        ch = self.chain(text, where)
        self.define(ch.parts[0], ch.parts[1], where)
        self.expand(ch.parts[1], where)  # a cycle is an error now, not at decision time

    def expand(self, e, where="expression", *, keep=(), keep_derived=()):
        """``e`` with every defined symbol replaced by its definition (to a fixed point); the
        paper's definitions of the symbols in ``keep`` are left in place, and so are the
        quantities claims derive (``define``) for the symbols in ``keep_derived`` (the variable of
        a frequency equation stays its variable, whatever claim names its root)."""
        if not hasattr(e, "xreplace"):
            return e
        if self.functions or e.has(sp.re, sp.im):
            e = self._apply_functions(e)
        defs = {k: v for k, v in self.definitions.items() if k not in keep}
        for _ in range(len(self.definitions) + len(self.lazy) + 1):
            free = getattr(e, "free_symbols", set())
            for sym in (free & set(self.lazy)) - set(keep_derived):
                if sym not in self.derived:
                    self.derived[sym] = _lowest_terms(self.lazy[sym]())
            reps = {k: v for k, v in {**defs, **self.derived}.items() if k in free and k not in keep_derived}
            if not reps:
                return e
            e = e.xreplace(reps)
        raise ClaimsFileError(f"{where}: the definitions refer to each other in a cycle")


def _printed(name):
    """How the paper prints a reader's name of a letter in a math alphabet (``Wcal`` is
    ``\\mathcal{W}``, as SymPy spells the suffix), else the name."""
    from ..latex.names import FONTS

    if not any(name.split("_")[0].endswith(suffix) for suffix in set(FONTS.values())):
        return name
    tex = sp.latex(sp.Symbol(name))
    return tex if tex.startswith("\\math") or tex.startswith("\\bold") else name


def _lowest_terms(e):
    """A derived quantity in lowest terms when it is a rational function of its symbols (a
    claim that names it, an extremum or a monotone statement, then hands the prover the
    rational function, not the unreduced form a derivation left); anything else as it is."""
    from ...decision.exact import ratfunc

    if not isinstance(e, sp.Expr) or e.is_number:
        return e
    try:
        el = ratfunc.fraction_field_element(e)
    except (ZeroDivisionError, TypeError, ValueError):
        return e
    return lowest_with_radicals(e) if el is None else ratfunc.to_expr(el)


def lowest_with_radicals(e):
    """``e`` in lowest terms through ``x = y^d`` (``y > 0``) for each positive symbol under a
    root of order ``d``, and ``\\pi``, ``\\Gamma(q)``, ``e^q`` as indeterminates: an identity of
    rational functions there holds at their values wherever ``e`` is defined (a super-twisting
    amplitude ``4W^{3/2}\\sqrt{b}\\mu(...)/(\\pi\\lambda(...))`` is ``4W^2\\mu^2\\Gamma(7/4)^2/
    (\\pi\\lambda^2\\Gamma(5/4)^2)``); ``e`` itself where that is no rational function."""
    from ...decision.exact import ratfunc

    if sp.count_ops(e) > 400:
        return e
    roots = {}
    for p in e.atoms(sp.Pow):
        if p.base.is_Symbol and p.base.is_positive and p.exp.is_Rational and p.exp.q > 1:
            roots[p.base] = sp.ilcm(roots.get(p.base, 1), p.exp.q)
    consts = {c: sp.Dummy(f"c{k}", positive=True) for k, c in enumerate(sorted(
        (c for c in e.atoms(sp.gamma, sp.exp) if c.is_number), key=sp.default_sort_key))}
    if e.has(sp.pi):
        consts[sp.pi] = sp.Dummy("pi", positive=True)
    if not roots and not consts:
        return e
    ys = {x: sp.Dummy(x.name, positive=True) for x in roots}
    try:
        e2 = sp.powdenest(e.xreplace(consts).xreplace({x: ys[x] ** roots[x] for x in roots}), force=True)
        el = ratfunc.fraction_field_element(e2)
    except (ZeroDivisionError, TypeError, ValueError):
        return e
    if el is None:
        return e
    back = {ys[x]: x ** sp.Rational(1, roots[x]) for x in roots}
    back.update({v: c for c, v in consts.items()})
    return ratfunc.to_expr(el).xreplace(back)
