"""Export verified claims to Coq and check them with coqc (issue 7).

SymPy and interval arithmetic are not trusted kernels; Coq is.  For every claim that is an
algebraic identity or a polynomial/rational inequality over the reals, :func:`export` writes a
Coq file with a lemma of the same id, its hypotheses and a proof (``field`` for identities,
``lra``/``nra``/positivity or a Positivstellensatz certificate for inequalities), plus one lemma
per reduction step of the chain from the paper's statement to the checked fact.  :func:`check`
runs ``coqc`` on the files.

Beyond identities and inequalities (:class:`CoqItem`, :class:`CoqCounterexample`):

* :mod:`.bridge` -- items from a claim's decision or a ``(id, statement, hypotheses, kind)``
  record (a claims file), so no Coq text is written per claim;
* :mod:`.numbers` -- :class:`CoqRounding` (a printed decimal against an exact value) and
  :class:`~.numbers.CoqNumeric`, proved by the Interval library;
* :mod:`.limits` -- :class:`~.limits.CoqLimit`, ``is_lim`` through Coquelicot;
* :mod:`.theorems`, :mod:`.hbchain` -- :class:`~.theorems.CoqTheorem`, a theorem composed from
  step lemmas in one file (``Print Assumptions`` recorded), and the harmonic-balance steps;
* :class:`NoLemma` -- a claim without a lemma, with the reason.

>>> from dsm_symbolic.outputs.coq.items import CoqItem                    # doctest: +SKIP
>>> from dsm_symbolic.outputs.coq.runner import export, check
>>> item = CoqItem(id="thm:step", statement=2*q**2 - 5*q > 0, hypotheses=[q < 0])
>>> export([item], "build/coq"); check("build/coq")["thm:step"]["accepted"]
True

The package itself imports nothing: a claim's kernel digest (:mod:`.digest`, read by every
``dsm check`` where ``make coq`` ran) loads without the exporters.
"""


def verify(items, outdir, timeout=60, jobs=None):
    """``export`` then ``check``: ``{id: result}`` for every item (see :func:`check`)."""
    from .runner import check, export

    export(items, outdir)
    return check(outdir, timeout=timeout, jobs=jobs)
