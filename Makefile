# Thin wrapper over CMake. `make demo` and `make test` work on a fresh Debian machine by themselves:
# each installs what is missing, builds, then runs.

BUILD ?= build
JOBS  ?= $(shell nproc)
GENERATOR := $(shell command -v ninja >/dev/null 2>&1 && echo Ninja || echo "Unix Makefiles")

# The Debian packages every part needs (plus the build tools themselves).
PACKAGES := g++ cmake ninja-build pkg-config \
  portaudio19-dev liblo-dev liblo-tools librtmidi-dev libglfw3-dev libegl-dev libepoxy-dev libglm-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libsndfile1-dev libmysofa-dev libfftw3-dev \
  libreaderwriterqueue-dev libtomlplusplus-dev libcli11-dev libpng-dev \
  jackd2 xvfb ffmpeg sox python3-liblo clang-14 supercollider-server \
  libegl1 libegl-mesa0 libgl1-mesa-dri libfreetype-dev fonts-dejavu-core
PACKAGES += libboost-dev nlohmann-json3-dev libavahi-client-dev python3-websockets curl

.PHONY: all deps configure build test bench demo tour clean

all: build

# Install only the packages that are missing, non-interactively (jackd2 asks about real-time limits).
deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed$$' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing $$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  echo "jackd2 jackd/tweak_rt_limits boolean false" | $$SUDO debconf-set-selections; \
	  $$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
	  $$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "make deps: all packages present"; fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -G "$(GENERATOR)" -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Every benchmark program, each printing its summary table; the scsynth comparison where scsynth is installed.
bench: build
	$(BUILD)/bench/ga_bench --summary
	$(BUILD)/bench/geo_bench
	@for b in sim_bench runtime_bench audio_bench scene_bench osc_bench oscquery_bench midi_bench; do p=$$(find $(BUILD)/bench -name $$b -type f -perm -u+x | head -1); \
	  if [ -n "$$p" ]; then echo "== $$b"; $$p --summary || exit 1; fi; done
	@p=$$(find $(BUILD)/bench -name scsynth_compare -type f -perm -u+x | head -1); \
	  if [ -n "$$p" ] && command -v scsynth >/dev/null 2>&1; then echo "== scsynth_compare (SuperCollider's scsynth, NRT)"; $$p || exit 1; fi

demo: build
	$(BUILD)/app/versor tour

tour: demo

clean:
	rm -rf $(BUILD)
