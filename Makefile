# The two commands: `make demo` (install packages, build, run the default case) and `make test`.
# CI also runs `make sanitize`; `make fuzz` fuzzes the readers for FUZZ_SECONDS.
BUILD ?= build
JOBS ?= 2
CASE ?= cases/s_channel_2d.yaml
DEMO_OUT ?= out/demo

SANITIZE_BUILD ?= build-sanitize
# The unit tests only: the validation runs take minutes even unsanitized, and a timing
# bound means nothing under the sanitizers. Of the heat-transfer checks the three short ones
# stay (slab, contact, energy), so the thermal model runs sanitized.
SANITIZE_FILTER ?= -Validation*:HydrostaticWalls*:PressureProbes*:SChannel*:InletChannel*:Fill3D*:Soak*:ProgressCli*:HeatTransfer.Stefan*:HeatTransfer.Fluidity*:HeatTransfer.HeldDie*:HeatTransfer.SlabConverges*
FUZZ_SECONDS ?= 60

.PHONY: deps build demo test sanitize fuzz bench bench-mpi bench-peer clean

deps:
	./scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/sphcast run $(CASE) --out $(DEMO_OUT) --overwrite --threads $(JOBS)
	@echo "pictures: $(DEMO_OUT)/snapshots.png (the paper's four times), $(DEMO_OUT)/fill_time.png, $(DEMO_OUT)/pictures/*.png"
	@echo "ParaView: $(DEMO_OUT)/particles.pvd and $(DEMO_OUT)/fill.vti; figures: $(DEMO_OUT)/summary.json, series.csv, voids.csv"

test: build
	cd $(BUILD) && ctest --output-on-failure -j 1

# AddressSanitizer and UBSan; the suppressions cover leaks inside libgomp, gmsh and OpenCASCADE only.
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Debug -DSPHCAST_SANITIZE=ON
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target sphcast_tests
	ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=print_stacktrace=1 \
	$(SANITIZE_BUILD)/sphcast_tests --gtest_filter='$(SANITIZE_FILTER)'

# Failing inputs land in fuzz-failures/; each failure prints how to replay it.
fuzz: build
	$(BUILD)/sphcast_fuzz --seconds $(FUZZ_SECONDS)

bench: build
	$(BUILD)/sphcast_bench --benchmark_counters_tabular=true

# The 3D dam break at 1.3 M particles on 1 process (1 and 2 threads) and on 2 and 4 processes
# under mpirun: particle-steps per second, ghost fraction, time in MPI (not in CI).
bench-mpi: build
	./bench/mpi/scaling.py --sphcast $(BUILD)/sphcast

# Side by side with DualSPHysics on its own dam break (not in CI): PEER is the folder that
# ../shared/peer-bench/build_dualsphysics.sh made from a fetched copy of the peer.
PEER ?=
bench-peer: build
	@test -n "$(PEER)" || { echo "make bench-peer PEER=<folder of build_dualsphysics.sh>"; exit 2; }
	./bench/peer/side_by_side.py $(PEER) --sphcast $(BUILD)/sphcast

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) out fuzz-failures
