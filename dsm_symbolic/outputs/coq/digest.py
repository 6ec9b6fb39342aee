"""Which statement a kernel result belongs to: a digest of a claim's decision.

``dsm coq`` decides every claim, exports its decision as Coq lemmas and records coqc's verdict;
``dsm proofs`` (or ``dsm check``) reads that record later, without running coqc again.  Between
the two runs the paper can change: an edited display gives another printed form, another
derived side or another verdict, and coqc's old result is about a statement that is no longer
the claim's.  :func:`claim_digest` is a SHA-256 over exactly what the exported lemma is built
from -- the claim's id, its verdict, the LaTeX it was read from and the file, the printed side,
the derived side, the assumptions, the counterexample and the correction, and for a limit the
function it was taken of (SymPy objects by
``srepr``, which is independent of hash order) -- so a kernel result is shown only for a claim
whose digest is the one ``dsm coq`` recorded, and ``stale`` otherwise.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path


def _form(x):
    if x is None:
        return None
    if isinstance(x, str):
        return x
    import sympy as sp

    if isinstance(x, sp.Basic):
        return sp.srepr(x)
    if isinstance(x, (list, tuple)):
        return [_form(v) for v in x]
    if isinstance(x, dict):
        return {str(k): _form(v) for k, v in sorted(x.items(), key=lambda kv: str(kv[0]))}
    return repr(x)


def _file(path):
    if not path:
        return None
    try:
        return str(Path(path).resolve())
    except OSError:
        return str(path)


def claim_digest(result) -> str:
    """The digest of one decided claim (:class:`~dsm_symbolic.verdicts.registry.Result`), hex.

    The forms are the outcome's rendered strings (``Outcome.render``: srepr of the printed and
    derived sides, LaTeX of the assumptions and the correction), which a decision made in a
    worker process carries back as well as one made in this process."""
    o = result.outcome
    shown = o.render()
    doc = {"id": result.claim.id, "verdict": str(result.verdict), "file": _file(result.source_file),
           "printed": result.paper_latex, "paper": shown.get("paper_expr"),
           "derived": shown.get("derived_expr"), "assumptions": shown.get("assumptions"),
           "counterexample": _form(o.counterexample), "corrected": shown.get("corrected")}
    limit = (o.certificate or {}).get("limit") if isinstance(o.certificate, dict) else None
    if limit is not None:  # a limit's lemma is of the function it was taken of
        doc["limit"] = _form(limit)
    forms = (o.certificate or {}).get("forms") if isinstance(o.certificate, dict) else None
    if forms is not None:  # a chain of printed forms: its lemma states every one
        doc["forms"] = _form(forms)
    text = _dummies(json.dumps(doc, sort_keys=True, ensure_ascii=True))
    return hashlib.sha256(text.encode()).hexdigest()


def _dummies(text):
    """A ``Dummy``'s index counts the dummies a process made before it: numbered here in the
    order they appear, so the same decision gives the same digest in any process."""
    seen = {}
    return _DUMMY_INDEX.sub(lambda m: f"dummy_index={seen.setdefault(m.group(1), len(seen))}", text)


_DUMMY_INDEX = re.compile(r"dummy_index=(\d+)")


def digests(results) -> dict:
    """``{claim id: digest}`` of decided claims."""
    return {r.claim.id: claim_digest(r) for r in results}
