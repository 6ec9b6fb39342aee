"""A longer paper for the benchmarks, made of the example papers: their bodies one after the
other, each as a part of its own, and their claims files merged.

No example paper has 40 or 120 claims; a composite of them has, and it is checked exactly as a
user's paper is (``dsm check COMPOSITE.tex``).  What the merge renames, per part ``P``:

* claim ids (``P:id``), ``depends_on`` and model names (``P_name``);
* labels, with every ``\\label``, ``\\ref`` and ``\\eqref`` of the part's LaTeX (``P:eq:x``);
* the phrases ``after`` and ``sentence`` anchor on: each is preceded by the word ``PartP`` in
  the part's prose and in the anchor, so that it occurs once in the composite.

Symbols and definitions are shared: a name two parts declare must be declared alike, and a part
may not use (declare, or apply as a function) a name another paper ``define``s, since the
definition would then change what the part's claims say; :func:`build` refuses such a mix.  A
second copy of a paper repeats its claims (``define`` then only in the first copy, where the
value is the same): its derivations are the first copy's, which caches may serve, so a
composite with copies is a lower bound on the time of a paper with as many distinct claims.

The benchmark checks that every claim of the composite gets the verdict it gets in its own
paper (:func:`same_verdicts`); a composite that changed a verdict is not timed.
"""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path

_LABEL_CMD = re.compile(r"\\(label|ref|eqref)\s*\{([^{}]*)\}")


def _flex(text):
    return re.compile(r"\s*".join(re.escape(c) for c in text.split()))


