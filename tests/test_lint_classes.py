"""dsm lint, class by class: every class of misreading gets a right reading or NOT-CHECKABLE.

For each class a paper fragment whose steps are all true is never REFUTED, and one whose last
step is false never has that step VERIFIED; where lint has a right reading the verdicts are
exact (VERIFIED and REFUTED).  Then: a step that once hung returns within the prover's
timeout, and lint is linear in the number of relations.
"""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED, lint_file
from dsm_symbolic.verdicts.lint import judge as J


def lint_text(tmp_path, body, preamble=""):
    f = tmp_path / "p.tex"
    f.write_text("\\documentclass{article}\n" + preamble + "\\begin{document}\n" + body
                 + "\n\\end{document}\n")
    return lint_file(f)


def show(rep):
    return "\n".join(f"{s.latex!r}: {s.verdict} ({s.reason})" for s in rep.steps)


# (class, body whose steps are all true, body whose last step is false)
CASES = [
    ("siunitx prefix", r"$\SI{3}{\milli\second} = \SI{0.003}{\second}$.",
     r"$\SI{3}{\milli\second} = \SI{3}{\second}$."),
    ("siunitx qty", r"$\qty{2}{\kilo\meter} = \qty{2000}{\meter}$.",
     r"$\qty{2}{\kilo\meter} = \qty{2}{\meter}$."),
    ("siunitx literal unit", r"$\SI{5}{ms} = \SI{0.005}{s}$.", r"$\SI{5}{ms} = \SI{5}{s}$."),
    ("siunitx against a printed unit", r"$\SI{3}{\milli\second} = 0.003\,\mathrm{s}$.",
     r"$\SI{3}{\milli\second} = 3\,\mathrm{s}$."),
    ("siunitx two units", r"$\SI{1}{\second} < \SI{2}{\meter}$ is meaningless.",
     r"$\SI{1}{\second} = \SI{1}{\meter}$."),
    ("siunitx value of a name", r"With $\tau = \SI{3}{\milli\second}$ we get $1000 \tau = 3\,\mathrm{s}$.",
     r"With $\tau = \SI{3}{\milli\second}$ we get $\tau = 3$."),
    ("digit group", r"$2^{16} = 65\,536$ and $10^6 = 1\,000\,000$.", r"$2^{16} = 65\,535$."),
    ("digit group after the point", r"$3.141\,59 = 3.14159$.", r"$3.141\,59 = 3.14158$."),
    ("siunitx number", r"$\num{65 536} = 2^{16}$.", r"$\num{65 535} = 2^{16}$."),
    ("digits apart", r"$6\,5 = 65$.", r"$6\,5 = 30$."),
    ("mixed number", r"$1\,\frac{1}{2} = \frac{3}{2}$ and $2\tfrac12 = \frac{5}{2}$.",
     r"$1\,\frac{1}{2} = \frac{1}{2}$."),
    ("scientific notation", r"$\frac{1}{3} = 3.33 \times 10^{-1}$ and $\frac{2}{3} = 6.67 \cdot 10^{-1}$.",
     r"$\frac{1}{3} = 3.34 \times 10^{-1}$."),
    ("siunitx exponent", r"$\num{6.67e-1} = \frac{2}{3}$.", r"$\num{6.68e-1} = \frac{2}{3}$."),
    ("rounded coefficient", r"We have $a = 2\pi f = 6.28 f$.", r"We have $b = 2\pi f = 6.38 f$."),
    ("rounded coefficient in numbers", r"$2\pi \cdot 3 = 6.28 \cdot 3$.", r"$2.5 \cdot 4 = 11$."),
    ("rounded coefficient in a fraction", r"$\frac{6.28}{2} = \pi$.", r"$\frac{6.28}{2} = 3$."),
    ("inverse trigonometric", r"$\cos^{-1}(1) = 0$ and $\tan^{-1} 1 = \frac{\pi}{4}$.",
     r"$\cos^{-1}(0) = 1$."),
    ("inverse function", r"$f^{-1}(f(x)) = x$.", r"$f^{-1}(x) f(x) = 1$."),
    ("Leibniz", r"$\frac{dy}{dx} \frac{dx}{dt} = \frac{dy}{dt}$.", r"$\frac{dy}{dx} = \frac{y}{x}$."),
    ("Leibniz second order", r"$\frac{d^2}{dx^2} x^3 = 6 x$.", r"$\frac{d^2 y}{d x^2} = \frac{y}{x^2}$."),
    ("Leibniz slash", r"$dy/dx \cdot dx/dt = dy/dt$.", r"$dy/dx = y/x$."),
    ("Leibniz upright d", r"$\dfrac{\mathrm{d}}{\mathrm{d}x} x^2 = 2 x$.",
     r"$\dfrac{\mathrm{d} y}{\mathrm{d} x} = \frac{y}{x}$."),
    ("iterate", r"The doubling map gives $x^{(2)} = 2 x^{(1)} = 4 x$.", r"$x^{(2)} = x \cdot x^{(1)}$."),
    ("iterate in brackets", r"$f^{[2]} = 2 f^{[1]} = 4 f$.", r"$x^{[2]} = x x^{[1]}$."),
    ("derivative prime", r"$y'' = -y = y'' + y'' + y$.", r"$y'' = y y'$."),
    ("cross product", r"$a \times b = - b \times a$ and $a \times a = 0$.", r"$a \times b = b \times a$."),
    ("cross product of vectors", r"$\vec u \times \vec v + \vec v \times \vec u = 0$.",
     r"$\vec u \times \vec v = \vec v \times \vec u$."),
    ("Pauli matrices", r"The Pauli matrices satisfy $\sigma_x \sigma_y \sigma_x = -\sigma_y \sigma_x "
     r"\sigma_x = -\sigma_y$ and $\sigma_x \sigma_y + \sigma_y \sigma_x = 0$.",
     r"The Pauli matrices satisfy $\sigma_x \sigma_y = \sigma_y \sigma_x$."),
    ("quantum operators", r"For the quantum operators, $p q - q p = -i \hbar$.",
     r"For the quantum operators, $p q = q p$."),
    ("matrices in the sentence", r"For the anticommuting matrices $a$ and $b$, "
     r"$(a + b)^2 = a^2 + a b + b a + b^2 = a^2 + b^2$.",
     r"For square matrices $a$ and $b$, $(a + b)^2 = a^2 + 2 a b + b^2$."),
    ("difference operator", r"$\Delta(x^2) = (x + 1)^2 - x^2 = 2 x + 1$ and "
     r"$\Delta(x y) = x \Delta y + y \Delta x + \Delta x \Delta y$.", r"$\Delta(x y) = x \Delta y$."),
    ("second difference", r"$\Delta^2 x^2 = 2$.", r"$(\Delta x)^2 = \Delta^2 x^2$."),
    ("nabla", r"$\nabla(f g) = f \nabla g + g \nabla f$.", r"$\nabla(f g) = f \nabla g$."),
    ("paragraph reassigns", r"Let $n = 2$. Then $n^2 = 4$. Now take $n = 3$; then $n^2 = 9$.",
     r"Let $n = 2$. Now take $n = 3$; then $n^2 = 4$."),
    ("equation being solved", r"For example, with $x = 3$ we get $x^2 = 9$. Solving $x^2 - 4 = 0$ "
     r"gives $x = 2$, so $x^2 - 4 = (x - 2)(x + 2) = 0$.", r"With $x = 3$ we get $x^2 = 8$."),
    ("another section", "\\section{A}\nDefine $u := 2v$, so $u + v = 3v$.\n\\section{B}\n"
     r"Here $u$ is another quantity: $v^2 + v = (v + 1) v = u v$.",
     r"Define $u := 2v$. Then $v^2 + v = (v + 1) v = u v$."),
    ("renewcommand", "\\newcommand{\\K}{2}\n$\\K + \\K = 4$.\n\\renewcommand{\\K}{3}\n$\\K + \\K = 6$.",
     "\\newcommand{\\K}{2}\n$\\K + \\K = 4$.\n\\renewcommand{\\K}{3}\n$\\K + \\K = 4$."),
    ("renewcommand in a group", "\\newcommand{\\K}{2}\n{\\renewcommand{\\K}{3} $\\K = 3$} and $\\K + \\K = 4$.",
     "\\newcommand{\\K}{2}\n\\begin{proof}\\renewcommand{\\K}{3} $\\K = 3$\\end{proof} Then $\\K + \\K = 6$."),
    ("modular", r"Working modulo 7, $3 \cdot 5 = 1$ and $2 \cdot 4 = 1$.",
     r"All arithmetic is modulo 4. Then $2 \cdot 2 = 4$."),
    ("GF(2)", r"Over GF(2) we have $(a + b)^2 = a^2 + b^2$ and $1 + 1 = 0$.",
     r"Over $\mathbb{F}_2$ we have $(a + b)^2 = a^2 + 2 a b + b^2$."),
    ("ring Z_p", r"In $\mathbb{Z}_p$ with $p = 5$, $2 \cdot 3 = 1$.", r"In $\mathbb{Z}_p$, $2 \cdot 3 = 6$."),
    ("Boolean", r"In Boolean algebra, $1 + 1 = 1$ and $x + x = x$.", r"In Boolean algebra, $x + x = 2 x$."),
    ("floating point", r"In floating point, $0.1 + 0.2 = 0.30000000000000004$.",
     r"In floating point arithmetic, $(a + b) + c = a + (b + c)$."),
    ("pi as a name", r"Let $\pi$ denote the stationary distribution, with $\pi = \frac{1}{2}$ and $2\pi = 1$.",
     r"Let $\pi$ denote a probability, $\pi = \frac{1}{2}$, so that $\pi = 3.14$."),
    ("pi defined", r"Put $\pi := 3$; then $\pi + 1 = 4$.", r"Put $\pi := 3$; then $\pi = 3.14$."),
    ("iffalse", "\\iffalse\nWe have $1 + 1 = 3$.\n\\fi\nAnd $1 + 1 = 2$.",
     "\\iffalse\nWe set $x = 2$.\n\\ifdraft x \\fi\n\\fi\nThen $x + x = 4$."),
    ("contradiction", r"Suppose $x$ is a solution. Then $x = x + 1$, so $0 = 1$, a contradiction.",
     r"Suppose $x$ is a solution. Then $1 + 1 = 3$, a contradiction."),
    ("impossible", r"Then $2 = 3$, which is impossible.", r"Then $2 + 2 = 5$, which is impossible."),
    ("proof by contradiction", "\\begin{proof}\nAssume the contrary.\n\nThen $2 = 3 = 2 + 1$.\n\\end{proof}",
     "\\begin{proof}\nAssume the contrary.\n\nThen $2 + 2 = 5$.\n\\end{proof}"),
]


