"""A call that cannot outlive its limit: run in a forked child, stopped at a hard deadline.

A solver's own time limit (cvc5's ``tlimit-per``, Z3's ``timeout``) is checked inside its loops;
some of its procedures (cvc5's cylindrical algebraic coverings on large resultants) run for
minutes without reaching a check, and a call into C cannot be interrupted from Python (the time
budget's ``SIGALRM`` handler runs only when the call returns).  :func:`call` runs ``fn`` in a
forked child and reads its pickled result; at the deadline, or when the parent is interrupted
(the claim's budget running out), the child is killed.  Where ``fork`` is not available the call
runs in this process, as before.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import time


class HardLimit(Exception):
    """The child gave no answer within the hard limit (it was stopped)."""


def call(fn, limit: float):
    """``fn()``, computed in a forked child that is killed after ``limit`` seconds (wall).

    Returns what ``fn`` returns, or raises what it raised (both pickled across), or
    :class:`HardLimit`."""
    if not hasattr(os, "fork"):
        return fn()
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: compute, write, leave without running the parent's exit code
        code = 0
        try:
            os.close(r)
            try:
                payload = ("ok", fn())
            except BaseException as exc:  # noqa: BLE001 - carried to the parent, raised there
                payload = ("err", exc)
            try:
                data = pickle.dumps(payload)
            except Exception as exc:  # noqa: BLE001 - an unpicklable result or exception
                data = pickle.dumps(("err", RuntimeError(f"{type(exc).__name__}: {exc}")))
            with os.fdopen(w, "wb") as out:
                out.write(data)
        except BaseException:  # noqa: BLE001
            code = 1
        finally:
            os._exit(code)
    os.close(w)
    chunks, done = [], False
    try:
        deadline = time.monotonic() + limit
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            ready, _, _ = select.select([r], [], [], left)
            if not ready:
                continue
            chunk = os.read(r, 1 << 16)
            if not chunk:
                done = True
                break
            chunks.append(chunk)
    finally:
        os.close(r)
        if not done:
            _kill(pid)
        else:
            os.waitpid(pid, 0)
    if not done or not chunks:
        raise HardLimit(f"no answer within the hard limit of {limit:g} s (the solver was stopped)")
    status, value = pickle.loads(b"".join(chunks))
    if status == "err":
        raise value
    return value


def _kill(pid):
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass
