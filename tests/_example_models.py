"""The example model files of ``examples/`` analysed once per test process.

Several test files check different numbers of the same deterministic ``dsm analyze`` report
(the orbit against a simulation, the HB against mpmath, the keys of every file); each report
is computed on first use and then read, never changed, by every test that asks for it.

The first paper's two loops are read from their model files too (:func:`paper_model`,
:func:`paper_loop`, :func:`paper_arrays`, :func:`paper_initial_state`), as ``dsm
hb|cycle|simulate`` read them.
"""

import functools
from pathlib import Path

from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.analysis import analyze as AZ

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@functools.cache
def analysis(name, overrides=()):
    """``(model, report)`` of ``examples/<name>``: :func:`dsm_symbolic.reading.modelfile.read.analyze` of the
    file loaded with ``overrides`` (sorted ``(key, value)`` pairs), once per arguments."""
    m = MF.load_model(EXAMPLES / name, overrides=dict(overrides) or None)
    return m, AZ.analyze(m)


#: the first paper's two loops as model files: the static and the dynamic sliding manifold
PAPER_FILES = {"static": "paper_ssm.toml", "dynamic": "paper_dsm.toml"}


def paper_model(manifold, **values):
    """The model file of the first paper's loop ``manifold`` (``"static"`` or ``"dynamic"``) read
    as ``dsm hb MODEL.toml --set NAME=VALUE`` reads it: the file's ``[values]``, each of
    ``values`` (a number, written as its decimal text) replacing one."""
    overrides = {k: str(v) for k, v in values.items()}
    return MF.load_model(EXAMPLES / PAPER_FILES[manifold], overrides=overrides or None)


@functools.cache
def paper_loop(manifold):
    """The symbolic loop (:class:`dsm_symbolic.loops.models.Loop`, its parameters symbols) the
    model file of the first paper's loop ``manifold`` composes (once per process)."""
    return paper_model(manifold).composed()


def paper_arrays(manifold, **values):
    """``(A, B, C, C_x)`` float arrays of :func:`paper_model`: the arrays ``dsm hb`` and
    ``dsm cycle`` analyse for that file."""
    return AZ.numeric_matrices(paper_model(manifold, **values))


def paper_initial_state(manifold, x0):
    """``dsm simulate``'s start ``--x0 x0`` of that loop: ``x = x0`` (and the dynamic
    manifold's ``z = x0``), the actuator at rest."""
    from dsm_symbolic.commands.simulate import initial_state

    return initial_state(paper_model(manifold), x0)
