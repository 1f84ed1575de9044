// expect: different scalar types
#include <versor/cga.hpp>
int main() {
  auto c = versor::cga::Vec() * versor::cgaf::Vec();
  (void)c;
}
