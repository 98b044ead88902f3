# hinfgen: one documented verb per artefact. `make help` lists them.
#
#   make                 set up, design every arm, generate the Rust crate, build it
#   make ARM=design/arms/x.toml   the same for one arm only
#   make test            every test: Python (pytest, ruff) and Rust (cargo test, clippy), freshness
#   make check           fail if the committed IR or generated code is stale
#   make review          review changed snapshots (cargo insta review)

SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := all
.DELETE_ON_ERROR:

PYTHON_BOOT ?= python3
VENV := .venv
PY := $(VENV)/bin/python
CARGO ?= cargo
ARM ?=
ARMS := $(if $(ARM),$(ARM),$(sort $(wildcard design/arms/*.toml)))
IR := $(patsubst design/arms/%.toml,design/ir/%.json,$(ARMS))
DESIGN_SRC := $(wildcard design/*.py)
BENCH_ARMS := $(sort $(wildcard bench/arms/*.toml))
BENCH_IR := $(patsubst bench/arms/%.toml,bench/ir/%.json,$(BENCH_ARMS))
CODEGEN_SRC := $(wildcard codegen/src/*.rs codegen/templates/*) codegen/Cargo.toml

.PHONY: all help venv design generate fixtures op-table build summary study bench bench-scipy bench-generate bench-report scaling bench-callgrind test test-python test-rust lint check review clean

all: study ## design, generate, build, and run the paper's study into report/ (the default)
	@echo "hinfgen: generated crate is up to date for: $(notdir $(basename $(ARMS))); report in report/report.md"

summary: $(VENV)/.installed ## print the paper arm's P, certificate and op counts from its IR
	@$(PY) -m design summary design/ir/paper_2link.json

study: build ## the main job: the paper's study (Table 1, Figures 1-10, the H-inf battery) into report/
	@$(PY) -m design summary design/ir/paper_2link.json
	./target/release/hinfgen study design/studies/paper.toml --out report

help: ## list the verbs
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | expand -t 16

venv: $(VENV)/.installed ## the Python environment with pinned casadi, numpy, scipy

$(VENV)/.installed: design/requirements.txt
	$(PYTHON_BOOT) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r design/requirements.txt
	touch $@

design: $(IR) ## derive the IR (design/ir/<arm>.json) of every arm, or of ARM

# The derivation prints P and the op counts of every function.
design/ir/%.json: design/arms/%.toml $(DESIGN_SRC) $(VENV)/.installed
	$(PY) -m design build $<

generate: generated/src/lib.rs ## render the IR into generated/ (askama + prettyplease)

generated/src/lib.rs: $(IR) $(wildcard design/ir/*.json) $(CODEGEN_SRC)
	$(CARGO) run --quiet --release -p hinfgen-codegen -- --ir design/ir --out generated
	@touch $@

fixtures: $(VENV)/.installed ## regenerate codegen's printer-coverage test fixture
	$(PY) -m design fixture --out codegen/tests/fixtures
	$(CARGO) run --quiet --release -p hinfgen-codegen -- --module codegen/tests/fixtures/printer_coverage.json \
	  > codegen/tests/fixtures/printer_coverage.rs.tmp
	mv codegen/tests/fixtures/printer_coverage.rs.tmp codegen/tests/fixtures/printer_coverage.rs

op-table: $(VENV)/.installed ## op counts and derive times of the shipped arms and of n = 2..8 (Markdown)
	$(PY) -m design.optable

bench-generate: bench/generated/src/lib.rs bench/casadi_c/registry.c ## the benchmark arms' IR, Rust and CasADi C

bench/ir/%.json: bench/arms/%.toml $(DESIGN_SRC) $(VENV)/.installed
	$(PY) -m design build --quiet --no-reference --out bench/ir $<

bench/generated/src/lib.rs: $(BENCH_IR) $(CODEGEN_SRC)
	$(CARGO) run --quiet --release -p hinfgen-codegen -- --ir bench/ir --out bench/generated \
	  --crate-name hinfgen-bench-arms --arm-dir bench/arms
	@touch $@

bench/casadi_c/registry.c: design/arms/paper_2link.toml $(BENCH_ARMS) $(DESIGN_SRC) $(VENV)/.installed
	$(PY) -m design cgen design/arms/paper_2link.toml $(BENCH_ARMS) --out bench/casadi_c

bench: generate bench-generate ## criterion: generated Rust vs CasADi C per function and n, and the simulator
	$(CARGO) bench -p hinfgen-bench --bench functions
	$(CARGO) bench -p hinfgen --bench simulator

bench-callgrind: bench-generate $(VENV)/.installed ## instructions per call, Rust vs CasADi C (valgrind), into the README
	$(CARGO) build --release -p hinfgen-bench --bin callgrind_driver
	$(PY) -m design.bench_callgrind

scaling: build ## scaling study n = 2..12: derive/compile time, IR size, ops, LOC, ns per call -> docs/
	$(PY) -m design.scaling

bench-report: $(VENV)/.installed ## write the last `make bench` results into the README's table
	$(PY) -m design.bench_report

bench-scipy: build ## one-off: the paper run in Rust against SciPy solve_ivp with CasADi in Python
	$(PY) -m design.bench_scipy

build: generate ## build the workspace
	$(CARGO) build --release --workspace

test: test-python test-rust lint check ## every test, Python and Rust

test-python: $(VENV)/.installed ## pytest for design/
	$(PY) -m pytest -q design/tests

test-rust: ## cargo test for the workspace (snapshots are never written here)
	INSTA_UPDATE=no $(CARGO) test --workspace --release

lint: $(VENV)/.installed ## ruff, and clippy with -D warnings
	$(VENV)/bin/ruff check design
	$(CARGO) clippy --workspace --all-targets --release -- -D warnings

check: $(VENV)/.installed ## fail if the committed IR or generated code is stale
	@$(PY) -m design build --check --quiet $(sort $(wildcard design/arms/*.toml)) \
	  || { echo "make check: design/ir is stale: run \`make design\` and commit design/ir"; exit 1; }
	@$(CARGO) run --quiet --release -p hinfgen-codegen -- --ir design/ir --out generated --check \
	  || { echo "make check: generated/ is stale: run \`make generate\` and commit generated/"; exit 1; }
	@$(PY) -m design build --check --quiet --no-reference --out bench/ir $(BENCH_ARMS) \
	  || { echo "make check: bench/ir is stale: run \`make bench-generate\` and commit bench/"; exit 1; }
	@$(PY) -m design cgen --check design/arms/paper_2link.toml $(BENCH_ARMS) --out bench/casadi_c \
	  || { echo "make check: bench/casadi_c is stale: run \`make bench-generate\` and commit bench/"; exit 1; }
	@$(CARGO) run --quiet --release -p hinfgen-codegen -- --ir bench/ir --out bench/generated --check \
	  --crate-name hinfgen-bench-arms --arm-dir bench/arms \
	  || { echo "make check: bench/generated is stale: run \`make bench-generate\` and commit bench/"; exit 1; }
	@echo "make check: design/ir and generated/ are fresh"

review: ## review changed insta snapshots
	@command -v cargo-insta >/dev/null || $(CARGO) install --locked cargo-insta
	$(CARGO) insta review

clean: ## remove build products (not the committed IR or generated code)
	rm -rf target $(VENV)
