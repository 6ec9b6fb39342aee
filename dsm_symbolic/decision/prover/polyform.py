"""The reduced problem in polynomial form, for the quantifier-elimination procedures.

:func:`polynomial_form` turns a :class:`~dsm_symbolic.decision.prover.frontend.Problem` (atoms
``prod f_i^(n_i - d_i) op 0`` over generators: variables, radicals, ``Abs``/``Max``/``Min``,
``pi``/``E``/``gamma(r)``) into polynomial sign conditions over real variables only, in any number
of variables.  Each step is recorded (``steps``) for the certificate.

* ``clear-denominator``: ``prod f^(n - d) op 0`` has the sign of ``prod f^(n + d)`` wherever
  every ``f`` with ``d > 0`` is non-zero (multiplying by ``f^(2d)``, a positive number there);
  the exponent only matters through its parity, so ``f^(n + d)`` becomes ``f`` (odd) or ``f^2``
  (even).  ``f != 0`` is the atom's definedness condition.
* ``square-radical``: a generator ``y = b^(1/q)`` with ``b = N/D`` becomes a fresh variable with
  the graph ``(def /\\ y^q D - N = 0 [/\\ y >= 0 for even q]) \\/ (~def /\\ y = 0)``, where
  ``def = (D != 0 [/\\ N D >= 0 for even q])`` plus the definedness of ``b``'s own generators:
  for every point there is exactly one such ``y`` (the root where ``b`` is defined), so
  quantifying over ``y`` changes nothing, and ``def`` is stated explicitly where it matters.
* ``split-abs``/``split-max-min``: ``a = |u|`` is ``(u >= 0 /\\ a = u) \\/ (u < 0 /\\ a = -u)``;
  ``m = max(u_1..u_k)`` is ``\\/_i (m = u_i /\\ u_i >= u_j for all j)``; again one value per point.
* ``name-constant``: ``pi``, ``E``, ``gamma(r)`` become fresh variables ``c`` with a rigorous
  rational enclosure ``lo <= c <= hi`` (rounded outward from an arb ball), so a verdict for every
  ``c`` in the enclosure holds for the constant; a verdict that differs inside the enclosure is
  reported as depending on it (the caller tightens the enclosure).

The question for a universal statement is then: for all values of every variable,
``G /\\ DefDom /\\ Dom  ==>  DefSt /\\ St`` (``G`` the graphs and enclosures, ``Def*`` the
definedness conditions of the atoms; an undefined statement on the domain is not verified).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp
from flint import fmpq, fmpq_mpoly_ctx

from ...errors import ProverError
from . import logic as L
from .exprs import GenRing, generator_of, is_named_constant
from .numbers import estr, qstr, to_fraction

#: enclosure widths tried for the named constants, coarse to fine (decimal digits)
ENCLOSURE_DIGITS = (6, 15, 40)


def constant_enclosure(c, digits: int) -> tuple[Fraction, Fraction]:
    """Rational ``lo < c < hi`` with ``hi - lo <= 2 * 10**-digits``, rigorous (arb ball rounded
    outward to ``digits`` decimals)."""
    import math

    from flint import arb, ctx, fmpq

    from .numbers import ball_bounds

    old = ctx.prec
    try:
        ctx.prec = int(digits * 3.33) + 64
        if c is sp.pi:
            b = arb.pi()
        elif c is sp.E:
            b = arb.const_e()
        elif isinstance(c, sp.gamma) and c.args[0].is_Rational:
            b = arb(fmpq(int(c.args[0].p), int(c.args[0].q))).gamma()
        else:
            raise ProverError(f"internal: {c} is not a named constant")
        lo, hi = ball_bounds(b)
    finally:
        ctx.prec = old
    scale = 10 ** digits
    lo, hi = to_fraction(lo), to_fraction(hi)
    return (Fraction(math.floor(lo * scale) - 1, scale), Fraction(math.ceil(hi * scale) + 1, scale))


def _all_generators(exprs, variables) -> list:
    """The variables, then every non-polynomial leaf at any depth (inner ones first)."""
    seen: dict = {v: None for v in variables}
    order: list = []

    def walk(e):
        if e.is_Symbol:
            if e not in seen:
                seen[e] = None
            return
        if e.is_Number:
            return
        g = generator_of(e)
        if g is not None:
            gen = g[0]
            if gen in seen:
                return
            for a in (gen.args if not is_named_constant(gen) else ()):
                walk(a)
            seen[gen] = None
            order.append(gen)
            return
        for a in e.args:
            walk(a)

    for e in exprs:
        walk(e)
    syms = sorted((s for s in seen if s.is_Symbol and s not in set(variables)), key=lambda s: s.name)
    return list(variables) + syms + order


_NAME_OK = re.compile(r"^[A-Za-z][A-Za-z0-9]*$")


@dataclass
class PolyForm:
    """Polynomial sign conditions over real variables.

    Leaves of the formulas are ``("r", i)``: ``polys[i] ops[i] 0``; polynomials are
    ``fmpq_mpoly`` in :attr:`ctx` (variables named :attr:`names`).
    """

    names: list  # variable names, in order (original variables first, then fresh ones)
    origin: dict  # name -> the SymPy object it stands for (a symbol, radical, |u|, constant)
    kinds: dict  # name -> "variable" | "radical" | "abs" | "max-min" | "constant"
    ctx: object
    polys: list = field(default_factory=list)
    ops: list = field(default_factory=list)
    graphs: tuple = L.TRUE  # the fresh variables' graphs
    enclosures: dict = field(default_factory=dict)  # constant name -> (lo, hi)
    domain: tuple = L.TRUE  # DefDom /\ Dom
    statement: tuple = L.TRUE  # DefSt /\ St
    defined: tuple = L.TRUE  # DefSt alone
    steps: list = field(default_factory=list)
    vacuous: bool = False
    _index: dict = field(default_factory=dict, repr=False)

    def enclosure_formula(self):
        parts = []
        for name, (lo, hi) in self.enclosures.items():
            x = self.ctx.gens()[self.names.index(name)]
            for bound, op in ((lo, ">="), (hi, "<=")):
                c = self.ctx.from_dict({(0,) * len(self.names): fmpq(bound.numerator, bound.denominator)})
                parts.append(self.leaf(x - c, op))
        return L.AND(*parts)

    def leaf(self, poly, op):
        """The leaf ``poly op 0`` (constants folded to TRUE/FALSE)."""
        if poly.is_constant():
            vals = list(poly.to_dict().values())
            c = to_fraction(vals[0]) if vals else Fraction(0)
            s = (c > 0) - (c < 0)
            return L.TRUE if s in _SIGNS[op] else L.FALSE
        key = (str(poly), op)
        i = self._index.get(key)
        if i is None:
            i = len(self.polys)
            self.polys.append(poly)
            self.ops.append(op)
            self._index[key] = i
        return ("r", i)

    def poly_str(self, i, names=None) -> str:
        return poly_text(self.polys[i], names or self.names)


_SIGNS = {"<": {-1}, "<=": {-1, 0}, ">": {1}, ">=": {0, 1}, "==": {0}, "!=": {-1, 1}}


def poly_text(poly, names, mul=" ") -> str:
    """``poly`` as text with integer-free rational coefficients written ``p/q``."""
    terms = []
    for exps, c in sorted(poly.to_dict().items(), reverse=True):
        c = Fraction(int(c.p), int(c.q))
        mono = mul.join(f"{names[i]}" + (f"^{k}" if k > 1 else "") for i, k in enumerate(exps) if k)
        coef = qstr(abs(c))
        body = mono if (mono and abs(c) == 1) else (f"{coef}{mul}{mono}" if mono else coef)
        terms.append(("- " if c < 0 else "+ ") + body)
    if not terms:
        return "0"
    s = " ".join(terms)
    return s[2:] if s.startswith("+ ") else "-" + s[2:]


def _safe_names(objs) -> list:
    out, used = [], set()
    for o in objs:
        base = o.name.replace("_", "") if isinstance(o, sp.Symbol) else None
        if not base or not _NAME_OK.match(base) or base in used:
            base = None
        out.append(base)
        if base:
            used.add(base)
    return out, used


def polynomial_form(problem, digits: int = ENCLOSURE_DIGITS[0]) -> PolyForm:
    """The polynomial form of ``problem`` with the named constants enclosed to ``digits``."""
    factors = problem.factors
    atoms = problem.atoms
    dom = L.AND(problem.bound_formula, problem.hypotheses)
    # the leaves of each formula on its own: AND of the two is FALSE (no leaves) when the
    # statement is FALSE, yet the domain's atoms are still translated below
    used_atoms = sorted({leaf[1] for f in (dom, problem.statement) for leaf in L.leaves(f) if leaf[0] == "atom"})
    used_fids = sorted({fid for a in used_atoms for fid, _n, _d in atoms[a].factors})
    gens = _all_generators([factors[fid].expr for fid in used_fids], list(problem.variables))
    ring = GenRing(gens)
    names, kinds, origin, gen_name, used = _name_generators(gens)
    ctx = fmpq_mpoly_ctx.get(tuple(names) if names else ("x",), "lex")
    # the generator ring and the polynomial ring have the same variables in the same order
    pf = PolyForm(names=names, origin=origin, kinds=kinds, ctx=ctx, vacuous=problem.vacuous)
    tr = _Translator(pf, ring, gens)
    X = ctx.gens()
    graphs = []
    for g in gens:
        if g.is_Symbol:
            continue
        y = X[names.index(gen_name[g])]
        name = gen_name[g]
        if is_named_constant(g):
            lo, hi = constant_enclosure(g, digits)
            pf.enclosures[name] = (lo, hi)
            pf.steps.append({"kind": "name-constant", "from": estr(g), "to": name,
                             "side_conditions": [f"{qstr(lo)} <= {name} <= {qstr(hi)}"]})
            continue
        if isinstance(g, sp.Abs):
            graph = tr.abs_graph(g, y, name)
        elif isinstance(g, (sp.Max, sp.Min)):
            graph = tr.max_min_graph(g, y, name)
        else:  # b**(1/q)
            graph = tr.radical_graph(g, y, name, g.args[0] in problem.clamp)
        graphs.append(graph)
    pf.graphs = L.AND(*graphs)
    atom_truth, atom_def = tr.atom_conditions(atoms, factors, used_atoms)

    def resolve(leaf):
        return atom_truth[leaf[1]]

    dom_atoms = sorted({leaf[1] for leaf in L.leaves(dom) if leaf[0] == "atom"})
    st_atoms = sorted({leaf[1] for leaf in L.leaves(problem.statement) if leaf[0] == "atom"})
    pf.domain = L.AND(*[atom_def[a] for a in dom_atoms], L.substitute(dom, resolve))
    pf.defined = L.AND(*[atom_def[a] for a in st_atoms])
    pf.statement = L.AND(pf.defined, L.substitute(problem.statement, resolve))
    if any(_is_transcendental_constant(pf.origin[n]) for n in pf.names):
        pf = _collapse_constants(pf, digits, used)
    return pf


_PREFIX = {"variable": "v", "radical": "r", "abs": "a", "max-min": "m", "constant": "c"}


def _name_generators(gens):
    """A variable name for each generator (a symbol keeps its own name where it can), its kind
    and origin, and the set of names taken."""
    symbols = [g for g in gens if g.is_Symbol]
    sym_names, used = _safe_names(symbols)
    names, kinds, origin = [], {}, {}
    counters = dict.fromkeys(_PREFIX, 0)

    def fresh(kind, hint=None):
        if hint and _NAME_OK.match(hint) and hint not in used:
            used.add(hint)
            return hint
        while True:
            counters[kind] += 1
            n = f"{_PREFIX[kind]}{counters[kind]}"
            if n not in used:
                used.add(n)
                return n

    gen_name = {}
    for g in gens:
        if g.is_Symbol:
            n = sym_names[symbols.index(g)] or fresh("variable")
            kinds[n] = "variable"
        elif is_named_constant(g):
            hint = {sp.pi: "pi", sp.E: "e"}.get(g)
            n = fresh("constant", hint)
            kinds[n] = "constant"
        elif isinstance(g, sp.Abs):
            n = fresh("abs")
            kinds[n] = "abs"
        elif isinstance(g, (sp.Max, sp.Min)):
            n = fresh("max-min")
            kinds[n] = "max-min"
        else:
            n = fresh("radical")
            kinds[n] = "radical"
        gen_name[g] = n
        names.append(n)
        origin[n] = g
    return names, kinds, origin, gen_name, used


class _Translator:
    """Expressions over the generator ring as polynomials of ``pf.ctx``, with the definedness
    conditions of the generators they use, and the graphs of the fresh variables."""

    def __init__(self, pf: PolyForm, ring: GenRing, gens):
        self.pf = pf
        self.ring = ring
        self.gens = gens
        self.nv = len(pf.names)
        self.gen_def: dict = {}
        self.ratfunc: dict = {}

    def conv(self, poly):
        ctx = self.pf.ctx
        return ctx.from_dict({tuple(int(k) for k in exps): c for exps, c in poly.to_dict().items()}) \
            if poly.to_dict() else ctx.from_dict({})

    def one(self):
        return self.pf.ctx.from_dict({(0,) * self.nv: 1})

    def rf(self, e):
        got = self.ratfunc.get(e)
        if got is None:
            n, d = self.ring.to_ratfunc(e)
            got = (self.conv(n), self.conv(d))
            self.ratfunc[e] = got
        return got

    def def_of_poly(self, poly) -> tuple:
        parts = []
        for exps in poly.to_dict():
            for i, k in enumerate(exps):
                if k and self.gens[i] in self.gen_def:
                    parts.append(self.gen_def[self.gens[i]])
        return L.AND(*parts)

    def def_of_expr(self, e):
        n, d = self.rf(e)
        return L.AND(self.def_of_poly(n), self.def_of_poly(d),
                     self.pf.leaf(d, "!=") if not d.is_constant() else L.TRUE)

    def abs_graph(self, g, y, name):
        pf = self.pf
        u = g.args[0]
        n, d = self.rf(u)
        du = self.def_of_expr(u)
        nd = n * d
        graph = L.OR(L.AND(du, pf.leaf(nd, ">="), pf.leaf(y * d - n, "==")),
                     L.AND(du, pf.leaf(nd, "<"), pf.leaf(y * d + n, "==")),
                     L.AND(L.NOT(du), pf.leaf(y, "==")))
        self.gen_def[g] = du
        pf.steps.append({"kind": "split-abs", "from": estr(g), "to": name,
                         "side_conditions": [f"{name} = {estr(u)} if {estr(u)} >= 0 else -({estr(u)})"]})
        return graph

    def max_min_graph(self, g, y, name):
        pf = self.pf
        sgn = 1 if isinstance(g, sp.Max) else -1
        args = [self.rf(a) for a in g.args]
        da = L.AND(*[self.def_of_expr(a) for a in g.args])
        cases = []
        for i, (ni, di) in enumerate(args):
            conds = [pf.leaf(y * di - ni, "==")]
            for j, (nj, dj) in enumerate(args):
                if j != i:
                    # u_i - u_j = (ni dj - nj di)/(di dj): its sign times di dj's
                    conds.append(pf.leaf((ni * dj - nj * di) * di * dj * sgn, ">="))
            cases.append(L.AND(da, *conds))
        graph = L.OR(*cases, L.AND(L.NOT(da), pf.leaf(y, "==")))
        self.gen_def[g] = da
        pf.steps.append({"kind": "split-max-min", "from": estr(g), "to": name, "side_conditions": []})
        return graph

    def radical_graph(self, g, y, name, clamp):
        """The graph of ``y = b**(1/q)``; ``clamp``: ``b >= 0`` is known on the domain."""
        pf = self.pf
        b, x = g.args
        q = int(x.q)
        n, d = self.rf(b)
        db = self.def_of_expr(b)
        if q % 2 == 0:
            dg = L.AND(db, L.TRUE if clamp else pf.leaf(n * d, ">="))
            graph = L.OR(L.AND(dg, pf.leaf(y, ">="), pf.leaf(y ** q * d - n, "==")),
                         L.AND(L.NOT(dg), pf.leaf(y, "==")))
            side = [f"{name} >= 0", f"{name}^{q} = {estr(b)}"] + ([] if clamp else [f"{estr(b)} >= 0"])
        else:
            dg = db
            graph = L.OR(L.AND(dg, pf.leaf(y ** q * d - n, "==")), L.AND(L.NOT(dg), pf.leaf(y, "==")))
            side = [f"{name}^{q} = {estr(b)}"]
        self.gen_def[g] = dg
        pf.steps.append({"kind": "square-radical", "from": estr(g), "to": name, "side_conditions": side})
        return graph

    def atom_conditions(self, atoms, factors, used_atoms):
        """The atoms with denominators cleared: each one's truth and definedness condition."""
        pf = self.pf
        atom_truth, atom_def = {}, {}
        cleared = []
        for a in used_atoms:
            atom = atoms[a]
            defs, poly = [], self.one()
            for fid, num, den in atom.factors:
                fp, fd = self.rf(factors[fid].expr)
                if not fd.is_constant():
                    raise ProverError(f"internal: factor {factors[fid].expr} is not a polynomial in the generators")
                defs.append(self.def_of_poly(fp))
                if den:
                    defs.append(L.TRUE if factors[fid].sign else pf.leaf(fp, "!="))
                    cleared.append(factors[fid].expr)
                e = num + den
                if e:
                    poly = poly * (fp if e % 2 else fp * fp)
            atom_def[a] = L.AND(*defs)
            if atom.const == 0:
                atom_truth[a] = L.TRUE if 0 in _SIGNS[atom.op] else L.FALSE
            else:
                atom_truth[a] = pf.leaf(poly, atom.op)
        if cleared:
            pf.steps.append({"kind": "clear-denominator",
                             "from": ", ".join(dict.fromkeys(estr(c) for c in cleared)),
                             "to": "multiplied by the square of each",
                             "side_conditions": [f"{estr(c)} != 0" for c in dict.fromkeys(cleared)]})
        return atom_truth, atom_def


