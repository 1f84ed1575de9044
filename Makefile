# Thin wrapper over CMake. `make demo` and `make test` work on a fresh Debian machine by themselves:
# each installs what is missing, builds, then runs.

BUILD ?= build
JOBS  ?= $(shell nproc)
GENERATOR := $(shell command -v ninja >/dev/null 2>&1 && echo Ninja || echo "Unix Makefiles")

# The developer build (docs/building.md): warnings are errors, and the code is compiled for this
# machine's CPU, as the benchmarks are measured. A user's `cmake` build has neither unless asked.
# VERSOR_WITHOUT="audio;runtime" leaves parts out (of the build and of `make deps`).
VERSOR_WITHOUT ?=
CMAKE_OPTIONS := -DCMAKE_BUILD_TYPE=Release -DVERSOR_WERROR=ON -DVERSOR_NATIVE=ON -DVERSOR_WITHOUT="$(VERSOR_WITHOUT)"

.PHONY: all deps configure build test bench demo tour clean

all: build

# The packages the parts of this build need, each printed with what needs it; only the missing ones are
# installed, non-interactively (the table is in tools/deps.sh).
deps:
	@VERSOR_WITHOUT="$(VERSOR_WITHOUT)" tools/deps.sh

# Configured when there is no build yet, or when the options differ from the last ones this file gave
# (build/make-options), e.g. another VERSOR_WITHOUT; otherwise the build starts at once.
configure: deps
	@if [ ! -f $(BUILD)/CMakeCache.txt ] || [ "$$(cat $(BUILD)/make-options 2>/dev/null)" != '$(CMAKE_OPTIONS)' ]; then \
	  cmake -S . -B $(BUILD) -G "$(GENERATOR)" $(CMAKE_OPTIONS) && echo '$(CMAKE_OPTIONS)' > $(BUILD)/make-options; fi

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Every benchmark program, each printing its summary table; the scsynth comparison where scsynth is installed.
bench: build
	$(BUILD)/bench/ga_bench --summary
	$(BUILD)/bench/geo_bench --summary
	@for b in sim_bench runtime_bench audio_bench scene_bench osc_bench oscquery_bench midi_bench show_bench; do p=$$(find $(BUILD)/bench -name $$b -type f -perm -u+x | head -1); \
	  if [ -n "$$p" ]; then echo "== $$b"; $$p --summary || exit 1; fi; done
	@p=$$(find $(BUILD)/bench -name scsynth_compare -type f -perm -u+x | head -1); \
	  if [ -n "$$p" ] && command -v scsynth >/dev/null 2>&1; then echo "== scsynth_compare (SuperCollider's scsynth, NRT)"; $$p || exit 1; fi

# The algebra tour, then the default piece rendered offline to out/demo/ (audio.wav, frames/, video.mp4
# when ffmpeg is there); versor render prints the paths.
demo: build
	$(BUILD)/app/versor tour
	$(BUILD)/app/versor render --seconds 20 --out out/demo

tour: demo

clean:
	rm -rf $(BUILD)
