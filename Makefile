# Front door. Every target installs what is missing first, so on a fresh machine
# `make test` alone does all the set-up.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

# Debian packages the project builds, tests and runs with.
DEB_PACKAGES := cmake g++ make pkg-config libeigen3-dev libhdf5-dev libvtk9-dev libfmt-dev \
  libboost-dev libhwy-dev libspdlog-dev libgtest-dev libgmock-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev xvfb xauth \
  slurmctld slurmd slurm-client munge

.PHONY: all deps configure build test bench bench-peer bench-scale peer-cutting peer-lockstep study figures paper ladder smoke-reference clean

all: build

deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  if [ "$$(id -u)" != 0 ]; then echo "make deps: need root (apt-get) for:$$missing" >&2; exit 1; fi; \
	  apt-get update -q >/dev/null && \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing >/tmp/regolith-deps.log 2>&1 \
	    || { tail -n 30 /tmp/regolith-deps.log; exit 1; }; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The embedded default study (manifests/quick.toml): runs, tables, figures and report.md/.html
# under $(OUT)/quick.
OUT ?= runs
study: build
	$(BUILD)/bin/regolith run manifests/quick.toml --out $(OUT)
	$(BUILD)/bin/regolith figures $(OUT)/quick
	$(BUILD)/bin/regolith report $(OUT)/quick

# Figures and report of any finished study folder: make figures DIR=runs/quick
figures: build
	@[ -n "$(DIR)" ] || { echo "usage: make figures DIR=OUT/<study>" >&2; exit 2; }
	$(BUILD)/bin/regolith figures $(DIR)
	$(BUILD)/bin/regolith report $(DIR)

# The full reproduction of Jiang et al. 2017 (30 runs of ~25k disks: see the README for its cost).
paper: build
	$(BUILD)/bin/regolith run manifests/paper.toml --out $(OUT)

# The resolution ladder (docs/reproduction.md): the quick study's cut at three disk sizes, then
# their table, $(OUT)/ladder.md and ladder.csv (about 3 h of two cores, 2 h of it the paper-size rung).
ladder: build
	for m in ladder_coarse ladder_mid ladder_paper; do \
	  $(BUILD)/bin/regolith run manifests/$$m.toml --out $(OUT) || exit 1; done
	$(BUILD)/bin/regolith ladder $(OUT)/ladder-coarse $(OUT)/ladder-mid $(OUT)/ladder-paper --out $(OUT)

# Regenerates CI's reference tables; commit them with a note on why the numbers moved.
smoke-reference: build
	rm -rf $(BUILD)/smoke-reference
	$(BUILD)/bin/regolith run manifests/smoke.toml --out $(BUILD)/smoke-reference --jobs 2 --threads 1
	mkdir -p manifests/reference/smoke
	cp $(BUILD)/smoke-reference/smoke/{summary,vdw_fraction,fits}.csv manifests/reference/smoke/

# The benchmark on a bed the project makes (deposited once, cached under runs/bench-beds):
# BENCH_N disks, BENCH_STEPS steps, both environments at 1 and 2 threads.
BENCH_N ?= 25000
BENCH_STEPS ?= 20000
bench: build
	@for env in terrestrial lunar; do for t in 1 2; do \
	  echo "== regolith bench: $$env, $$t thread(s)"; \
	  $(BUILD)/bin/regolith bench --generate $(BENCH_N) --steps $(BENCH_STEPS) --threads $$t --environment $$env || exit 1; \
	done; done

# The same side by side with the LAMMPS GRANULAR peer and the scalar kernel (apt-get install lammps).
bench-peer: build
	bash tests/bench/compare.sh $(BENCH_N) $(BENCH_STEPS)

# The cutting test in regolith and LAMMPS on the same disks (docs/peer-cutting.md); about two and a
# half hours on two cores. Skipped, with a message, without LAMMPS (apt-get install lammps).
peer-cutting: build
	@bash tests/peer/peer_cutting.sh $(BUILD)/bin/regolith $(BUILD)/peer-cutting 2; rc=$$?; \
	  if [ $$rc = 77 ]; then echo "make peer-cutting: skipped (no LAMMPS)"; else exit $$rc; fi

# The two codes step by step on the same disks, one reading of the law at a time (after make
# peer-cutting, whose 1 g ground it starts from; docs/peer-cutting.md, "In lockstep").
peer-lockstep: build
	python3 tests/peer/lockstep.py $(BUILD)/peer-cutting/peer/g1.0/study $(BUILD)/peer-lockstep --regolith $(BUILD)/bin/regolith

# Cost per particle-step and memory per disk at 1e4, 1e5 and 1e6 disks.
bench-scale: build
	bash tests/bench/scale.sh

clean:
	rm -rf $(BUILD)
