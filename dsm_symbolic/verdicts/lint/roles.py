"""What a step is in the paper: a definition, a stated assumption, or a relation to decide.

Lint reports every step; the share it decides is measured on the steps that are neither
definitions nor stated assumptions (``python bench/bench_lint.py``).  The role does not change a
verdict; it says which steps the paper states by fiat:

* ``definition``: a definition lint reads (``x := e``, "we set $f = -40$", used or not); a
  function definition ``F(s) = ...`` (the first equation with ``F(...)`` on its left); a model
  equation (a side with a time derivative ``\\dot x``, ``\\ddot v``); the first equation of a
  name (``\\sigma = x``, ``u = -K \\sign\\sigma``) when the prose before it announces no result;
  a parameter value in a table row (``SMC, $\\mu = 0.01$``) or a caption (``($K = 0.5$)``);
* ``assumption``: a sign condition the paper states (``$K > 0$``, ``$K, \\tau > 0$``), a
  condition on one name, a statement of what a name is (``$x \\in \\mathbb{R}$``), a condition
  the prose poses ("whenever ...", "if ...", "provided ...", "with $a > b$"), an equation it
  poses to be solved ("a periodic motion requires $G(i\\omega) = -1/N(a)$"), a limit process
  (``g \\to -f``);
* ``""``: a relation the paper claims, derived or stated as a result ("which gives",
  "eliminating $a$", "then") -- these are what lint is to decide; so is the point where the
  prose says an extremum is attained ("is largest when $x = y$"), which lint leaves undecided.
"""

from __future__ import annotations

import re

import sympy as sp

DEFINITION, ASSUMPTION = "definition", "assumption"

#: prose that announces a result derived before it (then a first equation is a claim)
DERIVED = re.compile(r"\b(?:gives?|giving|yields?|hence|thus|therefore|then|so|obtain|obtains|"
                     r"eliminating|follows?|reads?|becomes?|find|finds|get|gets|fixes|predicts?|"
                     r"oscillates?|vanish(?:es)?|i\.e)\b", re.I)
#: a heading is not part of the sentence that follows it
HEADING = re.compile(r"\\(?:sub)*section\*?\s*\{[^{}]*\}|\\paragraph\s*\{[^{}]*\}")
#: prose that poses a condition (the relation after it is a hypothesis, not a claim)
CONDITION = re.compile(r"\b(?:whenever|provided(?: that)?|unless|if|as long as)(?:[\s$\\(,~]|\band\b|\bor\b)*$", re.I)
#: the sentence assumes what follows ("Assume that ... and that"), with no result announced after
ASSUMED = re.compile(r"\b(?:assume|assumes|assuming|suppose|supposing)\b(?![^.;]*\b(?:then|hence|thus|therefore|"
                     r"gives?|yields?|obtains?|leads?|find|get)\b)[^.;]*$", re.I)
#: the relation right after is named a requirement ("Condition $a < b$ must hold", "we need $f<0$")
REQUIRED = re.compile(r"\b(?:conditions?|constraints?|requirements?|need(?:s|ed)?|must\s+(?:have|satisfy)|"
                      r"ha(?:s|ve)\s+to\s+(?:satisfy|fulfil+))(?:\s+that)?[\s$\\(:~]*$", re.I)
#: the sentence sets something to zero ("we set the imaginary part of (7) to zero"): an equation
#: with a zero side after it is posed to be solved
ZEROED = re.compile(r"\b(?:set(?:s|ting)?|equat(?:e|es|ing))\b[^.;]*\b(?:to|with)\s+zero\b"
                    r"(?![^.;]*\b(?:gives?|yields?|obtains?|get|gets|find|finds|hence|thus|then|leads?)\b)[^.;]*$", re.I)
#: the sentence chooses what follows ("the same selection $h = -l = -1$", "we initialize ... $z(0) = 0$")
CHOSEN = re.compile(r"\b(?:choose|chooses|chose|chosen|choosing|select(?:s|ed|ing)?|selection|choice|"
                    r"initiali[sz](?:e|es|ed|ing)|pick(?:s|ed)?)\b(?![^.;]*\b(?:is|are|gives?|yields?|hence|"
                    r"thus|then|so|obtain|find|get)\b)[^.;]*$", re.I)
_IN_SET = re.compile(r"\\in\s*(?:\\left\s*)?(?:\\lbrace|\\\{)")


def stance(prose):
    """What the sentence before a piece of math makes of it, for :func:`role`:
    ``"assumed"``, ``"required"``, ``"zeroed"``, ``"chosen"`` or ``""``."""
    if ASSUMED.search(prose):
        return "assumed"
    if REQUIRED.search(prose):
        return "required"
    if ZEROED.search(prose):
        return "zeroed"
    if CHOSEN.search(prose):
        return "chosen"
    return ""
