// Every provided algebra against the reference model: products of full and of single-grade
// multivectors, including the spacetime algebra as a check that nothing is wired to 5 dimensions.
#include <gtest/gtest.h>

#include "support.hpp"

namespace {
using namespace versor::ga;
using versor::test::matches_reference;
using versor::test::random_mv;
using versor::test::to_reference;
namespace ref = versor::ga::reference;

template <class X, class Y>
void compare_all_products(std::mt19937& rng) {
  using A = typename X::algebra;
  const auto metric = versor::test::reference_metric<A>();
  for (int t = 0; t < 5; ++t) {
    const X a = random_mv<X>(rng);
    const Y b = random_mv<Y>(rng);
    const auto ra = to_reference(a), rb = to_reference(b);
    EXPECT_TRUE(matches_reference(a * b, ref::geometric(ra, rb, metric), 1e-11));
    EXPECT_TRUE(matches_reference(a ^ b, ref::outer(ra, rb, metric), 1e-11));
    EXPECT_TRUE(matches_reference(a <= b, ref::left_contraction(ra, rb, metric), 1e-11));
    EXPECT_TRUE(matches_reference(a % b, ref::commutator(ra, rb, metric), 1e-11));
    EXPECT_TRUE(matches_reference(right_contraction(a, b), ref::right_contraction(ra, rb, metric), 1e-11));
    EXPECT_TRUE(matches_reference(scalar_product(a, b), ref::scalar_product(ra, rb, metric), 1e-11));
    EXPECT_TRUE(matches_reference(hestenes_inner(a, b), ref::hestenes_inner(ra, rb, metric), 1e-11));
  }
}

template <class A>
class AgainstReference : public ::testing::Test {};
using Algebras = ::testing::Types<G3, CGA, CGA2, PGA, STA>;
TYPED_TEST_SUITE(AgainstReference, Algebras);

TYPED_TEST(AgainstReference, FullAndGradedProducts) {
  using A = TypeParam;
  std::mt19937 rng(31);
  using Full = MV<A, A::all_blades>;
  using Vec = MV<A, grade_set(A::dim, 1)>;
  using Biv = MV<A, grade_set(A::dim, 2)>;
  using Even = MV<A, select_grades(A::all_blades, 0b1010101)>;
  compare_all_products<Full, Full>(rng);
  compare_all_products<Vec, Biv>(rng);
  compare_all_products<Biv, Vec>(rng);
  compare_all_products<Even, Vec>(rng);
  compare_all_products<Even, Even>(rng);
}

TEST(Algebras, SpacetimeSignature) {
  using V = MV<STA, grade_set(4, 1)>;
  const V g0(1, 0, 0, 0), g1(0, 1, 0, 0);
  EXPECT_EQ((g0 * g0)[0], 1.0);
  EXPECT_EQ((g1 * g1)[0], -1.0);
  // a boost in the g0 g1 plane: exp(φ/2 g01) takes g0 to cosh φ g0 + sinh φ g1
  const double phi = 0.8;
  const auto B = std::cosh(phi / 2) + std::sinh(phi / 2) * (g0 ^ g1);
  const V moved = g0.spin(B);
  EXPECT_NEAR(moved[0], std::cosh(phi), 1e-14);
  EXPECT_NEAR(std::abs(moved[1]), std::sinh(phi), 1e-14);
  EXPECT_EQ(pseudoscalar_square<STA>, -1.0);
}

TEST(Algebras, ProjectiveDegenerateVector) {
  using P = MV<PGA, grade_set(4, 1)>;
  using E0 = MV<PGA, set_of({8})>;
  const E0 e0(1.0);
  const P e1(1, 0, 0, 0);
  EXPECT_EQ(decltype(e0 * e0)::size, 0u);  // e0² = 0 is a structural zero
  EXPECT_EQ((e1 * e1)[0], 1.0);
  EXPECT_EQ(pseudoscalar_square<PGA>, 0.0);
}

TEST(Algebras, PlaneConformalModel) {
  using Pnt = MV<CGA2, set_of({1, 2, 4, 8})>;
  auto up = [](double x, double y) { return Pnt(x, y, 1, 0.5 * (x * x + y * y)); };
  const auto d = up(1, 2) <= up(4, 6);
  EXPECT_NEAR(d[0], -12.5, 1e-12);  // −½ · 5²
  EXPECT_EQ(pseudoscalar_square<CGA2>, -1.0);
  EXPECT_EQ(type_name<decltype(up(0, 0) ^ up(1, 0))>(), "Par");
}

TEST(Algebras, EuclideanRotorComposition) {
  using Vec = MV<G3, set_of({1, 2, 4})>;
  const Vec a(1, 0, 0), b(0, 1, 0);
  const auto R = a * b;  // e12: rotation by π in the e12 plane
  EXPECT_EQ(type_name<decltype(R)>(), "Rot");
  const Vec v = Vec(1, 0, 0).spin(R);
  EXPECT_NEAR(v[0], -1, 1e-15);
}
}  // namespace
