"""Boolean formulas over atoms, shared by both methods.

A formula is a tuple: ``TRUE``, ``FALSE``, ``("atom", i)`` (a statement atom), ``("p", pid,
signs)`` (a polynomial sign condition of the exact method: polynomial ``pid`` has a sign in
``signs``), ``("and", parts)``, ``("or", parts)``, ``("not", f)``.  The constructors fold constants
and flatten, so formulas stay small.
"""

from __future__ import annotations

import sympy as sp

from ...errors import ProverError

TRUE = ("T",)
FALSE = ("F",)


def AND(*parts):
    out = []
    for p in parts:
        if p == FALSE:
            return FALSE
        if p == TRUE:
            continue
        if p[0] == "and":
            out.extend(p[1])
        else:
            out.append(p)
    out = list(dict.fromkeys(out))
    if not out:
        return TRUE
    if len(out) == 1:
        return out[0]
    return ("and", tuple(out))


def OR(*parts):
    out = []
    for p in parts:
        if p == TRUE:
            return TRUE
        if p == FALSE:
            continue
        if p[0] == "or":
            out.extend(p[1])
        else:
            out.append(p)
    out = list(dict.fromkeys(out))
    if not out:
        return FALSE
    if len(out) == 1:
        return out[0]
    return ("or", tuple(out))


def NOT(p):
    if p == TRUE:
        return FALSE
    if p == FALSE:
        return TRUE
    if p[0] == "not":
        return p[1]
    if p[0] == "p":
        return ("p", p[1], frozenset({-1, 0, 1}) - p[2])
    return ("not", p)


def IMPLIES(a, b):
    return OR(NOT(a), b)


def EQUIV(a, b):
    return OR(AND(a, b), AND(NOT(a), NOT(b)))


def evaluate(f, leaf) -> bool:
    """Truth of ``f`` given ``leaf(node) -> bool`` for ``atom``/``p`` nodes."""
    tag = f[0]
    if tag == "T":
        return True
    if tag == "F":
        return False
    if tag == "and":
        return all(evaluate(p, leaf) for p in f[1])
    if tag == "or":
        return any(evaluate(p, leaf) for p in f[1])
    if tag == "not":
        return not evaluate(f[1], leaf)
    return leaf(f)


def leaves(f, out=None) -> set:
    if out is None:
        out = set()
    tag = f[0]
    if tag in ("and", "or"):
        for p in f[1]:
            leaves(p, out)
    elif tag == "not":
        leaves(f[1], out)
    elif tag not in ("T", "F"):
        out.add(f)
    return out


def substitute(f, fn):
    """Replace every leaf by ``fn(leaf)`` (a formula), folding constants."""
    tag = f[0]
    if tag in ("T", "F"):
        return f
    if tag == "and":
        return AND(*[substitute(p, fn) for p in f[1]])
    if tag == "or":
        return OR(*[substitute(p, fn) for p in f[1]])
    if tag == "not":
        return NOT(substitute(f[1], fn))
    return fn(f)


def to_str(f, leaf_str) -> str:
    tag = f[0]
    if tag == "T":
        return "True"
    if tag == "F":
        return "False"
    if tag in ("and", "or"):
        j = " & " if tag == "and" else " | "
        return "(" + j.join(to_str(p, leaf_str) for p in f[1]) + ")"
    if tag == "not":
        return "~" + to_str(f[1], leaf_str)
    return leaf_str(f)


def from_sympy(b, atomize):
    """A formula from a SymPy Boolean; ``atomize(relational) -> formula``."""
    if b is True or b is sp.true:
        return TRUE
    if b is False or b is sp.false:
        return FALSE
    if isinstance(b, sp.core.relational.Relational):
        return atomize(b)
    if isinstance(b, sp.And):
        return AND(*[from_sympy(a, atomize) for a in b.args])
    if isinstance(b, sp.Or):
        return OR(*[from_sympy(a, atomize) for a in b.args])
    if isinstance(b, sp.Not):
        return NOT(from_sympy(b.args[0], atomize))
    if isinstance(b, sp.Implies):
        return IMPLIES(from_sympy(b.args[0], atomize), from_sympy(b.args[1], atomize))
    if isinstance(b, sp.Equivalent):
        parts = [from_sympy(a, atomize) for a in b.args]
        out = TRUE
        for p in parts[1:]:
            out = AND(out, EQUIV(parts[0], p))
        return out
    if isinstance(b, sp.Xor):
        parts = [from_sympy(a, atomize) for a in b.args]
        out = parts[0]
        for p in parts[1:]:
            out = OR(AND(out, NOT(p)), AND(NOT(out), p))
        return out
    if isinstance(b, sp.ITE):
        c, t, e = (from_sympy(a, atomize) for a in b.args)
        return OR(AND(c, t), AND(NOT(c), e))
    name = getattr(getattr(b, "func", None), "__name__", type(b).__name__)
    raise ProverError(f"unsupported connective or function {name} in the statement {b}")