_ARROW = re.compile(r"\\(?:to|rightarrow|longrightarrow)(?![A-Za-z])")
_LIM = re.compile(r"\\lim(?:its)?\s*(?:\\limits\s*)?_\s*\{(?:[^{}]|\{[^{}]*\})*\}")
_NAME = r"\s*(?:\\(?:hat|tilde|bar|dot)\s*)?\{?\s*(?:[A-Za-z]|\\[A-Za-z]+)\s*\}?(?:_\s*(?:\{[^{}]*\}|[A-Za-z0-9]))?"
_NAME_EQ = re.compile("^" + _NAME + r"\s*=")
_CONTROL_LAW = re.compile("^" + _NAME + r"\s*(?:\(\s*t\s*\))?\s*&?=.*\\(?:sign|sgn|operatorname\s*\{\s*(?:sign|sgn)\s*\})"
                          r"(?![A-Za-z])", re.S)
#: prose that says where an extremum is attained ("is largest when", "is attained at", "has its
#: minimum for"): the equation after it is a condition of the extremum, neither a definition
#: nor a value of the name
EXTREMUM = re.compile(
    r"\b(?:(?:is|are|becomes?|gets?)\s+(?:the\s+|at\s+its\s+)?(?:largest|smallest|greatest|least|highest|lowest|"
    r"maximal|minimal|maximum|minimum|optimal|extremal|maximi[sz]ed|minimi[sz]ed|stationary)|"
    r"(?:attains?|reach(?:es)?|has|takes?|assumes?)\s+(?:its|a|the)\s+(?:\w+\s+)?"
    r"(?:maximum|minimum|peak|extremum|optimum|largest|smallest|greatest|least)|"
    r"(?:attained|achieved|maximi[sz]ed|minimi[sz]ed|maximi[sz]ing|minimi[sz]ing))\b"
    r"[^.;]*?\b(?:when|at|for|where|if|with|by)\b[^.;]*$", re.I)
#: prose after the extremum's point that announces its extreme value ("at $\rho = 1$, where it
#: reaches $V^{\max} = c$"): the math after it is a value claimed, not the condition
EXTREME_VALUE = re.compile(r"\b(?:where|at\s+which|whence)\s+(?:it|they|its\s+\w+|the\s+\w+)?\s*"
                           r"(?:reach(?:es)?|is|are|equals?|takes?|attains?|becomes?|has)\b[^.;]*$|"
                           r"\b(?:reaching|attaining|with\s+(?:the\s+)?(?:maximum|minimum|extreme|peak)\s+value)\b[^.;]*$", re.I)
#: prose that announces the same function in another form ("which, expanded, reads",
#: "equivalently", "rewritten"): a new equation ``W(s) = ...`` after it is a restatement of ``W``, an identity in
#: its argument, not a new definition
RESTATING = re.compile(r"\b(?:expanded|expanding|multiplied\s+out|equivalently|"
                       r"in\s+(?:expanded|polynomial)\s+form|rewritten)\b[\s,]*"
                       r"(?:(?:it\s+|this\s+)?(?:reads?|is|becomes|gives|as|to))?[\s,:]*$", re.I)
#: prose that poses an equation to be solved for the quantities in it
POSED = re.compile(r"\b(?:requires?|required|must satisfy|satisf(?:y|ies)|solves?|such\s+that)\b[\s,:$\\(]*$", re.I)
_DERIVATIVE = re.compile(r"\\d?dot(?![A-Za-z])")
_STATED_KIND = re.compile(r"\\in\s*\\mathbb(?![A-Za-z])")
_CALL_LEFT = re.compile(r"^\s*(?:\\[A-Za-z]+\s*)*\{?[A-Za-z\\]+\}?(?:_\s*(?:\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\}|\\?[A-Za-z0-9]+))?"
                        r"\s*(?:\(|\\left\s*\()")


def extremum(prose):
    """Does the sentence before an equation say that it is where an extremum is attained?"""
    return bool(EXTREMUM.search(prose)) and not EXTREME_VALUE.search(prose)


