// expect: cannot combine multivectors of different algebras
#include <versor/cga.hpp>
int main() {
  versor::ga::MV<versor::ga::G3, versor::ga::set_of({1, 2, 4})> a;
  versor::cga::Vec b;
  auto c = a * b;
  (void)c;
}
