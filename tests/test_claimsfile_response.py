"""Frequencies printed in a scaled variable, the printed real and imaginary parts and modulus of
G(i w), the amplitudes of x and of the switch's output, and a label on a continuation row, on a
small paper written here: first-order SMC of an integrator through 1/(tau s + 1)^2 with the
static manifold sigma = 2 x (numbers checked by hand below)."""

import pytest

from dsm_symbolic.errors import DsmError
from _claimsfile import run_paper

# P(s) = K/(s (tau s + 1)^2) from u = -sign(sigma) to sigma (x' = u', sigma = 2 x, u' = -K/2 sign):
# P(i w) = K (-2 w tau - i (1 - w^2 tau^2)) / (w (4 w^2 tau^2 + (1 - w^2 tau^2)^2)); with
# w~ = w tau: Im P = 0 at w~ = 1, where P = -K tau/2, so pi a/4 = K tau/2, a = 2 K tau/pi;
# the switch's output has amplitude a/|P| = 4/pi and x = sigma/2 has K tau/pi.
PAPER = r"""
\documentclass{article}
\begin{document}
We scale with $\tilde s := s\tau$.  The loop oscillates at
\begin{equation}
  \tilde\omega_p = 1 \label{eq:wtp}
\end{equation}
and a misprint says
\begin{equation}
  \tilde\omega_p = 2 \label{eq:wtp2}
\end{equation}
because
\begin{align}
  0 &= \Im\{G(i\tilde\omega_p)\} \nonumber \\
    &= -\frac{K\tau(1 - \tilde\omega_p^2)}{\tilde\omega_p (4\tilde\omega_p^2 + (1 - \tilde\omega_p^2)^2)} \label{eq:im}
\end{align}
\begin{align}
  \Re\{G(i\tilde\omega_p)\} &= -\frac{2K\tau}{4\tilde\omega_p^2 + (1 - \tilde\omega_p^2)^2} = -\frac{K\tau}{2} \label{eq:re} \\
  \Re\{G(i\tilde\omega_p)\} &= -\frac{2K\tau}{4\tilde\omega_p^2 + (1 - \tilde\omega_p^2)^4} = -\frac{K\tau}{2} \label{eq:re-form} \\
  \Re\{G(i\tilde\omega_p)\} &= -\frac{K\tau}{4} \label{eq:re-value} \\
  |G(i\tilde\omega_p)| &= \frac{K\tau}{2} \label{eq:abs} \\
  G(i\tilde\omega_p) &= \frac{K\tau}{2} \label{eq:nohead}
\end{align}
\begin{equation}
  \hat u = \frac{\hat\sigma}{|G(i\omega_p)|} = \frac{4}{\pi} \label{eq:u}
\end{equation}
\begin{equation}
  \hat u = \frac{2}{\pi} \label{eq:u-wrong}
\end{equation}
\begin{align}
  \hat x &= \frac{\hat\sigma}{2} \nonumber \\
         &= \frac{K\tau}{\pi} \label{eq:x} \\
  \hat x &= \frac{\hat\sigma}{2} \nonumber \\
         &= \frac{2 K\tau}{\pi} \label{eq:x-wrong}
\end{align}
The design: $\sigma = 2x$ and the reaching law $\dot\sigma = -K\sign(\sigma)$ give
\begin{align}
  \sigma &= 2 x \label{eq:sigma} \\
  \sigma &= x \label{eq:sigma-wrong} \\
  u &= -\frac{K}{2}\sign(\sigma) \label{eq:law} \\
  u &= -K\sign(\sigma) \label{eq:law-wrong}
\end{align}
and with the dynamic manifold $\dot z = -z + x$, $\sigma = z + x$ (the row of $z$ and the
sliding variable, then a misprinted row of $z$):
\begin{subequations}
\begin{align}
  \dot z &= -z + x \\
  \sigma &= z + x
\end{align} \label{eq:dsm}
\end{subequations}
\begin{subequations}
\begin{align}
  \dot z &= -z - x \\
  \sigma &= z + x
\end{align} \label{eq:dsm-wrong}
\end{subequations}
\end{document}
"""

HEAD = r"""
[symbols]
tau = { assume = "positive", example = "1/10" }
K = { assume = "positive", example = "1" }
f = "real"
omegap = { assume = "positive", latex = '\omega_p' }
omegatp = { assume = "positive", latex = '\tilde\omega_p' }
sigmahat = "positive"
uhat = "positive"
xhat = "positive"
sigma = "real"
x = "real"
u = "real"
z = "real"
zdot = { assume = "real", latex = '\dot z' }
[[definitions]]
at = { after = "We scale with", math = '\tilde s := s\tau' }
[models.smc]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\tau s + 1)^2}', manifold = { kind = "static", c = ["2"] }, K = "K" }
nonlinearity = { kind = "relay" }
[models.dyn]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\tau s + 1)^2}', manifold = { kind = "dynamic", f = "-1", g = "1", h = "1", l = "1" }, K = "K" }
nonlinearity = { kind = "relay" }
[models.lag]
loop = { transfer_function = '\frac{K}{s(\tau s + 1)^2}' }
nonlinearity = { kind = "relay" }
"""


