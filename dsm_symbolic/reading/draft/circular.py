"""Equations a drafted model was read from: the model's definition, never checked against it.

A model read from what the paper prints rather than from its plant and actuator equations (the
transfer function an HB equation closes through the switch, :func:`.models._printed_models`; a
switch recognised from its printed describing function,
:func:`.printed.describing_function_laws`) *is* that equation.  A claim comparing the equation
with the model then restates it: the transfer function at the display the loop was read from,
the HB equation whose sign fixed the loop's sign, the describing function the switch was
recognised from.  Such a claim would be VERIFIED whatever the paper prints there, an error too,
so it is written as a commented entry that says so (:func:`unchecked`), with what would make it
a check: the plant's and actuator's equations, or a ``[models]`` form of the loop.  The parts of
such a transfer function (``\\Re\\{P(j\\omega)\\}``) are still decided against the model, as
derivations from the paper's definition (:func:`restated_part`).

A printed transfer function that the HB equation closes through the switch, in a paper whose
plant and actuator equations were read, is that loop whatever it equals (:func:`closed_tf`): it
is drafted as a claim, so a wrong one is refuted.
"""

from __future__ import annotations

import re

import sympy as sp

from . import models as M
from .common import UNCHECKED, Claim, _plain, define_name
from .printed import printed_loop
from .responses import add_response, part_head

_ASK = ("give the plant's and actuator's equations, or the loop as a [models] form (a state-space "
        "loop = { A = ..., B = ..., C = ... }), and this is a check")


def unchecked(out, c, reason):
    """Draft ``c`` as not checked, for ``reason``; the matchers' :data:`UNCHECKED`."""
    base, k = c.id, 2
    while c.id in out.ids:
        c.id = f"{base}-{k}"
        k += 1
    out.ids.add(c.id)
    c.why = reason
    out.unchecked.append(c)
    return UNCHECKED


def _origin(m):
    return f"model {m.name} was read from this display ({'; '.join(m.sources)})"


def restated_tf(m, it, name, spelling, keys, at, out):
    """The transfer function ``name`` at the display model ``m``'s loop was read from."""
    out.forms[name] = keys["input"]
    out.restated[name] = (m.name, keys["input"], spelling, it.line)
    keys = dict(keys, define=define_name(name, it)) if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", name) else keys
    reason = (f"{_origin(m)}, so this display is the model's definition and is not checked (compared with the "
              f"model it restates itself, VERIFIED whatever it prints); {_ASK}")
    return unchecked(out, Claim("tf", "transfer_function", at, "", keys, it.line), reason)


def hb_sign_read(m, it):
    """Did model ``m``'s loop take its sign from the HB equation at ``it``?"""
    return bool(m.printed_at) and m.hb_at == it.line


def unchecked_hb(m, it, name, form, at, out):
    reason = (f"the sign of model {m.name}'s loop was read from this HB equation (1 + N {name} = 0 or "
              f"{name} = -1/N: {name} is the loop; {name} = 1/N: -{name}), so it is the model's definition and "
              f"is not checked (VERIFIED whatever sign it prints); {_ASK}")
    return unchecked(out, Claim("hb-equation", "hb_equation", at, "", {"model": m.name, "transfer": form},
                                it.line), reason)


def unchecked_df(m, it, keys, at, out):
    reason = (f"the switch of model {m.name} ({m.kind}) was recognised from this describing function (it is "
              "that switch's), so it is the model's definition and is not checked: a wrong one would have "
              "been recognised as no switch; write the switch's kind in [models] from the paper's words (or print its "
              "control law, u = ...) and this is a check")
    return unchecked(out, Claim("df", "describing_function", at, "", keys, it.line), reason)


def defining_equation(models, it, at, out):
    """A plant, actuator, sliding-variable or control-law equation a model's matrices were read
    from (:mod:`.odes`): a ``model_equation`` claim on it restates the model, so it is drafted
    as not checked, with the ``signals`` that would name the paper's states (UNCHECKED), else
    None."""
    key = (it.line, it.latex)
    hits = [m for m in models if key in m.defines]
    if not hits or at is None:
        return None
    m = hits[0]
    role = m.defines[key]
    signals = ", ".join(f'{k} = "{v}"' for k, v in (m.signals or {}).items())
    reason = (f"the {role} of model {m.name} was read from this equation (its matrices are these equations), "
              "so it is the model's definition and is not checked (compared with the model it defines, "
              "VERIFIED whatever it prints); give the model from another source (its matrices as the paper "
              f"prints them elsewhere), name the paper's signals (signals = {{ {signals} }}, each name declared "
              "with its latex), and this is a check")
    keys = {"model": m.name, "quantity": "equation"}
    return unchecked(out, Claim(role.replace(" ", "-"), "model_equation", at, "", keys, it.line), reason)


