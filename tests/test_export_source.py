"""The exports' input: entries from results and from their JSON, and the restricted srepr reader."""

import json

import pytest
import sympy as sp

from proofs import symbols as S
from dsm_symbolic.verdicts.registry import to_json
from _samples import sample_results
from dsm_symbolic.outputs.source import SreprError, entries_from_json, entries_from_results, from_srepr

OBJECTS = [
    -S.K / (S.s * (S.s**2 * S.tau**2 + 2 * S.s * S.tau + 1)),
    sp.sqrt(1 - 2 * S.ftilde) / S.tau,
    sp.Abs(-4 * S.K * S.tau / (sp.pi * (2 * S.ftilde**2 - 5 * S.ftilde + 2))),
    sp.Eq(sp.Function("G_S")(sp.I * S.omega), 1 / sp.Function("N")(S.sigmahat)),
    sp.Matrix([[S.f, S.g, 0], [0, -1 / S.tau**2, -2 / S.tau]]),
    sp.Equivalent(S.f < 0, sp.And(S.ftilde < sp.Rational(1, 2), S.gtilde > S.ftilde)),
    sp.Implies(S.gtilde < -S.ftilde, sp.Abs(S.gtilde) < sp.Abs(S.ftilde)),
    sp.sign(S.x) * S.K + sp.re(S.s) - sp.im(S.s) + sp.Float("0.98"),
    sp.Tuple(S.tau, sp.Rational(-39, 2)),
    sp.true,
]


@pytest.mark.parametrize("obj", OBJECTS, ids=lambda o: type(o).__name__)
def test_srepr_text_is_rebuilt_into_the_same_sympy_object(obj):
    back = from_srepr(sp.srepr(obj))
    if back != obj:
        # Rebuilding re-evaluates (Abs(1/p) becomes 1/Abs(p)): then the two must agree exactly at
        # rational points, and the rebuilt text must be a fixed point of the reader.
        assert from_srepr(sp.srepr(back)) == back
        for k in (1, 2, 3):
            pt = {sym: sp.Rational(-k, 3) if not sym.is_positive else sp.Rational(k, 7)
                  for sym in obj.free_symbols}
            assert back.subs(pt) - obj.subs(pt) == 0
    # symbols keep their assumptions (tau positive, f real)
    if hasattr(obj, "free_symbols"):
        assert {(s.name, s.is_positive, s.is_real) for s in back.free_symbols} == \
            {(s.name, s.is_positive, s.is_real) for s in obj.free_symbols}


@pytest.mark.parametrize("text", [
    "__import__('os').system('true')",
    "Symbol('x').__class__",
    "(lambda: 1)()",
    "open('/etc/passwd')",
    "Add(Symbol('x'), eval('1'))",
    "Symbol(*['x'])",
    "Integer(1) + Integer(2)",
    "getattr(Symbol('x'), 'name')",
])
def test_the_srepr_reader_refuses_anything_but_sympy_constructors(text):
    with pytest.raises(SreprError):
        from_srepr(text)


def test_entries_from_the_json_carry_the_same_expressions_as_entries_from_the_results():
    results = sample_results()
    direct = entries_from_results(results)
    via_json = entries_from_json(to_json(results))
    assert [e.id for e in direct] == [e.id for e in via_json]
    for a, b in zip(direct, via_json):
        assert a.verdict == b.verdict and a.expected == b.expected and a.method == b.method
        if isinstance(a.derived, sp.Basic):
            assert b.derived == a.derived, a.id
        assert a.paper_latex == b.paper_latex


def test_a_results_file_without_claims_is_a_one_line_error():
    from dsm_symbolic.errors import DsmError

    with pytest.raises(DsmError, match="no 'claims' list"):
        entries_from_json(json.dumps({"totals": {}}))
    with pytest.raises(DsmError, match="does not parse"):
        entries_from_json("{not json")


def test_a_certified_root_is_rebuilt_and_a_malformed_one_refused():
    from dsm_symbolic.decision.exact.certroot import real_roots

    w = sp.Dummy("w", real=True)
    (r,) = [x for x in real_roots(w**5 * sp.pi + 5 * w**3 * sp.pi + 40 * w**2 + 4 * w * sp.pi - 80, w)]
    back = from_srepr(sp.srepr(r))
    assert type(back).__name__ == "CertifiedRoot" and back.index == r.index
    assert abs(sp.N(back, 30) - sp.N(r, 30)) < sp.Float("1e-25")
    for bad in ("CertifiedRoot(Symbol('x'), Symbol('x'))",
                "CertifiedRoot(Add(Symbol('x'), Symbol('y')), Symbol('x'), Integer(0))",
                "CertifiedRoot(sin(Symbol('x')), Symbol('x'), Integer(0))"):
        with pytest.raises(SreprError):
            from_srepr(bad)
