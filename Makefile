# [Re] Kulkarni & Sahasrabudhe (2014): every figure and test from a fresh clone.
# `make figures` and `make test` bootstrap the environment from the lock of the interpreter found
# (environment.lock for CPython 3.11 on Linux x86_64, the reference; locks/ for the others).
SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DELETE_ON_ERROR:
.DEFAULT_GOAL := help

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
PY := $(BIN)/python
# The interpreter's version and platform pick the lock: environment.lock (CPython 3.11, Linux
# x86_64: the reference environment of the committed results and of CI) or locks/py3.X-<platform>.lock.
PYTAG := $(shell $(PYTHON) -c 'import platform, sys; s = {"Linux": "linux", "Darwin": "macos"}.get(platform.system(), platform.system().lower()); m = {"AMD64": "x86_64", "aarch64": "arm64"}.get(platform.machine(), platform.machine()); print(f"py{sys.version_info[0]}.{sys.version_info[1]}-{s}-{m}")' 2>/dev/null)
LOCK := $(if $(filter py3.11-linux-x86_64,$(PYTAG)),environment.lock,locks/$(PYTAG).lock)
LOCKS := environment.lock $(sort $(wildcard locks/*.lock))
STAMP := $(VENV)/.installed-$(PYTAG)
TIMEOUT ?= 900

# Pin every source of run-to-run noise (CONVENTIONS.md, "Execution"). MPLBACKEND is never set:
# ipykernel then keeps its inline backend.
export PYTHONHASHSEED := 0
export OMP_NUM_THREADS := 1
export OPENBLAS_NUM_THREADS := 1
export MKL_NUM_THREADS := 1
export NUMEXPR_NUM_THREADS := 1
export MPLCONFIGDIR := $(CURDIR)/build/mpl
# numba checks a cached kernel against its own file's date only, not the files of the functions it
# inlines (numba's "Notes on Caching", cache invalidation): a kernel of model/dynamics.py would
# outlive an edit of defects/pulses.py. The cache is therefore kept per checksum of the package's
# sources, and an edit anywhere compiles afresh.
PACKAGE_PY := $(sort $(wildcard src/bearingmodel/*.py src/bearingmodel/*/*.py src/bearingmodel/*/*/*.py))
SRC_SUM := $(shell cat $(PACKAGE_PY) | cksum | cut -d' ' -f1)
export NUMBA_CACHE_DIR := $(CURDIR)/build/numba/$(SRC_SUM)
# Downloaded records (when no mirror is set) go to the clone's ignored data/cache/
export BEARINGMODEL_DATA_CACHE ?= $(CURDIR)/data/cache
export SOURCE_DATE_EPOCH := 0
export PYDEVD_DISABLE_FILE_VALIDATION := 1
export JUPYTER_PLATFORM_DIRS := 1
# ... and of machine-to-machine noise on x86-64: numpy and OpenBLAS choose their vector code when
# they start, by the CPU, and their AVX-512 paths round differently in the last bit. (Two machines
# of the reference environment gave two checksums of notebook 16's data set and two drawings of
# notebook 13's transfer-path fit, all else equal; these paths are the likely cause, not proven: the
# machine without AVX-512 was the only one at hand.) Where AVX2 is there, both keep to their AVX2 code.
ifneq ($(shell grep -qw avx2 /proc/cpuinfo 2>/dev/null && echo yes),)
export NPY_DISABLE_CPU_FEATURES := X86_V4 AVX512_ICL AVX512_SPR
export OPENBLAS_CORETYPE := Haswell
endif

