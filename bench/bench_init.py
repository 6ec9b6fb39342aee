"""`dsm init` then `dsm check` on each paper, its hand-written claims file moved away, against
`dsm check` with the hand-written file; and `dsm init` on the first paper against
`python -c "import sympy"`, both measured here, now.

For every paper (the four of ``examples/papers/`` and ``proofs/paper/``) the paper is copied
alone into a fresh directory, drafted (``dsm init``) and checked against the unedited draft
(``dsm check --claims DRAFT --json``); the hand-written file is checked as it stands.  A claim
of one run is the same claim as one of the other when both read the same printed math (the
located LaTeX, spaces and labels dropped), or, for a table cell, the same printed number with
the same derived value.  Printed per paper:

* ``decided``: of the claims the hand-written file decides (VERIFIED, REFUTED, ERRATUM), the
  share the draft decides too;
* ``errors found``: of the hand-written file's expected REFUTED / ERRATUM claims, those the
  draft refutes (REFUTED or ERRATUM at the same math);
* ``false refutations``: draft refutations of math the hand-written file verifies (must be 0);
  ``other refutations``: draft refutations of math the hand-written file does not hold (to read);
* ``corrected copy``: the refutations of the draft of the paper with its deliberate errors
  corrected (must be 0).

    python bench/bench_init.py [--runs N]
"""

import argparse
import json
import re
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

from _timing import once

ROOT = Path(__file__).resolve().parents[1]
PAPERS = [ROOT / "examples" / "papers" / n / "paper.tex" for n in ("smc_third_order", "hysteresis_first_order",
                                                                    "super_twisting", "servo_relay")] + \
         [ROOT / "proofs" / "paper" / "paper.tex"]
DECIDED = ("VERIFIED", "REFUTED", "ERRATUM")
BAD = ("REFUTED", "ERRATUM")
FLOOR = 10.0
#: the example papers' deliberate errors, corrected: a draft of the corrected paper must refute nothing
CORRECTIONS = {
    "smc_third_order": [(r"= -\frac{9}{8\tau} , \label{eq:real}", r"= -\frac{8}{9\tau} , \label{eq:real}"),
                        (r"\hat\sigma = \frac{9 K \tau}{\pi} .", r"\hat\sigma = \frac{9 K \tau}{2\pi} ."),
                        ("0.1532", "0.1432")],
    "hysteresis_first_order": [(r"= \frac{2K}{\pi b} , \label{eq:freq}", r"= \frac{4K}{\pi b} , \label{eq:freq}"),
                               ("0.003981", "0.003891"),
                               (r"has its minimum at $\tau = 0$", r"has its infimum as $\tau \to 0$")],
    "super_twisting": [(r"{2\gamma^2 k_1^2} .", r"{4\gamma^2 k_1^2} ."), ("517.0", "571.0")],
    "servo_relay": [(r"(1 - \omega^2 T\mu)\right)} ,", r"(1 - \omega^2 T\mu)^2\right)} ,"),
                    (r"where it reaches $V^{\max} = \frac{4kM}{\pi}$", r"where it reaches $V^{\max} = \frac{2kM}{\pi}$"),
                    (r"$1.271\cdot10^{-2}$ & $1.462", r"$1.271\cdot10^{-3}$ & $1.462")],
}


def _dsm(*args):
    return [sys.executable, "-c", "from dsm_symbolic.cli import entry; entry()", *map(str, args)]


def _check(tex, claims):
    out = once(_dsm("check", tex, "--claims", claims, "--json", "--no-timings"), ok=(0, 1, 3), keep_output=True)[2]
    return json.loads(out[out.index("{"):])["claims"]


def _key(c):
    if c["kind"] == "table" or c.get("paper_latex") is None:
        try:
            d = round(float(re.sub(r"[^0-9.eE+-]", "", c.get("derived_latex") or "") or "nan"), 6)
        except ValueError:
            d = None
        return ("cell", c.get("paper_expr"), d)
    text = re.sub(r"\\label\s*\{[^{}]*\}", "", c["paper_latex"])
    return ("math", re.sub(r"\s+|[.,]$", "", text).rstrip(".,"))


