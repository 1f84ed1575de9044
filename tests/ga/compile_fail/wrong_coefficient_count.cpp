// expect: exactly one coefficient per blade
#include <versor/cga.hpp>
int main() {
  versor::cga::Pnt p(1.0, 2.0, 3.0);
  (void)p;
}