def _is_transcendental_constant(e) -> bool:
    """Free of symbols and built from pi, E or Gamma values."""
    return not e.free_symbols and (e.has(sp.pi, sp.E) or any(g.args[0].is_Rational for g in e.atoms(sp.gamma)))


def expression_enclosure(e, digits: int) -> tuple[Fraction, Fraction]:
    """Rational ``lo <= e <= hi`` for a real constant expression, rounded outward to ``digits``
    decimals from an arb ball at a precision above that."""
    import math

    from flint import ctx

    from .arbeval import compile_expr
    from .numbers import ball_bounds

    old = ctx.prec
    try:
        ctx.prec = int(digits * 3.33) + 64
        b = compile_expr(e, ())(())
        if not b.is_finite():
            raise ProverError(f"constant {e} has no finite enclosure")
        lo, hi = ball_bounds(b)
    finally:
        ctx.prec = old
    scale = 10 ** digits
    lo, hi = to_fraction(lo), to_fraction(hi)
    return Fraction(math.floor(lo * scale) - 1, scale), Fraction(math.ceil(hi * scale) + 1, scale)


def _collapse_constants(pf: PolyForm, digits: int, used: set) -> PolyForm:
    """Each polynomial as a polynomial in the non-constant variables whose coefficients are
    constant expressions (pi, Gamma values, radicals of them); a leaf ``sum c_m m op 0`` is
    divided by its leading coefficient when that is transcendental (its sign decided by arb: the
    relation flips when it is negative).  When what is left is ONE transcendental coefficient
    (say ``-2 sqrt(pi) Gamma(5/4)/Gamma(7/4)``), it becomes one enclosed constant in place of
    pi, sqrt(pi), Gamma(5/4), Gamma(7/4) and their graphs (leaves in constants alone decided by
    their exact sign): fewer variables for the decision procedures, and exact, since one
    constant has no relation to lose.  With two or more the exact constants stay (``pf``
    unchanged): ``1/sqrt(pi)`` and ``1/pi`` named apart would lose ``c1^2 = c2``."""
    const_idx = {j for j, n in enumerate(pf.names) if _is_transcendental_constant(pf.origin[n])}
    keep = [n for j, n in enumerate(pf.names) if j not in const_idx]
    used = set(used) - {pf.names[j] for j in const_idx}  # the names of the replaced constants are free
    leaves = _constant_coefficient_leaves(pf, const_idx)
    named = _name_coefficients(leaves, used)
    if len(named) > 1:
        # two named coefficients may be related (1/sqrt(pi) and 1/pi): keep the exact constants
        return pf
    names = keep + list(named.values())
    ctx = fmpq_mpoly_ctx.get(tuple(names) if names else ("x",), "lex")
    out = PolyForm(names=names, origin={n: pf.origin[n] for n in keep}, kinds={n: pf.kinds[n] for n in keep},
                   ctx=ctx, vacuous=pf.vacuous)
    nk = len(keep)
    X = ctx.gens()
    zero = (0,) * len(names)
    for v, n in named.items():
        out.origin[n] = v
        out.kinds[n] = "constant"
        lo, hi = expression_enclosure(v, digits)
        out.enclosures[n] = (lo, hi)
    new_leaf = []
    for item in leaves:
        if not isinstance(item, tuple) or item[0] in ("T", "F"):
            new_leaf.append(item)
            continue
        groups, op = item
        poly = ctx.from_dict({})
        for key, v in groups.items():
            mono = ctx.from_dict({tuple(key) + (0,) * (len(names) - nk): 1})
            if v.is_Rational:
                poly = poly + mono * ctx.from_dict({zero: fmpq(int(v.p), int(v.q))})
            else:
                poly = poly + mono * X[names.index(named[v])]
        new_leaf.append(out.leaf(poly, op))

    def sub(f):
        return L.substitute(f, lambda leaf: new_leaf[leaf[1]])

    out.graphs = sub(pf.graphs)
    out.domain = sub(pf.domain)
    out.defined = sub(pf.defined)
    out.statement = sub(pf.statement)
    gone = {n for j, n in enumerate(pf.names) if j in const_idx}
    out.steps = [st for st in pf.steps if st["to"] not in gone]
    for v, n in named.items():
        lo, hi = out.enclosures[n]
        out.steps.append({"kind": "name-constant", "from": estr(v), "to": n,
                          "side_conditions": [f"{qstr(lo)} <= {n} <= {qstr(hi)}"]})
    return out


