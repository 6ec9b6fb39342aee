"""MathML for the report: browsers render it natively, so the page needs no script or network.

* :func:`tex_to_mathml` converts LaTeX (the paper's own display, or the export's) with the
  ``latex2mathml`` package, after :func:`normalize_tex` has replaced the paper's macros and
  alignment environments by forms that converter knows;
* :func:`expr_to_mathml` prints a SymPy object: its paper-notation LaTeX through
  :func:`tex_to_mathml`, and SymPy's presentation MathML printer where that fails.

Both return one ``<math>`` element, or ``None`` when nothing could be converted (the report then
shows the LaTeX source as text).
"""

from __future__ import annotations

import html
import re

import sympy as sp

from .printing import paper_latex

#: macro -> replacement (the paper's \DeclareMathOperator's, siunitx, amsmath spellings)
_MACROS = [
    (r"\Real", r"\operatorname{Re}"),
    (r"\Imag", r"\operatorname{Im}"),
    (r"\imag", r"\mathrm{i}"),
    (r"\sign", r"\operatorname{sign}"),
    (r"\dfrac", r"\frac"),
    (r"\tfrac", r"\frac"),
    (r"\lbrace", r"\{"),
    (r"\rbrace", r"\}"),
    (r"\limits", ""),
    (r"\nolimits", ""),
    (r"\nonumber", ""),
    (r"\notag", ""),
    (r"\displaystyle", ""),
    (r"\dsmfit", ""),
]
_ENVS_MULTI = ("aligned", "align", "align*", "alignat", "alignat*", "eqnarray", "eqnarray*",
               "gather", "gather*", "gathered", "multline", "multline*", "subequations", "equation",
               "equation*", "split")


def normalize_tex(tex):
    """LaTeX the converter reads: paper macros replaced, labels dropped, rows as ``split``."""
    t = tex.strip()
    t = re.sub(r"\\label\{[^}]*\}", "", t)
    t = re.sub(r"\\(?:eq)?ref\{([^}]*)\}", r"\\text{(\1)}", t)
    t = re.sub(r"\\SI\{([^}]*)\}\{([^}]*)\}", r"\1\\,\\mathrm{\2}", t)
    t = re.sub(r"\\mathrm\{\\([a-zA-Z]+)\}", r"\\\1", t)
    for env in _ENVS_MULTI:
        t = t.replace(r"\begin{%s}" % env, "").replace(r"\end{%s}" % env, "")
    # Longest macro names first, and only whole control words (\imag must not eat \imagx).
    for name, rep in sorted(_MACROS, key=lambda p: -len(p[0])):
        t = re.sub(re.escape(name) + r"(?![A-Za-z])", lambda _m, r=rep: r, t)
    t = t.strip().rstrip(".,;").strip()
    if _top_level_rows(t):
        t = r"\begin{split}" + t + r"\end{split}"
    return t


def _top_level_rows(t):
    """Whether ``t`` has ``&`` or ``\\\\`` outside ``\\begin..\\end`` groups (matrices, cases)."""
    depth = 0
    i = 0
    while i < len(t):
        if t.startswith(r"\begin{", i):
            depth += 1
            i += 7
            continue
        if t.startswith(r"\end{", i):
            depth -= 1
            i += 5
            continue
        if depth == 0 and (t[i] == "&" and (i == 0 or t[i - 1] != "\\")):
            return True
        if depth == 0 and t.startswith(r"\\", i):
            return True
        i += 1
    return False


def tex_to_mathml(tex, *, display="block"):
    """One ``<math>`` element for a LaTeX math string, or ``None`` if it does not convert."""
    if not tex:
        return None
    try:
        from latex2mathml.converter import convert
    except ImportError:  # pragma: no cover - a declared dependency of the report
        return None
    try:
        out = convert(normalize_tex(tex), display=display)
    except Exception:  # noqa: BLE001 - an unconvertible string is shown as source instead
        return None
    if "<merror" in out:
        return None
    return out


def sympy_mathml(obj, *, display="block"):
    """SymPy's presentation MathML wrapped in ``<math>``, or ``None``."""
    try:
        body = sp.mathml(obj, printer="presentation")
    except Exception:  # noqa: BLE001
        return None
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML" display="{display}">{body}</math>'


def expr_to_mathml(obj, *, display="block", names=None):
    """MathML of a SymPy object in the paper's notation (``names``: its spellings; SymPy's own
    printer as fallback)."""
    if obj is None:
        return None
    if isinstance(obj, str):
        return f'<math xmlns="http://www.w3.org/1998/Math/MathML" display="{display}"><mtext>{html.escape(obj)}</mtext></math>'
    try:
        tex = paper_latex(obj, names)
    except Exception:  # noqa: BLE001
        tex = None
    out = tex_to_mathml(tex, display=display) if tex else None
    return out or sympy_mathml(obj, display=display)
