// midi_bench: what MIDI costs. The decoder per 3-byte message (the port's thread), and the drain per
// message (the render thread: ring, bindings, transfer, parameter), with 1 or 32 bindings of which one
// takes each message, smoothed or not.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>
#include <versor/midi/input.hpp>

#include "../common/summary.hpp"

namespace {

using namespace versor;

std::vector<std::uint8_t> controllers(int messages) {
  std::vector<std::uint8_t> out;
  for (int k = 0; k < messages; ++k) {
    out.push_back(0xB0);
    out.push_back(static_cast<std::uint8_t>(k % 32));
    out.push_back(static_cast<std::uint8_t>(k % 128));
  }
  return out;
}

void Decode(benchmark::State& state) {
  const auto bytes = controllers(256);
  midi::Decoder d;
  std::uint64_t sum = 0;
  for (auto _ : state) {
    d.decode(bytes, [&](const midi::Event& e) { sum += e.value; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 256);
}
BENCHMARK(Decode)->Repetitions(5)->ReportAggregatesOnly(true);

// 256 controller messages fed, then drained by apply(); bindings cc 0 … cc (n − 1) on tone.fm_index.
void drain(benchmark::State& state, int n, bool smooth) {
  std::string text = "[[entity]]\nname = \"ball\"\n[[voice]]\nname = \"tone\"\nentity = \"ball\"\n";
  for (int k = 0; k < n; ++k)
    text += "[[midi]]\nfrom = \"cc " + std::to_string(k) + "\"\nto = \"tone.fm_index\"\nout = [0, 10]\n" +
            (smooth ? "smooth = 0.05\n" : "");
  const auto loaded = scene::parse_patch(text, "bench.toml", ".");
  auto built = scene::Scene::build(*loaded.patch);
  scene::Scene& s = *built.scene;
  midi::MidiInput input;
  const int port = input.open_feed("bench").port;
  input.bind(s);
  // Each message taken by one binding: controllers 0 … n − 1 in turn.
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 256; ++k) {
    bytes.push_back(0xB0);
    bytes.push_back(static_cast<std::uint8_t>(k % n));
    bytes.push_back(static_cast<std::uint8_t>(k % 128));
  }
  for (auto _ : state) {
    state.PauseTiming();
    input.feed(port, bytes);
    state.ResumeTiming();
    input.apply(s);
  }
  state.SetItemsProcessed(state.iterations() * 256);
  state.counters["unbound"] = static_cast<double>(input.counts().unbound);
}
void Drain1(benchmark::State& state) { drain(state, 1, false); }
void Drain32(benchmark::State& state) { drain(state, 32, false); }
void Drain32Smoothed(benchmark::State& state) { drain(state, 32, true); }
BENCHMARK(Drain1)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(Drain32)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(Drain32Smoothed)->Repetitions(5)->ReportAggregatesOnly(true);

// Per message, against what a frame can spend: 256 messages a frame must stay far inside 1/60 s.
void print_summary(const bench::Medians& m) {
  std::printf("\nMIDI (medians, per message)                         CPU\n");
  std::printf("decode (3-byte CC, the port's thread)          %8.1f ns\n", m.cpu("Decode") / 256);
  std::printf("drain, 1 binding                               %8.1f ns\n", m.cpu("Drain1") / 256);
  std::printf("drain, 32 bindings                             %8.1f ns\n", m.cpu("Drain32") / 256);
  std::printf("drain, 32 bindings, smoothed                   %8.1f ns\n", m.cpu("Drain32Smoothed") / 256);
  std::printf("a frame of 256 messages, 32 bindings           %8.1f us   (a frame: 16667 us)\n",
              m.cpu("Drain32Smoothed") * 1e-3);
}

}  // namespace

int main(int argc, char** argv) { return versor::bench::run(argc, argv, print_summary); }
