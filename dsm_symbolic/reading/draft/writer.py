"""The draft as a claims file (TOML, the schema of ``docs/CLAIMS_FILE.md``), with comments."""

from __future__ import annotations

import sympy as sp

_RESERVED = {"s", "pi", "I", "E", "i", "e"}


def lit(text):
    """A TOML string for LaTeX: a literal string where possible."""
    text = " ".join(str(text).split())
    if "'" not in text:
        return f"'{text}'"
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, sp.Basic):
        return lit(sp.latex(v))
    return lit(v)


def _key(k):
    import re

    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else '"' + k + '"'


def write(d) -> str:
    """TOML text of a :class:`~dsm_symbolic.reading.draft.Draft`."""
    out = [f"# Claims-file draft of {d.file} (dsm init): read it, edit it, then `dsm check`.",
           "# Every entry says where it comes from; what the draft could not place is listed at the end.", "",
           "[paper]", f"title = {lit(d.title)}"] + \
        ([f"imaginary_unit = {lit(d.imaginary_unit)}   # the paper says so"] if d.imaginary_unit != "i" else []) + \
        ([f"functions = {_value(list(d.functions))}   # applied by the paper, given a formula by no claim below"]
         if d.functions else []) + [""]
    out += ["[symbols]"]
    for name in sorted(d.symbols):
        spec = d.symbols[name]
        body = {"assume": spec["assume"]}
        if "example" in spec:
            body["example"] = spec["example"]
        out.append(f"{name} = {_value(body)}" + (f"   # {spec['why']}" if spec.get("why") else ""))
    out.append("")
    for at, name, _ in d.definitions:
        if isinstance(at, dict) and set(at) == {"latex"}:  # the first step of a chain, as a definition
            out += ["[[definitions]]", f"latex = {lit(at['latex'])}   # {name}, as the chain's first step reads", ""]
        else:
            out += ["[[definitions]]", f"at = {_value(at)}   # {name}", ""]
    for m in d.models:
        out += [f"# model {m.name}: " + "; ".join(m.sources)]
        if m.printed_at:
            out.append(f"# (its loop is the transfer function printed at line {m.printed_at}, taken as the paper's "
                       "definition: the claims on this model are decided on it, and it is not checked itself)")
        out.append(f"[models.{m.name}]")
        if m.form == "smc":
            out.append(f"smc = {_value(m.smc)}")
        elif m.matrices:
            out.append(f"loop = {_value(m.matrices)}")
        else:
            loop = {"transfer_function": m.tf_latex, **({"delay": m.delay} if getattr(m, "delay", "") else {})}
            out.append(f"loop = {_value(loop)}")
        out += [f"nonlinearity = {_value(m.nonlin)}", ""]
    for c in d.claims:
        out.append(f"# line {c.line}: {c.why}")
        out += _claim(c) + [""]
    out += _unchecked(d)
    if d.notes:
        out.append("# Not placed (line: math -- why):")
        for line, latex, why in d.notes:
            out.append(f"#   {line}: {' '.join(str(latex).split())[:110]} -- {why}")
    return "\n".join(out) + "\n"


def _claim(c):
    """The ``[[claims]]`` entry of a drafted claim, line by line."""
    out = ["[[claims]]", f"id = {_value(c.id)}", f"kind = {_value(c.kind)}"]
    if c.at is not None:
        out.append(f"at = {_value(c.at)}")
        place = c.at if isinstance(c.at, str) else c.at.get("label", f"line {c.line}")
        out.append(f"where = {_value('draft, ' + place)}")
    return out + [f"{k} = {_value(v)}" for k, v in c.keys.items()]


def _unchecked(d):
    """The claims on a model's own definition, commented out with the reason (:mod:`.circular`)."""
    if not d.unchecked:
        return []
    out = ["# Not checked: each entry below compares an equation with a model the draft read from that very",
           "# equation (its definition), so it would be VERIFIED whatever the paper prints there.  Give the",
           "# model another source (each entry says which), then uncomment the entry to check the equation.", ""]
    for c in d.unchecked:
        out.append(f"# line {c.line}: NOT CHECKED: {c.why}")
        out += ["#   " + line for line in _claim(c)] + [""]
    return out
