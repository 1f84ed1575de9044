// Offline rendering speed of the audio engine, one thread: 1024 sine voices on moving sources
// (orbits of 2-20 m, so gains and delays change every sample), 48 kHz, 128-frame blocks, 10 s of
// audio, snapshots at 60 fps. Wall seconds per 10 s rendered, median of 3 runs, for:
//   stereo (equal-power), vbap8 (octagon), hoa3 (3rd-order AmbiX, 16 channels), binaural (hoa3 +
//   the binaural stage, its 8 direct paths on the 8 nearest voices), and the binaural stage alone
//   on a 16-channel bus (binaural_extra_s: its cost does not depend on the voices), with 8 direct
//   paths on moving sources too (binaural_direct8_extra_s); and stereo with every voice FM or a
//   triangle instead of a sine (stereo-fm, stereo-triangle: through delay lines, as most patches' voices).
// No flag: the Google Benchmark listing and a summary table against the targets of docs/audio.md (Speed);
// --summary: the table alone (what `make bench` shows); --json: exactly one JSON object
// {"voices": 1024, "seconds": 10, "stereo_wall_s": …, "vbap8_wall_s": …, "hoa3_wall_s": …, "binaural_extra_s": …,
//  "binaural_direct8_extra_s": …} (the stage with 8 direct paths on moving sources).
// Diagnostic environment knobs: NODELAY=1 (no propagation delay), MAXDELAY=s (delay-line length),
// DIRECTIVITY=a (every source directive, a = 0.5 cardioid, and spinning), BED_ORDER=n (the Ambisonic
// order of hoa3 and of binaural's bed, 3 unless set), WAVEFORM=saw|square|triangle|fm|white_noise|pink_noise
// (every voice of that waveform instead of a sine: through delay lines rather than at retarded time).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/binaural.hpp>
#include <versor/audio/engine.hpp>
#include <versor/audio/layout.hpp>
#include <versor/audio/offline.hpp>
#include <versor/audio/stereo.hpp>
#include <versor/audio/vbap.hpp>
#include <versor/ga/isa.hpp>
#include <versor/scsynth/orbit.hpp>

namespace va = versor::audio;