_FLIP = {"<": ">", ">": "<", "<=": ">=", ">=": "<=", "==": "==", "!=": "!="}


def _constant_coefficient_leaves(pf: PolyForm, const_idx) -> list:
    """Per leaf of ``pf``: ``(coefficients, op)``, the coefficients (constant expressions) of
    its monomials in the kept variables, or TRUE/FALSE when its sign is decided exactly."""
    from .numbers import constant_sign

    def origin_power(j, k):
        return pf.origin[pf.names[j]] ** k

    leaves = []
    for i, poly in enumerate(pf.polys):
        op = pf.ops[i]
        groups: dict = {}
        for exps, c in poly.to_dict().items():
            key = tuple(int(k) for j, k in enumerate(exps) if j not in const_idx)
            coef = sp.Rational(int(c.p), int(c.q)) * sp.Mul(*[origin_power(j, int(k)) for j, k in enumerate(exps)
                                                                if j in const_idx and k])
            groups[key] = groups.get(key, 0) + coef
        groups = {k: v for k, v in groups.items() if v != 0}
        nonconst = {k: v for k, v in groups.items() if any(k)}
        if not nonconst:
            try:
                sgn = constant_sign(sp.Add(*groups.values())) if groups else 0
            except Exception:  # noqa: BLE001 - undecidable sign: keep the leaf with its constants
                sgn = None
            if sgn is not None:
                leaves.append(L.TRUE if sgn in _SIGNS[op] else L.FALSE)
                continue
        lead = groups[max(groups)]
        if not lead.is_Rational:
            s = constant_sign(lead)
            if s:
                groups = {k: v / lead for k, v in groups.items()}
                if s < 0:
                    op = _FLIP[op]
        leaves.append((groups, op))
    return leaves


