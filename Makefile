# rotpend: every target bootstraps a local .venv on a fresh machine (Python 3.11, pip, gcc).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
OUT    ?= paper-out

.PHONY: all venv run test regenerate check-generated bench clean-cache clean

all: test

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev,plot,progress,dask]"
	touch $(STAMP)

venv: $(STAMP)

## The main job: reproduce the paper's results with figures into $(OUT)/.
run: $(STAMP)
	$(PY) -m rotpend paper --out $(OUT)

## The test suite (includes the regenerate-and-diff check of generated/).
test: $(STAMP) check-generated
	$(PY) -m pytest -q

## Re-derive the equations with SymPy and rewrite generated/ (commit the result).
regenerate: $(STAMP)
	$(PY) -m derive --out generated

## Regenerate into a temporary folder and diff against the committed generated/.
check-generated: $(STAMP)
	$(PY) -m derive --check generated

bench: $(STAMP)
	$(PY) benchmarks/run_all.py

## Numba caches only notice changes to a function's own file; clear them after editing rotpend/.
clean-cache:
	find . -path ./$(VENV) -prune -o \( -name '*.nbi' -o -name '*.nbc' \) -print -exec rm -f {} +

clean: clean-cache
	rm -rf $(VENV) build *.egg-info $(OUT)
