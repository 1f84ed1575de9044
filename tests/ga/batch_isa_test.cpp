// The batch transform's run-time instruction-set paths (versor/ga/batch_isa.hpp): every path this CPU
// supports moves points as the reference model's sandwich M up(x) M̃ does (its Euclidean part over its
// weight), the names parse and nothing else does, and VERSOR_ISA picks the path (ctest runs this file
// once more with VERSOR_ISA=scalar and with =avx2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>
#include <versor/cga.hpp>

#include "support.hpp"
#include "versor/ga/batch_isa.hpp"

namespace {
using namespace versor::cga;
namespace ref = versor::ga::reference;
using versor::ga::Isa;

TEST(BatchIsa, EverySupportedPathMovesPointsAsTheReferenceSandwich) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-5, 5), a(-3, 3);  // the range and bound of sandwich_test's batch test
  const Rot r = Gen::rot(unit(Vec(u(rng), u(rng), u(rng))), a(rng));
  const Mot m = Mot(Gen::trs(u(rng), u(rng), u(rng)) * r);
  const ref::Metric metric = ref::Metric::conformal(3);
  const auto rm = versor::test::to_reference(m);
  constexpr std::size_t n = 1003;  // odd: the vector loops' tails run too
  std::vector<double> x0(n), y0(n), z0(n);
  for (std::size_t i = 0; i < n; ++i) x0[i] = u(rng), y0[i] = u(rng), z0[i] = u(rng);
  int paths = 0;
  for (Isa isa : {Isa::scalar, Isa::avx2, Isa::avx512}) {
    if (!versor::ga::isa_supported(isa)) continue;
    ++paths;
    auto x = x0, y = y0, z = z0;
    versor::ga::transform_points_isa(isa, m, x.data(), y.data(), z.data(), n);
    for (std::size_t i = 0; i < n; i += 7) {
      const auto moved = ref::geometric(ref::geometric(rm, versor::test::to_reference(point(x0[i], y0[i], z0[i])), metric),
                                        ref::reverse(rm), metric);
      const double w = moved[8];  // no
      ASSERT_NEAR(x[i], moved[1] / w, 1e-12) << versor::ga::isa_name(isa) << " point " << i;
      ASSERT_NEAR(y[i], moved[2] / w, 1e-12) << versor::ga::isa_name(isa) << " point " << i;
      ASSERT_NEAR(z[i], moved[4] / w, 1e-12) << versor::ga::isa_name(isa) << " point " << i;
    }
  }
  EXPECT_GE(paths, 1);
  EXPECT_TRUE(versor::ga::isa_supported(Isa::scalar));
}

TEST(BatchIsa, NamesParseAndOthersDoNot) {
  for (Isa isa : {Isa::scalar, Isa::avx2, Isa::avx512}) EXPECT_EQ(versor::ga::parse_isa(versor::ga::isa_name(isa)), isa);
  for (const char* bad : {"", "AVX2", "sse", "avx", "avx512 ", "scalar2"}) EXPECT_FALSE(versor::ga::parse_isa(bad)) << bad;
}

TEST(BatchIsa, EnvironmentChoosesThePath) {
  const char* env = std::getenv("VERSOR_ISA");
  const Isa chosen = versor::ga::chosen_isa();
  EXPECT_TRUE(versor::ga::isa_supported(chosen));
  if (env == nullptr) {  // the best the CPU has
    const Isa best = versor::ga::isa_supported(Isa::avx512) ? Isa::avx512
                     : versor::ga::isa_supported(Isa::avx2) ? Isa::avx2
                                                            : Isa::scalar;
    EXPECT_EQ(chosen, best);
  } else if (const auto want = versor::ga::parse_isa(env); want && versor::ga::isa_supported(*want)) {
    EXPECT_EQ(chosen, *want) << "VERSOR_ISA=" << env;
  }
  // the dispatched call takes that path: same bytes as the explicit one
  std::vector<double> x{1, 2, 3}, y{4, 5, 6}, z{7, 8, 9}, x2 = x, y2 = y, z2 = z;
  const Mot m = Mot(Gen::trs(1.0, 2.0, 3.0) * Gen::rot(Vec(0, 0, 1), 0.5));
  versor::ga::transform_points_dispatched(m, x.data(), y.data(), z.data(), 3);
  versor::ga::transform_points_isa(chosen, m, x2.data(), y2.data(), z2.data(), 3);
  EXPECT_EQ(x, x2);
  EXPECT_EQ(z, z2);
}
}  // namespace
