// render_bench: what a frame of the picture costs on this machine's GL (llvmpipe in CI). A frame is:
// the draw list made from the moved elements (rounds cut by their projected size), drawn offscreen at
// 1280×720 (one sample, analytic antialiasing; or 4× MSAA, resolved), read back and handed to the PNG
// writer, whose two threads encode and write it while the next frame renders.
// The writer's queue is drained at the end of each timed run, so encoding counts in the frame rate.
//     render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <png.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <versor/render/draw.hpp>
#include <versor/render/offscreen.hpp>
#include <versor/render/png.hpp>
#ifdef VERSOR_RENDER_HAVE_SCENE
#include <versor/render/scene_picture.hpp>
#include <versor/scene/patch.hpp>
#endif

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

// The encoder before libdeflate, kept to compare (the same rows, the same Up filter): libpng and zlib level 1.
void append(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void flush(png_structp) {}
std::vector<unsigned char> encode_png_zlib(const render::Image& picture) {
  std::vector<unsigned char> out;
  out.reserve(picture.rgba.size() / 8);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<unsigned char> row(3 * static_cast<std::size_t>(picture.width));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return {};
  }
  png_set_write_fn(png, &out, append, flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(picture.width), static_cast<png_uint_32>(picture.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  for (int y = 0; y < picture.height; ++y) {
    const std::uint8_t* src = picture.pixel(0, y);
    for (int x = 0; x < picture.width; ++x) std::memcpy(&row[3 * static_cast<std::size_t>(x)], src + 4 * x, 3);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

const std::filesystem::path folder = std::filesystem::temp_directory_path() / "versor_render_bench";

// Arguments: samples a pixel, PNG threads (0: no PNG at all, the picture is only read back), segments
// of rounds by projected size (1) or fixed (0), the encoder (1: libdeflate and the picture handed over
// without a copy, as now; 0: libpng with zlib level 1 and a copy, as before; 2: as 1, and pipelined:
// Offscreen::render_next reads the frame before back while this one rasterises).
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
  const bool now = state.range(3) != 0, pipelined = state.range(3) == 2;
  render::PngWriter writer(4, std::max(1, threads), now ? render::encode_png : encode_png_zlib);
  int frame = 0;
  for (auto _ : state) {
    list.clear();
    make(list, frame, detail);
    if (pipelined) {  // the frame before comes back; this one rasterises while the next list is made
      if (!screen.render_next(list, camera, {0, 0, 0, 1}, image)) {
        ++frame;
        continue;
      }
    } else {
      screen.render(list, camera, {0, 0, 0, 1}, image);
    }
    if (threads > 0) {
      const auto file = folder / ("frame" + std::to_string(frame % 8) + ".png");
      if (now)
        writer.exchange(file, image);
      else
        writer.push(file, image);
    }
    ++frame;
  }
  if (pipelined && screen.finish(image) && threads > 0) writer.exchange(folder / "last.png", image);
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
// {samples, PNG threads, detail, encoder}: the fast path first, then each saving undone alone
BENCHMARK(BM_Frame1000Elements)
    ->Args({1, 2, 1, 2})
    ->Args({1, 2, 1, 1})
    ->Args({1, 2, 1, 0})
    ->Args({1, 0, 1, 2})
    ->Args({1, 1, 1, 2})
    ->Args({4, 2, 1, 1})
    ->Args({1, 2, 0, 1})
    ->Args({1, 0, 1, 1})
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
    ->Args({1, 2, 1, 2})
    ->Args({1, 2, 1, 1})
    ->Args({1, 2, 1, 0})
    ->Args({4, 2, 1, 1})
    ->Args({1, 0, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3);

#ifdef VERSOR_RENDER_HAVE_SCENE
// A 64³ hyper fluid stirred at its middle, drawn as its tracers (21³ = 9,261 moving points) and 6³ arrows:
// one step of the Scene (the fluid's own cost), the tracers carried, the picture drawn, rendered and its PNG
// queued. Argument: 1 the whole frame; 0 the Scene's step alone (what the picture adds is the difference).
void BM_Field64(benchmark::State& state) {
  std::string why;
  if (!render::offscreen_available(&why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  auto loaded = versor::scene::parse_patch(R"~(
[render.camera]
position = [0, 0, 7]
[[entity]]
name = "flow"
kind = "hyper_fluid"
cells = [64, 64, 64]
spacing = 0.0625
origin = [-2, -2, -2]
viscosity = 0.001
[[entity.force]]
position = [0, 0, 0]
vector = "vec(cos(t), 0.3, sin(t))"
radius = 1
)~",
                                           "field.toml", folder);
  auto built = versor::scene::Scene::build(*loaded.patch);
  if (!built) {
    state.SkipWithError("the field's patch was not built");
    return;
  }
  auto& scene = *built.scene;
  const bool picture_too = state.range(0) != 0;
  std::filesystem::create_directories(folder);
  render::Offscreen screen(1280, 720);
  render::ScenePicture picture(scene);
  render::DrawList list;
  render::Image image;
  render::PngWriter writer(4, 2);
  int frame = 0;
  for (auto _ : state) {
    scene.step();
    if (!picture_too) continue;
    picture.record(scene);
    list.clear();
    picture.draw(list, scene);
    screen.render(list, picture.camera(scene), picture.background(), image);
    writer.exchange(folder / ("field" + std::to_string(frame++ % 8) + ".png"), image);
  }
  writer.finish();
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(list.points.size());
}
BENCHMARK(BM_Field64)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);
#endif

// One 1280×720 frame of the 1,000 elements encoded as PNG (the writer thread's work), and its size.
// Argument: the encoder (1: libdeflate, now; 0: libpng and zlib, before).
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
  const auto encode = state.range(0) ? render::encode_png : encode_png_zlib;
  for (auto _ : state) bytes = encode(image).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodePng)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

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
