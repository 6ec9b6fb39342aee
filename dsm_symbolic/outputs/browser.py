"""Load a page in headless Chromium and read what it reported (for the report's tests).

:func:`load_page` runs ``chromium --headless --dump-dom`` on a local file with networking,
extensions and first-run work switched off and a throw-away profile, with
``--enable-logging=stderr --v=0`` so that every console message (``console.*`` calls, uncaught
errors, Content-Security-Policy violations) appears on standard error as a ``CONSOLE`` line, and
a virtual-time budget so that the load event and the page's self-check have run before the DOM
is dumped.
"""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

CANDIDATES = ("/usr/bin/chromium", "chromium", "chromium-browser", "google-chrome", "google-chrome-stable")

FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--disable-default-apps", "--mute-audio", "--hide-scrollbars",
         "--enable-logging=stderr", "--v=0")

_CONSOLE = re.compile(r"CONSOLE[^\]]*\]\s*(.*)$")
_STATUS = re.compile(r'id="dsm-selfcheck"[^>]*data-status="([^"]*)"|data-status="([^"]*)"[^>]*id="dsm-selfcheck"')


def find_chromium():
    """Path of a Chromium executable, or ``None``."""
    for c in CANDIDATES:
        p = shutil.which(c) if not c.startswith("/") else (c if Path(c).exists() else None)
        if p:
            return p
    return None


@dataclass
class PageLoad:
    dom: str
    console: list
    status: dict | None
    returncode: int
    stderr: str


def load_page(path, *, budget_ms=5000, timeout=90, window="1280,2000", exe=None):
    """Open ``path`` (a local file) and return the dumped DOM, console lines and self-check."""
    exe = exe or find_chromium()
    if exe is None:
        raise FileNotFoundError("no Chromium executable found")
    url = Path(path).resolve().as_uri()
    with tempfile.TemporaryDirectory(prefix="dsm-chromium-") as profile:
        cmd = [exe, *FLAGS, f"--user-data-dir={profile}", f"--window-size={window}",
               f"--virtual-time-budget={int(budget_ms)}", "--dump-dom", url]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    console = [m.group(1) for line in proc.stderr.splitlines() if (m := _CONSOLE.search(line))]
    status = None
    m = _STATUS.search(proc.stdout)
    if m:
        raw = html.unescape(m.group(1) or m.group(2) or "")
        try:
            status = json.loads(raw) if raw else None
        except json.JSONDecodeError:
            status = None
    return PageLoad(proc.stdout, console, status, proc.returncode, proc.stderr)
