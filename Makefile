# hybridnav: one-command set-up, test, demo.  See README.md.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
DEPS_STAMP := $(VENV)/.hybridnav-deps
MSGS_STAMP := $(VENV)/.hybridnav-msgs
MSG_SOURCES := $(shell find msgs -type f)
# Quiet OMPL/DDS and keep every run on loopback.
export ROS_AUTOMATIC_DISCOVERY_RANGE := LOCALHOST

.PHONY: setup test unit integration lint demo bench reproduce reproduce-quick clean

setup: $(MSGS_STAMP)

$(DEPS_STAMP): pyproject.toml scripts/fix_ros_cmake.py
	@test -x $(VPY) || $(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install --quiet -e '.[dev]'
	$(VPY) scripts/fix_ros_cmake.py $(VENV)
	@touch $@

$(MSGS_STAMP): $(DEPS_STAMP) $(MSG_SOURCES) scripts/build_msgs.sh
	bash scripts/build_msgs.sh $(VENV)
	@touch $@

test: setup
	$(VPY) -m pytest tests --durations=25

unit: setup
	$(VPY) -m pytest tests/unit

integration: setup
	$(VPY) -m pytest tests/integration

lint: setup
	$(VENV)/bin/ruff check src nodes scripts tests
	$(VENV)/bin/ruff format --check src nodes scripts tests

DEMO_OUT := runs/demo
demo: setup
	rm -rf $(DEMO_OUT)
	$(VPY) scripts/launch.py navigate --world worlds/dynamic_8x8.yaml --episodes 5 --seed 0 \
	  --policy models/td3_rrt_worlds.pt --planner rrt \
	  --record $(DEMO_OUT)/bag --summary $(DEMO_OUT)/summary.json
	$(VPY) scripts/plot_bag.py $(DEMO_OUT)/bag -o $(DEMO_OUT)/demo.png
	@echo "demo: bag $(DEMO_OUT)/bag, drawing $(DEMO_OUT)/demo.png, summary $(DEMO_OUT)/summary.json"

bench: setup
	@for b in scripts/bench_*.py; do echo "== $$b"; $(VPY) $$b || exit 1; done
	$(VPY) scripts/report_benchmarks.py

# the paper's Tables 1-3 and Figures 5-9 (scripts/reproduce.py; resumable: run it again)
reproduce: setup
	$(VPY) scripts/reproduce.py $(REPRODUCE_ARGS)
reproduce-quick: setup
	$(VPY) scripts/reproduce.py --quick $(REPRODUCE_ARGS)

clean:
	rm -rf build $(VENV)
