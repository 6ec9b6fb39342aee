"""Run every benchmark in bench/ (each prints ratios against a baseline measured in the same run)."""

import runpy
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
status = 0
for script in sorted(here.glob("bench_*.py")):
    print(f"== {script.name}")
    sys.argv = [str(script)]
    try:
        runpy.run_path(str(script), run_name="__main__")
    except SystemExit as exc:
        status |= int(exc.code or 0)
sys.exit(status)