def _run(tmp_path, claims):
    return run_paper(tmp_path, PAPER, HEAD, claims)


def _claim(cid, kind, at, expected="VERIFIED", **keys):
    lines = ["[[claims]]", f'id = "{cid}"', f'kind = "{kind}"', f"at = {at}", 'model = "smc"']
    if expected != "VERIFIED":
        lines += [f'expected = "{expected}"', 'reason = "a misprint of the fixture"']
    lines += [f"{k} = {v}" for k, v in keys.items()]
    return "\n".join(lines) + "\n"


def _verdicts(out):
    return {k: str(r.verdict) for k, r in out.items()}


def test_a_frequency_printed_in_the_scaled_variable_is_decided_through_its_scale(tmp_path):
    out = _run(tmp_path, _claim("scaled", "hb_frequency", '"eq:wtp"', scale="'\\tau'", only="true")
               + _claim("through-s", "hb_frequency", '"eq:wtp"', scale="'\\tilde{s}/s'")
               + _claim("misprint", "hb_frequency", '"eq:wtp2"', "REFUTED", scale="'\\tau'")
               + _claim("unscaled", "hb_frequency", '"eq:wtp"', "REFUTED"))
    assert _verdicts(out) == {"scaled": "VERIFIED", "through-s": "VERIFIED", "misprint": "REFUTED",
                              "unscaled": "REFUTED"}
    # the refutation names a point where w_p = 1 is not a zero: tau != 1
    assert out["unscaled"].outcome.counterexample["tau"] != "1"


def test_printed_parts_of_the_frequency_response_are_identities_in_the_frequency(tmp_path):
    out = _run(tmp_path, _claim("wtp", "hb_frequency", '"eq:wtp"', scale="'\\tau'", define='"omegatp"')
               + _claim("im", "frequency_response", '"eq:im"', input='"feedback"', scale="'\\tau'")
               + _claim("re", "frequency_response", '"eq:re"', input='"feedback"', scale="'\\tau'")
               + _claim("abs", "frequency_response", '"eq:abs"', input='"feedback"', scale="'\\tau'")
               + _claim("re-form", "frequency_response", '"eq:re-form"', "REFUTED", input='"feedback"',
                        scale="'\\tau'")
               + _claim("re-value", "frequency_response", '"eq:re-value"', "REFUTED", input='"feedback"',
                        scale="'\\tau'")
               + _claim("re-switch", "frequency_response", '"eq:re"', "REFUTED", scale="'\\tau'"))
    assert _verdicts(out) == {"wtp": "VERIFIED", "im": "VERIFIED", "re": "VERIFIED", "abs": "VERIFIED",
                              "re-form": "REFUTED", "re-value": "REFUTED", "re-switch": "REFUTED"}
    # (1 - w~^2)^4 for (1 - w~^2)^2 agrees at w~_p = 1 only: refuted as a function of w~_p
    assert "form 1 of 2" in out["re-form"].outcome.why
    assert "form 1 of 1" in out["re-value"].outcome.why


def test_a_constant_form_without_a_defined_frequency_is_an_identity_and_refuted(tmp_path):
    # no claim defines w~_p: "0 = Im G(i w~_p)" then says Im vanishes for every w~_p
    r = _run(tmp_path, _claim("im", "frequency_response", '"eq:im"', "REFUTED", input='"feedback"',
                              scale="'\\tau'"))["im"]
    assert str(r.verdict) == "REFUTED" and "form 1 of 2" in r.outcome.why


def test_the_amplitudes_of_the_switch_output_and_of_x_on_a_continuation_row(tmp_path):
    out = _run(tmp_path, _claim("u", "hb_amplitude", '"eq:u"', output='"switch"')
               + _claim("u-wrong", "hb_amplitude", '"eq:u-wrong"', "REFUTED", output='"switch"')
               + _claim("x", "hb_amplitude", '"eq:x"', output='"x"')
               + _claim("x-wrong", "hb_amplitude", '"eq:x-wrong"', "REFUTED", output='"x"')
               + _claim("sigma-is-not-x", "hb_amplitude", '"eq:x"', "REFUTED", output='"sigma"'))
    assert _verdicts(out) == {"u": "VERIFIED", "u-wrong": "REFUTED", "x": "VERIFIED", "x-wrong": "REFUTED",
                              "sigma-is-not-x": "REFUTED"}


def test_a_label_on_a_continuation_row_reads_the_rows_it_continues(tmp_path):
    from dsm_symbolic.reading.claimsfile import schema
    from dsm_symbolic.reading.claimsfile.locate import locate
    from dsm_symbolic.reading.claimsfile.mathtext import Notation
    from dsm_symbolic.reading.latex.document import LatexDocument

    (tmp_path / "p.tex").write_text(PAPER)
    spec = schema.loads(HEAD + _claim("x", "hb_amplitude", '"eq:x"'))
    doc = LatexDocument.from_file(tmp_path / "p.tex")
    loc = locate(doc, Notation(spec), "x", {"label": "eq:x-wrong"})
    (ch,) = loc.chains
    assert [str(p) for p in ch.parts] == ["xhat", "sigmahat/2", "2*K*tau/pi"]
    loc = locate(doc, Notation(spec), "x", {"label": "eq:im", "row": 2})
    assert len(loc.chains[0].parts) == 3 and loc.chains[0].parts[0] == 0


