"""``dsm simulate``: simulation of the full nonlinear loop of the paper."""

from __future__ import annotations

from ._numeric import add_loop_arguments, describe, emit, fmt, loop_arrays, parameters


def register(subparsers):
    p = subparsers.add_parser(
        "simulate", help="event-driven (exact) or fixed-step simulation of the relay loop",
        description="Simulate w' = A w + B sign(C w) from the paper's initial state (its x0, actuator "
                    "at rest); amplitudes as peak and as fundamental over the last periods.")
    add_loop_arguments(p)
    p.add_argument("--t-end", type=float, default=10.0, help="final time in s (default 10)")
    p.add_argument("--method", choices=("event", "euler", "rk4"), default="event",
                   help="exact event-driven integration or a fixed step with the relay held (default event)")
    p.add_argument("--dt", type=float, default=None,
                   help="step of euler/rk4 (required there); event: spacing of the samples")
    p.add_argument("--x0", type=float, default=None, help="initial x = z (default: the paper's)")
    p.add_argument("--samples", action="store_true", help="include the samples in the JSON output")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    import math

    from ..errors import NumericError
    from ._numeric import loops
    from ..analysis.orbits.simulation import simulate

    if args.x0 is None:
        args.x0 = float(loops().X0)
    if not math.isfinite(args.x0):
        raise NumericError(f"x0={args.x0!r} must be finite")
    A, B, C, Cx = loop_arrays(args)
    res = simulate(A, B, C, Cx, w0=loops().paper_initial_state(args.manifold, args.x0), t_end=args.t_end,
                   method=args.method, dt=args.dt)
    payload = res.to_json(samples=args.samples)
    payload.update({"command": "simulate", "manifold": args.manifold, "parameters": parameters(args),
                    "x0": args.x0})
    text = "\n".join(x for x in [
        f"simulation ({describe(args)}; {args.method}{'' if args.dt is None else f', dt={args.dt:g}'}, "
        f"t_end={args.t_end:g} s, x0={args.x0:g})",
        f"  status: {res.status}{(': ' + res.message) if res.message else ''}",
        f"  switches: {len(res.switch_times)}  steady: {res.steady}"
        + (f" (from t = {res.steady_from:.6g} s)" if res.steady_from is not None else ""),
        f"  frequency = {fmt(res.frequency, '.10g')} rad/s  period = {fmt(res.period, '.10g')} s",
        f"  amplitude sigma: peak {fmt(res.amplitude_sigma)}  fundamental {fmt(res.fundamental_sigma)}",
        f"  amplitude x:     peak {fmt(res.amplitude_x)}  half peak-to-peak {fmt(res.amplitude_x_p2p)}"
        f"  fundamental {fmt(res.fundamental_x)}  mean {fmt(res.mean_x, '.3g')}",
    ])
    emit(args, payload, text)
    return 0
