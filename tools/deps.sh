#!/usr/bin/env bash
# Installs the Debian packages the parts of this build need, only those missing, non-interactively, and
# says for each what needs it (docs/building.md, Packages). `make deps` runs it; by hand:
#   tools/deps.sh [--without "audio;runtime"] [--no-tests] [--no-bench] [--dry-run]
# A row is needed when what it is for is built: "build" always; a part (app, runtime, audio, scene, osc,
# render, midi) when its folder is in this tree and not in --without (VERSOR_WITHOUT's list); "tests"/"bench"
# with the tests/benchmarks; "tests:<part>" and "bench:<part>" when both are.
set -euo pipefail
cd "$(dirname "$0")/.."

# package               for                        why
table='
g++                     build                      the C++20 compiler
cmake                   build                      the build (3.25 or later)
ninja-build             build                      the generator the Makefile prefers
pkg-config              build                      finds the audio libraries (and their flags) for CMake
libsleef-dev            build                      sin/cos and atan2 of the garden'"'"'s exp and log (engine/geo)
libcli11-dev            app                        the versor executable'"'"'s command line
libtomlplusplus-dev     audio,scene                speaker layouts and patch files (TOML; errors carry line and column)
libsndfile1-dev         audio                      sound files: WAV/AIFF/FLAC read and write
libfftw3-dev            audio,tests:audio          the HRIR convolution (float); the tests'"'"' spectra (double)
libmysofa-dev           audio                      HRTFs from AES69 SOFA files, and its default.sofa
portaudio19-dev         audio                      live output through ALSA and JACK
libgtest-dev            tests                      GoogleTest, every test program
libbenchmark-dev        bench                      Google Benchmark, every program under bench/
clang-14                tests                      the libFuzzer targets runtime_fuzz and scene_fuzz
jackd2                  tests:audio                the live test against jackd'"'"'s dummy back-end
sox                     tests:audio                a second reader of the sound files the tests write
supercollider-server    tests:audio,bench:audio    scsynth: the audio tests'"'"' and the comparison'"'"'s peer
liblo-dev               osc                        OSC: bundles, timetags, UDP and TCP
liblo-tools             tests:osc                  oscsend/oscdump, real peers for the OSC tests
python3-liblo           tests:osc                  a scripted OSC peer for the tests
libboost-dev            osc                        Boost.Beast and Asio: OSCQuery'"'"'s HTTP and WebSocket
nlohmann-json3-dev      osc                        OSCQuery'"'"'s JSON
libavahi-client-dev     osc                        mDNS/DNS-SD advertisement of the OSC and OSCQuery ports
curl                    tests:osc                  an HTTP client for the OSCQuery tests
chromium                tests:osc                  the browser surface'"'"'s tests (tests/web): a real browser, headless
nodejs                  tests:osc                  runs the browser tests and npm (puppeteer-core drives Chromium)
python3-websockets      tests:osc                  a WebSocket client for the OSCQuery tests
avahi-daemon            tests:osc                  an mDNS responder the mDNS test starts on a private D-Bus
avahi-utils             tests:osc                  avahi-browse: finds the server'"'"'s advertisement
librtmidi-dev           midi                       MIDI through ALSA and JACK
jackd2                  tests:midi                 the MIDI tests'"'"' dummy JACK server (RtMidi'"'"'s JACK back-end)
libglfw3-dev            render                     the live window and its GL context
libegl-dev              render                     offscreen rendering (EGL)
libepoxy-dev            render                     GL and EGL entry points
libglm-dev              render                     camera and projection matrices
libpng-dev              render                     PNG frames
libdeflate-dev          render                     the PNG frames'"'"' compression (faster than zlib'"'"'s)
libfreetype-dev         render                     the text overlay'"'"'s glyphs
fonts-dejavu-core       render                     the text overlay'"'"'s font (DejaVu Sans)
libegl1                 tests:render               EGL at run time (offscreen tests)
libegl-mesa0            tests:render               Mesa'"'"'s EGL: the surfaceless platform
libgl1-mesa-dri         tests:render               llvmpipe, the software GL the tests draw with
xvfb                    tests:render               an X server for the window tests
ffmpeg                  render,tests:render        versor render'"'"'s video.mp4 (H.264, AAC); the tests read it back (ffprobe)
'

without="${VERSOR_WITHOUT:-}" tests=1 bench=1 dry=0
while [ $# -gt 0 ]; do
  case "$1" in
    --without) without="$2"; shift 2 ;;
    --no-tests) tests=0; shift ;;
    --no-bench) bench=0; shift ;;
    --dry-run) dry=1; shift ;;
    *) echo "tools/deps.sh: unknown argument '$1' (--without LIST, --no-tests, --no-bench, --dry-run)" >&2; exit 2 ;;
  esac
done

# A part is built when its folder is here and VERSOR_WITHOUT does not name it.
part_built() {
  local folder
  case "$1" in
    runtime | scene) folder="engine/$1" ;;
    *) folder="$1" ;;
  esac
  [ -f "$folder/CMakeLists.txt" ] && [[ ";$without;" != *";$1;"* ]]
}
needed() {
  case "$1" in
    build) return 0 ;;
    tests) [ "$tests" = 1 ] ;;
    bench) [ "$bench" = 1 ] ;;
    tests:*) [ "$tests" = 1 ] && part_built "${1#tests:}" ;;
    bench:*) [ "$bench" = 1 ] && part_built "${1#bench:}" ;;
    *) part_built "$1" ;;
  esac
}

missing=() reasons=() count=0
while read -r package uses why; do
  [ -n "$package" ] || continue
  wanted=()
  IFS=, read -ra list <<<"$uses"
  for use in "${list[@]}"; do needed "$use" && wanted+=("$use"); done
  [ ${#wanted[@]} -gt 0 ] || continue
  count=$((count + 1))
  if ! dpkg-query -W -f='${Status}\n' "$package" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$package")
    reasons+=("$(IFS=,; echo "${wanted[*]}"): $why")
  fi
done <<<"$table"

# The browser tests' npm packages (tests/web/package.json, pinned by its package-lock.json): npm ci when the
# tests of osc/ are built and what is installed is older than the lock.
npm_step() {
  { [ "$tests" = 1 ] && part_built osc && [ -f tests/web/package-lock.json ]; } || return 0
  [ tests/web/node_modules/.package-lock.json -nt tests/web/package-lock.json ] && return 0
  echo "make deps: npm ci in tests/web (puppeteer-core, for the browser tests)"
  [ "$dry" = 0 ] || return 0
  if ! command -v npm >/dev/null; then
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends npm
  fi
  (cd tests/web && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
}
sudo=()
[ "$(id -u)" = 0 ] || sudo=(sudo)

if [ ${#missing[@]} -eq 0 ]; then
  echo "make deps: the $count packages this build needs are installed"
  npm_step
  exit 0
fi
for i in "${!missing[@]}"; do echo "make deps: installing ${missing[$i]} (for ${reasons[$i]})"; done
[ "$dry" = 0 ] || { npm_step; exit 0; }
# jackd2 asks whether to allow real-time priority; answered here (no), so the install never waits.
echo "jackd2 jackd/tweak_rt_limits boolean false" | "${sudo[@]}" debconf-set-selections
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
npm_step
