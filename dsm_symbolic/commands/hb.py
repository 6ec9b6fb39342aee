"""``dsm hb``: harmonic balance of the paper's loop at finite parameters."""

from __future__ import annotations

from ._numeric import add_loop_arguments, describe, emit, loop_arrays, loops, parameters


def register(subparsers):
    p = subparsers.add_parser(
        "hb", help="harmonic balance (describing function) at finite parameters",
        description="Every positive root of Im G(iw) = 0 with Re G > 0, the amplitudes of sigma and "
                    "x, Loeb's stability indication, and the paper's closed forms beside them.")
    add_loop_arguments(p)
    from ._model import add_model_argument

    add_model_argument(p, "harmonic balance")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    if getattr(args, "model", None):
        from ._model import run_model

        return run_model(args, "hb")
    from ..errors import NumericError
    from ..analysis.hb.numeric import CONVENTION, STABILITY_CRITERION, harmonic_balance, principal_solution

    A, B, C, Cx = loop_arrays(args)
    sols = harmonic_balance(A, B, C, Cx)
    if not sols:
        raise NumericError(f"no harmonic-balance solution for the {describe(args)}: "
                           "Im G(iw) has no positive root with Re G(iw) > 0 (no oscillation predicted)")
    main = principal_solution(sols)
    payload = {
        "command": "hb", "manifold": args.manifold, "parameters": parameters(args),
        "frequency": main.frequency, "period": main.period,
        "amplitude_sigma": main.amplitude_sigma, "amplitude_x": main.amplitude_x,
        "stable": main.stable, "re_G": main.re_G,
        "solutions": [s.to_json() for s in sols],
        "convention": CONVENTION, "criterion": STABILITY_CRITERION,
    }
    lines = [f"harmonic balance ({describe(args)})",
             f"convention: {CONVENTION}",
             f"stability: {STABILITY_CRITERION}"]
    for s in sols:
        mark = " *" if s is main else ""
        lines.append(f"  w = {s.frequency:.10g} rad/s  period = {s.period:.6g} s  sigma_hat = {s.amplitude_sigma:.6g}"
                     f"  x_hat = {s.amplitude_x:.6g}  Re G = {s.re_G:.6g}  "
                     f"{'stable' if s.stable else 'unstable'} (dIm/dw = {s.dim_dw:.3g}){mark}")
    reference = getattr(loops(), "reference", None)
    if reference is not None:  # the paper's closed forms beside the numeric HB
        extra, more = reference(args.manifold, parameters(args))
        payload.update(extra)
        lines.extend(more)
    emit(args, payload, "\n".join(lines))
    return 0
