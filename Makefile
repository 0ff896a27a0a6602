# The two commands of the README: `make run` (the main job) and `make test` (the suite).
# Both bootstrap a local .venv from the package registries (requirements.txt) by themselves.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.cpg_ros-installed

.PHONY: run test lint venv clean

venv: $(STAMP)

$(STAMP): requirements.txt setup.py setup.cfg package.xml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps -e .
	touch $(STAMP)

lint: $(STAMP)
	$(BIN)/flake8 cpg_ros test setup.py $(wildcard bench)

test: $(STAMP) lint
	$(BIN)/python -m pytest -q test

run: $(STAMP)
	$(BIN)/cpg simulate --gait walk

clean:
	rm -rf $(VENV) build install log *.egg-info
