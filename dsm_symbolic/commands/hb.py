"""``dsm hb``: harmonic balance of the paper's loop at finite parameters."""

from __future__ import annotations

from ..numeric._cli import add_loop_arguments, describe, emit, fmt, loop_arrays, parameters


def register(subparsers):
    p = subparsers.add_parser(
        "hb", help="harmonic balance (describing function) at finite parameters",
        description="Every positive root of Im G(iw) = 0 with Re G > 0, the amplitudes of sigma and "
                    "x, Loeb's stability indication, and the paper's limit formulas (DSM).")
    add_loop_arguments(p)
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    from ..errors import NumericError
    from ..numeric.hb import CONVENTION, STABILITY_CRITERION, dsm_limit, harmonic_balance, principal_solution, ssm_formulas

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
    if args.manifold == "dynamic":
        try:
            lim = dict(dsm_limit(args.tau, args.K, args.f), applicable=True)
        except NumericError as exc:  # e.g. f tau >= 1/2: the formulas do not apply, the HB above stands
            lim = {"applicable": False, "reason": str(exc)}
        payload["limit"] = lim
        if lim["applicable"]:
            lines.append(f"limit g -> -f ({lim['assumes']}): w = {lim['frequency']:.10g} rad/s  "
                         f"sigma_hat = {lim['amplitude_sigma']:.6g}  x_hat = {lim['amplitude_x']:.6g}")
        else:
            lines.append(f"limit g -> -f: not applicable ({lim['reason']})")
        if not (args.h == -1 and args.l == 1):
            lines.append("  note: the limit formulas assume h = -1, l = 1")
    else:
        cf = ssm_formulas(args.tau, args.K)
        payload["closed_form"] = cf
        lines.append(f"closed form: w = 1/tau = {cf['frequency']:.10g} rad/s  "
                     f"sigma_hat = x_hat = 2 K tau/pi = {cf['amplitude_sigma']:.6g}")
    emit(args, payload, "\n".join(lines))
    return 0
