"""The paper an output command is about: ``dsm latex|figures|table PAPER [--claims FILE]``.

:func:`resolve` finds the claims file as ``dsm check`` does (``--claims FILE``, else
``<stem>.claims.toml`` or ``claims.toml`` beside the paper) and says who decides its claims: a
paper whose claims file names a client (``[paper] python``, :mod:`dsm_symbolic.reading.claimsfile.paper`)
keeps the client's outputs (its figures, its table); any other paper is compiled from its
claims file (:func:`dsm_symbolic.reading.claimsfile.compile_file`) and its outputs are built from the
claims file alone (:mod:`.paper_table`, :mod:`.paper_figures`).  Every bad input (no such
paper, no claims file, a claims file without models, an unknown model) is a one-line
:class:`~dsm_symbolic.errors.DsmError`, exit code 2.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..errors import DsmError


@dataclass
class Paper:
    """A paper and its claims file; ``client`` is set when the client its claims file names
    decides them."""

    tex: Path
    claims: Path
    client: object = None
    #: the ids of Python claims that did not run (``[paper] python`` without ``--allow-python``)
    external: tuple = ()
    #: the time budget of one claim's decision (``--claim-timeout``; None: the default)
    budget: float | None = None
    _compiled: list = field(default_factory=list, repr=False)

    @property
    def via_client(self):
        return self.client is not None

    def compiled(self):
        """``(registry, context)`` of the claims file read from the paper (compiled once; a
        client's claims file lazily, as the client compiles it, its claims read when decided:
        only its models are used here)."""
        if not self._compiled:
            from ..reading.claimsfile.build import compile_file

            # the client's claims file may rest on its Python claims (decided by the client)
            external = self.client.need("python_ids")() if self.via_client else tuple(self.external)
            try:
                self._compiled.append(compile_file(self.tex, self.claims, external=external,
                                                   lazy=self.via_client))
            except RecursionError:
                raise DsmError(f"{self.claims}: nested too deeply") from None
        return self._compiled[0]

    @property
    def spec(self):
        return self.compiled()[1].spec

    def models(self, wanted=None):
        """``{name: PaperModel}`` of the claims file, or those named in ``wanted``."""
        ctx = self.compiled()[1]
        if not ctx.models:
            raise DsmError(f"{self.claims}: the claims file declares no [models.NAME]")
        if not wanted:
            return dict(ctx.models)
        unknown = [m for m in wanted if m not in ctx.models]
        if unknown:
            raise DsmError(f"--model {unknown[0]!r}: no such model in {self.claims} "
                           f"(models: {', '.join(ctx.models)})")
        return {m: ctx.models[m] for m in wanted}

    def latex_names(self):
        """``{symbol or function name: LaTeX}``: the first ``latex`` spelling of each declared
        symbol, the ``[paper] functions`` as the file writes them, each function a claim
        ``define``s with a subscript (``G_S``) as the paper spells it (:func:`function_spellings`),
        and, with a client, the client's own ``latex_names`` over them."""
        names = {name: sy.latex[0] for name, sy in self.spec.symbols.items() if sy.latex}
        ctx = self.compiled()[1]
        for k, tex in enumerate(self.spec.functions):
            names.setdefault(ctx.notation._function_name(tex, f"paper.functions[{k}]"), tex)
        wanted = [n for n in ctx.notation.function_names if "_" in n and n not in names]
        if wanted:
            names.update(function_spellings(self.tex.read_text(errors="replace"), wanted, ctx.notation))
        if self.via_client:
            names.update(self.client.latex_names or {})
        return names

    def registry_context(self):
        """``(registry, context)`` of every claim of the paper, read from the paper's file, as
        ``dsm check PAPER`` decides them: the compiled claims file, or with the client its
        registry read from the paper (its Python claims too)."""
        if self.via_client:
            return (self.client.registry(paper=self.tex, claims=self.claims),
                    self.client.context([self.tex], claims=self.claims))
        return self.compiled()

    def decide(self, ids=None, progress=None, workers=2):
        """The runner's results for the paper's claims (``ids``: only those), every claim read
        from the paper's file, as ``dsm check PAPER`` decides them (:meth:`registry_context`)."""
        from ..verdicts.parallel import run_parallel

        from ..verdicts.budget import DEFAULT_SECONDS

        reg, ctx = self.registry_context()
        ctx.allow_absent = True
        return run_parallel(reg, lambda: ctx, ids=ids, progress=progress, keep_expressions=True,
                            workers=workers, budget=DEFAULT_SECONDS if self.budget is None else self.budget)


def function_spellings(text, names, notation):
    r"""``{name: LaTeX}``: for each function name with a subscript (``G_S``, ``G_Dsigma``), the
    first subscripted spelling in the paper's ``text`` of its head letter that the paper's reader
    reads as that name (``G_{\mathrm{S}}``, ``G_{\mathrm{D},\sigma}``); a name the paper never
    spells so keeps the default printing."""
    import re

    from ..errors import DsmError

    out = {}
    for name in names:
        head = name.split("_", 1)[0]
        if not re.fullmatch(r"[A-Za-z]", head):
            continue
        pat = re.compile(r"(?<![A-Za-z\\])" + head + r"_(\{(?:[^{}]|\{[^{}]*\})*\}|\\mathrm\{[^{}]*\}|[A-Za-z0-9])")
        for m in dict.fromkeys(m.group(0) for m in pat.finditer(text)):
            try:
                if notation._single_name(m, "a function's spelling", "one name") == name:
                    out[name] = m
                    break
            except DsmError:
                continue
    return out


def add_paper_arguments(p, *, required=True, decides=False):
    """The ``PAPER`` argument and ``--claims`` of the output commands; ``decides``: the command
    decides the paper's claims, and takes ``--claim-timeout`` as ``dsm check`` does."""
    p.add_argument("paper", nargs=None if required else "?", default=None, metavar="PAPER",
                   help="the paper's LaTeX file (its claims file beside it, as dsm check finds it)")
    p.add_argument("--claims", default=None, metavar="FILE.toml",
                   help="the paper's claims file (default: <stem>.claims.toml or claims.toml beside it)")
    p.add_argument("--allow-python", action="store_true",
                   help="run the Python code the claims file names ([paper] python; see dsm check)")
    if decides:
        from ..verdicts.budget import add_claim_timeout

        add_claim_timeout(p)


def resolve(args, what):
    """The :class:`Paper` of ``args.paper`` and ``args.claims`` (one-line errors, exit 2), found
    as ``dsm check`` finds it (:func:`dsm_symbolic.reading.claimsfile.paper.for_paper`): the Python
    code its claims file names runs only with ``--allow-python`` or when shipped."""
    from ..reading.claimsfile.paper import for_paper

    if not getattr(args, "paper", None):
        raise DsmError(f"give the paper: dsm {what} PAPER.tex [--claims FILE.toml]")
    if args.claims and not Path(args.claims).is_file():
        raise DsmError(f"--claims {args.claims}: no such file")
    from ..verdicts.budget import seconds_of

    paper = of_claims(for_paper(args.paper, args.claims, allow_python=getattr(args, "allow_python", False)))
    paper.budget = seconds_of(args)
    return paper


def of_claims(pc):
    """The :class:`Paper` of a :class:`~dsm_symbolic.reading.claimsfile.paper.PaperClaims`: with
    its client, or compiled from its claims file with the ids of the Python claims that do not
    run (a claim may rest on them)."""
    if pc.client is not None:
        return Paper(pc.tex, pc.claims, pc.client)
    return Paper(pc.tex, pc.claims, external=tuple(pc.spec.python_claims) if pc.refused_python else ())