def _toml(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)  # a JSON string is a TOML basic string
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {_toml(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def dumps(data):
    """The merged claims file as TOML text (tables of scalars and inline tables only)."""
    out = []
    for sect in ("paper", "symbols"):
        if data.get(sect):
            out.append(f"[{sect}]")
            out += [f"{json.dumps(k)} = {_toml(v)}" for k, v in data[sect].items()]
            out.append("")
    for d in data.get("definitions", []):
        out.append("[[definitions]]")
        out += [f"{json.dumps(k)} = {_toml(v)}" for k, v in d.items()]
        out.append("")
    for name, model in data.get("models", {}).items():
        out.append(f"[models.{json.dumps(name)}]")
        out += [f"{json.dumps(k)} = {_toml(v)}" for k, v in model.items()]
        out.append("")
    for c in data.get("claims", []):
        out.append("[[claims]]")
        out += [f"{json.dumps(k)} = {_toml(v)}" for k, v in c.items()]
        out.append("")
    return "\n".join(out)


def _body(tex):
    m = re.search(r"\\begin\{document\}(.*)\\end\{document\}", tex, re.S)
    return m.group(1) if m else tex


class _Part:
    """One paper of the composite, renamed with the tag ``tag``."""

    def __init__(self, paper, tag, first_copy):
        self.paper, self.tag, self.first_copy = Path(paper), tag, first_copy
        self.spec = tomllib.loads((self.paper.parent / "claims.toml").read_text())
        self.body = _body(self.paper.read_text())
        self.phrases = sorted({p for c in self.spec.get("claims", []) + self.spec.get("definitions", [])
                               for p in self._anchor_phrases(c.get("at"))}, key=len, reverse=True)

    @staticmethod
    def _anchor_phrases(at):
        if isinstance(at, dict):
            return [at[k] for k in ("after", "sentence") if k in at]
        return []

    def label(self, name):
        return f"{self.tag}:{name}"

    def mark(self, text):
        """``text`` with every anchor phrase of the part preceded by the part's word."""
        for p in self.phrases:
            text = _flex(p).sub(lambda m: f"Part{self.tag} {m.group()}", text)
        return text

    def tex(self):
        body = _LABEL_CMD.sub(lambda m: f"\\{m.group(1)}{{{self.label(m.group(2))}}}", self.body)
        return f"\n\\section*{{Part {self.tag}: {self.paper.parent.name.replace('_', ' ')}}}\n" + self.mark(body)

    def at(self, at):
        if isinstance(at, str):
            return self.label(at)
        at = dict(at)
        for k in ("label", "before"):
            if k in at:
                at[k] = self.label(at[k])
        for k in ("after", "sentence"):
            if k in at:
                at[k] = self.mark(at[k])
        return at

    def claim(self, c, models):
        c = dict(c)
        c["id"] = f"{self.tag}:{c['id']}"
        if "at" in c:
            c["at"] = self.at(c["at"])
        if "table" in c:
            c["table"] = self.label(c["table"])
        if "model" in c:
            c["model"] = models[c["model"]]
        if "rows" in c:
            c["rows"] = [dict(r, model=models[r["model"]]) if "model" in r else r for r in c["rows"]]
        if "depends_on" in c:
            c["depends_on"] = [f"{self.tag}:{d}" for d in c["depends_on"]]
        if "define" in c and not self.first_copy:
            del c["define"]  # the first copy defines the same name to the same value
        return c


def _merge_symbols(parts):
    symbols, defined = {}, {}
    for p in parts:
        for name, spec in p.spec.get("symbols", {}).items():
            if name in symbols and symbols[name] != spec:
                raise ValueError(f"{p.paper}: symbol {name} is declared otherwise in another part")
            symbols[name] = spec
        for c in p.spec.get("claims", []):
            if "define" in c:
                defined.setdefault(c["define"], p.paper)
    for p in parts:
        used = set(p.spec.get("symbols", {})) | {f for f in defined if re.search(rf"\b{f}\s*\(", p.body)}
        for name in used & set(defined):
            if defined[name] != p.paper:
                raise ValueError(f"{p.paper}: uses {name}, which {defined[name]} defines")
    return symbols


def build(papers, out_dir, title="composite"):
    """Write ``paper.tex`` and ``claims.toml`` of the composite of ``papers`` (paths to example
    papers; one may repeat) in ``out_dir``; returns ``(tex_path, {composite id: (paper, id)})``."""
    seen, parts = set(), []
    for k, paper in enumerate(papers):
        parts.append(_Part(paper, chr(ord("A") + k), Path(paper) not in seen))
        seen.add(Path(paper))
    data = {"paper": {"title": title}, "symbols": _merge_symbols(parts), "definitions": [],
            "models": {}, "claims": []}
    for p in parts:
        for key in ("imaginary_unit", "functions"):
            if key in p.spec.get("paper", {}):
                if data["paper"].setdefault(key, p.spec["paper"][key]) != p.spec["paper"][key]:
                    raise ValueError(f"{p.paper}: [paper] {key} differs from another part's")
        for d in p.spec.get("definitions", []):
            d = dict(d, at=p.at(d["at"])) if "at" in d else d
            if p.first_copy:
                data["definitions"].append(d)
        models = {name: f"{p.tag}_{name}" for name in p.spec.get("models", {})}
        for name, table in p.spec.get("models", {}).items():
            data["models"][models[name]] = table
        data["claims"] += [p.claim(c, models) for c in p.spec.get("claims", [])]
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    tex = out_dir / "paper.tex"
    tex.write_text("\\documentclass{article}\n\\usepackage{amsmath}\n\\title{" + title + "}\n\\author{}\n"
                   "\\begin{document}\n\\maketitle\n" + "".join(p.tex() for p in parts) + "\n\\end{document}\n")
    (out_dir / "claims.toml").write_text(dumps(data))
    return tex, {p.tag: p.paper for p in parts}


def same_verdicts(composite_json, own_json, origin):
    """The claims of the composite whose verdict differs from the one in their own paper
    (``own_json``: paper -> that paper's ``dsm check --json`` document); empty when none."""
    own = {(Path(paper), c["id"]): c["verdict"] for paper, doc in own_json.items() for c in doc["claims"]}
    bad = []
    for c in composite_json["claims"]:
        tag, _, cid = c["id"].partition(":")
        if own.get((Path(origin[tag]), cid)) != c["verdict"]:
            bad.append(f"{c['id']}: {c['verdict']} here, {own.get((Path(origin[tag]), cid))} in {origin[tag]}")
    if len(composite_json["claims"]) != sum(len(doc["claims"]) for paper, doc in own_json.items()
                                            for _ in range(sum(Path(p) == Path(paper) for p in origin.values()))):
        bad.append("the composite does not hold every claim of its parts")
    return bad
