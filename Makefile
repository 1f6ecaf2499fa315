# Two commands do all the set-up on a fresh machine:
#   make serve   installs everything (venv, pinned dependencies, the compiled model) and serves
#                on http://127.0.0.1:8000
#   make test    installs everything and runs the whole test suite (lint, types, tests)
VENV ?= .venv
BIN := $(VENV)/bin
PIP_FLAGS ?= -q --disable-pip-version-check

.PHONY: install serve test lint native generate bench clean sanitize portable

$(BIN)/python:
	"$$(scripts/find-python.sh)" -m venv $(VENV)

$(VENV)/.installed: $(BIN)/python pyproject.toml constraints.txt
	$(BIN)/python -m pip install $(PIP_FLAGS) --upgrade "pip==26.3"
	$(BIN)/python -m pip install $(PIP_FLAGS) -c constraints.txt -e ".[test,build]"
	touch $@

native: $(VENV)/.installed
	$(BIN)/python -m model.native.build

install: native

serve: install
	$(BIN)/python -m app

generate: $(VENV)/.installed
	$(BIN)/python -m model.derivation

lint: install
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy model app api_tests benchmarks
	$(BIN)/lint-imports

test: lint
	$(BIN)/python -m pytest -q

sanitize: install
	PYTHON=$(abspath $(BIN)/python) bash .ci/sanitize

portable: install
	PYTHON=$(abspath $(BIN)/python) bash .ci/portable

bench: install
	$(BIN)/python -m benchmarks.bench_simulation
	$(BIN)/python -m benchmarks.bench_search
	$(BIN)/python -m benchmarks.bench_dask_chart

clean:
	rm -rf $(VENV) build model/native/_crane*.so
