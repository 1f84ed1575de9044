// Memory layout of the named types: each is aligned to the largest power of two (≤ 64) dividing its
// size and never grows, so a std::vector of Mot (64 bytes) or Rot (32) never splits a value across
// two cache lines, and code that treats a value as n coefficients (sizeof = n · sizeof(T)) holds.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>
#include <versor/cga.hpp>

namespace {

// the truth, written out: size in bytes and the alignment expected of it
template <class X>
constexpr bool laid_out(std::size_t bytes, std::size_t align) {
  return sizeof(X) == bytes && alignof(X) == align && sizeof(X) == X::size * sizeof(typename X::value_type);
}
static_assert(laid_out<versor::cga::Mot>(64, 64) && laid_out<versor::cgaf::Mot>(32, 32));
static_assert(laid_out<versor::cga::Rot>(32, 32) && laid_out<versor::cgaf::Rot>(16, 16));
static_assert(laid_out<versor::cga::Trs>(32, 32) && laid_out<versor::cga::Dlp>(32, 32));
static_assert(laid_out<versor::cga::Pnt>(40, 8) && laid_out<versor::cgaf::Pnt>(20, 4));
static_assert(laid_out<versor::cga::Sph>(40, 8));
static_assert(laid_out<versor::cga::Lin>(48, 16) && laid_out<versor::cga::Dll>(48, 16));
static_assert(laid_out<versor::cga::Par>(80, 16) && laid_out<versor::cga::Cir>(80, 16));
static_assert(laid_out<versor::cga::Vec>(24, 8) && laid_out<versor::cgaf::Vec>(12, 4));
static_assert(laid_out<versor::cga::Sca>(8, 8) && laid_out<versor::cga::Bst>(88, 8));
static_assert(laid_out<versor::cga::Pss>(8, 8) && laid_out<versor::cgaf::Sca>(4, 4));

template <class X>
bool each_in_one_line(const std::vector<X>& xs) {
  for (const X& x : xs) {
    const auto first = reinterpret_cast<std::uintptr_t>(&x), last = first + sizeof(X) - 1;
    if (first / 64 != last / 64) return false;
  }
  return true;
}

TEST(Layout, VectorsOfMotorsAndRotorsKeepEachValueInOneCacheLine) {
  for (std::size_t n : {1u, 3u, 17u, 1000u}) {
    EXPECT_TRUE(each_in_one_line(std::vector<versor::cga::Mot>(n))) << n;
    EXPECT_TRUE(each_in_one_line(std::vector<versor::cga::Rot>(n))) << n;
    EXPECT_TRUE(each_in_one_line(std::vector<versor::cgaf::Mot>(n))) << n;
    EXPECT_TRUE(each_in_one_line(std::vector<versor::cgaf::Rot>(n))) << n;
  }
}

TEST(Layout, APointStillSplitsSomewhereInAVector) {
  // the 40-byte Pnt is not padded (it would grow by 60 %): some of eight consecutive ones straddle
  EXPECT_FALSE(each_in_one_line(std::vector<versor::cga::Pnt>(8)));
}
}  // namespace
