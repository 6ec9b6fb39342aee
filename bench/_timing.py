"""One timed run of a command for the benchmarks: wall seconds and the CPU seconds (user + system)
of its whole process tree, from ``getrusage`` of the finished children."""

import os
import resource
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: the environment of the timed commands: as a user's, where Python writes its bytecode cache
#: (``make`` unexports PYTHONDONTWRITEBYTECODE likewise); a run that may not write it compiles
#: every module it imports from source again (half a second for the project's modules)
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def once(cmd, ok=(0,), keep_output=False):
    """``(wall, cpu, output)`` of ``cmd`` run from the repository; ``output`` is its standard
    output and error (text) when ``keep_output``, else "".  A failing run is not a fast run: an
    exit code outside ``ok`` stops the benchmark with the command's last output."""
    cpu0, t0 = _children_cpu(), time.perf_counter()
    p = subprocess.run(cmd, cwd=ROOT, env=ENV, check=False, stdout=subprocess.PIPE if keep_output else subprocess.DEVNULL,
                       stderr=subprocess.STDOUT if keep_output else subprocess.PIPE)
    dt, cpu = time.perf_counter() - t0, _children_cpu() - cpu0
    out = (p.stdout or b"").decode()
    if p.returncode not in ok:
        tail = (out or (p.stderr or b"").decode())[-600:]
        raise SystemExit(f"{' '.join(map(str, cmd))} failed with exit code {p.returncode}: {tail}")
    return dt, cpu, out
