// A consumer of the installed package: the algebra (a circle through three points and its centre), the
// run-time layer (the same centre from an expression) and audio (a second rendered offline), each
// checked against its analytic value. Exits 0 when all agree, 1 with one line per disagreement.
//
// The circle through (2, 1, 0), (1, 2, 0), (0, 1, 0) is the unit circle about c = (1, 1, 0) in the xy
// plane, so Round::center gives up(c) = c + no + ½|c|² ni = (1, 1, 0, 1, 1) on Pnt{e1, e2, e3, no, ni},
// and Round::radius gives 1. A 1 kHz sine voice of 0 dB hard left with no distance law and no delay is
// sin(2π · 1000 · n / 48000) in the left channel and silence in the right.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string_view>
#include <vector>
#include <versor/audio/engine.hpp>
#include <versor/audio/offline.hpp>
#include <versor/audio/stereo.hpp>
#include <versor/cga.hpp>
#include <versor/ga/batch_isa.hpp>
#include <versor/runtime/error.hpp>
#include <versor/runtime/expression.hpp>

namespace va = versor::audio;
namespace vr = versor::runtime;
using namespace versor::cga;

namespace {

int failures = 0;
void check(bool ok, const char* what) {
  if (!ok) std::fprintf(stderr, "consumer: %s\n", what);
  failures += !ok;
}

}  // namespace

int main() {
  // The algebra.
  const Cir circle = point(2, 1, 0) ^ point(1, 2, 0) ^ point(0, 1, 0);
  const Pnt center = Round::center(circle);
  const std::array<double, 5> expected{1, 1, 0, 1, 1};
  for (std::size_t k = 0; k < expected.size(); ++k)
    check(std::fabs(center[k] - expected[k]) < 1e-12, "Round::center of the circle is not up(1, 1, 0)");
  check(std::fabs(Round::radius(circle) - 1) < 1e-12, "Round::radius of the circle is not 1");

  // The batch transform on the path the CPU chose: a translation by (1, 2, 3) moves (1, 0, 0) to (2, 2, 3).
  std::array<double, 2> xs{1, 0}, ys{0, 0}, zs{0, 0};
  versor::ga::transform_points_dispatched(Trs(1, -0.5, -1, -1.5) * Rot(1, 0, 0, 0), xs.data(), ys.data(), zs.data(), xs.size());
  check(std::fabs(xs[0] - 2) < 1e-12 && std::fabs(ys[0] - 2) < 1e-12 && std::fabs(zs[0] - 3) < 1e-12 &&
            std::fabs(xs[1] - 1) < 1e-12,
        "the dispatched batch transform did not translate by (1, 2, 3)");

  // The run-time layer: the circle bound to a name, its centre computed by an expression.
  const std::array<std::string_view, 1> names{"k"};
  const std::string_view source = "Round::center(k)";
  vr::Result<vr::Expression> e = vr::Expression::compile(source, names);
  if (!e) {
    std::fprintf(stderr, "consumer: %s\n", vr::format_error(source, e.error()).c_str());
    return 1;
  }
  const std::array<vr::Value, 1> values{vr::Value::from(circle)};
  vr::Result<vr::Value> v = e->evaluate(values);
  check(static_cast<bool>(v), "the expression failed");
  if (v)
    for (std::size_t k = 0; k < Pnt::size; ++k)
      check(std::fabs(v->get(Pnt::blades[k]) - expected[k]) < 1e-12, "the expression's centre is not up(1, 1, 0)");
  const std::string_view radius_source = "Round::radius(point(2, 1, 0) ^ point(1, 2, 0) ^ point(0, 1, 0))";
  vr::Result<vr::Expression> r = vr::Expression::compile(radius_source, {});
  vr::Result<double> radius = r ? r->evaluate_number({}) : vr::Result<double>(r.error());
  check(radius && std::fabs(*radius - 1) < 1e-12, "the expression's radius is not 1");

  // Audio: one second rendered offline.
  va::Engine engine({.max_voices = 4, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
                    std::make_unique<va::StereoPanner>());
  const va::VoiceParams tone{.frequency = 1000.0f, .gain_db = 0.0f, .attack = 0.0f, .decay = 0.0f, .release = 0.0f};
  check(engine.command_queue(0).try_enqueue(va::Command::voice_on(1, 0, tone, {-1, 0, 0})), "voice_on refused");
  std::vector<float> left, right;
  va::OfflineRenderer renderer(engine, 60.0);
  renderer.render(
      48000, [](std::int64_t, std::int64_t) {},
      [&](const float* const* out, int n) {
        left.insert(left.end(), out[0], out[0] + n);
        right.insert(right.end(), out[1], out[1] + n);
      });
  check(left.size() == 48000 && right.size() == 48000, "the render is not 48000 frames");
  // The first 0.1 s sample by sample; the whole second by its RMS (1/√2 for a unit sine over whole
  // periods) and its upward zero crossings, one a period after the first sample's (999: the 1000th is
  // sample 48000), which a phase drift of the float oscillator's increment (a few 1e-4 over the second)
  // leaves unchanged.
  double worst_left = 0, worst_right = 0, energy = 0;
  int crossings = 0;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const double sine = std::sin(2 * std::numbers::pi * 1000.0 * static_cast<double>(i) / 48000.0);
    if (i < 4800) worst_left = std::fmax(worst_left, std::fabs(left[i] - sine));
    worst_right = std::fmax(worst_right, std::fabs(right[i]));
    energy += static_cast<double>(left[i]) * left[i];
    crossings += i > 0 && left[i - 1] < 0 && left[i] >= 0;
  }
  const double rms = std::sqrt(energy / static_cast<double>(left.size()));
  check(worst_left < 1e-4, "the left channel is not the 1 kHz sine");
  check(std::fabs(rms - std::numbers::sqrt2 / 2) < 1e-4, "the left channel's RMS is not 1/sqrt(2)");
  check(crossings == 999, "the left channel does not cross zero upward once a period");
  check(worst_right < 1e-6, "sound in the right channel");

  std::printf(
      "consumer: centre (%g, %g, %g), radius %g; the expression agrees; 1 s rendered: |left - sine| <= %.1e over "
      "0.1 s, RMS %.6f, %d upward zero crossings\n",
      center[0], center[1], center[2], Round::radius(circle), worst_left, rms, crossings);
  return failures == 0 ? 0 : 1;
}
