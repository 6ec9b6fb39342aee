"""Compile the draft as ``dsm check`` would, and take out what the compiler refuses.

Each refusal names its part (``claim ID: ...``, ``models.NAME...``, ``symbols.NAME...``,
``definitions[k]...``); that part is removed (a model with the claims that use it) and listed
among the notes with the refusal, and the draft is compiled again, until it compiles.
"""

from __future__ import annotations

import re
import tempfile
from pathlib import Path

_CLAIM = re.compile(r"claim ([^\s:.]+(?:[.:][^\s:.]+)*?)(?:[.:\s]|$)")
_MODEL = re.compile(r"models\.([A-Za-z0-9_]+)")
_DEF = re.compile(r"definitions\[(\d+)\]")


def prune(d, tex, rounds=12):
    from ..claimsfile.build import compile_file
    from ...errors import DsmError

    for _ in range(rounds):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "draft.claims.toml"
            path.write_text(d.toml())
            try:
                compile_file(tex, path)
                return
            except DsmError as exc:
                messages = getattr(exc, "messages", None) or [str(exc).splitlines()[0]]
        if not any(_drop(d, m) for m in messages):
            # nothing to take out: keep no claim rather than a file that does not compile
            d.notes += [(c.line, c.id, f"taken out: {messages[0]}") for c in d.claims]
            d.claims = []
            return


def _drop(d, message):
    m = _MODEL.search(message)
    if m and any(x.name == m.group(1) for x in d.models):
        name = m.group(1)
        d.models = [x for x in d.models if x.name != name]
        d.notes.append((0, f"model {name}", f"taken out: {message}"))
        for c in [c for c in d.claims if _uses(c, name)]:
            d.claims.remove(c)
            d.notes.append((c.line, c.id, f"taken out with model {name}"))
        d.unchecked = [c for c in d.unchecked if not _uses(c, name)]
        return True
    m = _DEF.search(message)
    if m and int(m.group(1)) < len(d.definitions):
        at, name, _ = d.definitions.pop(int(m.group(1)))
        d.notes.append((0, f"definition of {name}", f"taken out: {message}"))
        return True
    for c in d.claims:
        if re.search(rf"claim {re.escape(c.id)}(?![A-Za-z0-9_+-])", message):
            d.claims.remove(c)
            d.notes.append((c.line, f"{c.kind} {c.id}", f"taken out: {message}"))
            for other in [o for o in d.claims if c.id in o.keys.get("depends_on", ())]:
                other.keys["depends_on"].remove(c.id)
            return True
    return False


def _uses(c, name):
    if c.keys.get("model") == name:
        return True
    return any(r.get("model") == name for r in c.keys.get("rows", ()))
