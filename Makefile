# The two commands: `make demo` (install packages, build, run the default case) and `make test`.
BUILD ?= build
JOBS ?= 2
CASE ?= cases/dam_break_2d.yaml

.PHONY: deps build demo test bench clean

deps:
	./scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/sphcast run $(CASE) --out out/demo --overwrite
	@echo "outputs in out/demo: open out/demo/particles.pvd in ParaView; figures in out/demo/summary.json"

test: build
	cd $(BUILD) && ctest --output-on-failure -j 1

bench: build
	$(BUILD)/sphcast_bench --benchmark_counters_tabular=true

clean:
	rm -rf $(BUILD) out