def test_the_sliding_variable_and_the_control_law_against_the_composed_loop(tmp_path):
    # sigma = 2 x and sigma' = 2 u = -K sign(sigma): u = -(K/2) sign(sigma)
    law = {"quantity": '"control_law"', "sliding": '"sigma"'}
    out = _run(tmp_path, _claim("sigma", "model_equation", '"eq:sigma"', quantity='"sliding_variable"')
               + _claim("sigma-wrong", "model_equation", '"eq:sigma-wrong"', "REFUTED",
                        quantity='"sliding_variable"')
               + _claim("law", "model_equation", '"eq:law"', **law)
               + _claim("law-wrong", "model_equation", '"eq:law-wrong"', "REFUTED", **law))
    assert _verdicts(out) == {"sigma": "VERIFIED", "sigma-wrong": "REFUTED", "law": "VERIFIED",
                              "law-wrong": "REFUTED"}
    assert set(out["law-wrong"].outcome.counterexample) >= {"K"}


def test_a_state_derivative_and_a_sliding_variable_as_rows_of_one_display(tmp_path):
    # z' = f z + g x with f = -1, g = 1: the row of z in the composed loop; sigma = h z + l x
    both = {"quantity": '["derivative", "sliding_variable"]', "state": '"z"'}
    out = _run(tmp_path, _claim("dsm", "model_equation", '"eq:dsm"', **both).replace('"smc"', '"dyn"')
               + _claim("dsm-wrong", "model_equation", '"eq:dsm-wrong"', "REFUTED", **both).replace('"smc"', '"dyn"'))
    assert _verdicts(out) == {"dsm": "VERIFIED", "dsm-wrong": "REFUTED"}


@pytest.mark.parametrize("keys, message", [
    ({"kind": '"hb_frequency"', "at": '"eq:wtp"', "scale": "'f'"}, "scale: f = f is not positive"),
    ({"kind": '"hb_frequency"', "at": '"eq:wtp"', "scale": "'s'"}, "scale: s is not a factor"),
    ({"kind": '"hb_frequency"', "at": '"eq:wtp"', "scale": "'\\tau'", "variable": '"omegatp"'},
     "scales a printed frequency"),
    ({"kind": '"hb_frequency"', "at": '"eq:wtp"', "scale": "1"}, "scale: expected string"),
    ({"kind": '"hb_amplitude"', "at": '"eq:u"', "output": '"u"'}, "output: u is not one of sigma, x, switch"),
    ({"kind": '"frequency_response"', "at": '"eq:nohead"'}, "found 0"),
    ({"kind": '"frequency_response"', "at": '"eq:re"', "output": '"z"'}, "output one of sigma, x"),
    ({"kind": '"frequency_response"', "at": '"eq:missing"'}, "label eq:missing is not in the paper"),
    ({"kind": '"frequency_response"', "at": '"eq:re"', "model": '"none"'}, "no model named none"),
    ({"kind": '"model_equation"', "at": '"eq:law"', "quantity": '"gain"'}, "quantity: gain is not one of"),
    ({"kind": '"model_equation"', "at": '"eq:law"'}, "missing key quantity"),
    ({"kind": '"model_equation"', "at": '"eq:law"', "quantity": '"control_law"', "model": '"lag"'},
     "model: .*no sliding-mode composition"),
    ({"kind": '"model_equation"', "at": '"eq:law"', "quantity": '"control_law"', "sliding": '"nu"'},
     "nu is not declared"),
    ({"kind": '"model_equation"', "at": '"eq:dsm"', "model": '"dyn"', "state": '"z"',
      "quantity": '["derivative", "sliding_variable", "control_law"]'}, "3 quantities for the 2 equations"),
    ({"kind": '"model_equation"', "at": '"eq:dsm"', "model": '"dyn"', "quantity": '["derivative", "sliding_variable"]'},
     "needs state"),
    ({"kind": '"model_equation"', "at": '"eq:dsm"', "model": '"dyn"', "state": '"w"',
      "quantity": '["derivative", "sliding_variable"]'}, "state: w is not a state of the model"),
    ({"kind": '"model_equation"', "at": '"eq:dsm"', "model": '"dyn"', "state": '"xi2"',
      "quantity": '["derivative", "sliding_variable"]'}, "holds the switching input"),
])
def test_bad_keys_of_the_scaled_and_response_claims_are_one_line_errors(tmp_path, keys, message):
    body = "[[claims]]\nid = \"c\"\n" + "".join(f"{k} = {v}\n" for k, v in {"model": '"smc"', **keys}.items())
    with pytest.raises(DsmError, match=message) as exc:
        _run(tmp_path, body)
    assert "\n" not in str(exc.value)
