# The two commands of the README: `make run` (the main job) and `make test` (the suite).
# Both bootstrap a local .venv from the package registries (requirements.txt) by themselves.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.cpg_ros-installed

.PHONY: run test lint venv clean

venv: $(STAMP)

$(STAMP): requirements.txt setup.py setup.cfg package.xml Makefile
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	# gymnasium only for its ant.xml (the gym_ant profile): without its dependencies
	$(BIN)/python -m pip install --quiet --no-deps gymnasium==1.4.0
	# the URDF parser (cpg profile --urdf): without its lxml, which it does not import
	$(BIN)/python -m pip install --quiet --no-deps urdf-parser-py==0.0.4
	$(BIN)/python -m pip install --quiet --no-deps -e .
	touch $(STAMP)

lint: $(STAMP)
	$(BIN)/flake8 cpg_ros test setup.py $(wildcard bench)

test: $(STAMP) lint
	$(BIN)/python -m pytest -q test

# cpg_node (defaults: quadruped walk) and cpg_monitor together; `cpg watch` prints a line a
# second: the node's gait and rate, the monitor's gait, frequency and phases. Ctrl-C stops
# all three; RUN_LINES=N stops after N lines.
RUN_LINES ?= 0
run: $(STAMP)
	@trap 'kill $$node $$mon 2>/dev/null; wait' EXIT INT TERM; \
	$(BIN)/cpg_node & node=$$!; \
	$(BIN)/cpg_monitor & mon=$$!; \
	$(BIN)/cpg watch --count $(RUN_LINES)

clean:
	rm -rf $(VENV) build install log *.egg-info
