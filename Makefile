# hinfgen: one documented verb per artefact. `make help` lists them.
#
#   make                          set up, design every arm, generate the Rust crate, run the paper's study
#   make ARM=design/arms/x.toml   iterate on one arm: derive it, generate, compile and test just that arm
#   make python                   build the Python extension `hinfgen` into .venv (part of `make`)
#   make test                     every test and gate: pytest, cargo test, fmt, ruff, mypy, clippy, freshness
#   make check                    fail if the committed IR or generated code is stale
#   make review                   review changed snapshots (cargo insta review)

SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := all
.DELETE_ON_ERROR:
MAKEFLAGS += --no-print-directory

PYTHON_BOOT ?= python3
VENV := .venv
PY := $(VENV)/bin/python
CARGO ?= cargo
ARM ?=
ALL_ARMS := $(sort $(wildcard design/arms/*.toml))
ifneq ($(ARM),)
ifneq ($(filter-out design/arms/%.toml,$(ARM)),)
$(error ARM=$(ARM): arm files live in design/arms/<name>.toml)
endif
ifneq ($(words $(ARM)),$(words $(wildcard $(ARM))))
$(error ARM=$(ARM): no such file; the arms are $(ALL_ARMS))
endif
endif
ARMS := $(if $(ARM),$(ARM),$(ALL_ARMS))
ARM_NAMES := $(notdir $(basename $(ARMS)))
IR := $(patsubst design/arms/%.toml,design/ir/%.json,$(ARMS))
ALL_IR := $(patsubst design/arms/%.toml,design/ir/%.json,$(ALL_ARMS))
# Exactly the files an arm's IR is derived from (tools/ and the fixture generator are not).
DESIGN_SRC := $(addprefix design/,__init__.py __main__.py commit.py config.py control.py dynamics.py facts.py facts.toml \
  f32_error.py functions.py guard.py hinf.py ir.py jsonrecord.py measured.py model.py progress.py realtime.py reference.py report.py sampling.py ssa.py bounds.py urdf.py) $(wildcard design/spatial/*.py)
CODEGEN_SRC := $(wildcard codegen/src/*.rs codegen/src/*/*.rs codegen/templates/*) codegen/Cargo.toml design/facts.toml
CODEGEN := target/release/hinfgen-codegen
GEN_STAMP := target/stamps/generated
HINFGEN := target/release/hinfgen
DEFAULT_STUDY := design/studies/paper.toml
STUDY ?= $(DEFAULT_STUDY)
STUDIES := $(sort $(wildcard design/studies/*.toml))
# The string a TOML file gives a top-level key ($(call toml_string,FILE,KEY)); the arm a study
# file names, and where `make study` writes its report.
toml_string = $(shell sed -n 's/^$(2) *= *"\(.*\)".*/\1/p' $(1))
arm_of = $(call toml_string,$(1),arm)
STUDY_ARM := $(call arm_of,$(STUDY))
STUDY_OUT := $(if $(filter $(DEFAULT_STUDY),$(STUDY)),report,reports/$(notdir $(basename $(STUDY))))
MODEL_STAMP := target/stamps/models
# What the hinfgen binary is compiled from, besides the generated crate.
RUNTIME_SRC := $(shell find src runtime core check -name '*.rs' -o -name '*.md' -o -name Cargo.toml) Cargo.toml Cargo.lock
# rustfmt covers the hand-written crates; generated/ and the codegen fixture are formatted by
# codegen (prettyplease), and bench/ is a workspace of its own.
HAND_WRITTEN_CRATES := -p hinfgen -p hinfgen-cli -p hinfgen-sim -p hinfgen-study -p hinfgen-report -p hinfgen-core -p hinfgen-check \
  -p hinfgen-codegen -p hinfgen-python
BENCH_RS := $(wildcard bench/build.rs bench/src/*.rs bench/src/bin/*.rs bench/benches/*.rs bench/tests/*.rs bench/pinocchio/rust/build.rs bench/pinocchio/rust/src/*.rs)
EMBEDDED_RS := embedded/build.rs embedded/src/main.rs
comma := ,
empty :=
space := $(empty) $(empty)

# Benchmark inputs are derived on demand into an ignored folder, never committed.
BENCH := target/bench
BENCH_NS := 2 3 4 5 6 7 8 9 10 11 12
# Random arms of the sweep in `make test` (seed, links), and of `make sweep` (n = 2..10).
SWEEP_SEED ?= 7
SWEEP_NS ?= 2 5 8

.PHONY: FORCE all help venv design generate iterate fixtures op-table mdh-table build python summary study studies bench bench-generate bench-pinocchio bench-python \
  bench-test bench-scipy bench-report loop-timing scaling bench-callgrind sweep ray bench-sweep bench-cluster test test-python test-rust test-sweep test-docs test-layers lint \
  check review clean FORCE ffi test-ffi cpp-loop realtime f32-error embedded embedded-tools

all: $(if $(ARM),iterate,study ffi python) ## design, generate, build, run the paper's study, build the C ABI and the Python extension (with ARM=: `make iterate`)

help: ## list the verbs
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | expand -t 18

venv: $(VENV)/.installed ## the Python environment: design/ installed editable with pinned casadi, numpy, scipy

$(VENV)/.installed: pyproject.toml
	$(PYTHON_BOOT) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[dev]'
	touch $@

# A URDF arm is derived from its URDF too: its IR depends on the file its `urdf = "..."` names
# (when it exists: a missing URDF is design/'s error to report, naming the arm file).
urdf_of = $(call toml_string,$(1),urdf)
$(foreach a,$(ALL_ARMS),$(if $(call urdf_of,$(a)),$(eval design/ir/$(notdir $(basename $(a))).json: \
  $(wildcard $(dir $(a))$(call urdf_of,$(a))))))

design: $(IR) ## derive the IR (design/ir/<arm>.json, .reference.json, .report.md, .sha256) of every arm, or of ARM

# One derivation writes all four files of an arm as one set (a grouped pattern rule). They are
# committed, and a rejected arm file leaves them as they were: never delete them on an error.
.PRECIOUS: design/ir/%.json design/ir/%.reference.json design/ir/%.report.md design/ir/%.sha256
design/ir/%.json design/ir/%.reference.json design/ir/%.report.md design/ir/%.sha256: design/arms/%.toml $(DESIGN_SRC) | $(VENV)/.installed
	$(PY) -m design build $<

$(CODEGEN): $(CODEGEN_SRC)
	$(CARGO) build --quiet --release -p hinfgen-codegen
	@touch $@

generate: $(GEN_STAMP) ## render the IR into generated/ (askama + prettyplease); unchanged files are not rewritten

# A stamp, not generated/src/lib.rs: codegen leaves unchanged files alone, so that cargo
# recompiles only what changed. With ARM=, only that arm's IR is brought up to date first. The
# directory is a prerequisite too, so removing an arm's IR removes its module.
$(GEN_STAMP): $(IR) $(CODEGEN) design/ir
	$(CODEGEN) --ir design/ir --out generated --entries runtime/entries --ffi-out ffi
	@mkdir -p $(@D) && touch $@

# Compile and test only the arms of ARM: the generated crate is built with just their features.
iterate: generate ## with ARM=: compile that arm alone and run its cross-check and physics tests
	@[ -n "$(ARM)" ] || { echo "make iterate: name the arm: make ARM=design/arms/<arm>.toml"; exit 2; }
	$(CARGO) test --quiet --release -p hinfgen-check --test arms --no-default-features \
	  --features $(subst $(space),$(comma),$(addprefix hinfgen-generated/,$(ARM_NAMES)))

build: generate ## build the simulator and study runner (the hinfgen binary)
	$(CARGO) build --release -p hinfgen

# The hinfgen binary depends on the arms' models, not on their designs: the laws take the
# design as data and hinfgen reads it from the IR, so a changed [controller] or [hinf] needs a
# derivation and no compile (hinfgen refuses an IR whose model is not the compiled one). The
# stamp lists every arm's model hash and is rewritten only when one changes; generated/ is
# written first (order-only), and its changed design constants alone start no compile.
$(MODEL_STAMP): $(ALL_IR)
	@mkdir -p $(@D)
	@grep -H '"model_hash"' $(ALL_IR) > $@.tmp
	@if cmp -s $@.tmp $@; then rm $@.tmp; else mv $@.tmp $@; fi

$(HINFGEN): $(MODEL_STAMP) $(RUNTIME_SRC) | $(GEN_STAMP)
	$(CARGO) build --release -p hinfgen
	@touch $@

# The Python extension `hinfgen` (python/: PyO3 and rust-numpy), built by maturin into .venv
# with the pins of pyproject.toml. It embeds the generated crate whole (its design constants
# are the laws' defaults), so it is rebuilt when generated/ is regenerated or the runtime or
# the crate changes; the stamp makes a second `make` do nothing.
PYTHON_EXT := $(VENV)/.hinfgen-python
PYTHON_EXT_SRC := $(wildcard python/src/*.rs) python/Cargo.toml python/pyproject.toml python/hinfgen.pyi
$(PYTHON_EXT): $(GEN_STAMP) $(RUNTIME_SRC) $(PYTHON_EXT_SRC) | $(VENV)/.installed
	PYO3_BUILD_EXTENSION_MODULE=1 VIRTUAL_ENV=$(CURDIR)/$(VENV) $(VENV)/bin/maturin develop --release --quiet \
	  -m python/Cargo.toml
	@touch $@

python: $(PYTHON_EXT) ## build the Python extension `hinfgen` into .venv (maturin, PyO3): `import hinfgen`

study: ## the main job: run STUDY (default the paper's: Table 1, Figures, the H-inf battery) into report/ (other studies: reports/<study>/), when an input changed
	@[ -f "$(STUDY)" ] || { echo "make study: STUDY=$(STUDY): no such file; the studies are $(STUDIES)"; exit 2; }
	@$(MAKE) $(HINFGEN)
	@$(MAKE) $(STUDY_OUT)/.done

# A study's report depends on the study file, its notes, its arm's IR (the design it runs) and
# the binary.
report/.done: $(HINFGEN) $(STUDY) $(wildcard $(STUDY:.toml=.notes.md)) design/ir/$(STUDY_ARM).json
	@$(PY) -m design summary design/ir/paper_2link.json
	$(HINFGEN) study $(STUDY) --out report
	@touch $@

studies: $(HINFGEN) ## every study of design/studies (the robustness sweep, the URDF arms, ...) into reports/<study>/
	@$(MAKE) $(patsubst design/studies/%.toml,reports/%/.done,$(filter-out $(DEFAULT_STUDY),$(STUDIES)))

.SECONDEXPANSION:
reports/%/.done: design/studies/%.toml $$(wildcard design/studies/$$*.notes.md) \
  design/ir/$$(call arm_of,design/studies/$$*.toml).json $(HINFGEN)
	$(HINFGEN) study $< --out reports/$*
	@touch $@

summary: | $(VENV)/.installed ## print the paper arm's P, certificate and op counts from its IR
	@$(PY) -m design summary design/ir/paper_2link.json

fixtures: | $(VENV)/.installed ## regenerate codegen's printer-coverage test fixture
	$(PY) -m design fixture --out codegen/tests/fixtures
	$(MAKE) $(CODEGEN)
	$(CODEGEN) --module codegen/tests/fixtures/printer_coverage.json --regenerate "make fixtures" \
	  > codegen/tests/fixtures/printer_coverage.rs.tmp
	mv codegen/tests/fixtures/printer_coverage.rs.tmp codegen/tests/fixtures/printer_coverage.rs

op-table: | $(VENV)/.installed ## op counts and derive times of the shipped arms and of n = 2..8, into docs/op-counts.md
	$(PY) -m tools.optable

mdh-table: | $(VENV)/.installed ## op counts of the joint-space functions in URDF frames and in MDH frames, per chain (shipped arms, test robots, example-robot-data chains, PUMA 560), into docs/mdh.md
	$(PY) -m tools.mdh_ops

# ---------------------------------------------------------------------------------------------
# The C ABI: the hinfgen-ffi crate (ffi/src) and its headers (ffi/include) are rendered by codegen
# with generated/; cargo builds the static and the shared library into target/release.

FFI_LIB := target/release/libhinfgen_ffi.a
FFI_STAMP := target/stamps/ffi
FFI_OUT := target/ffi-tests
FFI_CC := gcc
FFI_CXX := g++
FFI_WARN := -Wall -Wextra -Werror -pedantic
FFI_LIBS := $(FFI_LIB) -lm -lpthread -ldl

ffi: $(FFI_STAMP) ## the C ABI: target/release/libhinfgen_ffi.a and .so, headers hinfgen.h (C) and hinfgen.hpp (C++17) in ffi/include

$(FFI_STAMP): $(GEN_STAMP) $(wildcard ffi/src/*.rs generated/src/*.rs generated/base/src/*.rs generated/arms/*/src/lib.rs generated/arms/*/Cargo.toml) ffi/Cargo.toml generated/Cargo.toml Cargo.lock
	$(CARGO) build --release -p hinfgen-ffi
	@mkdir -p $(@D) && touch $@

$(FFI_OUT)/cpp_loop: examples/cpp_loop/main.cpp $(FFI_STAMP)
	@mkdir -p $(@D)
	$(FFI_CXX) -std=c++17 -O2 $(FFI_WARN) -Iffi/include $< $(FFI_LIBS) -o $@

test-ffi: $(FFI_STAMP) $(FFI_OUT)/cpp_loop | $(VENV)/.installed ## the C ABI from C and C++ (gcc, g++): headers under -Werror -pedantic, every function against CasADi, no allocation in 10^6 updates, a short 1 kHz loop
	$(FFI_CC) -std=c11 $(FFI_WARN) -fsyntax-only -x c ffi/include/hinfgen.h
	$(FFI_CXX) -std=c++17 $(FFI_WARN) -fsyntax-only -x c++ ffi/include/hinfgen.h
	$(FFI_CXX) -std=c++17 $(FFI_WARN) -fsyntax-only -x c++ ffi/include/hinfgen.hpp
	$(PY) -m tools.ffi_tests --out $(FFI_OUT)
	$(FFI_CC) -std=c11 -O1 $(FFI_WARN) -Iffi/include -Iffi/tests $(FFI_OUT)/reference_c.c $(FFI_LIBS) -o $(FFI_OUT)/reference_c
	$(FFI_OUT)/reference_c
	$(FFI_CXX) -std=c++17 -O1 $(FFI_WARN) -Iffi/include -Iffi/tests $(FFI_OUT)/reference_cpp.cpp $(FFI_LIBS) -o $(FFI_OUT)/reference_cpp
	$(FFI_OUT)/reference_cpp
	$(FFI_CXX) -std=c++17 -O2 $(FFI_WARN) -Iffi/include ffi/tests/no_alloc.cpp $(FFI_LIBS) -o $(FFI_OUT)/no_alloc
	$(FFI_OUT)/no_alloc
	$(FFI_OUT)/cpp_loop 2000 > /dev/null

cpp-loop: $(FFI_OUT)/cpp_loop | $(VENV)/.installed ## the UR5 controller in a C++ 1 kHz loop, 10^5 cycles with the default scheduler and with SCHED_FIFO (200 s), into docs/cpp-loop.md
	$(PY) -m tools.cpp_loop --binary $(FFI_OUT)/cpp_loop

$(FFI_OUT)/realtime: ffi/tests/realtime.c $(FFI_STAMP)
	@mkdir -p $(@D)
	$(FFI_CC) -std=c11 -O2 $(FFI_WARN) -Iffi/include $< $(FFI_LIBS) -lpthread -o $@

realtime: $(FFI_OUT)/realtime | $(VENV)/.installed ## every arm's control update: instructions (callgrind, 1000+ states), stack, code size, panic paths, into docs/realtime.md, docs/realtime.json and the design reports
	$(PY) -m tools.realtime --binary $(FFI_OUT)/realtime

# ---------------------------------------------------------------------------------------------
# Single precision and the microcontroller. Each arm crate's module `single` (cargo feature
# `f32`) is the same IR printed in f32, but for the functions of several outputs, which are f64
# only (the IR's `single` flag); only what asks for the feature compiles it: the tests of
# hinfgen-check, the firmware, and the hinfgen binary's entry crates (a study may run a
# controller in f32), never the C ABI.

F32_RECORDS := $(foreach a,paper_2link ur5,target/f32-error/$(a).json)

f32-error: generate | $(VENV)/.installed ## every arm's f32 functions against f64 at 10^5 seeded states, under the bound derived from the IR, into docs/f32-error.md, docs/f32-error.json and the design reports
	$(PY) -m tools.f32_error --cargo $(CARGO)

$(F32_RECORDS): $(GEN_STAMP) check/src/single.rs | $(VENV)/.installed
	$(PY) -m tools.f32_error --cargo $(CARGO)

# The firmware is built by the Debian toolchain (rustc-web, cargo-web and rust-web-src: Rust with
# its library source, so that core is built for the target), linked by GNU ld from
# gcc-arm-none-eabi, and run by qemu-system-arm. It is a workspace of its own (embedded/).
EMBEDDED_PACKAGES := rustc-web cargo-web rust-web-src qemu-system-arm gcc-arm-none-eabi binutils-arm-none-eabi
EMBEDDED_TARGET := thumbv7em-none-eabihf
EMBEDDED_ELF := target/embedded/$(EMBEDDED_TARGET)/release/hinfgen-embedded
EMBEDDED_CARGO := env PATH=/usr/bin:$$PATH RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 CARGO_TARGET_DIR=$(CURDIR)/target/embedded \
  HINFGEN_F32_BOUNDS=$(CURDIR)/target/f32-error /usr/bin/cargo

embedded-tools: ## install what `make embedded` needs through apt-get: the Debian Rust toolchain with its source, qemu-system-arm, gcc-arm-none-eabi
	@missing=""; for p in $(EMBEDDED_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" != 0 ] && ! command -v sudo >/dev/null; then \
	    echo "make embedded: cannot install$$missing: not root and no sudo; install them with apt-get"; exit 2; fi; \
	  sudo=$$([ "$$(id -u)" = 0 ] || echo sudo); echo "make embedded: installing$$missing (apt-get)"; \
	  $$sudo apt-get update -qq && $$sudo apt-get install -y -qq $$missing \
	    || { echo "make embedded: apt-get could not install$$missing"; exit 2; }; fi

embedded: embedded-tools $(F32_RECORDS) ## the Cortex-M4F firmware (embedded/) under QEMU mps2-an386: both arms' controller and forward dynamics in f32 and f64 within their bounds; size, stack, instructions into docs/embedded.md
	cd embedded && $(EMBEDDED_CARGO) build --release --locked -Zbuild-std=core --ignore-rust-version
	$(PY) -m tools.embedded --elf $(EMBEDDED_ELF) --toolchain "$$(/usr/bin/rustc --version)"

# ---------------------------------------------------------------------------------------------
# Benchmarks: everything they need is derived into target/bench on demand.

FORCE:

# The benchmark arms depend on BENCH_NS through a file rewritten only when its value changes.
$(BENCH)/ns: FORCE
	@mkdir -p $(@D)
	@echo '$(BENCH_NS)' | cmp -s - $@ || echo '$(BENCH_NS)' > $@

$(BENCH)/arms/.done: tools/arms.py $(BENCH)/ns | $(VENV)/.installed
	rm -rf $(BENCH)/arms
	$(PY) -m tools.arms --out $(BENCH)/arms --general $(BENCH_NS)
	@touch $@

$(BENCH)/ir/.done: $(BENCH)/arms/.done $(DESIGN_SRC)
	$(PY) -m design build --quiet --no-reference --out $(BENCH)/ir $(BENCH)/arms/*.toml
	@touch $@

$(BENCH)/generated/.done: $(BENCH)/ir/.done $(CODEGEN)
	$(CODEGEN) --ir $(BENCH)/ir --out $(BENCH)/generated --crate-name hinfgen-bench-arms \
	  --arm-dir $(BENCH)/arms --standalone --regenerate "make bench-generate"
	@touch $@

# CasADi's C for every shipped arm (all of generated/ is benchmarked) and every benchmark arm.
$(BENCH)/casadi_c/registry.c: $(BENCH)/arms/.done $(ALL_ARMS) $(DESIGN_SRC) tools/cgen.py
	$(PY) -m tools.cgen $(ALL_ARMS) $(BENCH)/arms/*.toml --out $(BENCH)/casadi_c

bench-generate: $(BENCH)/generated/.done $(BENCH)/casadi_c/registry.c ## the benchmark arms' IR, Rust and CasADi C, into target/bench

BENCH_CARGO := CARGO_TARGET_DIR=$(CURDIR)/target $(CARGO)

bench: generate bench-generate ## criterion: generated Rust vs CasADi C per function and n, and the simulator
	$(BENCH_CARGO) bench --manifest-path bench/Cargo.toml --bench functions
	$(CARGO) bench -p hinfgen --bench simulator

bench-test: generate bench-generate ## the generated Rust of every benchmark arm against CasADi's C
	$(BENCH_CARGO) test --release --manifest-path bench/Cargo.toml

bench-callgrind: generate bench-generate | $(VENV)/.installed ## instructions per call, Rust vs CasADi C (valgrind), into docs/bench-casadi.md
	$(BENCH_CARGO) build --release --manifest-path bench/Cargo.toml --bin callgrind_driver
	$(PY) -m tools.bench_callgrind

# Pinocchio's C++, header-only from the `pin` wheel with Eigen from `cmeel-eigen`, with the
# definitions Pinocchio's CMake exports, for AVX2 + FMA (x86-64-v3: valgrind 3.19 cannot run AVX-512).
# Minutes on 2 cores: only `make bench-pinocchio` builds it.
PIN_DEFINES := -DNDEBUG -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
  -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12
PIN_CXXFLAGS := -std=c++17 -O3 -march=x86-64-v3 $(PIN_DEFINES)
# The same at generic x86-64, the ISA `make` builds the Python extension for: `make bench-python`.
PIN_CXXFLAGS_GENERIC := -std=c++17 -O3 $(PIN_DEFINES)
PIN_PREFIX = $$($(PY) -c 'import cmeel, pathlib; print(pathlib.Path(cmeel.__file__).parent.parent / "cmeel.prefix")')

# Ray, for sweeps sharded over a cluster: installed only where needed (the sweep tests, the
# cluster measurement, which also times a fresh install of it).
RAY := $(VENV)/.ray
$(RAY): $(VENV)/.installed pyproject.toml
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[dev,ray]'
	touch $@

ray: $(RAY) ## install Ray into .venv (the `ray` extra of pyproject.toml), for hinfgen.sweep on a cluster

bench-sweep: generate ## sweeps of the paper arm, UR5 and Panda: plants/s and RK4 steps/s, law and plant apart vs fused, 1 and 2 threads, and a profile, into docs/bench-sweep.md
	$(CARGO) build --release --example bench_sweep
	$(CARGO) build --release --features lanes --example bench_lanes
	$(PY) -m tools.bench_sweep

bench-cluster: $(PYTHON_EXT) $(RAY) ## hinfgen.sweep on a local Ray cluster: overhead per shard, 1 -> 2 workers, the 10^6-plant UR5 estimate, into docs/bench-cluster.md
	$(PY) -m tools.bench_cluster

$(VENV)/.bench: $(VENV)/.installed
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[dev,bench]'
	touch $@

target/pinocchio/pinocchio_bench: bench/pinocchio/bench.cpp | $(VENV)/.bench
	mkdir -p $(@D)
	prefix=$(PIN_PREFIX); $(CXX) $(PIN_CXXFLAGS) -I$$prefix/include -I$$prefix/include/eigen3 $< -o $@

target/pinocchio/pinocchio_bench_generic: bench/pinocchio/bench.cpp | $(VENV)/.bench
	mkdir -p $(@D)
	prefix=$(PIN_PREFIX); $(CXX) $(PIN_CXXFLAGS_GENERIC) -I$$prefix/include -I$$prefix/include/eigen3 $< -o $@

PIN_RUST := bench/pinocchio/rust
PIN_RUST_SRC := $(PIN_RUST)/Cargo.toml $(PIN_RUST)/Cargo.lock $(wildcard $(PIN_RUST)/src/*.rs)

# The benchmark's chains: arm files of test robots, derived and rendered as a user's arm is.
PIN_CHAINS := target/pinocchio/chains
$(PIN_CHAINS)/.done: tools/pinocchio_bench.py tools/pinocchio_check.py $(DESIGN_SRC) $(CODEGEN) | $(VENV)/.bench
	rm -rf $(PIN_CHAINS)
	$(PY) -m tools.pinocchio_bench --arm-files $(PIN_CHAINS)/arms
	$(PY) -m design build --quiet --no-reference --out $(PIN_CHAINS)/ir $(PIN_CHAINS)/arms/*.toml
	mkdir -p $(PIN_CHAINS)/src
	for arm in $(PIN_CHAINS)/arms/*.toml; do name=$$(basename $$arm .toml); \
	  $(CODEGEN) --module $(PIN_CHAINS)/ir/$$name.json > $(PIN_CHAINS)/src/$$name.rs || exit 1; done
	@touch $@

bench-pinocchio: generate target/pinocchio/pinocchio_bench $(PIN_CHAINS)/.done ## the generated Rust against Pinocchio's C++ on the shipped UR5, Panda and SO-101 and on nine chains with rotated frames (ns and instructions; about 40 min), into docs/bench-pinocchio.md
	CARGO_TARGET_DIR=$(CURDIR)/target/pinocchio/rust $(CARGO) build --release --manifest-path $(PIN_RUST)/Cargo.toml
	HINFGEN_BENCH_CHAINS=$(CURDIR)/$(PIN_CHAINS)/src RUSTFLAGS="-C target-cpu=x86-64-v3 -C no-vectorize-slp" \
	  CARGO_TARGET_DIR=$(CURDIR)/target/pinocchio/rust-v3 $(CARGO) build --release --manifest-path $(PIN_RUST)/Cargo.toml
	$(PY) -m tools.pinocchio_bench

bench-report: | $(VENV)/.installed ## the last `make bench` results, into docs/bench-casadi.md
	$(PY) -m tools.bench_report

bench-python: $(PYTHON_EXT) target/pinocchio/pinocchio_bench_generic ## the extension's batched mass_matrix and forward_dynamics (Panda, 1e5 states) vs Rust and Pinocchio's C++ and Python, into docs/bench-python.md
	$(PY) -m tools.bench_python --pinocchio target/pinocchio/pinocchio_bench_generic

bench-scipy: build ## the paper run in Rust against SciPy solve_ivp with CasADi in Python, into docs/bench-scipy.md
	$(PY) -m tools.bench_scipy

loop-timing: | $(VENV)/.installed ## the design loop's wall times in a fresh clone (a gain change, a new arm) -> docs/loop-timing.md
	$(PY) -m tools.loop_timing

scaling: $(CODEGEN) | $(VENV)/.installed ## scaling study n = 2..12: derive/compile time, IR size, ops, LOC, ns per call -> docs/
	$(PY) -m tools.scaling

sweep: $(CODEGEN) | $(VENV)/.installed ## seeded random arms n = 2..10: derive, generate, compile, cross-check, physics
	$(PY) -m tools.sweep --seed $(SWEEP_SEED) --n 2 3 4 5 6 7 8 9 10

# ---------------------------------------------------------------------------------------------
# Tests and gates.

test: test-python test-rust test-ffi test-sweep test-docs test-layers lint check ## every test and gate, Python, Rust, C and C++

test-python: $(CODEGEN) $(PYTHON_EXT) $(HINFGEN) $(RAY) | $(VENV)/.installed ## pytest for design/, tools/ and the extension (python/tests; the snapshot-focus test runs codegen)
	$(PY) -m pytest -q

test-rust: generate ## cargo test of the default members (snapshots are never written here)
	INSTA_UPDATE=no $(CARGO) test --release

test-sweep: $(CODEGEN) | $(VENV)/.installed ## a few seeded random arms through the whole pipeline (SWEEP_NS)
	$(PY) -m tools.sweep --seed $(SWEEP_SEED) --n $(SWEEP_NS)

test-docs: build $(FFI_STAMP) $(PYTHON_EXT) ## the README's make verbs, CLI flags, file examples, C/C++ and Python examples exist and run; no tracked file points outside
	$(PY) -m tools.readme_check --hinfgen $(HINFGEN) --ffi-lib $(FFI_LIB)

test-layers: | $(VENV)/.installed ## every crate depends only on what ARCHITECTURE.md allows; no import circle in Rust or Python
	$(PY) -m tools.layers

lint: | $(VENV)/.installed ## formatting (cargo fmt, ruff format), ruff, mypy --strict, clippy -D warnings
	$(CARGO) fmt $(HAND_WRITTEN_CRATES) --check
	rustfmt --edition 2024 --check $(BENCH_RS)
	rustfmt --edition 2021 --check $(EMBEDDED_RS)
	$(VENV)/bin/ruff format --check design tools python
	$(VENV)/bin/ruff check design tools python
	$(VENV)/bin/mypy
	$(CARGO) clippy --workspace --all-targets --release -- -D warnings

check: $(CODEGEN) | $(VENV)/.installed ## fail if the committed IR, generated code or codegen fixture is stale
	@$(PY) -m design build --check --quiet $(ALL_ARMS) \
	  || { echo "make check: design/ir is stale: run \`make design\` and commit design/ir"; exit 1; }
	@$(CODEGEN) --ir design/ir --out generated --entries runtime/entries --ffi-out ffi --check \
	  || { echo "make check: generated/, runtime/entries/ or ffi/ is stale: run \`make generate\` and commit them"; exit 1; }
	@$(CODEGEN) --module codegen/tests/fixtures/printer_coverage.json --regenerate "make fixtures" \
	  | diff -q - codegen/tests/fixtures/printer_coverage.rs >/dev/null \
	  || { echo "make check: codegen/tests/fixtures/printer_coverage.rs is stale: run \`make fixtures\`"; exit 1; }
	@tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && $(PY) -m design fixture --out $$tmp \
	  && diff -q $$tmp/printer_coverage.json codegen/tests/fixtures/printer_coverage.json >/dev/null \
	  && diff -q $$tmp/printer_coverage.reference.json codegen/tests/fixtures/printer_coverage.reference.json >/dev/null \
	  || { echo "make check: codegen/tests/fixtures/printer_coverage*.json are stale: run \`make fixtures\`"; exit 1; }
	@echo "make check: design/ir, generated/, runtime/entries/, ffi/ and the codegen fixture are fresh"

review: ## review changed insta snapshots
	@command -v cargo-insta >/dev/null || $(CARGO) install --locked cargo-insta
	$(CARGO) insta review

clean: ## remove build products (not the committed IR or generated code)
	rm -rf target $(VENV) report reports