def role(step, item, first, seen):
    """The role of ``step`` (``first``: is it the chain's first relation?); ``seen`` collects
    the names that already had an equation, in file order."""
    reason = step.reason
    if step.method == "extremum condition":
        return ""  # where an extremum is attained: a claim lint does not decide
    if step.method == "definition" or reason.startswith("definition of"):
        return DEFINITION
    if item.fact or reason.startswith(("a condition on one name", "a sign condition")):
        return ASSUMPTION
    if _STATED_KIND.search(step.latex) or step.relation == "\\in" or _IN_SET.search(step.latex):
        return ASSUMPTION  # what a name is, or the values it takes
    if first and item.condition:
        return ASSUMPTION
    if item.stance == "assumed" or (first and item.kind == "inline" and item.stance == "required"):
        return ASSUMPTION  # "Assume that ... $x = a\sin\omega t$", "Condition $a < b$ must hold"
    if item.stance == "zeroed" and step.relation == "=" and _zero_side(step):
        return ASSUMPTION  # "we set the imaginary part to zero": ... = 0 is posed
    if item.stance == "chosen" and item.kind == "inline" and step.relation == "=" and _choice(step, item, first):
        return DEFINITION  # "the same selection $h = -l = -1$": each value chosen
    if item.kind == "inline" and item.posing and step.relation in ("<", ">", "\\le", "\\ge", "\\neq"):
        return ASSUMPTION  # "for $\sigma = a\sin\omega t$ with $a > b$": a condition posed
    if _ARROW.search(_LIM.sub(" ", step.latex)):
        return ASSUMPTION  # "g \to -f": the limit process the prose speaks of, not a relation
    ch = item.chain
    if ch is None:
        unread = first and item.kind == "inline" and item.defining and _NAME_EQ.match(item.latex)
        return DEFINITION if unread or (first and _CONTROL_LAW.match(item.latex)) else ""
    if first and item.posed and len(ch.relations) == 1 and step.relation == "=":
        return ASSUMPTION  # "a periodic motion requires G(i w) = -1/N(a)": an equation posed
    if not first or step.relation != "=":
        return ""
    if _CONTROL_LAW.match(item.latex) and len(ch.relations) == 1:
        return DEFINITION  # a switching law u = -K sign(sigma) defines the control
    if _DERIVATIVE.search(step.latex) and len(ch.relations) == 1:
        return DEFINITION  # a model equation states the dynamics
    left = ch.parts[0]
    if item.table and isinstance(left, sp.Symbol) and len(ch.relations) == 1:
        return DEFINITION
    if item.caption and not (item.derived or item.restated) and isinstance(left, sp.Symbol) and len(ch.relations) == 1 \
            and isinstance(ch.parts[1], sp.Expr) and ch.parts[1].is_number:
        return DEFINITION  # "(K = 0.5, T_1 = 4)" in a caption: the values it is drawn at
    if step.method == "function definition" or (_function_left(left, step.latex)
                                                 and left.func.__name__ not in seen):
        return DEFINITION
    if item.derived:
        return ""
    right = ch.parts[1]
    if isinstance(left, sp.Symbol) and len(ch.relations) == 1 and left not in seen and 0 not in ch.part_limits \
            and not (isinstance(right, sp.Expr) and right.is_number):
        return DEFINITION  # (a number outside a defining sentence is a value claimed)
    return ""


def _zero_side(step):
    """Is one side of the step the number zero?"""
    if step.sides is None:
        return bool(re.search(r"(?:^|=)\s*0\s*[.,]?\s*(?:$|=)", step.latex))
    return any(isinstance(p, sp.Expr) and p.is_zero for p in step.sides)


def _choice(step, item, first):
    """A step of a chosen inline relation that fixes values: each side a name, minus a name or
    a number (``h = -l = -1``); unread, the first step of a single equation (``z(t_0) = 0``)."""
    if item.chain is None or step.sides is None:
        return first and item.latex.count("=") == 1
    def plain(p):
        return isinstance(p, sp.Expr) and (p.is_number or isinstance(p, sp.Symbol)
                                           or (isinstance(-p, sp.Symbol)))
    return step.sides is not None and all(plain(p) for p in step.sides)


def _function_left(left, latex):
    """Is the left side ``F(a, b)`` printed as a function of plain names (a definition of F)?"""
    from sympy.core.function import AppliedUndef

    return isinstance(left, AppliedUndef) and all(isinstance(a, sp.Symbol) for a in left.args) \
        and bool(_CALL_LEFT.match(latex))


def note(item, seen):
    """Record the names ``item`` gives an equation for (its plain-name sides)."""
    ch = item.chain
    if ch is None:
        return
    from sympy.core.function import AppliedUndef

    if ch.parts and isinstance(ch.parts[0], AppliedUndef):
        seen.add(ch.parts[0].func.__name__)  # F(...) = ...: later equations for F are claims
    for k, rel in enumerate(ch.relations):
        if rel in ("=", ":="):
            for p in (ch.parts[k], ch.parts[k + 1]):
                if isinstance(p, sp.Symbol):
                    seen.add(p)
