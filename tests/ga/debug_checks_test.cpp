// Debug builds catch an index past a type's coefficients (compiled with assertions on).
#undef NDEBUG
#include <gtest/gtest.h>

#include <versor/cga.hpp>

namespace {
TEST(DebugChecks, IndexPastTheEndAborts) {
  versor::cga::Vec v(1, 2, 3);
  volatile std::size_t i = 3;
  EXPECT_DEATH({ (void)v[i]; }, "index past the end");
  EXPECT_EQ(v[2], 3.0);
}
}  // namespace