# Where figures, tables and executed notebooks go: results/ (committed). `make reproducible` and the
# interruption test rebuild into other folders with RESULTS=... , and make test's nbval writes the
# notebooks' figures, tables and models into a copy of results/ with it.
RESULTS ?= results
export BEARINGMODEL_RESULTS := $(abspath $(RESULTS))
WORK := build/work/$(subst /,_,$(abspath $(RESULTS)))
NOTEBOOKS := $(sort $(wildcard notebooks/[0-9][0-9]_*.py))
EXECUTED := $(patsubst notebooks/%.py,$(RESULTS)/notebooks/%.ipynb,$(NOTEBOOKS))
SRC := $(PACKAGE_PY) $(wildcard src/bearingmodel/tables/*.csv) \
  $(wildcard notebooks/studies/*.py data/*.csv) tools/coalesce_streams.py tools/run_notebook.py
STRIP_KEYS := metadata.papermill cell.metadata.papermill metadata.language_info.version cell.metadata.execution metadata.widgets

.PHONY: help figures notebooks test unit lock lint clean venv readme bench reproducible quick docs docs-check dataset dataset-sim2real install-check

help: ## List the targets
	@awk 'BEGIN {FS = ":.*## "} /^[a-zA-Z_.-]+:.*## / {printf "  make %-12s %s\n", $$1, $$2}' $(MAKEFILE_LIST)

venv: $(STAMP) ## Build .venv from the lock that matches $(PYTHON) (done on demand by the other targets)

# Only its own lock: a change to another platform's lock does not rebuild this venv (or outdate results).
$(STAMP): $(wildcard $(LOCK)) pyproject.toml
	@test -n "$(PYTAG)" || { echo "make: no Python at PYTHON=$(PYTHON); give one, e.g. make figures PYTHON=python3.11"; exit 2; }
	@test -f "$(LOCK)" || { echo "make: no lock for $(PYTAG) ($(PYTHON)). Locks: $(LOCKS)."; \
	  echo "      Use PYTHON= with one of those Pythons, or run make lock after adding the target to LOCK_TARGETS."; exit 2; }
	@echo "== building $(VENV) with $(PYTHON) ($(PYTAG)) from $(LOCK)"
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --require-hashes --no-deps -r $(LOCK)
	$(BIN)/pip install --quiet --no-deps --no-build-isolation -e .
	@mkdir -p build/mpl
	$(PY) -c "import matplotlib.pyplot"  # warm the font cache outside the notebooks
	touch $@

# Notebooks run JOBS at a time (default: one per core): each writes only its own files, and the
# claims notebook waits for the others. JOBS=1 runs them one by one.
# (nproc counts OMP_NUM_THREADS, which this Makefile exports as 1 to every command: not here)
JOBS ?= $(shell env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc 2>/dev/null || sysctl -n hw.ncpu 2>/dev/null || echo 1)

# With several notebooks at once, each runs its compiled kernel on one thread (the results do not
# depend on the number of threads: tested to the bit); JOBS=1 keeps numba's default.
# The notebook runs and their kernels start as forks of one warm process (tools/warm.py: the imports
# done once, not twice per notebook; the executed notebooks are the same bytes); WARM=0 turns it off.
# Linux only by default: forking a process that has loaded these libraries is tested there, not on macOS.
WARM ?= $(if $(filter Linux,$(shell uname -s 2>/dev/null)),1,0)
figures: $(STAMP) ## Execute every notebook (papermill), regenerating results/figures, tables, notebooks
	@$(if $(filter 1,$(JOBS)),,export NUMBA_NUM_THREADS=1;) \
	if [ "$(WARM)" = 1 ] && ! $(MAKE) --no-print-directory -q notebooks 2>/dev/null; then \
	  dir=$$(mktemp -d); $(PY) tools/warm.py serve $$dir/socket & server=$$!; \
	  trap 'kill $$server 2>/dev/null || :; wait $$server 2>/dev/null || :; rm -rf $$dir' EXIT; \
	  export BEARINGMODEL_WARM=$$dir/socket; \
	fi; \
	$(MAKE) --no-print-directory -j$(JOBS) notebooks

# The slowest first, so that the last to finish are short ones: $(call slowest_first,PATTERN,LIST)
# orders LIST by FIRST, PATTERN naming a notebook's item with @ for its stem (the rest after them).
FIRST := 14_diagnosis_benchmark 18_sim2real 13_sensor_signal 11_inner_race 12_rolling_element 17_prediction 16_synthetic_dataset 15_sensitivity 09_experimental_comparison 06_radial_load 07_defect_size 04_time_response 05_defect_position 08_two_defects
slowest_first = $(foreach n,$(FIRST),$(filter $(subst @,$(n),$(1)),$(2))) $(filter-out $(foreach n,$(FIRST),$(subst @,$(n),$(1))),$(2))
# Seconds since the shell variable start=$${EPOCHREALTIME} was set, in a recipe.
ELAPSED = $$(echo "$${EPOCHREALTIME} $$start" | awk '{print $$1 - $$2}')
notebooks: $(call slowest_first,%/@.ipynb,$(EXECUTED))

# jupytext source -> build/NN.ipynb -> papermill -> normalised -> moved into results/ on success only
# (tools/run_notebook.py: the three steps in one process).
$(RESULTS)/notebooks/%.ipynb: notebooks/%.py $(SRC) $(STAMP)
	@mkdir -p $(WORK) $(RESULTS)/notebooks $(RESULTS)/figures $(RESULTS)/tables
	@start=$${EPOCHREALTIME}; \
	$(PY) tools/run_notebook.py $< $(WORK)/$*.run.ipynb $(TIMEOUT) "$(STRIP_KEYS)" \
	  > $(WORK)/$*.log 2>&1 || { echo "FAILED  $* (log: $(WORK)/$*.log)"; tail -n 30 $(WORK)/$*.log; exit 1; }; \
	mv $(WORK)/$*.run.ipynb $@; \
	printf "ok      %-28s %6.1f s\n" "$*" "$(ELAPSED)"

# Notebook 18 reads notebook 14's diagnosis of every CWRU record; notebook 16 (and make dataset)
# draws its cases from notebook 17's ensemble members.
$(RESULTS)/notebooks/18_sim2real.ipynb: $(RESULTS)/notebooks/14_diagnosis_benchmark.ipynb
$(RESULTS)/notebooks/16_synthetic_dataset.ipynb: $(RESULTS)/notebooks/17_prediction.ipynb

# The claims table reads the tables of every other notebook: it runs last.
$(RESULTS)/notebooks/10_paper_claims.ipynb: $(filter-out %/10_paper_claims.ipynb,$(EXECUTED))

README_TABLES := paper_claims x13_summary x14_agreement
readme: $(foreach t,$(README_TABLES),results/tables/$(t).md) ## Splice the claims table, its tally and the quoted tables into README.md and docs/*.md (between their markers)
	$(PY) tools/splice_readme.py $(README_TABLES)

results/tables/x13_summary.md: results/notebooks/13_sensor_signal.ipynb
results/tables/x14_agreement.md: results/notebooks/14_diagnosis_benchmark.ipynb
results/tables/paper_claims.md: results/notebooks/10_paper_claims.ipynb

# The documentation site: Sphinx with the PyData theme; the pages of docs/, the executed notebooks of
# $(RESULTS)/notebooks as they are (myst-nb, nothing is re-run, their figures are their PNG outputs) and
# an API reference made from the modules (autosummary, numpydoc). docs/conf.py stages the sources into
# $(DOCS)/src. -E: every page is read afresh, so no warning hides in a cached page; -W: warnings are
# errors. Offline: no intersphinx, math as MathML. tools/docs_check.py then checks every page (each
# image shown, each local link resolves); docs-check loads pages in headless Chromium (not in make test:
# CI has no browser; tests/test_docs.py builds the site and runs the static check).
DOCS := build/docs
DOCS_PAGES ?= index.html notebooks/04_time_response.html
docs: $(STAMP) ## The documentation site (Sphinx): docs/, the executed notebooks, the API reference; open build/docs/html/index.html
	@mkdir -p $(DOCS)/src && rm -rf $(DOCS)/html
	@start=$${EPOCHREALTIME}; \
	$(BIN)/sphinx-build -b html -E -W --keep-going -q -c docs -d $(DOCS)/doctrees $(DOCS)/src $(DOCS)/html; \
	$(PY) tools/docs_check.py $(DOCS)/html --forbid $(CURDIR); \
	printf "docs: open %s (built and checked in %.0f s)\n" "$(DOCS)/html/index.html" "$(ELAPSED)"

docs-check: docs ## Load the site's index and a notebook page (DOCS_PAGES=) in headless Chromium: fails on an image not shown or a broken link
	$(PY) tools/docs_check.py --browser $(DOCS)/html $(DOCS_PAGES) --screenshots $(DOCS)/check

quick: $(STAMP) ## One notebook with papermill parameters into build/quick (never committed): make quick NB=05_defect_position P="-p step_deg 30"
	@test -n "$(NB)" || { echo "usage: make quick NB=<notebook stem> [P=\"-p name value ...\"]"; exit 2; }
	@mkdir -p build/quick/notebooks
	$(BIN)/jupytext --quiet --to ipynb --set-kernel python3 -o build/quick/$(NB).src.ipynb notebooks/$(NB).py
	BEARINGMODEL_RESULTS=$(CURDIR)/build/quick $(BIN)/papermill --no-progress-bar --log-level WARNING -k python3 \
	  --cwd notebooks $(P) build/quick/$(NB).src.ipynb build/quick/notebooks/$(NB).ipynb
	@echo "quick: build/quick/notebooks/$(NB).ipynb, figures and tables in build/quick/"

reproducible: $(STAMP) ## Rebuild results/ twice from clean into build/repro and compare every file byte for byte
	rm -rf build/repro
	$(MAKE) --no-print-directory figures RESULTS=build/repro/a
	$(MAKE) --no-print-directory figures RESULTS=build/repro/b
	diff -r build/repro/a build/repro/b && echo "reproducible: two clean rebuilds are identical ($$(find build/repro/a -type f | wc -l) files)"
	diff -r build/repro/a results && echo "reproducible: and identical to the committed results/"

test: $(STAMP) lint ## Lint, doctests of the docstrings' Examples, unit tests (the site's build among them), notebook/source sync, nbval over the executed notebooks, whose figures, tables and models must be those of results/ byte for byte
	$(PY) -m pytest -q -p no:cacheprovider --doctest-modules src/bearingmodel
	$(PY) -m pytest -q tests
	@if ls results/notebooks/*.ipynb >/dev/null 2>&1; then \
	  $(PY) tools/results_current.py prepare build/nbval/results && \
	  $(if $(filter 1,$(JOBS)),,NUMBA_NUM_THREADS=1) $(MAKE) --no-print-directory -j$(JOBS) nbval RESULTS=build/nbval/results && \
	  $(PY) tools/results_current.py check build/nbval/results; \
	else echo "no executed notebooks in results/notebooks yet: nbval skipped"; fi

# nbval re-executes each executed notebook in a pytest of its own, JOBS at a time, the slowest first
# (one pytest over all of them ran them one by one); each prints one line, or its log if it fails.
# Each notebook writes its figures, tables and models into $(RESULTS): results/ under a plain make
# nbval; make test points it at a copy of results/, and tools/results_current.py then requires the
# copy to equal results/ byte for byte.
# Its kernels start in results/notebooks/: the notebooks' studies package is put on their path.
NBVAL_RUNS := $(patsubst results/notebooks/%.ipynb,nbval-%,$(wildcard results/notebooks/*.ipynb))
.PHONY: nbval $(NBVAL_RUNS)
nbval: $(call slowest_first,nbval-@,$(NBVAL_RUNS))
$(NBVAL_RUNS): nbval-%: $(STAMP)
	@mkdir -p build/nbval
	@start=$${EPOCHREALTIME}; \
	PYTHONPATH=$(CURDIR)/notebooks$${PYTHONPATH:+:$$PYTHONPATH} $(PY) -m pytest -q -p no:cacheprovider --nbval-lax --nbval-current-env \
	  --nbval-sanitize-with tests/nbval-sanitize.cfg results/notebooks/$*.ipynb > build/nbval/$*.log 2>&1 \
	  || { echo "nbval FAILED  $* (log: build/nbval/$*.log)"; tail -n 40 build/nbval/$*.log; exit 1; }; \
	printf "nbval ok %-28s %6.1f s  %s\n" "$*" "$(ELAPSED)" \
	  "$$(tail -n 1 build/nbval/$*.log | tr -d '=')"

# The package outside the clone: a new venv from the lock, `pip install .` (not editable), then the
# README's checked example run from a folder outside the clone (tools/readme_example.py).
install-check: ## pip install . (not editable) into a new venv from the lock and run the README's example outside the clone
	@test -f "$(LOCK)" || { echo "make: no lock for $(PYTAG)"; exit 2; }
	@dir=$$(mktemp -d); trap 'rm -rf $$dir' EXIT; \
	$(PYTHON) -m venv $$dir/venv && \
	$$dir/venv/bin/pip install --quiet --require-hashes --no-deps -r $(LOCK) && \
	$$dir/venv/bin/pip install --quiet --no-deps --no-build-isolation . && \
	cd $$dir && NUMBA_CACHE_DIR=$$dir/numba $$dir/venv/bin/python $(CURDIR)/tools/readme_example.py $(CURDIR)/README.md

unit: $(STAMP) ## Unit tests only
	$(PY) -m pytest -q tests

bench: $(STAMP) ## Speed and memory of the solver against the compiled loops of shared/bench, of sweeps at scale, and one FFT length of the diagnosis; writes docs/performance.md's table
	@mkdir -p build
	{ $(PY) bench/bench_solver.py && $(PY) bench/bench_sweep.py && $(PY) bench/bench_diagnosis.py && $(PY) bench/bench_sim2real.py; } | tee build/bench.txt
	$(PY) tools/write_bench.py build/bench.txt

# The labelled synthetic fault data set (notebooks/studies/dataset.py, notebook 16): signals as Zarr, features
# and labels as Parquet, a data card with the command and the checksum. Resumes an unfinished store;
# refuses a folder holding another data set. WORKERS=0 runs in this process.
DATASET ?= build/dataset/synthetic
CASES ?= 4096
SEED ?= 0
WORKERS ?= $(JOBS)
dataset: $(STAMP) ## The labelled synthetic fault data set in $(DATASET) (CASES=4096 SEED=0 WORKERS=<cores>; DATACARD.md inside)
	PYTHONPATH=notebooks $(PY) -m studies.dataset --out $(DATASET) --cases $(CASES) --seed $(SEED) --workers $(WORKERS)

# Notebook 18's training set (notebooks/studies/sim2real.py): two stores of simulated cases and their
# classifier features under data/cache/sim2real, with DATACARD.md; notebook 18 makes it if it is missing.
dataset-sim2real: $(STAMP) ## Notebook 18's simulated training set in data/cache/sim2real (CASES_PER_RIG=1024; DATACARD.md inside)
	PYTHONPATH=notebooks $(PY) -m studies.sim2real --cases $(CASES_PER_RIG) --seed $(SEED) --workers $(JOBS)
CASES_PER_RIG ?= 1024

# make lock: every lock from requirements.in with uv, which resolves for another Python and platform
# than the one it runs on. One line per target: <lock file> <python version> <uv platform>. uv starts
# from each target's current lock, so a new requirement adds its packages without moving the other pins
# (delete a lock to re-resolve it from scratch).
UV_VERSION := 0.13.14
LOCK_TARGETS := environment.lock:3.11:x86_64-manylinux_2_28 \
  locks/py3.12-linux-x86_64.lock:3.12:x86_64-manylinux_2_28 locks/py3.13-linux-x86_64.lock:3.13:x86_64-manylinux_2_28 \
  locks/py3.11-macos-arm64.lock:3.11:aarch64-apple-darwin locks/py3.12-macos-arm64.lock:3.12:aarch64-apple-darwin \
  locks/py3.13-macos-arm64.lock:3.13:aarch64-apple-darwin

lock: ## Recompile every lock (3.11-3.13, Linux x86_64 and macOS arm64) from requirements.in (needs PyPI)
	$(PYTHON) -m venv build/locktools
	build/locktools/bin/pip install --quiet uv==$(UV_VERSION)
	@mkdir -p locks
	@for t in $(LOCK_TARGETS); do \
	  f=$${t%%:*}; rest=$${t#*:}; v=$${rest%%:*}; plat=$${rest#*:}; \
	  if [ -f $$f ]; then cp $$f build/lock.new; else rm -f build/lock.new; fi; \
	  build/locktools/bin/uv pip compile --quiet --generate-hashes --no-header --python-version $$v \
	    --python-platform $$plat --override requirements-overrides.txt -o build/lock.new requirements.in || exit 1; \
	  { printf '%s\n' \
	    "# $$f: every package of the repository pinned and hash-checked." \
	    "# Target: CPython $$v on $$plat. Generated by make lock (uv $(UV_VERSION) pip compile --generate-hashes)" \
	    "# from requirements.in (overrides: requirements-overrides.txt). Install: pip install --require-hashes --no-deps -r $$f" '#'; \
	    cat build/lock.new; } > $$f; \
	  echo "wrote $$f (CPython $$v, $$plat)"; \
	done
	@echo "locks rewritten: review the diff, then run make test"

lint: $(STAMP) ## ruff check and format over src, tests, bench, tools and the notebooks; lint-imports: the package's layers (pyproject.toml)
	$(BIN)/ruff check src tests bench tools notebooks
	$(BIN)/ruff format --check src tests bench tools notebooks
	$(BIN)/lint-imports --no-cache

clean: ## Remove build outputs and the venv (committed results/ stay)
	rm -rf build $(VENV) .pytest_cache src/*.egg-info
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
