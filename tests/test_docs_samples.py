"""The samples of the documentation that show a command's output are what the command prints
today: the README's three steps on a paper of one's own, the hand-written claims file of
docs/CLAIMS_FILE.md, the draft of docs/INIT.md, the lint run of docs/LINT.md and the model files
of docs/OWN_LOOP.md (the runs of ``make proofs``: tests/test_docs_proofs.py).  Timings are left
out of the comparison."""

import shutil

from _docs import ROOT, blocks_of, commands, row_fields, section, table_rows
from dsm_symbolic.cli import main

README = ROOT / "README.md"
DOCS = ROOT / "docs"
PAPER = "proofs/paper/paper.tex"


def _transcript(block):
    """``[(command line, output lines)]`` of a sample with ``$`` prompts."""
    out = []
    for line in block.strip("\n").split("\n"):
        if line.startswith("$ "):
            out.append((line[2:], []))
        elif out:
            out[-1][1].append(line)
    return out


def _run(argv, capsys):
    rc = main(argv)
    cap = capsys.readouterr()
    return rc, cap.out.rstrip("\n").split("\n"), cap.err.rstrip("\n").split("\n")


def test_the_readmes_three_steps_on_its_own_paper(tmp_path, monkeypatch, capsys):
    text = section(README, "Check your own paper in three steps")
    (paper,) = [b for lang, b in blocks_of(text, "latex")]
    assert paper == (ROOT / "tests" / "data" / "init" / "readme_paper.tex").read_text()  # tests/test_init.py's paper
    (init, check) = [_transcript(b)[0] for lang, b in blocks_of(text, "") if b.startswith("$ ")]
    (record,) = [b for lang, b in blocks_of(text, "toml")]
    monkeypatch.chdir(tmp_path)
    (tmp_path / "paper.tex").write_text(paper)

    assert init[0] == "dsm init paper.tex"
    rc, out, err = _run(commands(init[0])[0][1:], capsys)
    assert rc == 0 and err == init[1]
    assert "mv paper.claims.draft.toml paper.claims.toml" in text
    (tmp_path / "paper.claims.draft.toml").rename(tmp_path / "paper.claims.toml")

    assert check[0] == "dsm check paper.tex"
    rc, out, err = _run(["check", "paper.tex"], capsys)
    rows, after = table_rows("\n".join(check[1]))
    assert rc == 1 and [row_fields(r) for r in rows] == [row_fields(r) for r in table_rows("\n".join(out))[0]]
    assert after == table_rows("\n".join(out))[1] + err

    claims = tmp_path / "paper.claims.toml"
    assert claims.read_text().count("id = 'value'\n") == 1 and "under `id = 'value'`" in text
    claims.write_text(claims.read_text().replace("id = 'value'\n", "id = 'value'\n" + record))
    rc, out, _ = _run(["check", "paper.tex"], capsys)
    assert rc == 0 and out[-1].endswith("6/6 as expected") and '("6/6 as expected")' in text


def test_the_claims_file_written_by_hand_gives_its_sample_run(tmp_path, monkeypatch, capsys):
    text = section(DOCS / "CLAIMS_FILE.md", "A claims file written by hand, step by step")
    (paper,) = [b for lang, b in blocks_of(text, "latex")]
    (claims,) = [b for lang, b in blocks_of(text, "toml")]
    run, report = [b for lang, b in blocks_of(text, "sh")]
    (sample,) = [b for lang, b in blocks_of(text, "") if "claims from paper.tex" in b]
    (tmp_path / "mypaper").mkdir()
    (tmp_path / "mypaper" / "paper.tex").write_text(paper)
    (tmp_path / "mypaper" / "claims.toml").write_text(claims)
    monkeypatch.chdir(tmp_path)

    (dsm,) = commands(run)
    assert run.startswith("cd mypaper && ") and dsm[0] == "dsm"
    monkeypatch.chdir(tmp_path / "mypaper")
    rc, out, err = _run(dsm[1:], capsys)
    rows, after = table_rows(sample)
    assert rc == 1 and [row_fields(r) for r in rows] == [row_fields(r) for r in table_rows("\n".join(out))[0]]
    assert after == table_rows("\n".join(out))[1] + err
    for argv in (c for line in report.split("\n") for c in commands(line, True)):
        assert _run(argv[1:], capsys)[0] == 0, argv
    assert (tmp_path / "mypaper" / "report.html").exists() and (tmp_path / "mypaper" / "derived.tex").exists()


def _like(sample, actual, cut=None):
    """A sample line stands for an actual one: equal, equal up to ``cut`` columns, or with the
    pieces between its ``...`` in the actual line in order."""
    if "..." in sample:
        pos = 0
        for piece in (p.strip() for p in sample.split("...")):
            pos = actual.find(piece, pos)
            if pos < 0:
                return False
        return True
    if cut is not None and len(actual) > cut:
        actual = actual[:cut - 1] + "…" if sample.endswith("…") else actual[:cut]
    return sample.rstrip() == actual.rstrip()


def test_the_draft_of_the_third_order_paper_is_the_sample_of_init(tmp_path, monkeypatch, capsys):
    text = (DOCS / "INIT.md").read_text()
    (block,) = [b for lang, b in blocks_of(text, "") if b.startswith("$ dsm init paper.tex")]
    shutil.copy(ROOT / "examples" / "papers" / "smc_third_order" / "paper.tex", tmp_path / "paper.tex")
    monkeypatch.chdir(tmp_path)
    for line, sample in _transcript(block):
        (argv,) = commands(line)
        rc, out, err = _run(argv[1:], capsys)
        actual = [line for stream in (out, err) if stream != [""] for line in stream]
        assert rc in (0, 1)
        assert len(sample) == len(actual), line
        bad = [(s, a) for s, a in zip(sample, actual) if not _like(s, a, cut=88)]
        assert bad == [], line


def test_the_lint_run_of_the_first_paper_is_the_sample(capsys, monkeypatch):
    text = (DOCS / "LINT.md").read_text()
    (block,) = [b for lang, b in blocks_of(text, "") if " steps: " in b]
    lines = block.strip("\n").split("\n")
    monkeypatch.chdir(ROOT)
    rc, out, _ = _run(["lint", PAPER], capsys)
    decided = [a for a in out[2:] if a and " NOT-CHECKABLE " not in a and not a.startswith(PAPER)]
    sample = [s for s in lines[1:-2]]
    assert rc == 1 and lines[-2] == "..." and lines[-1] == out[-1]
    assert _like(lines[0], out[0], cut=130) and len(sample) == len(decided)
    assert [(s, a) for s, a in zip(sample, decided) if not _like(s, a, cut=130)] == []


def test_the_model_files_of_your_own_loop_print_the_samples(capsys, monkeypatch):
    text = (DOCS / "OWN_LOOP.md").read_text()
    runs = [r for lang, b in blocks_of(text, "") for r in _transcript(b)]
    assert len(runs) >= 3
    monkeypatch.chdir(ROOT)
    for line, sample in runs:
        (argv,) = commands(line)
        rc, out, _ = _run(argv[1:], capsys)
        assert rc == 0, line
        pos = 0
        for s in (s for s in sample if s.strip() != "..."):
            while pos < len(out) and out[pos] != s:
                pos += 1
            assert pos < len(out), (line, s)