def _name_coefficients(leaves, used: set) -> dict:
    """A fresh name (``pi``, ``e`` or ``c<k>``, free in ``used``) for each distinct
    non-rational coefficient of ``leaves``."""
    named: dict = {}  # coefficient expression -> new name
    for item in leaves:
        if isinstance(item, tuple) and item[0] != "T" and item[0] != "F":
            for v in item[0].values():
                if not v.is_Rational and v not in named:
                    hint = {sp.pi: "pi", sp.E: "e"}.get(v)
                    name = hint if hint and hint not in used else None
                    k = 0
                    while name is None:
                        k += 1
                        cand = f"c{k}"
                        if cand not in used:
                            name = cand
                    used.add(name)
                    named[v] = name
    return named


def formula_text(pf: PolyForm, f, leaf_fmt) -> str:
    """A formula as text with ``leaf_fmt(poly_index) -> str`` for the leaves."""
    return L.to_str(f, lambda leaf: leaf_fmt(leaf[1]))


def to_sympy_poly(pf: PolyForm, i) -> sp.Expr:
    """Polynomial ``i`` as a SymPy expression in the ORIGINAL objects (symbols, radicals, pi)."""
    terms = []
    for exps, c in pf.polys[i].to_dict().items():
        mono = [pf.origin[pf.names[j]] ** int(k) for j, k in enumerate(exps) if k]
        terms.append(sp.Mul(sp.Rational(int(c.p), int(c.q)), *mono))
    return sp.Add(*terms)