@pytest.mark.parametrize("name,true,false", CASES, ids=[c[0] for c in CASES])
def test_a_true_step_is_never_refuted_and_a_false_one_never_verified(tmp_path, name, true, false):
    rep = lint_text(tmp_path, true)
    assert REFUTED not in {s.verdict for s in rep.steps}, show(rep)
    rep = lint_text(tmp_path, false)
    assert rep.steps and rep.steps[-1].verdict != VERIFIED, show(rep)


# classes with a right reading: the verdict is exact
EXACT = {
    "siunitx prefix": (VERIFIED, REFUTED), "siunitx qty": (VERIFIED, REFUTED),
    "siunitx literal unit": (VERIFIED, REFUTED), "digit group": (VERIFIED, REFUTED),
    "digit group after the point": (VERIFIED, REFUTED), "siunitx number": (VERIFIED, REFUTED),
    "scientific notation": (VERIFIED, REFUTED), "siunitx exponent": (VERIFIED, REFUTED),
    "paragraph reassigns": (VERIFIED, REFUTED), "renewcommand": (VERIFIED, REFUTED),
    "renewcommand in a group": (VERIFIED, REFUTED),
    "another section": (NOT_CHECKABLE, REFUTED), "rounded coefficient in numbers": (NOT_CHECKABLE, REFUTED),
    "rounded coefficient in a fraction": (NOT_CHECKABLE, REFUTED),
}


