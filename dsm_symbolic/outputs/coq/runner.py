"""Write the ``.v`` files (:func:`export`) and run coqc on them (:func:`check`).

``export`` writes one self-contained file per item (``coqc file.v`` checks it alone), a
``_CoqProject`` (so ``coq_makefile`` or an editor can open the directory) and ``manifest.json``
(id -> file, lemma, or the reason the item could not be exported).

``check`` reads that manifest and judges each claim: accepted only if its lemmas compile, the
file holds none of the commands that would let a proof be skipped or weaken the checker
(``Admitted``, ``admit``, ``Axiom``, ``Unset``, ...), and ``Print Assumptions`` of its main lemma
lists no axiom beyond those the standard library's real numbers rest on.  Loading the library
and ``Print Assumptions`` cost more than most proofs, so by default the files are checked as
modules of one batch per job (library loaded once, assumptions printed once for a tuple of all
main lemmas); a module that fails is taken out, checked alone for its error, and the batch
re-run, so verdicts stay per claim.  ``batch=False`` checks file by file (then the assumptions
are printed in ``DsmAudit.v``, again once for all, per claim only if something unexpected shows).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ...errors import ProverError
from .coqtext import (
    METHOD_RE,
    REQUIRE,
    batch_source,
    batch_timings,
    header,
    span_owner,
    strip_comments,
    strip_strings,
)
from .dispatch import item_text
from .items import NoLemma
from .numbers import INTERVAL_REQUIRE, interval_axiom
from .printer import NotExportable, exportable, lemma_ident
from .prelude import ALLOWED_AXIOMS

MANIFEST = "manifest.json"
#: logical name of the export directory (``-R . DsmSymbolic``)
LOGICAL = "DsmSymbolic"
RESULTS = "results.json"
#: commands that would make coqc accept an unproved statement
FORBIDDEN = ("Admitted", "admit", "Axiom", "Axioms", "Parameter", "Parameters", "Hypothesis",
             "Hypotheses", "Variable", "Variables", "Conjecture", "Context", "Abort",
             # flags and plugins that could weaken the checker for the rest of a batch
             "Set", "Unset", "Global", "Declare", "Load", "Extraction")
_FORBIDDEN_RE = re.compile(r"\b(" + "|".join(FORBIDDEN) + r")\b")


def find_coqc():
    """Path of ``coqc`` (``$DSM_COQC`` or the ``PATH``), or ``None``."""
    env = os.environ.get("DSM_COQC")
    if env:
        return env if Path(env).exists() else None
    return shutil.which("coqc")


def require_coqc():
    path = find_coqc()
    if path is None:
        raise ProverError("coqc not found (install Coq: apt-get install coq, or set DSM_COQC)")
    return path


def coq_version(coqc=None):
    """``"8.16.1"`` (the version coqc reports), or ``None`` without coqc."""
    coqc = coqc or find_coqc()
    if coqc is None:
        return None
    try:
        out = subprocess.run([coqc, "--version"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.TimeoutExpired):
        return None
    m = re.search(r"version\s+(\S+)", out)
    return m.group(1) if m else out.strip() or None


def export(items, outdir):
    """Write one ``.v`` file per item into ``outdir``; return the list of written paths.

    Items that cannot be exported (transcendental content, floats, a malformed chain) get no
    file; the manifest records why.  Files of a previous export (listed in its manifest) are
    removed first, so the directory holds exactly this export.
    """
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    old = outdir / MANIFEST
    if old.exists():
        try:
            prev = json.loads(old.read_text())
        except ValueError:
            prev = {}
        for entry in prev.get("items", {}).values():
            f = entry.get("file")
            if f:
                stem = Path(f).stem
                for ext in (".v", ".vo", ".vok", ".vos", ".glob"):
                    p = outdir / (stem + ext)
                    if p.exists():
                        p.unlink()
                aux = outdir / f".{stem}.aux"
                if aux.exists():
                    aux.unlink()
    manifest = {"format": 1, "kernel": "coq", "items": {}}
    paths, used = [], set()
    ids = set()
    for item in items:
        if item.id in ids:
            raise ProverError(f"claim id {item.id!r} is exported twice")
        ids.add(item.id)
        name = lemma_ident(item.id)
        cand, k = name, 2
        while cand.lower() in used:
            cand, k = f"{name}_{k}", k + 1
        name = cand
        used.add(name.lower())
        entry = {"id": item.id, "lemma": None, "file": None, "exportable": True, "reason": "",
                 "kind": _kind(item)}
        if isinstance(item, NoLemma):
            entry.update(exportable=False, reason=item.reason)
            manifest["items"][item.id] = entry
            continue
        ok, why = exportable(item.statement)
        if not ok:
            entry.update(exportable=False, reason=why)
            manifest["items"][item.id] = entry
            continue
        try:
            text, main, lemmas = item_text(item, name)
        except NotExportable as exc:
            entry.update(exportable=False, reason=str(exc))
            manifest["items"][item.id] = entry
            continue
        except Exception as exc:  # noqa: BLE001 - a writer's own failure: no lemma, with why
            from .paper import exporter_error

            entry.update(exportable=False, reason=exporter_error(exc))
            manifest["items"][item.id] = entry
            continue
        path = outdir / f"{name}.v"
        path.write_text(text)
        paths.append(path)
        entry.update(lemma=main, file=path.name, lemmas=lemmas)
        for key in ("chain", "uses"):
            if getattr(item, key, None):
                entry[key] = list(getattr(item, key))
        manifest["items"][item.id] = entry
    (outdir / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    files = sorted(e["file"] for e in manifest["items"].values() if e["file"])
    (outdir / "_CoqProject").write_text("-R . DsmSymbolic\n" + "".join(f + "\n" for f in files))
    return paths


def _kind(item):
    name = type(item).__name__
    return {"CoqCounterexample": "counterexample", "CoqRounding": "rounding", "NoLemma": "none",
            "CoqTheorem": "theorem", "CoqNumeric": "numeric", "CoqLimit": "limit"}.get(name) or (getattr(item, "kind", None) or "auto")


def _unexpected(axioms, text):
    """The axioms in ``axioms`` that a file with this text may not rest on: beyond those of R,
    only an ``interval`` proof (a file loading the Interval library) may use the
    primitive-float specifications (see :mod:`.numbers`)."""
    uses_interval = INTERVAL_REQUIRE in text
    return sorted(a for a in axioms if a not in ALLOWED_AXIOMS
                  and not (uses_interval and interval_axiom(a)))


def _first_error(stderr, stdout, source_lines):
    text = (stderr or "") + "\n" + (stdout or "")
    m = re.search(r'File "[^"]*", line (\d+), characters (\d+)-(\d+):\s*\n(Error:[^\n]*(?:\n[^\n]+)?)',
                  text)
    if m:
        line = int(m.group(1))
        err = " ".join(m.group(4).split())
        src = source_lines[line - 1].strip() if 0 < line <= len(source_lines) else ""
        if len(src) > 160:
            src = src[:157] + "..."
        return f"line {line}: {err} [{src}]"
    for ln in text.splitlines():
        if ln.strip():
            return ln.strip()
    return ""


def _axioms(stdout):
    """Names listed by the last ``Print Assumptions`` (empty when closed)."""
    idx = stdout.rfind("Axioms:")
    if idx < 0:
        return [] if "Closed under the global context" in stdout else None
    names = []
    for ln in stdout[idx + len("Axioms:"):].splitlines():
        if not ln.strip() or ln[0].isspace():
            continue
        if ln.startswith("dsm-method"):
            continue
        names.append(ln.split(" : ")[0].strip())
    return names


def _check_one(coqc, outdir, entry, timeout):
    path = outdir / entry["file"]
    res = {"kernel": "coq", "accepted": False, "file": str(path), "lemma": entry["lemma"],
           "seconds": 0.0, "log": "", "methods": {}, "certificates": [], "axioms": [],
           "exportable": True, "reason": ""}
    text = path.read_text()
    code = strip_strings(strip_comments(text))
    bad = _FORBIDDEN_RE.search(code)
    if bad:
        res["log"] = f"refused: the file uses {bad.group(1)!r}"
        return res
    vo = path.with_suffix(".vo")
    if vo.exists():
        vo.unlink()
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([coqc, "-q", "-noglob", "-R", ".", LOGICAL, path.name], cwd=outdir,
                              capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        res["seconds"] = round(time.perf_counter() - t0, 3)
        res["log"] = f"timeout after {timeout} s"
        return res
    res["seconds"] = round(time.perf_counter() - t0, 3)
    methods = {}
    for ln in proc.stdout.splitlines():
        m = METHOD_RE.match(ln.strip())
        if m:
            methods[m.group(1)] = m.group(2)
    if proc.returncode != 0:
        res["log"] = _first_error(proc.stderr, proc.stdout, text.splitlines())
        return res
    res["accepted"] = True    # provisional: the axiom audit may still refuse it
    res["methods"] = dict(sorted(methods.items()))
    res["certificates"] = sorted(k for k, v in methods.items() if v == "certificate")
    return res


def _audit(coqc, outdir, accepted, timeout):
    """Print Assumptions of the given main lemmas; ``{id: (axioms or None, log)}``.

    One traversal for all of them (``Definition dsm_audit := (l1, l2, ...)``); only when that
    shows an unexpected axiom is each lemma printed separately, to say which claim uses it."""
    if not accepted:
        return {}
    mods = {i: f"{LOGICAL}.{Path(r['file']).stem}" for i, r in accepted.items()}
    req = "Require " + " ".join(sorted(set(mods.values()))) + ".\n"

    def run(body):
        (outdir / "DsmAudit.v").write_text(req + body)
        try:
            proc = subprocess.run([coqc, "-q", "-noglob", "-R", ".", LOGICAL, "DsmAudit.v"],
                                  cwd=outdir, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None, f"axiom audit: timeout after {timeout} s"
        if proc.returncode != 0:
            return None, "axiom audit: " + _first_error(proc.stderr, proc.stdout, [])
        return proc.stdout, ""

    names = [f"{mods[i]}.{r['lemma']}" for i, r in sorted(accepted.items())]
    out, log = run("Definition dsm_audit := (" + ", ".join(names) + ").\n"
                   "Print Assumptions dsm_audit.\n")
    if out is None:
        return {i: (None, log) for i in accepted}
    axioms = _axioms(out)
    if axioms is None:
        return {i: (None, "axiom audit: no Print Assumptions output") for i in accepted}
    if not _unexpected(axioms, "") or len(accepted) == 1:
        # expected axioms only, or a single lemma: the list is each claim's own
        return {i: (sorted(axioms), "") for i in accepted}
    # something unexpected: print each claim's assumptions separately
    out, log = run("".join(f"Print Assumptions {n}.\n" for n in names))
    if out is None:
        return {i: (None, log) for i in accepted}
    blocks = re.split(r"(?=^Axioms:|^Closed under the global context)", out, flags=re.M)
    blocks = [b for b in blocks if b.startswith(("Axioms:", "Closed under"))]
    res = {}
    for (i, _r), b in zip(sorted(accepted.items()), blocks):
        res[i] = (sorted(_axioms(b) or []), "")
    return res


def _run_batch(coqc, outdir, group, timeout, tag):
    """Check the files of ``group`` in one coqc process (``DsmBatch<tag>.v``).

    Each file becomes ``Module DsmItem_<stem>. <file without its Require line> End ...``; the
    library is loaded once, the prelude checked once (before the modules, when the files hold it
    verbatim), and ``Print Assumptions`` runs once for all main lemmas.  Returns
    ``(results, failed_id)``: the results of every item when the batch compiled (failed_id
    None), else ``({}, id of the item whose module failed)``.  Only files in the exported form
    (exactly one ``Require``, the prelude's) are batched; others return ``(None, None)``."""
    texts = {i: (outdir / e["file"]).read_text() for i, e in group}
    hdr = header(next(iter(texts.values()))) if texts else None
    if hdr is None or any(header(t) != hdr for t in texts.values()):
        return None, None
    out_parts, spans, prints = batch_source(hdr, texts, group)
    name = f"DsmBatch{tag}.v"
    (outdir / name).write_text("\n".join(out_parts))
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([coqc, "-q", "-noglob", "-time", name], cwd=outdir,
                              capture_output=True, text=True, timeout=timeout * len(group))
    except subprocess.TimeoutExpired:
        return None, None
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        # the error's location (a library's warning, also located, is not it)
        m = re.search(r'File "[^"]*", line (\d+), characters (\d+)-\d+:\s*\nError',
                      proc.stderr + proc.stdout)
        if not m:
            return None, None
        line = int(m.group(1))
        pos = len("\n".join("\n".join(out_parts).split("\n")[: line - 1]).encode()) + 1
        who = span_owner(spans, pos)
        return ({}, who) if who is not None else (None, None)
    results = _batch_results(outdir, proc.stdout, spans, prints, hdr)
    if results is None:
        return None, None
    results["__wall__"] = wall
    return results, None


def _batch_results(outdir, stdout, spans, prints, hdr):
    """The result of each item of a batch that compiled, or None when its audit shows an
    unexpected axiom (the per-file path then says which claim)."""
    secs, methods, printed, audit_out = batch_timings(stdout, spans, prints)
    # the audit's output: everything before the theorems' own prints (the audit is last before them)
    axioms = _axioms("\n".join(audit_out))
    results = {}
    for i, e, _mod, _a, _b in spans:
        res = {"kernel": "coq", "accepted": True, "file": str(outdir / e["file"]),
               "lemma": e["lemma"], "seconds": round(secs[i], 3), "log": "",
               "methods": dict(sorted(methods[i].items())),
               "certificates": sorted(k for k, v in methods[i].items() if v == "certificate"),
               "axioms": sorted(axioms or []), "exportable": True, "reason": ""}
        if axioms is None:
            res["accepted"], res["log"] = False, "axiom audit: no Print Assumptions output"
        elif _unexpected(axioms, "\n".join(hdr)):
            # something unexpected: the per-file path says which claim
            return None
        res["_audited"] = True
        if i in printed:
            res["_print_assumptions"] = printed[i]
        results[i] = res
    return results


def _check_batched(coqc, outdir, todo, timeout, workers):
    """Batched checking (see :func:`_run_batch`): ``workers`` groups in parallel; an item whose
    module fails is taken out (and checked on its own for the log) and its group re-run."""
    results = {}
    queue = []
    for i, e in todo:
        text = (outdir / e["file"]).read_text()
        bad = _FORBIDDEN_RE.search(strip_strings(strip_comments(text)))
        if bad:
            results[i] = _check_one(coqc, outdir, e, timeout)   # refuses it, with the reason
        else:
            queue.append((i, e, len(text)))
    # files loading the same libraries share a batch (a library is loaded once per batch)
    by_header = {}
    for i, e, n in queue:
        by_header.setdefault(header((outdir / e["file"]).read_text()), []).append((i, e, n))
    groups = []
    for hdr, members in sorted(by_header.items(), key=lambda kv: str(kv[0])):
        k_groups = [[] for _ in range(max(1, min(workers if hdr == (REQUIRE,) else 1, len(members))))]
        loads = [0] * len(k_groups)
        for i, e, n in sorted(members, key=lambda x: (-x[2], x[0])):
            k = loads.index(min(loads))
            k_groups[k].append((i, e))
            loads[k] += n
        groups.extend(k_groups)
    fallback = []

    def work(k, group):
        group = sorted(group)
        local, rounds = {}, 0
        res, failed = _run_batch(coqc, outdir, group, timeout, f"{k}_1")
        while True:
            if res is None:
                return local, group          # not batchable: check these file by file
            if failed is None:
                res.pop("__wall__", None)
                local.update(res)
                return local, []
            entry = dict(group)[failed]
            rest = [g for g in group if g[0] != failed]
            # the failed item alone (for its error) and the batch without it, side by side; the
            # batch's result is used only if the item fails alone too (as when run one after
            # the other)
            rounds += 1
            with ThreadPoolExecutor(max_workers=2) as pair:
                alone = pair.submit(_check_one, coqc, outdir, entry, timeout)
                again = pair.submit(_run_batch, coqc, outdir, rest, timeout, f"{k}_{rounds + 1}") \
                    if rest else None
                local[failed] = alone.result()
                nxt = again.result() if again is not None else ({}, None)
            if local[failed]["accepted"]:      # fine alone: the batch failed for another reason
                return local, rest
            group = rest
            if not group:
                return local, []
            res, failed = nxt

    with ThreadPoolExecutor(max_workers=max(1, min(workers, len(groups)))) as pool:
        for local, rest in pool.map(lambda kg: work(*kg), enumerate(groups)):
            results.update(local)
            fallback.extend(rest)
    return results, fallback


def _print_assumptions(coqc, outdir, entry, timeout):
    """The output of ``Print Assumptions`` of the entry's main lemma (its file checked alone,
    the command appended), or the error."""
    src = (outdir / entry["file"]).read_text()
    name = "DsmPrint_" + Path(entry["file"]).stem + ".v"
    (outdir / name).write_text(src + f"\nPrint Assumptions {entry['lemma']}.\n")
    try:
        proc = subprocess.run([coqc, "-q", "-noglob", name], cwd=outdir, capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"timeout after {timeout} s"
    finally:
        for ext in (".v", ".vo", ".vok", ".vos", ".glob"):
            p = outdir / (Path(name).stem + ext)
            if p.exists():
                p.unlink()
    if proc.returncode != 0:
        return "error: " + _first_error(proc.stderr, proc.stdout, [])
    out = [ln for ln in proc.stdout.splitlines() if not ln.startswith("dsm-method")]
    return "\n".join(out).strip()


def check(outdir, timeout=60, jobs=None, batch=True):
    """Run coqc on every exported file of ``outdir``.

    With ``batch`` (the default) the files are checked as modules of a few batch files (one
    per job: the library is loaded and the axioms printed once per batch, not once per claim);
    an item whose module fails is taken out, checked on its own for the error, and the batch
    re-run without it, so every verdict is still per claim.  ``batch=False`` runs one coqc per
    file.  ``seconds`` is the coqc time of the claim's own sentences (batched) or of its file.

    Returns ``{id: {"kernel": "coq", "accepted": bool, "file", "lemma", "seconds", "log",
    "methods", "certificates", "axioms", "exportable", "reason"}}``; items that were not
    exportable have ``accepted`` False, ``exportable`` False and the ``reason``.  Also writes
    ``results.json`` next to the files.  Raises :class:`ProverError` without coqc.
    """
    outdir = Path(outdir)
    mpath = outdir / MANIFEST
    if not mpath.exists():
        raise ProverError(f"no {MANIFEST} in {outdir} (run export first)")
    manifest = json.loads(mpath.read_text())
    coqc = require_coqc()
    version = coq_version(coqc)
    for old in list(outdir.glob("DsmBatch*")):
        old.unlink()
    entries = manifest.get("items", {})
    todo = [(i, e) for i, e in sorted(entries.items()) if e.get("file")]
    results = {}
    for i, e in sorted(entries.items()):
        if not e.get("file"):
            results[i] = {"kernel": "coq", "accepted": False, "file": None, "lemma": None,
                          "seconds": 0.0, "log": "", "methods": {}, "certificates": [],
                          "axioms": [], "exportable": False, "reason": e.get("reason", "")}
    workers = jobs or min(len(todo), os.cpu_count() or 1) or 1
    single = todo
    if batch and todo:
        done, rest = _check_batched(coqc, outdir, todo, timeout, workers)
        results.update(done)
        single = [(i, e) for i, e in todo if i in {r for r, _ in rest}]
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futs = {i: pool.submit(_check_one, coqc, outdir, e, timeout) for i, e in single}
        for i, fut in futs.items():
            results[i] = fut.result()
    # per-file results still need the axiom audit (batched ones printed theirs already)
    unaudited = {i: r for i, r in results.items() if r["accepted"] and not r.pop("_audited", False)}
    for i, (axioms, log) in _audit(coqc, outdir, unaudited, timeout).items():
        r = results[i]
        if axioms is None:
            r["accepted"], r["log"] = False, log
            continue
        r["axioms"] = axioms
        extra = _unexpected(axioms, Path(r["file"]).read_text())
        if extra:
            r["accepted"], r["log"] = False, "unexpected axioms: " + ", ".join(extra)
    for i, r in results.items():
        r["coq_version"] = version
        e = entries.get(i, {})
        batch_printed = r.pop("_print_assumptions", None)
        if e.get("kind") == "theorem" and r["accepted"]:
            r["print_assumptions"] = batch_printed or _print_assumptions(coqc, outdir, e, timeout)
        for key in ("chain", "uses"):
            if e.get(key):
                r[key] = e[key]
    results = dict(sorted(results.items()))
    (outdir / RESULTS).write_text(json.dumps({"kernel": "coq", "coq_version": version,
                                              "items": results}, indent=2, sort_keys=True) + "\n")
    return results
