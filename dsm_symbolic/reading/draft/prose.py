"""Comparisons of two loops stated in words: "the super-twisting loop always oscillates more
slowly than the relay loop", "the super-twisting amplitude is the smaller one whenever $C$".

A sentence is read only when it names exactly the two loops the draft has models of (by the
words of their kinds or manifolds), compares them with one of a few fixed phrases (oscillates
more slowly / faster, amplitude is smaller / larger), and each loop's frequency or amplitude is
derived by a drafted claim.  The loop named first is the subject.  A condition is taken only as
``whenever $C$`` or ``if $C$`` with one relation in ``C`` (it becomes the claim's assumption);
any other conditional or negating word leaves the sentence alone.
"""

from __future__ import annotations

import re

from .common import Claim, _latex_of

_SENTENCE = re.compile(r"(?<=[.!?])\s+(?=[A-Z])")
_FREQ = [(re.compile(r"oscillates?\s+(?:always\s+)?(?:more\s+slowly|slower)\b", re.I), "<"),
         (re.compile(r"oscillates?\s+(?:always\s+)?(?:faster|more\s+quickly)\b", re.I), ">")]
_AMP = [(re.compile(r"amplitude\s+is\s+(?:always\s+)?(?:the\s+)?(?:smaller|lower)\b", re.I), "<"),
        (re.compile(r"amplitude\s+is\s+(?:always\s+)?(?:the\s+)?(?:larger|greater|higher)\b", re.I), ">")]
_WHENEVER = re.compile(r"\b(?:whenever|if)\s+\$([^$]*)\$")
_HEDGE = re.compile(r"\b(?:not|never|no|unless|may|might|can|cannot|could|for some|when|provided|suppose|assume)\b",
                    re.I)
_WORDS = {"relay": ("relay",), "super_twisting": ("super-twisting", "super twisting"),
          "relay_hysteresis": ("hysteresis", "hysteretic")}
_FLOAT = re.compile(r"\\begin\s*\{((?:equation|align|gather|multline|eqnarray|subequations|figure|table|tabular|"
                    r"tikzpicture|array|[pbvBV]?matrix|cases)\*?)\}(?:(?!\\begin\s*\{).)*?\\end\s*\{\1\}", re.S)
_MONOTONE = re.compile(r"\b(amplitude|frequency)\s+(increases|grows|decreases|falls)\s+with\s+\$([^$]*)\$", re.I)


def comparisons(sc, models, out):
    quantities = _quantities(out)
    if len(models) < 2:
        return
    text = re.sub(r"\\(?:sub)*section\*?\s*\{[^{}]*\}(?:\\label\s*\{[^{}]*\})?", "\n\n", sc.doc.clean)
    for _ in range(4):  # displays, figures and tables are no prose; nested ones from the inside
        text = _FLOAT.sub("\n\n", text)
    for para in re.split(r"\n\s*\n", text):
        for sentence in _SENTENCE.split(" ".join(para.split())):
            if "\\begin" not in sentence and "\\end" not in sentence:
                _sentence(sc, models, out, quantities, sentence)


def _quantities(out):
    """(model, "frequency" | "amplitude") -> the symbol a drafted claim defines for it."""
    q = {}
    for c in out.claims:
        if "define" in c.keys and c.kind in ("hb_frequency", "hb_amplitude") and "output" not in c.keys:
            q.setdefault((c.keys["model"], c.kind[3:]), (c.keys["define"], c.id))
    return q


def _named(sentence, models):
    """The models a sentence names, in the order it names them (by their kind, or by their
    manifold's word when several share a kind: ``SSM``, ``DSM``)."""
    text = re.sub(r"\$[^$]*\$", " ", sentence).lower()
    hits = []
    for m in models:
        words = _WORDS.get(m.kind, ())
        if sum(o.kind == m.kind for o in models) > 1:
            words = tuple(w for w in m.keywords if w in ("ssm", "dsm", "static", "dynamic"))
            pos = [mm.start() for w in words for mm in re.finditer(rf"\b{w}\b", text)]
            if pos:
                hits.append((min(pos), m))
            continue
        pos = [text.find(w) for w in words if w in text]
        if pos:
            hits.append((min(pos), m))
    return [m for _, m in sorted(hits, key=lambda h: h[0])]


