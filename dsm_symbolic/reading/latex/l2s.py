"""latex2sympy2_extended underneath, loaded on first use.

The converter's skeletons are read by :mod:`.skeleton` (latex2sympy's tree without ANTLR); a
skeleton outside that reader's fragment comes here, to latex2sympy itself, which parses it or
reports the error the user sees.  Importing latex2sympy and its ANTLR tables costs about 0.1 s,
paid only by a run that needs it.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp


def _is_matrix(obj):
    return bool(getattr(obj, "is_Matrix", False)) or isinstance(obj, sp.MatrixExpr)


def _make_converters():
    """latex2sympy's converter with a linear-time flat sum, in two prediction modes (``(None,
    None)`` if latex2sympy lacks the hooks).

    A flat sum: ``a + b - c + ...`` is the left-recursive tree ``((a + b) - c) + ...``, which
    latex2sympy's ``convert_add`` folds pairwise, rebuilding a longer unevaluated ``Add`` at each
    of the n levels (n^2 / 2 arguments sympified: 1000 terms took seconds).  Derivation of the
    one-pass fold: ``add_flat(l, r)`` is ``Add(*flat(l), *flat(r), evaluate=False)`` with
    ``flat(e)`` the arguments of ``e`` if ``e`` is an ``Add``, else ``[e]``; an unevaluated
    ``Add`` of two or more arguments keeps them as given, so the fold's result is one
    ``Add(*flat(a), *flat(b'), *flat(c'), ...)``, ``b'`` each right operand as latex2sympy turns
    it (``-c`` for a subtracted number, ``mul_flat(-1, c)`` otherwise).  A matrix operand (whose
    sum latex2sympy builds differently) takes latex2sympy's own path.

    The SLL converter uses ANTLR's fast SLL prediction: ANTLR guarantees that an SLL parse
    either returns the tree the full LL parse would return or fails with a syntax error (then
    :func:`parse` parses again with the full LL converter).  The hook is latex2sympy's own
    ``create_parser``.
    """
    try:
        from antlr4.atn.PredictionMode import PredictionMode
        from antlr4.error.ErrorStrategy import BailErrorStrategy
        from latex2sympy2_extended.latex2sympy2 import _Latex2Sympy
    except ImportError:  # pragma: no cover - other latex2sympy versions: LL only
        return None, None

    class _LL(_Latex2Sympy):
        def convert_add(self, add):
            spine = []  # the ADD/SUB nodes of the left spine, outermost first
            node = add
            while node.ADD() or node.SUB():
                spine.append(node)
                node = node.additive(0)
            if len(spine) < 2:
                return super().convert_add(add)
            first = super().convert_add(node)
            args = list(first.args) if getattr(first, "is_Add", False) else [first]
            for n in reversed(spine):
                rh = super().convert_add(n.additive(1))
                if _is_matrix(first) or _is_matrix(rh):
                    return super().convert_add(add)
                if n.SUB():
                    rh = -rh if getattr(rh, "func", None) is not None and rh.func.is_Number \
                        else self.mul_flat(-1, rh)
                args.extend(rh.args if getattr(rh, "is_Add", False) else [rh])
            return sp.Add(*args, evaluate=False)

    class _SLL(_LL):
        def create_parser(self, latex_str):
            parser = super().create_parser(latex_str)
            parser._interp.predictionMode = PredictionMode.SLL
            parser._errHandler = BailErrorStrategy()
            return parser

    return _LL, _SLL


@lru_cache(maxsize=1)
def _loaded():
    """``(latex2sympy, config, LL converter, SLL converter)`` (converters None if latex2sympy
    lacks the hooks)."""
    try:  # the well-kept parser underneath
        from latex2sympy2_extended import latex2sympy
        from latex2sympy2_extended.latex2sympy2 import ConversionConfig
    except ImportError as exc:  # pragma: no cover - a declared dependency
        raise ImportError("dsm_symbolic.reading.latex needs latex2sympy2_extended>=1.10") from exc
    config = ConversionConfig(lowercase_symbols=False, interpret_as_mixed_fractions=False,
                              interpret_simple_eq_as_assignment=False,
                              interpret_contains_as_eq=False)
    return (latex2sympy, config, *_make_converters())


def config():
    """The conversion settings: no lower-casing, no mixed fractions, no assignments."""
    return _loaded()[1]


def parse_ll(src: str):
    """latex2sympy's tree of ``src`` with full LL prediction (``latex2sympy(src,
    normalization_config=None)``: no normalisation)."""
    latex2sympy, cfg, LL, _ = _loaded()
    if LL is None:  # pragma: no cover - other latex2sympy versions
        return latex2sympy(src, normalization_config=None, conversion_config=cfg)
    return LL(None, None, False, config=cfg).parse(src)


def parse_sll(src: str):
    """The SLL parse's tree, or None where SLL prediction gives up (or is unavailable)."""
    _, cfg, _, SLL = _loaded()
    if SLL is None:
        return None
    try:
        return SLL(None, None, False, config=cfg).parse(src)
    except RecursionError:
        raise
    except Exception:  # noqa: BLE001 - SLL gave up; the LL parse decides (and reports)
        return None


def parse(src: str):
    """Two-stage ANTLR parse: SLL first, the full LL parse if SLL cannot decide."""
    tree = parse_sll(src)
    return tree if tree is not None else parse_ll(src)
