# relnav: `make demo` runs the main job, `make test` runs every test.
# Both install what is missing (SWI-Prolog from Debian's swi-prolog-nox, a
# .venv with the package) and are idempotent.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.relnav-installed
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: demo test deps swipl bench clean reproduce fuzz

# The editable install leaves relnav's own modules uncompiled; with
# PYTHONDONTWRITEBYTECODE set, every relnav process would compile them again.
deps: swipl $(STAMP)
	@$(PY) -m compileall -q relnav bridge experiments prolog >/dev/null

swipl:
	@command -v swipl >/dev/null 2>&1 || { \
	  echo "installing SWI-Prolog (swi-prolog-nox)"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq swi-prolog-nox; }

$(STAMP): pyproject.toml
	@$(PYTHON) -m venv --help >/dev/null 2>&1 || { \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq python3-venv; }
	@[ -x $(PY) ] || $(PYTHON) -m venv $(VENV)
	@echo "installing relnav and its extras into $(VENV) (a minute or two the first time)"
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test,sim,gym]'
	@touch $(STAMP)

demo: deps
	$(VENV)/bin/relnav demo

test: deps
	$(PY) -m pytest

# The long fuzz campaign over every input kind the CLI reads (tests/fuzz): prints
# a table per kind and fails unless every error is clear and nothing crashed,
# hung or printed a traceback.  FUZZ_CASES, FUZZ_SEED, FUZZ_JOBS override.
FUZZ_CASES ?= 10000
FUZZ_SEED  ?= 0
FUZZ_JOBS  ?= 2
fuzz: deps
	nice $(PY) -m tests.fuzz --cases $(FUZZ_CASES) --seed $(FUZZ_SEED) --jobs $(FUZZ_JOBS)

# Every benchmark runs, whatever an earlier one printed; the exit status says
# whether every target was met.
bench: deps
	$(PY) -m pip install -q -e '.[bench]'
	@failed=""; for b in bench/bench_*.py; do echo "== $$b"; $(PY) $$b || failed="$$failed $$b"; done; \
	if [ -n "$$failed" ]; then echo "== a target is not met in:$$failed"; exit 1; fi

reproduce: deps
	$(VENV)/bin/relnav reproduce all --out results

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache
