"""``dsm simulate MODEL.toml``: event-driven (exact) or fixed-step simulation of the relay loop a
model file describes, at the file's ``[values]`` (``--set NAME=VALUE`` overrides one).

The initial state: ``--state w1,w2,...`` (the loop's whole state, in the order ``dsm analyze``
prints its matrices), else ``--x0``: the least-norm state with plant output ``C_x w = x0``, for
an ``[smc]`` model over the plant's states alone (the actuator at rest) and with a dynamic
manifold's state ``z`` at ``x0`` too (so ``sigma = h z + l x`` starts at ``(h + l) x0``)."""

from __future__ import annotations

from ._output import emit, fmt


def register(subparsers):
    p = subparsers.add_parser(
        "simulate", help="event-driven (exact) or fixed-step simulation of a model file's relay loop",
        description="Simulate w' = A w + B M sign(C w) of the loop MODEL.toml describes, from the "
                    "initial state (--state, else --x0); amplitudes as peak and as fundamental over "
                    "the last periods.")
    p.add_argument("model", metavar="MODEL.toml", help="a model file (see examples/*.toml) with an ideal relay")
    p.add_argument("--set", action="append", default=None, metavar="NAME=VALUE",
                   help="override a parameter value of its [values] (exact); repeatable")
    p.add_argument("--t-end", type=float, default=10.0, help="final time in s (default 10)")
    p.add_argument("--method", choices=("event", "euler", "rk4"), default="event",
                   help="exact event-driven integration or a fixed step with the relay held (default event)")
    p.add_argument("--dt", type=float, default=None,
                   help="step of euler/rk4 (required there); event: spacing of the samples")
    p.add_argument("--x0", type=float, default=0.1,
                   help="initial plant output x (default 0.1); a dynamic manifold's z starts there too, the actuator at rest")
    p.add_argument("--state", default=None, metavar="W1,W2,...",
                   help="the whole initial state instead of --x0 (one number per state of the loop)")
    p.add_argument("--samples", action="store_true", help="include the samples in the JSON output")
    p.set_defaults(func=run)
    return p


def relay_model(path, overrides):
    """The model file ``path`` read with ``overrides``, checked to be a loop ``simulate``
    integrates (an ideal relay, no delay), else a one-line :class:`ModelError`."""
    from ..errors import ModelError
    from ..reading.modelfile.read import load_model, parse_overrides

    model = load_model(path, overrides=parse_overrides(overrides))
    model.check_values()
    kind = model.nonlinearity.kind
    if kind != "relay":
        raise ModelError(f"{path}: nonlinearity kind={kind!r}: dsm simulate integrates the ideal relay "
                         f"only (dsm cycle {path} gives this loop's periodic orbit)")
    if model.delay is not None:
        raise ModelError(f"{path}: delay={model.delay}: dsm simulate has no input delay "
                         f"(dsm cycle {path} gives the delayed loop's orbits)")
    return model


def initial_state(model, x0, state=None):
    """The initial state: ``state`` (text ``"w1,w2,..."``) if given, else the rule of the
    module docstring at ``x0``."""
    import math

    import numpy as np

    from ..errors import ModelError
    from ..loops import symbols as S

    A, _, _, Cx = _arrays(model)
    n = A.shape[0]
    if state is not None:
        try:
            w0 = [float(v) for v in str(state).split(",")]
        except ValueError:
            raise ModelError(f"--state={state!r}: not a comma-separated list of numbers") from None
        if len(w0) != n or not all(math.isfinite(v) for v in w0):
            raise ModelError(f"--state={state!r}: the loop has {n} states (finite numbers expected)")
        return np.array(w0)
    if not math.isfinite(x0):
        raise ModelError(f"--x0={x0!r} must be finite")
    cx = np.asarray(Cx, dtype=float).reshape(-1)
    if model.form == "smc":  # the plant's part of C_x alone, and a dynamic manifold's z = x0
        states = model.composed().states
        plant = set(model.plant.states)
        cx = np.array([c if st in plant else 0.0 for st, c in zip(states, cx)])
    norm = float(cx @ cx)
    if norm == 0:
        raise ModelError(f"{model.source}: C_x is zero: give the initial state with --state")
    w0 = cx * (float(x0) / norm)
    if model.form == "smc":
        w0[[k for k, st in enumerate(states) if st == S.z]] = float(x0)
    return w0


def _arrays(model):
    from ..analysis.analyze import numeric_matrices

    return numeric_matrices(model)


def run(args) -> int:
    from ..analysis.orbits.simulation import simulate

    model = relay_model(args.model, args.set)
    w0 = initial_state(model, args.x0, args.state)
    A, B, C, Cx = _arrays(model)
    res = simulate(A, B, C, Cx, w0=w0, t_end=args.t_end, method=args.method, dt=args.dt,
                   relay_amplitude=float(model.at_values(model.nonlinearity.amplitude)))
    values = {k.name: str(v) for k, v in sorted(model.values.items(), key=lambda kv: kv[0].name)}
    payload = res.to_json(samples=args.samples)
    payload.update({"command": "simulate", "model": {"name": model.name, "source": model.source},
                    "values": values, "initial_state": [float(v) for v in w0]})
    where = ", ".join(f"{k}={v}" for k, v in values.items())
    start = f"state={','.join(f'{v:g}' for v in w0)}" if args.state else f"x0={args.x0:g}"
    text = "\n".join([
        f"simulation of {model.name} ({model.source}; {where + '; ' if where else ''}{args.method}"
        f"{'' if args.dt is None else f', dt={args.dt:g}'}, t_end={args.t_end:g} s, {start})",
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
