"""Coq text as the checker reads it: comments and strings stripped, a file's ``Require`` header,
the batched file assembled from many (:func:`batch_source`), and coqc's ``-time`` output read
back per module (:func:`batch_timings`).  No process runs here (:mod:`.runner` runs coqc)."""

from __future__ import annotations

import re
from pathlib import Path

from .numbers import INTERVAL_REQUIRE
from .prelude import PRELUDE

METHOD_RE = re.compile(r'^dsm-method (\S+) (\S+)\s*$')
_CHARS_RE = re.compile(r"^Chars (\d+) - (\d+) \[.*\] ([0-9.]+) secs")

REQUIRE = PRELUDE.splitlines()[0]   # "Require Import Reals Lra Psatz Setoid."
#: the prelude after its ``Require`` line (starts with ``Open Scope R_scope.``)
_PRELUDE_BODY = PRELUDE.split("\n", 1)[1].strip()
#: the library lines a batched file may start with (the prelude's first, then libraries)
HEADERS = (REQUIRE, INTERVAL_REQUIRE, "From Coquelicot Require Import Coquelicot.")


def strip_comments(text):
    out, depth, i = [], 0, 0
    while i < len(text):
        if text.startswith("(*", i):
            depth += 1
            i += 2
        elif text.startswith("*)", i) and depth:
            depth -= 1
            i += 2
        else:
            if depth == 0:
                out.append(text[i])
            i += 1
    return "".join(out)


def strip_strings(text):
    return re.sub(r'"[^"]*"', '""', text)


def header(text):
    """The file's ``Require`` lines as a tuple in :data:`HEADERS` order, or None if it has one
    outside that list (such a file is checked on its own)."""
    lines = [ln.strip() for ln in text.splitlines()]
    req = [ln for ln in lines if ln.startswith(("Require", "From "))]
    if REQUIRE not in req or any(r not in HEADERS for r in req) or \
            strip_comments(text).count("Require") != len(req):
        return None
    return tuple(h for h in HEADERS if h in req)


def batch_source(hdr, texts, group):
    """The batched file's parts (joined by newlines): ``hdr``, the prelude once, each file of
    ``group`` as ``Module DsmItem_<stem>``, the audit of all main lemmas and each theorem's own
    ``Print Assumptions``.  Returns ``(parts, spans, prints)``: ``spans`` the ``(id, entry,
    module, start, end)`` byte ranges of the modules, ``prints`` ``{offset: id}`` of the
    theorems' prints."""
    bodies = {i: "\n".join(ln for ln in t.splitlines() if ln.strip() not in hdr)
              for i, t in texts.items()}
    # the prelude's lemmas and tactics once, before the modules, instead of once per module (a
    # module whose file holds the exact prelude uses these; any other text is kept as it is)
    hoist = any(b.count(_PRELUDE_BODY) == 1 for b in bodies.values())
    out_parts = list(hdr) + ([_PRELUDE_BODY] if hoist else ["Open Scope R_scope."]) + [""]
    spans, mods = [], []
    size = len("\n".join(out_parts).encode())
    for i, e in group:
        body = bodies[i]
        if hoist and body.count(_PRELUDE_BODY) == 1:
            body = body.replace(_PRELUDE_BODY, "(* prelude: at the top of the batch *)")
        mod = "DsmItem_" + Path(e["file"]).stem
        block = f"Module {mod}.\n" + body + f"\nEnd {mod}.\n"
        start = size + 1
        out_parts.append(block)
        size = len("\n".join(out_parts).encode())
        spans.append((i, e, mod, start, size))
        mods.append(f"{mod}.{e['lemma']}")
    out_parts.append("Definition dsm_audit := (" + ", ".join(mods) + ").\n"
                     "Print Assumptions dsm_audit.\n")
    # a theorem's own assumptions (recorded in its result), after the audit: {offset: id}
    prints, cmds = {}, []
    pos = len("\n".join(out_parts).encode()) + 1
    for i, e, mod, _a, _b in spans:
        if e.get("kind") == "theorem":
            cmd = f"Print Assumptions {mod}.{e['lemma']}."
            prints[pos] = i
            cmds.append(cmd)
            pos += len(cmd.encode()) + 1
    if cmds:
        out_parts.append("\n".join(cmds) + "\n")
    return out_parts, spans, prints


def span_owner(spans, pos):
    """The id of the module whose byte range holds ``pos``, or None."""
    for i, _e, _m, a, b in spans:
        if a <= pos < b:
            return i
    return None


def batch_timings(stdout, spans, prints):
    """coqc ``-time`` output of a batch read back: per id its seconds and ``dsm-method`` lines,
    the theorems' printed assumptions, and the audit's output lines."""
    secs = {i: 0.0 for i, *_ in spans}
    methods = {i: {} for i, *_ in spans}
    pending, chunk, printed, audit_out, in_audit = [], [], {}, [], True
    for ln in stdout.splitlines():
        mm = METHOD_RE.match(ln.strip())
        if mm:
            pending.append((mm.group(1), mm.group(2)))
            continue
        mc = _CHARS_RE.match(ln)
        if not mc:
            chunk.append(ln)
            if in_audit:
                audit_out.append(ln)
            continue
        start = int(mc.group(1))
        who = span_owner(spans, start)
        if who is not None:
            secs[who] += float(mc.group(3))
            for k, v in pending:
                methods[who][k] = v
        if start in prints:       # the output since the previous sentence is this command's
            printed[prints[start]] = "\n".join(chunk).strip()
            in_audit = False
        pending, chunk = [], []
    return secs, methods, printed, audit_out
