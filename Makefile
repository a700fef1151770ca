# The README's two commands: `make demo` and `make test`. Each installs what it needs on a fresh
# Debian machine, configures and builds (Release) into build/, then runs.
PACKAGES := cmake g++ make libbox2d-dev libeigen3-dev libyaml-cpp-dev doctest-dev libcairo2-dev pkg-config
JOBS ?= 2

.PHONY: demo test test-slurm build deps reproduce docs clean

deps:
	@missing=""; for p in $(PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

build: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build build -j $(JOBS)

# the demo needs the program only, not the tests and benchmarks
demo: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build build -j $(JOBS) --target crushbox
	./build/crushbox run scenarios/quick.yaml --out runs/quick

test: build
	cd build && ctest --output-on-failure -j $(JOBS)

# crushbox sweep --slurm against a real one-node Slurm on localhost (installs slurm-wlm and munge; ~15 s)
test-slurm: build
	bash tests/slurm/test_slurm.sh build/crushbox

reproduce: build
	bash tools/reproduce.sh

# docs/scenario-keys.md and docs/output-files.md, from the program itself
docs: build
	bash tools/make_docs.sh

clean:
	rm -rf build
