"""``dsm check`` of statement claims with ``\\arcsin`` and ``\\tan``: a short paper in a temporary
directory, its two true bounds VERIFIED by the transcendental method, their false edits REFUTED
at a certified point."""

import json

import pytest

from dsm_symbolic.cli import main

PAPER = r"""\documentclass{article}
\begin{document}
With $r = \varepsilon/A$ the balance reads as before, and since $ASIN$ for
$0 < r < 1$, the ratio decreases in $r$.
The crossing satisfies $T\Omega\tan(\theta\Omega) = 1$ with $\theta\Omega < \pi/2$, so the
frequency never exceeds the small-delay estimate: $FREQ$.
\end{document}
"""

SYMBOLS = r"""[symbols]
T = "positive"
theta = "positive"
Omega = { assume = "positive", latex = '\Omega' }
r = "positive"
"""

#: (id, the words before the math, the assumptions)
CLAIMS = [("arcsin-bound", "the balance reads as before, and since", "['r < 1']", "ASIN"),
          ("freq-bound", "so the frequency never exceeds the small-delay estimate",
           r"['T\Omega\tan(\theta\Omega) = 1', '\theta\Omega < \frac{\pi}{2}']", "FREQ")]


def _claims_file(expect):
    blocks = [SYMBOLS]
    for cid, sentence, assume, latex in CLAIMS:
        blocks.append(f"[[claims]]\nid = \"{cid}\"\nkind = \"statement\"\n"
                      f"at = {{ sentence = \"{sentence}\", latex = '{latex}' }}\n"
                      f"quantifier = \"forall\"\nassume = {assume}\nexpected = \"{expect}\"\n"
                      "reason = \"an edit: x cot x < 1 and arcsin r > r sqrt(1 - r^2) on (0, 1)\"\n")
    return "\n".join(blocks)


def _check(capsys, tmp_path, asin, freq, expect):
    paper, claims = PAPER, _claims_file(expect)
    for k, v in {"ASIN": asin, "FREQ": freq}.items():
        paper, claims = paper.replace(k, v), claims.replace(k, v)
    (tmp_path / "p.tex").write_text(paper)
    (tmp_path / "p.claims.toml").write_text(claims)
    code = main(["check", str(tmp_path / "p.tex"), "--json", "--workers", "1", "--no-timings"])
    out, err = capsys.readouterr()
    assert out.strip(), err
    return code, {c["id"]: c for c in json.loads(out)["claims"]}


def test_the_true_bounds_are_verified(capsys, tmp_path):
    code, got = _check(capsys, tmp_path, r"\arcsin r > r\sqrt{1 - r^2}", r"\Omega^2 T\theta < 1", "VERIFIED")
    assert code == 0
    for c in got.values():
        assert c["verdict"] == "VERIFIED", c["why"]
        assert c["method"].startswith("prover: transcendental")


@pytest.mark.parametrize("asin, freq", [
    (r"\arcsin r < r\sqrt{1 - r^2}", r"\Omega^2 T\theta > 1"),
    (r"\arcsin r \le r\sqrt{1 - r^2}", r"\Omega^2 T\theta < \frac{1}{2}"),
])
def test_false_edits_are_refuted_at_a_certified_point(capsys, tmp_path, asin, freq):
    code, got = _check(capsys, tmp_path, asin, freq, "REFUTED")
    assert code == 0, {k: (c["verdict"], c["why"]) for k, c in got.items()}
    assert got["arcsin-bound"]["counterexample"]["r"]
    assert set(got["freq-bound"]["counterexample"]) == {"Omega", "theta"}
    assert "certified" in got["freq-bound"]["why"]
