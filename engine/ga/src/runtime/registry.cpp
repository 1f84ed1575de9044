// The registry of named types: lookup by name and the printing of blades and blade sets.
#include "versor/ga/runtime/registry.hpp"

#include "versor/ga/names.hpp"

namespace versor::ga::runtime {

int type_index(std::string_view name) noexcept {
  for (int k = 0; k < type_count; ++k)
    if (type_name(k) == name || type_long_name(k) == name) return k;
  return -1;
}

std::string blade_name(Mask m) { return ga::blade_name<Algebra>(m); }

std::string set_name(BladeSet s) { return ga::set_name<Algebra>(s); }

}  // namespace versor::ga::runtime
