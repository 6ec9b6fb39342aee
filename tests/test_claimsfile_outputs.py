"""``output = "x"`` names the model's output ``x``: an ``[smc]`` model's plant output, a
``[loop]`` model's ``C_x``.  A ``[loop]`` without ``C_x`` (a transfer function, or ``A, B, C``
alone) has no ``x``: a claim on it is refused, never decided as the amplitude of ``sigma``."""

from dsm_symbolic.cli import main

PAPER = r"""\documentclass{article}
\begin{document}
The relay $u = -\sign(\sigma)$ acts on $\sigma = c x + \dot x$ of the plant
$\ddot x = -\dot x + u_a$ with the actuator $\dot u_a = -u_a + u$, so the relay sees
\begin{equation}
  W(s) = \frac{s + c}{s(s + 1)^2} . \label{eq:W}
\end{equation}
At $c = 3$ the angle chatters with amplitude $\hat x = %s$.
\end{document}
"""

TF_LOOP = r"""loop = { transfer_function = '\frac{s + c}{s(s + 1)^2}' }"""
# states (x, x', u_a): x'' = -x' + u_a, u_a' = -u_a + u; sigma = c x + x'; the output x = x
SS_LOOP = r"""loop = { A = [[0, 1, 0], [0, -1, 1], [0, 0, -1]], B = [[0], [0], [1]], C = [['c', 1, 0]]%s }"""

CLAIMS = r"""[symbols]
c = { assume = "positive", example = "3" }
xhat = "positive"

[models.m]
%s
nonlinearity = { kind = "relay", amplitude = "1" }

[[claims]]
id = "ax"
kind = "value"
at = { after = 'amplitude', math = '\hat x = %s' }
derive = { xhat = { model = "m", quantity = "hb_amplitude", output = "x" } }
exact = '\hat x'
values = { c = "3" }
"""

# the HB frequency is sqrt(3) (Im W(i w) = 0), sigma's amplitude 2/pi = 0.6366, and
# x = sigma/(s + c): its amplitude (2/pi)/|3 + i sqrt(3)| = 1/(sqrt(3) pi) = 0.1838
TRUE, SIGMAS = "0.1838", "0.6366"


def _run(tmp_path, capsys, loop, printed):
    (tmp_path / "p.tex").write_text(PAPER % printed)
    (tmp_path / "p.claims.toml").write_text(CLAIMS % (loop, printed))
    code = main(["check", str(tmp_path / "p.tex"), "--json", "--no-timings"])
    return code, capsys.readouterr()


def test_x_of_a_transfer_function_loop_is_refused_with_one_line(tmp_path, capsys):
    for printed in (TRUE, SIGMAS):
        code, out = _run(tmp_path, capsys, TF_LOOP, printed)
        assert code == 2
        err = out.err.strip().splitlines()
        assert len(err) == 1 and "defines no output x" in err[0] and "C_x" in err[0]
        assert "Traceback" not in out.err


def test_x_of_a_state_space_loop_without_c_x_is_refused(tmp_path, capsys):
    code, out = _run(tmp_path, capsys, SS_LOOP % "", TRUE)
    assert code == 2 and "defines no output x" in out.err


def test_x_of_a_loop_with_c_x_is_its_output(tmp_path, capsys):
    import json

    loop = SS_LOOP % ", C_x = [[1, 0, 0]]"
    code, out = _run(tmp_path, capsys, loop, TRUE)
    got = {r["id"]: r["verdict"] for r in json.loads(out.out)["claims"]}
    assert got == {"ax": "VERIFIED"}, out.out
    code, out = _run(tmp_path, capsys, loop, SIGMAS)  # sigma's amplitude printed for x
    got = {r["id"]: r["verdict"] for r in json.loads(out.out)["claims"]}
    assert got == {"ax": "REFUTED"}, out.out
