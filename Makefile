# The README's commands. Each installs what is missing, configures and builds first.
BUILD   ?= build
JOBS    ?= $(shell nproc)
OUT     ?= out
WERROR  := $(if $(CI),ON,OFF)

# Debian packages the build needs. pagmo2, OMPL and FCL are only the side-by-side baselines of the
# benchmarks and independent checks in tests; clang and its runtime build the libFuzzer targets;
# chromium runs the report's browser test; OpenMPI the cluster build (docs/architecture.md).
# libfontconfig-dev: OCCT's imported TKService target links -lfontconfig (a fresh machine lacks it);
# occt-misc: OCCT's resource files (message texts, data-exchange defaults), only a Recommends of the
# libraries; installed so that a fresh machine has what a developer's machine has.
PACKAGES := cmake ninja-build g++ make pkg-config ccache \
  libcgal-dev libgmp-dev libmpfr-dev libembree-dev libassimp-dev libeigen3-dev \
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev libocct-foundation-dev \
  libfontconfig-dev occt-misc \
  libnlopt-cxx-dev libboost-graph-dev libtbb-dev nlohmann-json3-dev libcli11-dev liburdfdom-dev \
  libpng-dev libgraphviz-dev libjs-three \
  libgtest-dev libgmock-dev libbenchmark-dev libpagmo-dev libompl-dev libfcl-dev \
  clang libclang-rt-14-dev chromium libopenmpi-dev openmpi-bin

SAMPLE   = $(BUILD)/datasets/chainsaw/assembly.json

.PHONY: all deps configure build run test bench clean

all: build

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || printf '%s ' $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing: $$missing" >&2; \
	    DEBIAN_FRONTEND=noninteractive apt-get update -q >/dev/null && \
	    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing >/dev/null || exit 1; \
	  else \
	    echo "missing packages; run: sudo apt-get install -y $$missing" >&2; exit 1; \
	  fi; \
	fi

configure: deps
	@[ -f $(BUILD)/build.ninja ] || cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DASMPLAN_WERROR=$(WERROR)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the bundled sample: inspect the generated chainsaw, write its relation matrices
# and part graph, then plan it from CAD in one run (asm-plan: relations, the motion section by
# Algorithm 2, the order optimised with f_d, f_e, f_u under eq. 1-3, the report page). The motion
# section is planned with RRT-Connect (feasibility, US 1): with the default ConCERRT an expansion on
# the chainsaw's meshes costs about a second and the run takes about 14 min (docs/performance.md).
run: build
	@mkdir -p $(OUT)
	$(BUILD)/apps/asm-relations $(SAMPLE) --inspect
	$(BUILD)/apps/asm-relations $(SAMPLE) --csv $(OUT)/matrices --dot $(OUT)/parts.dot
	$(BUILD)/apps/asm-plan $(SAMPLE) -o $(OUT) --planner rrtconnect --threads $(JOBS)
	@echo "wrote $(OUT)/relations.json, $(OUT)/matrices/, $(OUT)/parts.dot, $(OUT)/plan.json, $(OUT)/pareto.csv, $(OUT)/report.html" >&2

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@mkdir -p $(OUT)
	$(BUILD)/tests/bench/run_benchmarks.sh $(BUILD) $(OUT)

clean:
	rm -rf $(BUILD) $(OUT)
