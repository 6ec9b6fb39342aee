"""HTML pieces of the ``dsm report`` page: escaping, verdict badges, and a claim's paper,
derived and corrected sides as MathML (or their LaTeX source when MathML fails)."""

from __future__ import annotations

import html
import json

from .mathml import expr_to_mathml, tex_to_mathml


def _e(text):
    return html.escape("" if text is None else str(text), quote=True)


def _badge(v):
    return f'<span class="badge v-{_e(v)}">{_e(v)}</span>'


def _math_or_source(mathml, tex):
    if mathml:
        return mathml
    if tex:
        return f"<code>{_e(tex)}</code>"
    return '<span class="meta">no display (a prose or derived claim)</span>'


def _paper_side(e, names=None):
    """MathML of the paper's side: its own LaTeX as printed, else the parsed SymPy object."""
    if e.paper_latex:
        m = tex_to_mathml(e.paper_latex)
        if m:
            return m, e.paper_latex
    if e.paper is not None:
        m = expr_to_mathml(e.paper, names=names)
        if m:
            return m, None
    return None, e.paper_latex


def _derived_side(e, names=None):
    if e.derived is not None and not isinstance(e.derived, str):
        m = expr_to_mathml(e.derived, names=names)
        if m:
            return m, None
    if e.derived_latex:
        return tex_to_mathml(e.derived_latex), e.derived_latex
    if isinstance(e.derived, str):
        return None, e.derived
    return None, None


def _corrected_side(e, names=None):
    if e.corrected is not None:
        return expr_to_mathml(e.corrected, names=names), None
    if e.corrected_latex:
        return tex_to_mathml(e.corrected_latex), e.corrected_latex
    return None, None


def _inline_math(tex):
    return tex_to_mathml(tex, display="inline") or f"<code>{_e(tex)}</code>"


def _json_block(obj):
    return "<pre>" + _e(json.dumps(obj, indent=2, sort_keys=True, default=str)) + "</pre>"