@pytest.mark.parametrize("name", sorted(EXACT))
def test_a_class_with_a_right_reading_is_decided(tmp_path, name):
    _, true, false = next(c for c in CASES if c[0] == name)
    want_true, want_false = EXACT[name]
    rep = lint_text(tmp_path, true)
    assert rep.steps[-1].verdict == want_true, show(rep)
    rep = lint_text(tmp_path, false)
    assert rep.steps[-1].verdict == want_false, show(rep)


def test_the_reason_names_the_class(tmp_path):
    words = {"inverse trigonometric": "inverse function", "Leibniz": "derivative",
             "iterate": "iterate", "cross product": "cross product", "Pauli matrices": "non-commuting",
             "difference operator": "difference operator", "mixed number": "mixed number",
             "modular": "modulo", "GF(2)": "GF(", "Boolean": "Boolean", "floating point": "floating",
             "pi as a name": "\\pi is a name", "contradiction": "contradiction",
             "equation being solved": "being solved", "siunitx two units": "different units",
             "rounded coefficient": "may be rounded"}
    for name, word in words.items():
        _, true, _ = next(c for c in CASES if c[0] == name)
        rep = lint_text(tmp_path, true)
        assert any(word in s.reason for s in rep.steps if s.verdict == NOT_CHECKABLE), (name, show(rep))


