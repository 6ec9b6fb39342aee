"""``dsm cycle``: the exact symmetric periodic orbit of the paper's relay loop."""

from __future__ import annotations

from ._numeric import add_loop_arguments, describe, emit, loop_arrays, parameters


def register(subparsers):
    p = subparsers.add_parser(
        "cycle", help="exact symmetric periodic orbit and its orbital stability",
        description="Half period from the switching condition C w0(T) = 0, w0 = -(I + e^{AT})^-1 Gamma(T); "
                    "peak amplitudes on the exact solution; multipliers of the half-period map with "
                    "the saltation matrix.")
    add_loop_arguments(p)
    from ._model import add_model_argument

    add_model_argument(p, "periodic orbit")
    p.add_argument("--waveform", type=int, metavar="N", default=0,
                   help="include N samples of one period (times, sigma, x) in the JSON output")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    if getattr(args, "model", None):
        from ._model import run_model

        return run_model(args, "cycle")
    from ..analysis.orbits.orbit import limit_cycle

    A, B, C, Cx = loop_arrays(args)
    lc = limit_cycle(A, B, C, Cx)  # NoPeriodicOrbit (a NumericError) -> exit 2
    payload = lc.to_json()
    payload.update({"command": "cycle", "manifold": args.manifold, "parameters": parameters(args)})
    if args.waveform:
        wf = lc.waveform(args.waveform)
        payload["waveform"] = {k: wf[k].tolist() for k in ("times", "sigma", "x")}
    mult = ", ".join(f"{abs(m):.6g}" for m in lc.multipliers)
    text = "\n".join([
        f"exact symmetric orbit ({describe(args)})",
        f"  frequency = {lc.frequency:.12g} rad/s  period = {lc.period:.12g} s",
        f"  amplitude sigma = {lc.amplitude_sigma:.10g}  amplitude x = {lc.amplitude_x:.10g}",
        f"  {'stable' if lc.stable else 'unstable'}: |multipliers| of the half-period map = {mult} "
        f"(trivial {abs(lc.trivial_multiplier):.3g})",
        f"  harmonic-balance estimate w = {lc.hb_frequency:.10g} rad/s" if lc.hb_frequency else "",
    ])
    emit(args, payload, text)
    return 0
