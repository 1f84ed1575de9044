// expect: the dual needs an invertible pseudoscalar
#include <versor/ga/ga.hpp>
int main() {
  using namespace versor::ga;
  MV<PGA, set_of({1})> a;
  auto d = dual(a);
  (void)d;
}
