"""Exports of a run: LaTeX (``dsm latex``), figures (``dsm figures``), the report (``dsm report``).

Everything here reads one list of :class:`~dsm_symbolic.outputs.source.Entry` records, made either
from the runner's :class:`~dsm_symbolic.verdicts.registry.Result` objects (in process) or from
``results/proofs.json``.  Nothing enumerates claims by hand: a claim added to ``proofs/`` shows up
in every export with no change here.

Modules
-------
source    entries from results or JSON; a restricted reader for the JSON's ``srepr`` fields
printing  LaTeX in the paper's notation (macros ``\\Real``, ``\\Imag``, ``\\imag``, ``\\sign``)
latex     ``derived.tex`` and ``derived-standalone.tex``; the round trip through the LaTeX reader
mathml    MathML for the report (``latex2mathml``, SymPy's presentation printer as fallback)
report    ``report.html`` (static, no network) and ``report.md``
figdata   the figures' data sources, each one function (numeric layer when present)
figures   the figures (matplotlib, Agg)
progress  a progress bar on a terminal, silent under CI, a pipe, ``--quiet`` or ``--json``
options   the ``--results`` / ``--run`` options of the commands (no heavy imports)
browser   headless Chromium: load a page offline, collect console messages and its self-check
samples   a small registry with one claim of each verdict (tests, demos)

Notebooks: :class:`~dsm_symbolic.verdicts.registry.Claim`, ``Outcome`` and ``Result`` have ``_repr_latex_``
(:func:`dsm_symbolic.outputs.printing.claim_latex` and its twins).
"""
