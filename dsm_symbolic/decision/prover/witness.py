"""Exact re-check of a counterexample: a point every method's claim of REFUTED must pass.

A point found by a solver (in floating point, or on a simplified problem) counts only if, in
exact rational arithmetic, it satisfies every *original* assumption and the declarations of
its symbols, and falsifies the *original* statement."""

from __future__ import annotations

import sympy as sp

from .exprs import exact_truth


def _flag_ok(sym, val) -> bool:
    checks = (("positive", lambda v: v > 0), ("negative", lambda v: v < 0),
              ("nonnegative", lambda v: v >= 0), ("nonpositive", lambda v: v <= 0),
              ("nonzero", lambda v: v != 0))
    for flag, test in checks:
        if getattr(sym, f"is_{flag}") and not test(val):
            return False
    return True


def _default_value(sym):
    if sym.is_positive or (sym.is_nonzero and not sym.is_negative):
        return sp.Integer(1)
    if sym.is_negative:
        return sp.Integer(-1)
    return sp.Integer(0)


def recheck(problem, point: dict):
    """``(ok, why, point)``: does ``point`` satisfy every original assumption and falsify the original
    statement, decided in exact arithmetic?"""
    point = dict(point)
    syms = set(problem.original_statement.free_symbols)
    for h in problem.original_assumptions:
        syms |= h.free_symbols
    for s in syms:
        if s not in point:
            point[s] = _default_value(s)
    for s in syms:
        v = point[s]
        if not v.is_Rational:
            return False, f"{s}={v} is not rational", point
        if not _flag_ok(s, v):
            return False, f"{s}={v} violates the declaration of {s}", point
    for h in problem.original_assumptions:
        t = exact_truth(h, point)
        if t is not True:
            return False, f"assumption {h} is {'undefined' if t is None else 'false'} there", point
    t = exact_truth(problem.original_statement, point)
    if t is None:
        return False, "the statement is undefined there", point
    if t:
        return False, "the statement holds there", point
    return True, "", point
