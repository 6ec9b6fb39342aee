"""The CLI's output does not depend on PYTHONHASHSEED.

``dsm analyze`` runs (a subprocess each, ``python -m dsm_symbolic.cli``) on example model files
and on bad model files whose error names one of several candidates (unknown symbols and keys,
where an unordered set would pick a different one per seed), and ``dsm check`` on every example
paper (its table and, from the same run, its JSON, without timings) and on bad claims files, under several hash
seeds; the bytes of stdout and stderr and the exit code must be the same for every seed.
"""

import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SEEDS = ("0", "1", "2", "12345")

HEAD = '[symbols]\nmu = "positive"\n\n[values]\nmu = "1/100"\n\n'
TF = 'transfer_function = "\\\\frac{1}{s (\\\\mu s + 1)^2}"\n'

BAD = {
    # docs/CLAIMS_FILE.md writes delay = "theta": undeclared, the error names theta whole
    "delay_undeclared.toml": HEAD + "[loop]\n" + TF + 'delay = "theta"\n',
    # several unknown letters: the message names the first by name
    "unknown_letters.toml": HEAD + "[loop]\n" + TF + 'delay = "x y z w q"\n',
    # a declared multi-letter name inside an expression is read letter by letter
    "delay_product.toml": HEAD.replace('mu = "positive"', 'mu = "positive"\ntheta = "positive"')
    .replace('mu = "1/100"', 'mu = "1/100"\ntheta = "1/1000"') + "[loop]\n" + TF
    + 'delay = "2 theta"\n',
    # several unknown keys, in a table and at the top
    "unknown_keys.toml": HEAD + "[loop]\n" + TF + 'zeta = 1\nalpha = 2\nomega = 3\n\n[extra]\n',
    "unknown_nonlinearity_key.toml": HEAD + "[loop]\n" + TF
    + '\n[nonlinearity]\nkind = "saturation"\nlimit = "1/2"\nzz = 1\nbb = 2\ncc = 3\n',
}

# a declared theta is the one symbol theta, the delay of the loop
GOOD = {"delay_declared.toml": BAD["delay_product.toml"].replace('delay = "2 theta"',
                                                                 'delay = "theta"')}

PAPERS = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "examples" / "papers").glob("*/paper.tex"))

# claims files with several faults: the first refusal named must not depend on the seed
BAD_CLAIMS = {
    "bad_symbols.claims.toml": '[symbols]\nqq = "positive"\nzz = "wobbly"\naa = "sometimes"\n\n'
                               '[[claims]]\nid = "c"\nkind = "identity"\nat = "eq:x"\n',
    "bad_keys.claims.toml": '[symbols]\nmu = "positive"\n\n[[claims]]\nid = "c"\nkind = "identity"\n'
                            'at = "eq:x"\nzeta = 1\nalpha = 2\nomega = 3\n',
}
BAD_PAPER = "\\begin{equation}\\label{eq:x} \\mu = \\mu \\end{equation}\n"

RUNS = ([("examples/double_integrator.toml", "--json"), ("examples/dead_zone_relay.toml", "--json"),
         ("examples/textbook_relay.toml", ""), ("examples/relay_hysteresis.toml", "--json"),
         ("examples/saturation.toml", "--json"), ("examples/static_piecewise.toml", "--json"),
         ("examples/backlash.toml", "--json")]
        + [(name, "") for name in BAD] + [(name, "--no-orbit") for name in GOOD]
        + [(p, "check") for p in PAPERS] + [(p, "check --json") for p in PAPERS]
        + [(name, "check bad") for name in BAD_CLAIMS])


def run_cli(path, flag, seed, json_out=None):
    """``(exit code, stdout, stderr)``; a paper's check writes its JSON to ``json_out`` too (one
    run gives the table and the JSON, as ``--json`` would print it)."""
    env = dict(os.environ, PYTHONHASHSEED=seed)
    if flag.startswith("check"):
        args = [sys.executable, "-m", "dsm_symbolic.cli", "check", "--no-timings", "--workers", "1"]
        if flag == "check bad":
            args += [str(path.with_name("bad.tex")), "--claims", str(path)]
        else:
            args += [str(path), "--out", str(json_out)]
    else:
        args = [sys.executable, "-m", "dsm_symbolic.cli", "analyze", str(path)] + ([flag] if flag else [])
    p = subprocess.run(args, cwd=ROOT, env=env, capture_output=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("determinism")
    for name, text in {**BAD, **GOOD, **BAD_CLAIMS}.items():
        (d / name).write_text(text)
    (d / "bad.tex").write_text(BAD_PAPER)
    jobs = [((ROOT / f) if f.startswith("examples/") else d / f, flag, seed,
             d / f"{seed}-{k}.json" if flag == "check" else None)
            for k, (f, flag) in enumerate(RUNS) if flag != "check --json" for seed in SEEDS]
    with ThreadPoolExecutor(max_workers=2) as pool:  # the subprocesses run two at a time
        results = list(pool.map(lambda j: run_cli(*j), jobs))
    out = {}
    for (path, flag, seed, json_out), res in zip(jobs, results):
        out.setdefault((_name(path), flag), {})[seed] = res
        if json_out is not None:  # the same run's JSON, as --json prints it
            text = json_out.read_bytes() if json_out.exists() else b""
            out.setdefault((_name(path), "check --json"), {})[seed] = (res[0], text, b"")
    return out


def _name(path):
    path = Path(path)
    return f"{path.parent.name}/{path.name}" if path.name == "paper.tex" else path.name


@pytest.mark.parametrize("name,flag", [(_name(f), flag) for f, flag in RUNS])
def test_output_is_the_same_bytes_under_every_hash_seed(outputs, name, flag):
    by_seed = outputs[(name, flag)]
    first = by_seed[SEEDS[0]]
    for seed in SEEDS[1:]:
        assert by_seed[seed] == first, f"{name} {flag}: output differs between seeds 0 and {seed}"


def test_the_bad_inputs_fail_with_one_line_naming_the_thing(outputs):
    msgs = {}
    for name in BAD:
        rc, out, err = outputs[(name, "")]["0"]
        assert rc == 2 and out == b""
        lines = err.decode().splitlines()
        assert len(lines) == 1 and "Traceback" not in lines[0]
        msgs[name] = lines[0]
    assert msgs["delay_undeclared.toml"].endswith("loop.delay: unknown symbol theta "
                                                  "(declare it in [symbols])")
    assert "loop.delay: unknown symbol q " in msgs["unknown_letters.toml"]  # q < w < x < y < z
    assert "theta inside an expression is read letter by letter" in msgs["delay_product.toml"]
    assert "write \\theta" in msgs["delay_product.toml"]
    assert "unknown key extra " in msgs["unknown_keys.toml"]  # the top level is read first
    assert "unknown key nonlinearity.bb " in msgs["unknown_nonlinearity_key.toml"]


def test_the_example_papers_and_bad_claims_files_ran(outputs):
    for p in PAPERS:
        rc, out, err = outputs[(_name(p), "check")]["0"]
        assert rc == 0 and b"as expected" in out, err.decode()
        rc, out, _ = outputs[(_name(p), "check --json")]["0"]
        assert rc == 0 and b'"seconds"' not in out
    for name in BAD_CLAIMS:
        rc, out, err = outputs[(name, "check bad")]["0"]
        assert rc == 2 and "Traceback" not in err.decode(), err.decode()


def test_a_declared_theta_is_the_delay(outputs):
    rc, out, err = outputs[("delay_declared.toml", "--no-orbit")]["0"]
    assert rc == 0, err.decode()
    assert "input delay: theta = 1/1000" in out.decode()
