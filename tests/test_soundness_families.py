"""Generated families of printed identities in many notations, decided by ``dsm check``.

Each case is an identity built here in SymPy (its truth known from how it was built: a product
of factors against its expansion, a defined function applied on the imaginary axis against its
value there) and printed in a notation drawn at random: ``\\cdot``, ``\\times`` or juxtaposition,
``\\frac``, ``\\dfrac``, ``\\tfrac`` or a slash, ``\\left(``, ``\\bigl(`` or a bare parenthesis,
thin spaces, a defined function ``W`` or its explicit value, ``j`` as the imaginary unit.  Every
true identity must be VERIFIED and never REFUTED; its false twin (one coefficient changed on the
expanded side) must be REFUTED, never VERIFIED.  One paper holds every case, so the file is
compiled once.
"""

import random

import sympy as sp

from _claimsfile import run_paper
from _examples import examples

mu, omega, K, x = sp.symbols("mu omega K x", positive=True)
NAMES = {mu: r"\mu", omega: r"\omega", K: "K", x: "x"}

HEAD = r"""
[paper]
imaginary_unit = "j"
[symbols]
mu = "positive"
omega = "positive"
K = "positive"
x = "positive"
[models.act]
loop = { transfer_function = '\frac{1}{s(\mu s + 1)}' }
"""

DEFINE = '''
[[claims]]
id = "w"
kind = "transfer_function"
at = "eq:w"
model = "act"
input = "feedback"
define = "W"
'''


def _factor(rng):
    """A linear factor ``a v + b`` with small positive integers (never zero on the domain)."""
    v = rng.choice(list(NAMES))
    return rng.randint(1, 3) * v + rng.randint(1, 4)


def _print(e, rng):
    """``e`` in LaTeX, in a notation drawn from ``rng``."""
    text = sp.latex(e, mul_symbol=rng.choice([None, "dot", "times"]), symbol_names=NAMES,
                    fold_short_frac=rng.random() < 0.3)
    paren = rng.choice([(r"\left(", r"\right)"), ("(", ")"), (r"\bigl(", r"\bigr)"), (r"\Bigl(", r"\Bigr)")])
    text = text.replace(r"\left(", paren[0]).replace(r"\right)", paren[1])
    text = text.replace(r"\frac", rng.choice([r"\frac", r"\dfrac", r"\tfrac"]))
    if rng.random() < 0.3:
        text = text.replace(" ", r"\, ", 1)
    return text


def _case(rng):
    """``(lhs, rhs, wrong_rhs)`` LaTeX of one identity."""
    if rng.random() < 0.3:
        # (1 + j mu w) W(j w) = 1/(j w), c times both sides
        c = rng.randint(1, 5)
        lhs = f"{c} (1 + j\\mu\\omega) W(j\\omega)" if rng.random() < 0.5 else f"{c} W(j\\omega)(1 + j\\mu\\omega)"
        rhs = rng.choice([f"\\frac{{{c}}}{{j\\omega}}", f"-\\frac{{{c} j}}{{\\omega}}", f"{c} (j\\omega)^{{-1}}"])
        return lhs, rhs, f"\\frac{{{c + 1}}}{{j\\omega}}"
    f1, f2 = _factor(rng), _factor(rng)
    d = _factor(rng) if rng.random() < 0.5 else sp.Integer(1)
    lhs_e = sp.Mul(f1, f2, evaluate=False) / d
    rhs_e = sp.expand(f1 * f2) / d
    num = sp.expand(f1 * f2)
    term = rng.choice(sp.Add.make_args(num))
    wrong = (num + term) / d  # one term doubled: differs wherever term != 0 (all terms > 0)
    return _print(lhs_e, rng), _print(rhs_e, rng), _print(wrong, rng)


def _paper_and_claims(n, seed):
    rng = random.Random(seed)
    rows, claims = [], [DEFINE]
    for k in range(n):
        lhs, rhs, wrong = _case(rng)
        for tag, right in (("t", rhs), ("f", wrong)):
            label = f"eq:{tag}{k}"
            rows.append(f"\\begin{{equation}}\n  {lhs} = {right} \\label{{{label}}}\n\\end{{equation}}")
            claims.append(f'[[claims]]\nid = "{tag}{k}"\nkind = "identity"\nat = "{label}"\n'
                          + ('' if tag == "t" else 'expected = "REFUTED"\nreason = "generated false twin"\n'))
    paper = ("\\documentclass{article}\n\\begin{document}\nWith $s = j\\omega$,\n"
             "\\begin{equation}\n  W(s) = \\frac{1}{s(\\mu s + 1)} \\label{eq:w}\n\\end{equation}\n"
             + "\n".join(rows) + "\n\\end{document}\n")
    return paper, "".join(claims)


def test_generated_true_identities_are_verified_and_false_twins_refuted(tmp_path):
    n = examples(60, floor=15)
    paper, claims = _paper_and_claims(n, seed=20261224)
    out = run_paper(tmp_path, paper, HEAD, claims)
    assert str(out["w"].verdict) == "VERIFIED"
    bad = []
    for k in range(n):
        t, f = out[f"t{k}"], out[f"f{k}"]
        if str(t.verdict) != "VERIFIED":
            bad.append((f"t{k}", str(t.verdict), t.claim.statement, t.outcome.why))
        if str(f.verdict) != "REFUTED":
            bad.append((f"f{k}", str(f.verdict), f.claim.statement, f.outcome.why))
    assert not bad, bad[:5]