def _sentence(sc, models, out, quantities, sentence):
    if _monotone(sc, models, out, quantities, sentence):
        return
    named = _named(sentence, models)
    rest = [m for m in models if not m.name.endswith("_no_actuator")]
    if len(rest) != 2 or not named or not all(any(m is r for r in rest) for m in named):
        return
    subject = named[0]
    other = next(m for m in rest if m is not subject)
    for what, phrases in (("frequency", _FREQ), ("amplitude", _AMP)):
        rel = next((r for rx, r in phrases if rx.search(sentence)), None)
        if rel is None:
            continue
        cond = _WHENEVER.findall(sentence)
        bare = _WHENEVER.sub(" ", sentence)
        if _HEDGE.search(re.sub(r"\$[^$]*\$", " ", bare)) or len(cond) > 1:
            return
        a, b = quantities.get((subject.name, what)), quantities.get((other.name, what))
        if a is None or b is None:
            return
        key = _key(sc, sentence)
        if key is None:
            return
        keys = {"quantifier": "forall"}  # the derived quantities, whatever the printed forms say
        if cond:
            keys["assume"] = [cond[0]]
        latex = f"{out.spellings.get(a[0]) or _latex_of(sc, a[0])} {rel} {out.spellings.get(b[0]) or _latex_of(sc, b[0])}"
        c = out.add(Claim("comparison", "statement", {"sentence": key, "latex": latex},
                          f"the sentence compares the {what} of model {subject.name} with model {other.name}"
                          + (f", under ${cond[0]}$" if cond else ""), keys, _line(sc, key)))
        c.names |= {a[0], b[0]}
        return


def _monotone(sc, models, out, quantities, sentence):
    """``The amplitude increases with $\\tau$ for the SSM``: the derived amplitude (or frequency)
    of the one loop the sentence names (or of the paper's one loop) is monotone in a symbol."""
    from ..latex.convert import parse_chain
    from ...verdicts.lint import reader as R

    m = _MONOTONE.search(sentence)
    if m is None or _HEDGE.search(re.sub(r"\$[^$]*\$", " ", sentence)):
        return False
    rest = [x for x in models if not x.name.endswith("_no_actuator")]
    named = _named(sentence, rest)
    if len(named) > 1 or (not named and len(rest) != 1):
        return False
    model = named[0] if named else rest[0]
    q = quantities.get((model.name, m.group(1).lower()))
    try:
        ch = parse_chain(m.group(3), symbols=R._PlainNames())
    except Exception:
        return False
    over = ch.parts[0]
    key = _key(sc, sentence)
    if q is None or ch.relations or not hasattr(over, "name") or over.name not in model.params or key is None:
        return False
    direction = "decreasing" if m.group(2).lower() in ("decreases", "falls") else "increasing"
    latex = out.spellings.get(q[0]) or _latex_of(sc, q[0])
    c = out.add(Claim("monotone", "monotone", {"sentence": key, "latex": latex}, f"the {m.group(1).lower()} of "
                      f"model {model.name} (claim {q[1]}) said to be {direction} in {over.name}",
                      {"over": over.name, "direction": direction}, _line(sc, key)))
    c.names |= {q[0], over.name}
    return True


def _line(sc, key):
    m = re.compile(r"\s*".join(re.escape(c) for c in key.split())).search(sc.doc.clean)
    return sc.line_of(m.start()) if m else 0


def _key(sc, sentence):
    """The sentence's opening words, up to its first math, if they occur once in the paper."""
    head = sentence.split("$")[0].strip().rstrip(",;:")
    flat = re.sub(r"\s+", "", sc.doc.clean)
    if len(head) >= 20 and flat.count(re.sub(r"\s+", "", head)) == 1:
        return head
    return None
