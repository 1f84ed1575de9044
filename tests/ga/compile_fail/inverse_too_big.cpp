// expect: general inverse is implemented for algebras of up to 5 dimensions
#include <versor/ga/ga.hpp>
struct R6 : versor::ga::Metric<6> {
  static constexpr std::array<std::string_view, 6> basis{"e1", "e2", "e3", "e4", "e5", "e6"};
  static constexpr std::array<versor::ga::NamedType, 0> named{};
};
int main() {
  using namespace versor::ga;
  MV<R6, set_of({1, 2})> a;
  auto d = inverse(a);
  (void)d;
}
