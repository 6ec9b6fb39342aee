"""Exact real-root isolation and the sign-invariant decomposition of the real line.

Polynomials are split into irreducible factors over Q (python-flint ``fmpz_poly.factor``).  The
real roots of each factor of degree >= 2 are enclosed by ``complex_roots`` (rigorous: every real
root is returned with an imaginary part exactly 0, each ball isolates one root) and turned into
rational isolating intervals ``[lo, hi]`` whose end points are checked exactly to carry a sign
change.  Intervals of different factors (which have no common roots) are bisected with exact
rational evaluation until they are pairwise disjoint.  The line then falls into open cells (a
rational sample each) and root cells; on every cell every factor has one sign, computed exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_poly, fmpz_poly

from .numbers import INF, qstr, simplest_between, to_fmpq


class ExactFailure(Exception):
    """The exact method cannot finish (reported as UNDECIDED with the message)."""


def sgn(x) -> int:
    return (x > 0) - (x < 0)


def primitive_part(p) -> fmpz_poly:
    """The primitive integer polynomial with positive leading coefficient proportional to p."""
    if isinstance(p, fmpq_poly):
        p = p.numer()
    c = int(p.content())
    if c not in (0, 1):
        p = fmpz_poly([int(x) // c for x in p.coeffs()])
    if p.degree() >= 0 and p.coeffs()[-1] < 0:
        p = -p
    return p


@dataclass
class Root:
    """A real root of the irreducible basis polynomial ``basis`` in ``[lo, hi]`` (exact if equal)."""

    basis: int
    lo: fmpq
    hi: fmpq

    @property
    def exact(self) -> bool:
        return self.lo == self.hi

    def as_dict(self, names):
        d = {"polynomial": names[self.basis]}
        if self.exact:
            d["value"] = qstr(self.lo)
        else:
            d["interval"] = [qstr(self.lo), qstr(self.hi)]
        return d


def isolate_roots(q: fmpz_poly, basis: int) -> list[Root]:
    """Isolating intervals (exact sign change at the ends) of the real roots of irreducible q."""
    d = q.degree()
    if d <= 0:
        return []
    cs = q.coeffs()
    if d == 1:
        r = fmpq(-int(cs[0]), int(cs[1]))
        return [Root(basis, r, r)]
    out = []
    for z, _m in q.complex_roots():
        if not z.imag.is_zero():
            continue
        re = z.real
        mid = _arf(re.mid())
        rad = _arf(re.rad())
        lo, hi = mid - rad, mid + rad
        if lo == hi:  # a point ball: widen (the root is irrational, so never exactly a dyadic)
            eps = fmpq(1, 1 << 60) * (abs(mid) + 1)
            lo, hi = mid - eps, mid + eps
        slo, shi = sgn(q(lo)), sgn(q(hi))
        if slo == 0 or shi == 0 or slo == shi:
            raise ExactFailure(f"root isolation of {q} did not give a sign change")
        out.append(Root(basis, lo, hi))
    out.sort(key=lambda r: r.lo)
    return out


def _arf(x) -> fmpq:
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * (1 << exp)) if exp >= 0 else fmpq(man, 1 << (-exp))


def refine(root: Root, q: fmpz_poly) -> None:
    """Halve the isolating interval of ``root`` (a root of ``q``), keeping the sign change."""
    if root.exact:
        return
    mid = (root.lo + root.hi) / 2
    s = sgn(q(mid))
    if s == 0:
        root.lo = root.hi = mid
        return
    if s == sgn(q(root.lo)):
        root.lo = mid
    else:
        root.hi = mid


def separate(roots: list[Root], basis: list[fmpz_poly]) -> list[Root]:
    """Refine until the intervals are pairwise strictly disjoint; return them sorted."""
    for _ in range(10000):
        roots.sort(key=lambda r: (r.lo, r.hi))
        bad = False
        for a, b in zip(roots, roots[1:]):
            if not a.hi < b.lo:
                bad = True
                if a.basis == b.basis and a.exact and b.exact:
                    raise ExactFailure("duplicate root")
                wa, wb = a.hi - a.lo, b.hi - b.lo
                if wa >= wb:
                    refine(a, basis[a.basis])
                if wb >= wa:
                    refine(b, basis[b.basis])
        if not bad:
            return roots
    raise ExactFailure("could not separate the real roots")


def _simplify(roots: list[Root]) -> list[Root]:
    """Replace isolating end points by the simplest rationals that keep the intervals disjoint.

    Between two isolating intervals there is no root of any basis polynomial, so an end point
    may move anywhere up to half-way towards its neighbour without losing the sign change.
    """
    from .numbers import simplest_in_closed
    for i, r in enumerate(roots):
        if r.exact:
            continue
        if i > 0:
            prev = roots[i - 1].hi
            r.lo = to_fmpq(simplest_in_closed(_frac((prev + r.lo) / 2), _frac(r.lo)))
        else:
            r.lo = to_fmpq(simplest_in_closed(_frac(r.lo - (abs(r.lo) + 1)), _frac(r.lo)))
        if i + 1 < len(roots):
            nxt = roots[i + 1].lo
            r.hi = to_fmpq(simplest_in_closed(_frac(r.hi), _frac((r.hi + nxt) / 2)))
        else:
            r.hi = to_fmpq(simplest_in_closed(_frac(r.hi), _frac(r.hi + abs(r.hi) + 1)))
    return roots


@dataclass
class Cell:
    """An open interval (``root is None``; ``sample`` rational) or a root."""

    signs: tuple
    sample: fmpq | None = None
    root: Root | None = None
    left: object = None   # fmpq or -inf (open cells)
    right: object = None

    @property
    def rational_point(self):
        if self.root is None:
            return self.sample
        return self.root.lo if self.root.exact else None

    def as_dict(self, names):
        sig = "".join("+" if s > 0 else "-" if s < 0 else "0" for s in self.signs)
        if self.root is None:
            return {"kind": "open", "between": [qstr(self.left), qstr(self.right)],
                    "sample": qstr(self.sample), "signs": sig}
        d = {"kind": "root", "signs": sig}
        d.update(self.root.as_dict(names))
        return d


class LineDecomposition:
    """Irreducible basis of a list of polynomials and the sign-invariant cells of the line."""

    def __init__(self, polys):
        self.basis: list[fmpz_poly] = []
        self.keys: dict = {}
        self.factorizations = []  # per input: (sign of constant, [(basis index, multiplicity)])
        for p in polys:
            self.factorizations.append(self._factor(p))
        roots = []
        for i, q in enumerate(self.basis):
            roots.extend(isolate_roots(q, i))
        self.roots = _simplify(separate(roots, self.basis))
        self.cells = self._cells()

    def _factor(self, p):
        if p.is_zero():
            return (0, [])
        c, fs = p.factor()
        const = sgn(c)
        out = []
        for f, m in fs:
            m = int(m)
            if f.degree() <= 0:
                const *= sgn(f.coeffs()[0]) ** m
                continue
            if f.coeffs()[-1] < 0 and m % 2:
                const = -const
            f = primitive_part(f)
            key = str(f)
            idx = self.keys.get(key)
            if idx is None:
                idx = len(self.basis)
                self.basis.append(f)
                self.keys[key] = idx
            out.append((idx, int(m)))
        return (const, out)

    def _signs_at(self, x: fmpq, zero_of=None):
        return tuple(0 if i == zero_of else sgn(q(x)) for i, q in enumerate(self.basis))

    def _cells(self):
        cells = []
        rs = self.roots
        if not rs:
            s = fmpq(0)
            return [Cell(self._signs_at(s), sample=s, left=-INF, right=INF)]
        left = -INF
        for r in rs:
            right = r.lo
            s = to_fmpq(simplest_between(left if left == -INF else _frac(left), _frac(right)))
            cells.append(Cell(self._signs_at(s), sample=s, left=left, right=right))
            # at the root: its own factor vanishes; others keep their sign on [lo, hi]
            cells.append(Cell(self._signs_at(r.lo if not r.exact else r.lo, zero_of=r.basis), root=r))
            left = r.hi
        s = to_fmpq(simplest_between(_frac(left), INF))
        cells.append(Cell(self._signs_at(s), sample=s, left=left, right=INF))
        return cells

    def poly_sign(self, idx: int, cell: Cell) -> int:
        const, fs = self.factorizations[idx]
        s = const
        for b, m in fs:
            v = cell.signs[b]
            if v == 0:
                return 0
            if m % 2 and v < 0:
                s = -s
        return s

    def names(self, var="x"):
        return [str(q).replace("x", var) for q in self.basis]


def _frac(x):
    from fractions import Fraction
    if isinstance(x, float):
        return x
    return Fraction(int(x.p), int(x.q))
