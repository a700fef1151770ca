# The README's two commands: `make demo` and `make test`. Each installs what it needs on a fresh
# Debian machine, configures and builds (Release) into build/, then runs.
PACKAGES := cmake g++ make libbox2d-dev libeigen3-dev libyaml-cpp-dev doctest-dev libcairo2-dev pkg-config
# what the tests read crushbox's files with: ffprobe (render --movie) and VTK's readers (frames/frames.pvd); the
# movie itself needs ffmpeg only when asked for
TEST_PACKAGES := ffmpeg python3-vtk9
JOBS ?= 2

# fuzzing: clang, its compiler-rt (libFuzzer, the sanitizer runtimes) and OpenMP runtime (the soft solver), from Debian
FUZZ_PACKAGES := clang libclang-rt-dev libomp-dev
FUZZ_RUNS ?= 50000 400000 400000

# installs those of the Debian packages $(1) that are missing (apt-get, with sudo unless root)
define install_missing
	@missing=""; for p in $(1); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi
endef

.PHONY: demo test test-deps test-slurm test-sanitize fuzz build bench deps fuzz-deps reproduce park docs clean

deps:
	$(call install_missing,$(PACKAGES))

build: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build build -j $(JOBS)

# the suite again, built with AddressSanitizer + UndefinedBehaviorSanitizer (first report fails), less the costliest
# tests that repeat a sanitized test's code path (label sanitizer_skip, named in tests/test_labels.cmake)
test-sanitize: deps test-deps
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DCRUSHBOX_SANITIZE=ON >/dev/null
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -LE sanitizer_skip -j $(JOBS)

fuzz-deps: deps
	$(call install_missing,$(FUZZ_PACKAGES))

# the libFuzzer targets of tests/fuzz/, a fixed number of executions each (FUZZ_RUNS: scenario bed checkpoint)
fuzz: fuzz-deps
	CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCRUSHBOX_FUZZ=ON >/dev/null
	cmake --build build-fuzz -j $(JOBS)
	tests/fuzz/run.sh build-fuzz $(FUZZ_RUNS)

# the demo needs the program only, not the tests and benchmarks
demo: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build build -j $(JOBS) --target crushbox
	./build/crushbox run scenarios/quick.yaml --out runs/quick

# the benchmarks of bench/ (build/speed_accuracy, build/box2d_overhead, build/broad_phase_order)
bench: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCRUSHBOX_BENCHMARKS=ON >/dev/null
	cmake --build build -j $(JOBS)

test-deps:
	$(call install_missing,$(TEST_PACKAGES))

test: build test-deps
	cd build && ctest --output-on-failure -j $(JOBS)

# crushbox sweep --slurm against a real one-node Slurm on localhost (installs slurm-wlm and munge; ~15 s)
test-slurm: build
	bash tests/slurm/test_slurm.sh build/crushbox

# make reproduce [METHODS="quasi_static soft box2d"] [SEEDS=3,4]: the whole study, or some beds of it
reproduce: build
	bash tools/reproduce.sh $(if $(METHODS),--methods "$(METHODS)") $(if $(SEEDS),--seeds $(SEEDS))

# the study's runs stopped mid-way, with their beds, into studies/paper/*/parked.tar.xz (tools/park.sh):
# commit them, and `make reproduce` on another machine goes on with them
park:
	bash tools/park.sh park

# docs/scenario-keys.md and docs/output-files.md, from the program itself
docs: build
	bash tools/make_docs.sh

clean:
	rm -rf build build-sanitize build-fuzz
