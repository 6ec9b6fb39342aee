"""The round trip of an exported certified root (``dsm latex --check``): a value given by the
k-th real root of a polynomial with ``pi`` in its coefficients reads back as that root; an
edited polynomial, index or factor around it does not."""

from __future__ import annotations

import pytest
import sympy as sp

from dsm_symbolic.decision.exact.certroot import CertifiedRoot
from dsm_symbolic.outputs.latex import Exported, roundtrip
from dsm_symbolic.outputs.printing import paper_latex

x = sp.Symbol("x", real=True)
ROOT = CertifiedRoot(sp.pi * x**3 + 4 * x - 20, x, 0)


def _export(obj):
    return Exported("c", "c", "derived", obj, paper_latex(obj))


@pytest.mark.parametrize("obj", [ROOT, 4 * ROOT / sp.pi, sp.sqrt(ROOT) + 1])
def test_an_exported_certified_root_reads_back_as_itself(obj):
    (trip,) = roundtrip([_export(obj)])
    assert trip.ok, trip.reason


@pytest.mark.parametrize("edit", [
    lambda t: t.replace("4 x", "5 x"),                         # another polynomial
    lambda t: t.replace("root}_{0}", "root}_{1}"),              # another root of it
    lambda t: t.replace(r"\frac{4", r"\frac{8"),               # another factor around it
])
def test_an_edited_export_of_a_certified_root_fails_its_round_trip(edit):
    item = _export(4 * ROOT / sp.pi)
    edited = Exported(item.claim_id, item.label, item.role, item.obj, edit(item.latex))
    assert edited.latex != item.latex
    (trip,) = roundtrip([edited])
    assert not trip.ok
