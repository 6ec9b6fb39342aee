"""Helpers of the lint tests: a fragment linted as a paper, and its last claimed step checked."""

from __future__ import annotations

from dsm_symbolic.verdicts.lint import REFUTED, VERIFIED, lint_file


def lint_text(tmp_path, body):
    """Lint ``body`` as the document of a LaTeX article."""
    f = tmp_path / "p.tex"
    f.write_text("\\documentclass{article}\n\\begin{document}\n" + body + "\n\\end{document}\n")
    return lint_file(f)


def show(rep):
    return "\n".join(f"{s.line} {s.latex!r}: {s.verdict} [{s.role}] ({s.reason})" for s in rep.steps)


def last(rep):
    """The last step the paper claims (neither a definition nor an assumption)."""
    return [s for s in rep.steps if not s.role][-1]


def decided_as(rep, verdict, why=""):
    """The last claimed step: ``verdict`` (None: anything but VERIFIED), ``why`` in its reason
    when VERIFIED; and no step of the fragment REFUTED."""
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)
    got = last(rep)
    if verdict is None:
        assert got.verdict != VERIFIED, show(rep)
    else:
        assert got.verdict == verdict, show(rep)
        assert why in got.reason, show(rep)
