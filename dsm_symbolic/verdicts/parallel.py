"""The parallel runner of ``dsm check``: the claims of a registry decided in forked processes.

The parent derives what most claims share (``ctx.warm()``), forks, and works through a queue
shared with its workers (:class:`_TwoEnded`); each outcome comes back rendered through a pipe,
and :func:`~dsm_symbolic.verdicts.registry.run` then applies the dependency rule to the
outcomes as they were decided.  The decisions are the functions :func:`~.registry.run` calls,
on the same inputs: the verdicts cannot depend on the split."""

from __future__ import annotations

import gc
import time

from .budget import DEFAULT_SECONDS, OutOfTime, claim_budget
from .registry import (DecisionFailed, Outcome, Registry, decide_within, failure_reason, report, run,
                       with_dependencies)


def _decide_one(registry, ctx, cid, keep_expressions, budget=None):
    """Decide one claim; an exception is returned (re-raised later in the parent, in claim
    order) rather than raised.  The outcome's LaTeX/srepr rendering is done here, in the worker,
    and unless ``keep_expressions`` its SymPy objects are then dropped (see :func:`run_parallel`).

    Returns ``(id, outcome or exception, seconds, latex)``: ``latex`` is the paper's LaTeX of the
    claim's label as the deciding context read it (a context may locate a claim only when it
    decides it, so the parent, which did not, takes it from here)."""
    t0 = time.perf_counter()
    claim = registry[cid]
    latex = None
    try:
        o = decide_within(claim, ctx, budget)
        if isinstance(o, Outcome):
            o.render()
            if not keep_expressions:
                o.paper = o.derived = o.differing_term = o.corrected = o.corrected_outcome = None
                o.assumptions = ()
    except Exception as exc:  # noqa: BLE001 - re-raised by run() in the parent
        from ..errors import DsmError

        # the traceback does not cross the pipe: a checker's failure is put in words here
        o = exc if isinstance(exc, DsmError) else DecisionFailed(failure_reason(exc))
    dt = time.perf_counter() - t0
    if claim.label:
        try:
            latex = ctx.paper_latex(claim.label)
        except Exception:  # noqa: BLE001 - the parent's run reports the claim's own error
            latex = None
    return cid, o, dt, latex


class _TwoEnded:
    """A queue of indices ``0..n-1`` (of claims, or of a table row's cells, :func:`_units`)
    shared by forked processes: the forked workers take
    from the front, the parent from the back.  Neighbouring claims share derivations (a
    section's loop, a cached limit), so each process works through a contiguous run of claims,
    and the runs meet wherever the work balances, whatever the claims cost.  A lock and two
    counters in shared memory (inherited through ``fork``): ``[lo, hi)`` is what is left."""

    def __init__(self, n, claims=None):
        import multiprocessing as mp

        fork = mp.get_context("fork")
        self._ends = fork.RawArray("q", [0, n, 0])  # lo, hi, claims decided
        self._lock = fork.Lock()
        self.n = n if claims is None else claims  # claims, for the progress count

    def done(self):
        """Count one more claim decided (by any process); the count so far."""
        with self._lock:
            self._ends[2] += 1
            return self._ends[2]

    def take(self, front):
        """The next index from the front (or the back), or None when the queue is empty."""
        with self._lock:
            lo, hi = self._ends[0], self._ends[1]
            if lo >= hi:
                return None
            if front:
                self._ends[0] = lo + 1
                return lo
            self._ends[1] = hi - 1
            return hi - 1


def _drain(queue, front, units, registry, ctx, keep, budget=None, progress=None):
    out = []
    while (i := queue.take(front)) is not None:
        for cid in units[i]:
            out.append(_decide_one(registry, ctx, cid, keep, budget))
            if progress:  # in whichever process decided it, as it is decided
                report(progress, queue.done(), queue.n, cid, out[-1][2])
    return out


def _units(registry, claims):
    """``claims`` in the queue's units: each claim alone, but the neighbouring cells of one
    table row (ids ``<table>:<row>:<column>``) together, since they share the row's orbit or
    HB solution: a row split between the processes would derive it in both."""
    units = []
    for cid in claims:
        row = cid.rsplit(":", 1)[0] if registry[cid].kind == "table" else None
        if row is not None and units and units[-1][0] == row:
            units[-1][1].append(cid)
        else:
            units.append((row, [cid]))
    return [ids for _, ids in units]