namespace {
constexpr int voice_count = 1024;
constexpr int rendered_seconds = 10;
constexpr float sample_rate = 48000.0f;
// The build's own instruction set (what the code outside the per-sample loops is compiled for).
#if defined(__AVX512F__)
constexpr const char* build_isa = "AVX-512 build";
#elif defined(__AVX2__)
constexpr const char* build_isa = "AVX2 build";
#else
constexpr const char* build_isa = "portable build (SSE2)";
#endif
// The float lanes of one vector of the per-sample loops' instruction set (chosen at run time).
int lanes(versor::ga::Isa isa) { return isa == versor::ga::Isa::avx512 ? 16 : isa == versor::ga::Isa::avx2 ? 8 : 4; }

va::Layout octagon() {
  va::Layout l;
  l.name = "octagon";
  for (int i = 0; i < 8; ++i) {
    char n[8];
    std::snprintf(n, sizeof n, "s%d", i);
    l.speakers.push_back({n, 22.5f + 45.0f * static_cast<float>(i), 0.0f, 1.0f, false, 0.0f});
  }
  return l;
}

// BED_ORDER: the Ambisonic order of the hoa3 row and of binaural's bed.
int bed_order() { return std::getenv("BED_ORDER") ? std::atoi(std::getenv("BED_ORDER")) : 3; }

std::unique_ptr<va::Spatialiser> make(const std::string& kind) {
  if (kind.starts_with("stereo")) return std::make_unique<va::StereoPanner>();
  if (kind == "vbap8") return std::make_unique<va::Vbap>(octagon());
  const int order = bed_order();
  if (kind == "hoa3") return std::make_unique<va::AmbisonicEncoder>(order);
  return std::make_unique<va::BinauralRenderer>(order, va::BinauralRenderer::default_sofa_path(), sample_rate, 128);
}

va::Waveform waveform() {
  const char* w = std::getenv("WAVEFORM");
  if (w == nullptr) return va::Waveform::sine;
  const std::map<std::string, va::Waveform> names{{"sine", va::Waveform::sine},         {"saw", va::Waveform::saw},
                                                  {"square", va::Waveform::square},     {"triangle", va::Waveform::triangle},
                                                  {"fm", va::Waveform::fm},             {"white_noise", va::Waveform::white_noise},
                                                  {"pink_noise", va::Waveform::pink_noise}};
  const auto it = names.find(w);
  if (it == names.end()) {
    std::fprintf(stderr, "audio_bench: WAVEFORM=%s is not a waveform; sines\n", w);
    return va::Waveform::sine;
  }
  return it->second;
}

// Renders 10 s of 1024 orbiting sine voices (tools/scsynth's orbit.hpp); the set-up (allocation,
// SOFA loading, FFT planning) is outside the timed part.
void render(benchmark::State& state, const std::string& kind, int voices) {
  state.PauseTiming();
  va::Engine e({.sample_rate = sample_rate,
                .block_size = 128,
                .max_voices = voices,
                .max_sources = voices,
                .max_delay_s = std::getenv("MAXDELAY") ? std::stof(std::getenv("MAXDELAY")) : 0.07f,  // sources ≤ 20 m
                .propagation_delay = std::getenv("NODELAY") == nullptr,
                .command_queue_capacity = voices + 16},
               make(kind));
  const float directivity = std::getenv("DIRECTIVITY") ? std::stof(std::getenv("DIRECTIVITY")) : 0.0f;
  // stereo-fm, stereo-triangle: every voice of that waveform (through delay lines)
  const va::Waveform wave = kind == "stereo-fm"         ? va::Waveform::fm
                            : kind == "stereo-triangle" ? va::Waveform::triangle
                                                        : waveform();
  versor::scsynth::start_orbits(e, voices, directivity, wave);
  va::OfflineRenderer r(e, 60.0);
  state.ResumeTiming();
  r.render(
      static_cast<std::int64_t>(rendered_seconds * sample_rate),
      [&](std::int64_t, std::int64_t t_end) { versor::scsynth::publish_orbits(e, voices, t_end, directivity != 0.0f); },
      nullptr);
  benchmark::DoNotOptimize(e.meters().read().channel_peak);
}

// The binaural stage alone: 10 s of 128-frame blocks of a 16-channel (3rd-order) bus through
// BinauralRenderer::finish — what binaural adds, whatever the voice count — with state.range(0)
// direct paths in use too, each on a source circling the head once a second (so every block
// interpolates a new filter and crossfades to it: the direct path's most expensive case).
void bench_binaural_bus(benchmark::State& state) {
  const int direct = static_cast<int>(state.range(0));
  va::BinauralRenderer bin(3, va::BinauralRenderer::default_sofa_path(), sample_rate, 128);
  const int nb = bin.bus_channels();
  std::vector<float> bus(static_cast<std::size_t>(nb * 128)), ears(2 * 128);
  std::vector<float*> b(static_cast<std::size_t>(nb)), o(2);
  for (int c = 0; c < nb; ++c) b[static_cast<std::size_t>(c)] = &bus[static_cast<std::size_t>(c * 128)];
  for (int c = 0; c < 2; ++c) o[static_cast<std::size_t>(c)] = &ears[static_cast<std::size_t>(c * 128)];
  for (std::size_t i = 0; i < bus.size(); ++i) bus[i] = std::sin(0.01f * static_cast<float>(i));
  for (auto _ : state) {
    for (int blk = 0; blk < rendered_seconds * 375; ++blk) {
      for (int k = 0; k < direct; ++k) {
        const float a = 6.2831853f * static_cast<float>(blk) / 375.0f + static_cast<float>(k);
        bin.direct(k, unit(va::Vec(std::cos(a), std::sin(a), 0.1f * static_cast<float>(k % 3))), blk == 0);
      }
      bin.finish(b.data(), o.data(), 128);
    }
    benchmark::DoNotOptimize(ears.data());
  }
}

void bench_render(benchmark::State& state, std::string kind) {
  for (auto _ : state) render(state, kind, static_cast<int>(state.range(0)));
  state.counters["realtime_x"] = benchmark::Counter(rendered_seconds, benchmark::Counter::kIsIterationInvariantRate);
}

struct Collect : benchmark::ConsoleReporter {
  std::map<std::string, double> median, cpu;  // name → seconds (wall, CPU)
  bool quiet = false;
  bool ReportContext(const Context& c) override { return quiet ? true : ConsoleReporter::ReportContext(c); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        // (append, not operator+: GCC 12's -Wrestrict misfires on the latter)
        std::string name = r.run_name.function_name;
        if (!r.run_name.args.empty()) name.append("/").append(r.run_name.args);
        median[name] = r.GetAdjustedRealTime();  // in the benchmark's unit: seconds
        cpu[name] = r.GetAdjustedCPUTime();
      }
    if (!quiet) ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  bool json = false, summary = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0)
      json = true;
    else if (std::strcmp(argv[i], "--summary") == 0)
      summary = true;
    else
      args.push_back(argv[i]);
  }
  benchmark::RegisterBenchmark("binaural_bus", bench_binaural_bus)
      ->Arg(0)
      ->Arg(8)
      ->Iterations(1)
      ->Repetitions(3)
      ->ReportAggregatesOnly(true)
      ->UseRealTime()
      ->Unit(benchmark::kSecond);
  for (const char* kind : {"stereo", "vbap8", "hoa3", "binaural", "stereo-fm", "stereo-triangle"})
    benchmark::RegisterBenchmark(std::string("render/").append(kind).c_str(), bench_render, std::string(kind))
        ->Arg(voice_count)
        ->Iterations(1)
        ->Repetitions(3)
        ->ReportAggregatesOnly(true)
        ->UseRealTime()
        ->Unit(benchmark::kSecond);
  int ac = static_cast<int>(args.size());
  benchmark::Initialize(&ac, args.data());
  Collect rep;
  rep.quiet = json || summary;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto get = [&](const std::map<std::string, double>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? -1.0 : it->second;
  };
  std::string n = "/";
  n.append(std::to_string(voice_count));
  const double st = get(rep.median, std::string("render/stereo").append(n)),
               vb = get(rep.median, std::string("render/vbap8").append(n)),
               h3 = get(rep.median, std::string("render/hoa3").append(n)),
               bi = get(rep.median, std::string("render/binaural").append(n));
  const double extra = get(rep.median, "binaural_bus/0"), direct8 = get(rep.median, "binaural_bus/8");
  if (json) {
    std::printf(
        "{\"voices\": %d, \"seconds\": %d, \"stereo_wall_s\": %.4f, \"vbap8_wall_s\": %.4f, "
        "\"hoa3_wall_s\": %.4f, \"binaural_extra_s\": %.4f, \"binaural_direct8_extra_s\": %.4f}\n",
        voice_count, rendered_seconds, st, vb, h3, extra, direct8);
    return 0;
  }
  // ns per voice-sample, and the share of the FMA peak it reaches: the work counted is the model's
  // 18 vector operations per voice-sample for the retarded sine (13 for the sine, 5 for its time,
  // phase and amplitude) plus 2 per bus channel (the ramped gain, the sum), every one counted as an
  // FMA slot; the peak is 2 FMA pipes × the lanes of the loops' instruction set × the clock. Binaural's
  // voices mix the bed's channels only (its direct channels are mixed by the 8 voices holding them alone).
  const double voice_samples = static_cast<double>(voice_count) * rendered_seconds * sample_rate;
  const double ghz = benchmark::CPUInfo::Get().cycles_per_second / 1e9;
  const auto isa = versor::ga::chosen_isa();  // the engines' (EngineConfig::isa unset)
  const double peak = ghz * 2 * lanes(isa);  // FMA-slot operations per ns
  const int bed = (bed_order() + 1) * (bed_order() + 1);
  char hoa_label[40];  // the bed's order and channels when BED_ORDER moves them
  std::snprintf(hoa_label, sizeof hoa_label, "hoa%d (%d channels)", bed_order(), bed);
  char binaural_label[40];
  std::snprintf(binaural_label, sizeof binaural_label, "binaural: hoa%d + binaural", bed_order());
  std::printf("\n%s, per-sample loops on %s (%d float lanes; VERSOR_ISA to choose), %.2f GHz: FMA peak %.0f "
              "operations/ns\n",
              build_isa, versor::ga::isa_name(isa), lanes(isa), ghz, peak);
  std::printf("%-34s %9s %9s %9s %6s %9s %9s\n", "1024 voices, 10 s at 48 kHz", "wall s", "cpu s", "target", "",
              "ns/v·smp", "of peak");
  // bus < 0: ns per voice-sample without the share of the peak (the operation count is the retarded sine's)
  auto row = [&](const char* label, const std::string& key, double target, int bus) {
    const double w = get(rep.median, key), c = get(rep.cpu, key);
    std::printf("%-34s %9.3f %9.3f %9.3f %6s", label, w, c, target, w >= 0 && w <= target ? "ok" : "MISS");
    if (bus != 0 && c > 0) {  // from CPU time: what the render itself took on a shared machine
      const double ns = c * 1e9 / voice_samples;
      std::printf(" %9.3f", ns);
      if (bus > 0) std::printf(" %8.1f%%", 100.0 * (18.0 + 2.0 * bus) / ns / peak);
    }
    std::printf("\n");
  };
  row("stereo", std::string("render/stereo").append(n), 0.4, 2);
  row("vbap8 (octagon)", std::string("render/vbap8").append(n), 10.0, 8);
  row(hoa_label, std::string("render/hoa3").append(n), 0.7, bed);
  row(binaural_label, std::string("render/binaural").append(n), 0.45, bed);
  row("binaural extra (the stage alone)", "binaural_bus/0", 0.5, 0);
  row("binaural extra, 8 moving direct", "binaural_bus/8", 0.5, 0);
  row("stereo, FM voices (delay lines)", std::string("render/stereo-fm").append(n), 10.0, -1);
  row("stereo, triangles (delay lines)", std::string("render/stereo-triangle").append(n), 10.0, -1);
  std::printf(
      "(medians of 3 runs; wall time is what the targets mean, CPU time shows what a shared machine\n"
      " took from it, and gives ns per voice-sample; vbap8 and the other waveforms have no target: 10 s would\n"
      " be real time)\n");
  (void)bi, (void)st, (void)vb, (void)h3;
  return 0;
}
