// render_bench: what a frame of the picture costs on this machine's GL (llvmpipe in CI). A frame is:
// the draw list made from the moved elements (rounds cut by their projected size), drawn offscreen at
// 1280×720 (one sample, analytic antialiasing; or 4× MSAA, resolved), read back and handed to the PNG
// writer, whose two threads encode and write it while the next frame renders.
// The writer's queue is drained at the end of each timed run, so encoding counts in the frame rate.
//     render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <versor/render/draw.hpp>
#include <versor/render/offscreen.hpp>
#include <versor/render/png.hpp>

namespace {

using namespace versor::cga;
namespace render = versor::render;

// 1,000 elements: circles, point pairs, points, lines and dual spheres (wire), spread over a 6 m cube.
struct Elements {
  std::vector<Cir> circles;
  std::vector<Par> pairs;
  std::vector<Pnt> points, spheres;
  std::vector<Lin> lines;
  explicit Elements(int n) {
    for (int k = 0; k < n; ++k) {
      const double a = 0.7 * k, b = 1.3 * k;
      const Vec c(3 * std::sin(a), 3 * std::cos(b), 3 * std::sin(a + b));
      switch (k % 5) {
        case 0:
          circles.push_back(Cir(point(c + Vec(0.2, 0, 0)) ^ point(c + Vec(0, 0.2, 0)) ^ point(c - Vec(0.2, 0, 0))));
          break;
        case 1:
          pairs.push_back(Par(point(c) ^ point(c + Vec(0.1, 0.2, 0.1))));
          break;
        case 2:
          points.push_back(point(c));
          break;
        case 3:
          lines.push_back(Flat::line(point(c), Vec(std::cos(a), std::sin(a), 0.3)));
          break;
        default:
          spheres.push_back(Round::dls(c, 0.15));
      }
    }
  }
  // every element turned by the frame's rotor, then drawn
  void draw(render::DrawList& out, const Rot& r, const render::Detail& detail = {}) const {
    const render::Style s{.segments = 48, .extent = 0.5, .detail = detail};
    for (const auto& x : circles) render::draw(out, x.spin(r), s);
    for (const auto& x : pairs) render::draw(out, x.spin(r), s);
    for (const auto& x : points) render::draw(out, x.spin(r), s);
    for (const auto& x : lines) render::draw(out, x.spin(r), s);
    for (const auto& x : spheres) render::draw(out, x.spin(r), s);
  }
};

const std::filesystem::path folder = std::filesystem::temp_directory_path() / "versor_render_bench";

// Arguments: samples a pixel, PNG threads (0: no PNG at all, the picture is only read back), segments
// of rounds by projected size (1) or fixed (0).
void frames(benchmark::State& state, const std::function<void(render::DrawList&, int, const render::Detail&)>& make) {
  std::string why;
  if (!render::offscreen_available(&why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  const int samples = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  std::filesystem::create_directories(folder);
  render::Offscreen screen(1280, 720, samples);
  const auto camera = render::Camera::look_at(Vec(0, 2, 12), Vec(0, 0, 0));
  const render::Detail detail = state.range(2) ? camera.detail(720) : render::Detail{};
  render::DrawList list;
  render::Image image;
  render::PngWriter writer(4, std::max(1, threads));
  int frame = 0;
  for (auto _ : state) {
    list.clear();
    make(list, frame, detail);
    screen.render(list, camera, {0, 0, 0, 1}, image);
    if (threads > 0) writer.push(folder / ("frame" + std::to_string(frame % 8) + ".png"), image);
    ++frame;
  }
  writer.finish();  // the encoding of the last frames belongs to the run
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["segments"] = static_cast<double>(list.segment_count());
}

void BM_Frame1000Elements(benchmark::State& state) {
  const Elements e(1000);
  frames(state, [&](render::DrawList& list, int k, const render::Detail& d) {
    e.draw(list, Gen::rot(Vec(0, 1, 0), 0.01 * k), d);
  });
}
// {samples, PNG threads, detail}: the fast path first, then each saving undone alone
BENCHMARK(BM_Frame1000Elements)
    ->Args({1, 2, 1})
    ->Args({4, 2, 1})
    ->Args({1, 2, 0})
    ->Args({1, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3);

void BM_Frame10000MovingPoints(benchmark::State& state) {
  std::vector<Vec> base;
  for (int k = 0; k < 10000; ++k)
    base.emplace_back(4 * std::sin(0.37 * k), 3 * std::cos(0.91 * k), 2 * std::sin(1.3 * k));
  frames(state, [&](render::DrawList& list, int f, const render::Detail&) {
    const double t = f / 60.0;
    for (std::size_t k = 0; k < base.size(); ++k) {
      const Vec& p = base[k];
      list.point({p[0] + 0.3 * std::sin(t + 0.1 * k), p[1] + 0.3 * std::cos(t + 0.2 * k), p[2]}, {1, 1, 1, 1}, 4);
    }
  });
}
BENCHMARK(BM_Frame10000MovingPoints)
    ->Args({1, 2, 1})
    ->Args({4, 2, 1})
    ->Args({1, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3);

// One 1280×720 frame of the 1,000 elements encoded as PNG (the writer thread's work), and its size.
void BM_EncodePng(benchmark::State& state) {
  std::string why;
  if (!render::offscreen_available(&why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  render::Offscreen screen(1280, 720);
  const auto camera = render::Camera::look_at(Vec(0, 2, 12), Vec(0, 0, 0));
  render::DrawList list;
  Elements(1000).draw(list, Gen::rot(Vec(0, 1, 0), 0.3), camera.detail(720));
  const auto image = screen.render(list, camera, {0, 0, 0, 1});
  std::size_t bytes = 0;
  for (auto _ : state) bytes = render::encode_png(image).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

// The element layer alone (no GL): 1,000 elements into a draw list.
// Argument: segments by projected size (1) or fixed (0).
void BM_DrawList1000Elements(benchmark::State& state) {
  const Elements e(1000);
  const auto camera = render::Camera::look_at(Vec(0, 2, 12), Vec(0, 0, 0));
  const render::Detail detail = state.range(0) ? camera.detail(720) : render::Detail{};
  render::DrawList list;
  int k = 0;
  for (auto _ : state) {
    list.clear();
    e.draw(list, Gen::rot(Vec(0, 1, 0), 0.01 * k++), detail);
    benchmark::DoNotOptimize(list.lines.data());
  }
  state.counters["segments"] = static_cast<double>(list.segment_count());
}
BENCHMARK(BM_DrawList1000Elements)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