def _paper(tex):
    hand = _check(tex, tex.with_name("claims.toml"))
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "paper.tex"
        shutil.copy(tex, copy)
        draft = Path(tmp) / "draft.toml"
        once(_dsm("init", copy, "--out", draft, "--quiet"))
        drafted = _check(copy, draft)
    hand_by = {}
    for c in hand:
        hand_by.setdefault(_key(c), []).append(c)
    draft_keys = {_key(c): c for c in drafted}
    decided = [c for c in hand if c["verdict"] in DECIDED]
    covered = [c for c in decided if draft_keys.get(_key(c), {}).get("verdict") in DECIDED]
    errors = [c for c in hand if c["expected"] in BAD and c["verdict"] in BAD]
    found = [c for c in errors if draft_keys.get(_key(c), {}).get("verdict") in BAD]
    false, other = [], []
    for c in drafted:
        if c["verdict"] not in BAD:
            continue
        mates = hand_by.get(_key(c), [])
        if any(m["verdict"] == "VERIFIED" for m in mates):
            false.append(c["id"])
        elif not mates:
            other.append(c["id"])
    return {"paper": str(tex.relative_to(ROOT)), "hand": len(hand), "hand_decided": len(decided),
            "draft": len(drafted), "draft_decided": sum(c["verdict"] in DECIDED for c in drafted),
            "covered": len(covered), "errors": len(errors), "found": len(found), "false": false, "other": other}


def _corrected(tex):
    """Refutations of the unedited draft of ``tex`` with its deliberate errors corrected."""
    text = tex.read_text()
    for old, new in CORRECTIONS[tex.parent.name]:
        assert old in text, (tex, old)
        text = text.replace(old, new)
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "paper.tex"
        copy.write_text(text)
        draft = Path(tmp) / "draft.toml"
        once(_dsm("init", copy, "--out", draft, "--quiet"))
        drafted = _check(copy, draft)
    return len(drafted), [c["id"] for c in drafted if c["verdict"] in BAD]


def _timing(runs):
    tex = PAPERS[-1]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "d.toml"
        init = _dsm("init", tex, "--out", out, "--force", "--quiet")
        base_cmd = [sys.executable, "-c", "import sympy"]
        once(init)
        base, t = [], []
        for _ in range(runs):
            base.append(once(base_cmd)[0])
            t.append(once(init)[0])
        base.append(once(base_cmd)[0])
    return statistics.median(base), statistics.median(t)


def main(runs=3):
    ok = True
    for tex in PAPERS:
        r = _paper(tex)
        share = r["covered"] / r["hand_decided"] if r["hand_decided"] else 1.0
        print(f"{r['paper']}: decided {r['covered']}/{r['hand_decided']} = {share:.0%} of the hand-written file's "
              f"(draft: {r['draft_decided']}/{r['draft']} decided); errors found {r['found']}/{r['errors']}; "
              f"false refutations {len(r['false'])}{' ' + ', '.join(r['false']) if r['false'] else ''}; "
              f"other refutations {len(r['other'])}{' ' + ', '.join(r['other']) if r['other'] else ''}")
        ok &= not r["false"]
        if tex.parent.name in CORRECTIONS:
            n, bad = _corrected(tex)
            print(f"  corrected copy: {n} drafted claims, refutations {len(bad)}{' ' + ', '.join(bad) if bad else ''}")
            ok &= not bad
    b, t = _timing(runs)
    print(f"dsm init proofs/paper/paper.tex median {t:.3f} s, import sympy median {b:.3f} s: "
          f"ratio {t / b:.2f} (floor: <= {FLOOR:g})")
    return ok and t / b <= FLOOR


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="timed runs of each (default %(default)s)")
    sys.exit(0 if main(ap.parse_args().runs) else 1)