def test_arithmetic_announced_in_one_section_ends_with_it(tmp_path):
    rep = lint_text(tmp_path, "\\section{Codes}\nWorking modulo 7, $3 \\cdot 5 = 1$.\n"
                              "\\section{Plain}\nHere $3 \\cdot 5 = 1$.")
    assert [s.verdict for s in rep.steps] == [NOT_CHECKABLE, REFUTED], show(rep)


def test_the_plain_reading_stays_where_no_class_applies(tmp_path):
    rep = lint_text(tmp_path, r"$2 \times 3 = 6$, $3 \times 10^{-3} = 0.003$, "
                              r"where $\Delta := b^2 - 4 a c$, so $\Delta - b^2 = -4 a c$, "
                              r"$\frac{a}{d} \cdot d = a$ and $0.5 x + 0.5 x = x$.")
    assert [s.verdict for s in rep.steps] == [VERIFIED] * 2 + [NOT_CHECKABLE] + [VERIFIED] * 3, show(rep)


def test_a_step_that_used_to_hang_returns_within_the_timeout(tmp_path):
    f = tmp_path / "hang.tex"
    f.write_text("\\documentclass{article}\n\\begin{document}\n$2^{0.04} > 1$ and "
                 "$0.5^{0.00003} < 1$ and $3^{0.001} > 1$.\n\\end{document}\n")
    # a generous multiple of the timeout covers the interpreter's start; a loop outside the
    # prover's timeout would run for hours
    out = subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", "lint", str(f)],
                         capture_output=True, text=True, timeout=30 * J.PROVER_TIMEOUT + 30)
    assert out.returncode in (0, 1), out.stderr
    assert "REFUTED" not in out.stdout.split("\n\n")[0]


def _paper(n):
    """n inline relations of mixed kinds in paragraphs and sections."""
    out = []
    for k in range(n):
        j = k % 5
        if j == 0:
            out.append(f"We set $c_{{{k % 40}}} = {k % 7 + 1}$ and")
        elif j == 1:
            out.append(f"then $c_{{{k % 40}}} + a = a + c_{{{k % 40}}}$,")
        elif j == 2:
            out.append(f"with $k_{{{k % 30}}} > 0$ and")
        elif j == 3:
            out.append(f"here $b_{{{k % 50}}} = 2 b_{{{k % 50}}} - b_{{{k % 50}}}$ holds.")
        else:
            out.append(f"Let $d = (y + {k % 9})^2 - y^2$.\n")
        if k % 1000 == 999:
            out.append("\\section{More}")
    return "\n".join(out)


def test_lint_is_linear_in_the_number_of_relations(tmp_path):
    def run(n):
        f = tmp_path / f"p{n}.tex"
        f.write_text("\\documentclass{article}\n\\begin{document}\n" + _paper(n) + "\n\\end{document}\n")
        start = time.perf_counter()
        rep = lint_file(f)
        took = time.perf_counter() - start
        assert len(rep.steps) >= n
        return took

    run(200)  # warm the caches
    small = min(run(2000), run(2000))
    large = run(20000)
    # linear: about 10; quadratic: about 100
    assert large / small < 35, (small, large)
