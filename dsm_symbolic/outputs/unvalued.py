"""A model whose loop has a parameter without a number, and the note an output gives for it.

A claim is decided with its symbols free, so a claims file may leave a parameter without an
``example`` and ``dsm check`` still runs.  A figure or a recomputed number needs the model at
numbers: every parameter of its loop (matrices or transfer function) needs a value, from its
``example`` in ``[symbols]``, the model's ``values``, a table row or ``dsm figures --set``.
An output that lacks one leaves that part out with a one-line note naming the model and the
parameter (:func:`note`), and writes the rest.
"""

from __future__ import annotations


def unvalued(pm):
    """The names of the parameters of model ``pm``'s loop that have no value, sorted."""
    model = pm.model
    return [p.name for p in model.parameters() if p not in model.values]


def note(name, missing, what, hint=True):
    """``model NAME: WHAT: parameter k has no example value; give example = ... in [symbols] or
    --set k=... (dsm figures)`` (``hint=False``: without ``--set``, for an output that has none)."""
    several = len(missing) > 1
    head = f"parameter{'s' if several else ''} {', '.join(missing)} {'have' if several else 'has'}"
    fix = "give example = ... in [symbols]" + (f" or --set {missing[0]}=... (dsm figures)" if hint else "")
    return f"model {name}: {what}: {head} no example value; {fix}"


def parse_set(texts):
    """``--set NAME=VALUE`` (repeatable) as ``{name: value text}``; the value is read exactly
    where it is used (:meth:`~dsm_symbolic.reading.claimsfile.build.Context.model_at`)."""
    from ..errors import DsmError

    out = {}
    for text in texts or ():
        name, eq, value = str(text).partition("=")
        if not (eq and name.strip() and value.strip()):
            raise DsmError(f"--set {text!r}: write NAME=VALUE (e.g. k=1/2)")
        out[name.strip()] = value.strip()
    return out
