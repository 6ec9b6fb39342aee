# Every target creates .venv and installs the project on first use; nothing but
# python3 and make is needed beforehand.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
DSM    := $(PY) -m dsm_symbolic.cli

# Python's bytecode cache (__pycache__/, git-ignored) is kept even where the environment turns
# it off: without it every run recompiles the project's ~60 modules from source (0.1-0.2 s).
unexport PYTHONDONTWRITEBYTECODE

.PHONY: proofs test bench latex figures report coq mutants region table explain clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

proofs: $(STAMP)        ## re-derive and decide every claim of the first paper; results/proofs.json
	$(DSM) check proofs/paper/paper.tex --out results/proofs.json

test: $(STAMP)          ## the test suite
	$(PY) -m pytest -n auto --dist loadgroup

PAPER  ?= proofs/paper/paper.tex

table: $(STAMP)         ## the paper's tables recomputed (PAPER=..., default the first paper)
	$(DSM) table $(PAPER)

region: $(STAMP)        ## the region map of the claims file's [[regions]] (first paper: Remark 2); results/region_map.json
	$(DSM) region $(PAPER)

latex: $(STAMP)         ## derived expressions as LaTeX; build/derived.tex
	$(DSM) latex $(PAPER) --out build/derived.tex

figures: $(STAMP)       ## the paper's figures; build/figures/
	$(DSM) figures $(PAPER) --out build/figures

report: $(STAMP)        ## static HTML report; build/report.html
	$(DSM) check $(PAPER) --out results/proofs.json --report build/report.html --quiet

explain: $(STAMP)       ## setups that reproduce the refuted printed numbers; results/explain.json
	$(DSM) explain $(PAPER) --all --out results/explain.json

coq: $(STAMP)           ## kernel-checked lemmas; build/coq/
	$(DSM) coq proofs/paper/paper.tex --out build/coq

mutants: $(STAMP)       ## mutation testing of the checker
	$(DSM) mutants $(PAPER)

bench: $(STAMP)         ## benchmarks (ratios against baselines measured in the same run)
	$(PY) bench/run_all.py

clean:
	rm -rf results build .pytest_cache
