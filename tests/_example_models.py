"""The example model files of ``examples/`` analysed once per test process.

Several test files check different numbers of the same deterministic ``dsm analyze`` report
(the orbit against a simulation, the HB against mpmath, the keys of every file); each report
is computed on first use and then read, never changed, by every test that asks for it.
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
