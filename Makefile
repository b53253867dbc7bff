# steerid: every target installs into a local virtual environment first (.venv).
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
OUT ?= demo-out

.PHONY: install demo test scorecards check lint fuzz bench example reference clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	$(BIN)/python -m steerid.models.warm
	$(BIN)/python -m steerid.bench.sim
	touch $(STAMP)

install: $(STAMP)

## demo: run every steerid command in pipeline order on recordings/example and summarise
demo: $(STAMP)
	$(BIN)/python -m steerid.demo recordings/example $(OUT)

## test: the test suite (CI) but the scorecards, on both cores, each file's tests in one worker (one steerid thread
## each: the workers fill the cores); under 8 min on 2 cores
test: $(STAMP)
	STEERID_THREADS=1 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(BIN)/python -m pytest -q -n 2 --dist loadfile -m "not scorecard"

## scorecards: the end-to-end scorecards and long tests (marked scorecard; CI runs them after make test), about 20 min
scorecards: $(STAMP)
	STEERID_THREADS=1 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(BIN)/python -m pytest -q -n 2 --dist loadfile -m scorecard

## check: the fast inner loop: every module, the tests under 4 s (not slow, not scorecard), under 90 s on 2 cores
check: $(STAMP)
	STEERID_THREADS=1 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(BIN)/python -m pytest -q -m "not slow and not scorecard" -n 2

## lint: ruff's lint (pyflakes, pycodestyle at 120 columns) and its formatter's check, as CI runs them
lint: $(STAMP)
	$(BIN)/ruff check steerid tests benchmarks
	$(BIN)/ruff format --check steerid tests benchmarks

## fuzz: the long hostile-input campaign: 20,000 mutated sets and YAML inputs (make test runs 1,000)
fuzz: $(STAMP)
	HYPOTHESIS_PROFILE=explore STEERID_FUZZ_CASES=$${STEERID_FUZZ_CASES:-20000} STEERID_FUZZ_EXAMPLES=$${STEERID_FUZZ_EXAMPLES:-10} \
	  $(BIN)/python -m pytest -q -s tests/test_fuzz.py

## bench: performance figures (never part of the tests)
bench: $(STAMP)
	$(BIN)/python benchmarks/run.py

## example: regenerate recordings/example and recordings/bench-example from configs/ (deterministic, seeded)
example: $(STAMP)
	$(BIN)/steerid simulate --model configs/example-model.yaml --plan configs/example-plan.yaml --out recordings/example
	$(BIN)/steerid simulate --plan configs/bench-plan.yaml --out recordings/bench-example

## reference: rewrite tests/reference_outputs from the shipped sets (a deliberate change of an answer only) and
## record the machine and libraries in tests/reference_outputs/ENVIRONMENT.md; REF=DIR writes elsewhere
reference: $(STAMP)
	$(BIN)/python tests/regenerate_reference.py $(REF)

clean:
	rm -rf $(VENV) $(OUT) .pytest_cache