def _portable(part):
    """``part`` as bytes for the pipe; an outcome or exception that cannot be pickled becomes
    an error naming the claim (so the parent reports it, never hangs)."""
    import pickle

    try:
        return pickle.dumps(part, protocol=pickle.HIGHEST_PROTOCOL)
    except Exception:  # noqa: BLE001 - decided per item below
        safe = []
        for cid, o, dt, latex in part:
            try:
                pickle.dumps(o, protocol=pickle.HIGHEST_PROTOCOL)
            except Exception as exc:  # noqa: BLE001
                o = RuntimeError(f"result of {cid} could not be sent back from the worker: {exc}")
            safe.append((cid, o, dt, latex))
        return pickle.dumps(safe, protocol=pickle.HIGHEST_PROTOCOL)


def _fork_worker(queue, units, registry, ctx, keep, budget=None, progress=None):
    """Fork a process that drains ``queue`` from the front and sends its results through a
    pipe; returns ``(pid, read_fd)``."""
    import os

    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # child: never returns
        code = 0
        try:
            os.close(r)
            data = _portable(_drain(queue, True, units, registry, ctx, keep, budget, progress))
            with os.fdopen(w, "wb") as fh:
                fh.write(data)
        except BaseException:  # noqa: BLE001 - reported by the parent as a failed worker
            code = 1
        finally:
            os._exit(code)  # no atexit handlers, no flushing of the parent's inherited buffers
    os.close(w)
    return pid, r


def _collect(pid, fd):
    import os
    import pickle

    with os.fdopen(fd, "rb") as fh:
        data = fh.read()
    _, status = os.waitpid(pid, 0)
    code = os.waitstatus_to_exitcode(status)
    if code != 0 or not data:
        raise RuntimeError(f"a worker process failed (exit code {code}); run with --workers 1 to see why")
    return pickle.loads(data)


def _stop(pid, fd):
    import os
    import signal

    try:
        os.kill(pid, signal.SIGTERM)
    except ProcessLookupError:
        pass
    os.close(fd)
    os.waitpid(pid, 0)


def run_parallel(registry: Registry, make_ctx, ids=None, workers=2, progress=None,
                 keep_expressions=False, budget=DEFAULT_SECONDS):
    """Decide the claims in ``workers`` processes, then apply the dependency rule exactly as
    :func:`run` does.  Falls back to :func:`run` where ``fork`` is unavailable.

    Each outcome comes back rendered (``Outcome.rendered``: the LaTeX and srepr strings the
    JSON holds).  Its SymPy objects (``paper``, ``derived``, ``assumptions``,
    ``differing_term``, ``corrected``) are dropped unless ``keep_expressions``: rebuilding them
    from a pickle in the parent costs more than deciding a dozen claims, and the proofs table
    and JSON need only the strings.  :func:`run` keeps everything.

    The parent derives the quantities most claims share (``ctx.warm()``) and forks; the workers
    inherit them.  The parent is itself a worker: it takes claims from the back of a shared
    queue while the forked workers take them from the front (:class:`_TwoEnded`), so the load
    balances itself.  The decisions are the same functions on the same inputs, so the verdicts
    cannot depend on the split (a test checks this).
    """
    import multiprocessing as mp

    closure = with_dependencies(registry, ids)
    claims = [c.id for c in registry if closure is None or c.id in closure]
    if workers < 2 or len(claims) < 2 or "fork" not in mp.get_all_start_methods():
        return run(registry, make_ctx(), ids=ids, progress=progress, budget=budget)
    ctx = make_ctx()
    if hasattr(ctx, "warm"):
        # derive what most claims share once, before the fork; within one claim's budget (past
        # it the workers derive what they need, each under its own budget: nothing is unbounded)
        try:
            with claim_budget(budget):
                ctx.warm()
        except OutOfTime:
            pass
    # What exists now is shared with the workers copy-on-write; frozen, the cyclic garbage
    # collector never walks it, so a worker's collections do not touch (and copy) those pages.
    gc.freeze()
    units = _units(registry, claims)
    queue = _TwoEnded(len(units), len(claims))
    keep = keep_expressions
    n_children = min(workers, len(units)) - 1
    children = [_fork_worker(queue, units, registry, ctx, keep, budget, progress) for _ in range(n_children)]
    try:
        mine = _drain(queue, False, units, registry, ctx, keep, budget, progress)
    except BaseException:  # interrupted: stop the workers, then let the interruption through
        for pid, fd in children:
            _stop(pid, fd)
        raise
    finally:
        gc.unfreeze()
    parts = [_collect(pid, fd) for pid, fd in children]
    decided = {cid: (o, dt, latex) for part in parts + [mine] for cid, o, dt, latex in part}
    # progress: told above; ids: the closure found above (None: every claim), not found again
    done = run(registry, ctx, ids=None if closure is None else claims, decided=decided)
    return [r for r in done if ids is None or r.claim.id in set(ids)]
