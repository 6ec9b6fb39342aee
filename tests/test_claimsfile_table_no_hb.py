"""A table cell of a loop with no HB solution at the row's values says so (it said "0 HB
solutions (0 stable): the cell does not say which", which fits several solutions, not none)."""

from dsm_symbolic.reading.claimsfile import loops as L
from dsm_symbolic.reading.claimsfile import tables as T


def test_no_solution_is_named_as_none_and_several_as_several(monkeypatch):
    monkeypatch.setattr(L, "hb_numeric", lambda pm: [])
    out = T.numeric_hb_value(None, "hb_frequency", "sigma")
    assert str(out.verdict) == "UNDECIDED" and out.why.startswith("no HB solution at the row's values")
    two = [{"frequency": 1.0, "amplitude": 0.1, "stable": True}, {"frequency": 2.0, "amplitude": 0.2, "stable": True}]
    monkeypatch.setattr(L, "hb_numeric", lambda pm: two)
    out = T.numeric_hb_value(None, "hb_frequency", "sigma")
    assert out.why == "2 HB solutions (2 stable): the cell does not say which"
    monkeypatch.setattr(L, "hb_numeric", lambda pm: two[:1])
    assert float(T.numeric_hb_value(None, "hb_frequency", "sigma")) == 1.0