def closed_tf(sc, candidates, it, name, rhs, at, out):
    """A printed ``name(s) = rhs`` equal to no reading of the one loop read from the paper's
    equations (``candidates``), which an HB equation closes through the switch (the only printed
    transfer function one closes: with two, the other may be the loop the equations give): the
    claim that it is the loop (REFUTED unless the loop was misread), or None."""
    found = printed_loop(sc, M.printed_tfs(sc))
    models = [m for m in candidates if not m.printed_at]
    # switches of one linear part (a relay and the dead zone its describing function gives) are one loop
    models = [m for k, m in enumerate(models) if not any(sp.cancel(m.loop_tf - p.loop_tf) == 0
                                                         for p in models[:k])]
    if found is None or found[0] is not it or found[1] != name or len(models) != 1:
        return None
    m, loop, hb_it = models[0], found[2], found[3]
    readings = [m.loop_tf, M.feedback_tf(m, "sigma"), M.feedback_tf(m, "x")] + \
        ([m.gain * m.loop_tf] if m.gain is not None else [])
    if any(r is not None and (sp.cancel(rhs - r) == 0 or sp.cancel(rhs + r) == 0) for r in readings):
        return None
    form = "feedback" if sp.cancel(loop - rhs) == 0 else "switch"
    keys = {"model": m.name, "input": form}
    out.forms[name] = form
    if (m.gain is None or m.matrices) and re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", name):
        # no gain outside the switch (none, or the amplitude of a [loop]'s switch): the loop's
        # own formula is what the paper's name stands for
        keys["define"] = define_name(name, it)
    why = (f"{name}(s) equals no reading of the loop of model {m.name} ({'; '.join(m.sources)}), but the HB "
           f"equation at line {hb_it.line} closes {name} through the switch, so {name} is that loop ({form} form): "
           "a difference is an error of the paper, or a misreading of those equations (check them)")
    c = out.add(Claim("tf", "transfer_function", at, why, keys, it.line))
    if "define" in keys:
        out.functions[name] = c.id
    else:
        out.restated.setdefault(name, (m.name, form, it.latex.split("(")[0].strip(), 0))
    return True


def restated_part(sc, models, it, ch, at, out):
    """``\\Re\\{P(j\\omega)\\} = F``: a part of a transfer function whose model was read from it,
    decided against that model (a ``frequency_response`` claim needs no formula for ``P``, which
    only the unchecked claim would give); a derivation through ``P(j\\omega)`` itself is noted."""
    if not out.restated or not _plain(ch.parts) or ch.relations != ["="] * (len(ch.parts) - 1):
        return None
    applied = [f for p in ch.parts for f in p.atoms(sp.Function) if type(f).__name__ in out.restated]
    if not applied:
        return None
    found = part_head(ch)
    if found is None or type(found[0]).__name__ not in out.restated:
        name = type(applied[0]).__name__
        model, _, _, line = out.restated[name]
        return (f"a derivation through {name}, whose formula only model {model} gives"
                + (f" (read from line {line}, where it is not checked)" if line else "")
                + f": a claims file gives a function a formula by a transfer_function claim's define; {_ASK}")
    w, name = found[1], type(found[0]).__name__
    model, form, _, line = out.restated[name]
    return add_response(out, it, at, {"model": model, "input": form}, f"a part of {name} against model {model}"
                        + (f", whose loop is read from line {line}: a derivation from the paper's definition"
                           if line else ""), w)


def functions(out):
    """The LaTeX of the functions the paper applies that no drafted claim defines (``[paper]
    functions``: read as functions, with no formula)."""
    return sorted({spelling for name, (_, _, spelling, _) in out.restated.items() if name not in out.functions})


def summary(d):
    """Lines of ``dsm init``'s summary where some claim is not checked: where each model was read
    from, and those claims (a draft whose models all come from the loop's equations has none)."""
    if not d.unchecked:
        return []
    lines = []
    for m in d.models:
        found = [re.match(r"([^,:$]+), line (\d+)", s) for s in m.sources]
        whence = [f"the printed loop at line {g[2]} (its sign from the HB equation at line {m.hb_at})"
                  if g[1] == "loop" else f"{g[1].strip()} at line {g[2]}" for g in found if g]
        lines.append(f"model {m.name}: from " + (", ".join(whence) or "the paper's equations")
                     + ("; no plant equations were read, so these are its definition" if m.printed_at else ""))
    return lines + ["not checked, each the definition of the model read from it: "
                    + ", ".join(f"{c.id} (line {c.line})" for c in d.unchecked) + "; see the draft's 'Not checked' entries"]
