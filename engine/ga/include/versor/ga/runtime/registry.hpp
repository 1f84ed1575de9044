// The registry of named types of the run-time layer: index ↔ blade set ↔ name, and blade names.
//
//     type k  =  CGA::named[k]  = (blade set, "Pnt", "Point"),   k = 0 .. type_count − 1
//
// A value's `type` (value.hpp) is such an index; sets that match no named type print as their blades
// in braces, "{e1,e2,e3,e123}" (the engine's set_name). Blades print in outer-product form of the null
// basis, factors ascending: "1", "e1", "e1^no", "no^ni", "e1^e2^e3^no^ni".
//
//     int k = type_index("Cir");            // also "Circle"; -1 if unknown
//     BladeSet s = type_set(k);             // cga_sets::Cir
//     std::string n = set_name(s);          // "Cir"
#pragma once

#include <string>
#include <string_view>

#include "versor/ga/runtime/value.hpp"

namespace versor::ga::runtime {

inline constexpr int type_count = static_cast<int>(Algebra::named.size());

[[nodiscard]] constexpr BladeSet type_set(int k) noexcept { return Algebra::named[static_cast<std::size_t>(k)].set; }
[[nodiscard]] constexpr std::string_view type_name(int k) noexcept {
  return Algebra::named[static_cast<std::size_t>(k)].name;
}
[[nodiscard]] constexpr std::string_view type_long_name(int k) noexcept {
  return Algebra::named[static_cast<std::size_t>(k)].long_name;
}

// Index of the named type called `name` (short "Pnt" or long "Point"), or -1.
[[nodiscard]] int type_index(std::string_view name) noexcept;

// "e1^no" (outer-product form, ascending factors), "1" for the scalar.
[[nodiscard]] std::string blade_name(Mask m);
// The named type's short name, or the blades in braces in compact form: "{e1,e2,e3,e123}".
[[nodiscard]] std::string set_name(BladeSet s);
// Bit k set when the set has a blade of grade k.
[[nodiscard]] constexpr unsigned grades_of(BladeSet s) noexcept {
  unsigned g = 0;
  for (Mask m = 0; m < max_blades; ++m)
    if (contains(s, m)) g |= 1u << grade(m);
  return g;
}

}  // namespace versor::ga::runtime
