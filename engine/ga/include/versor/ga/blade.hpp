// Blades as bit masks, and sets of blades as bit masks of masks.
//
// A basis blade of an n-dimensional algebra is the outer product of some basis vectors, factors in
// ascending order: bit i of its mask says whether vector i is a factor. Its grade is the number of
// factors. Reordering the factors of a ∧ b into ascending order costs one sign flip per pair
// (x in a, y in b) with x > y:
//
//     e_a e_b = reorder_sign(a, b) · (metric factor) · e_{a xor b}
//
// A *blade set* is a 64-bit number whose bit m says whether blade m is present (so algebras of up to
// six dimensions, 64 blades). A multivector type stores its coefficients in the canonical order of its
// set: by grade, then by mask — e.g. {e12, e13, e23} or {1, e12, e13, e23, e1∞, e2∞, e3∞, e123∞}.
//
//     static_assert(reorder_sign(0b10, 0b01) == -1);          // e2 e1 = -e12
//     constexpr BladeSet rot = set_of({0b000, 0b011, 0b101, 0b110});
//     static_assert(blade_index(rot, 0b101) == 2);             // Rot{1, e12, e13, e23}[2] is e13
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <initializer_list>

// Forces inlining of the small straight-line functions the products expand to.
#define VERSOR_INLINE [[gnu::always_inline]] inline
// The same for the index-sequence lambdas inside them: without it GCC calls a large product's lambda
// out of line, and its result goes through memory (a store-forwarding stall on every chained use).
#define VERSOR_INLINE_LAMBDA __attribute__((always_inline))

namespace versor::ga {

using Mask = std::uint32_t;      // one basis blade: bit i = basis vector i
using BladeSet = std::uint64_t;  // a set of blades: bit m = blade with mask m

inline constexpr int max_dimension = 6;  // 2^6 = 64 blades fit a BladeSet

[[nodiscard]] constexpr int grade(Mask m) noexcept { return std::popcount(m); }

// Sign of reordering the factors of e_a e_b into ascending order (thesis §6.3, algorithm 2).
[[nodiscard]] constexpr int reorder_sign(Mask a, Mask b) noexcept {
  int swaps = 0;
  for (a >>= 1; a != 0; a >>= 1) swaps += std::popcount(a & b);
  return (swaps & 1) ? -1 : 1;
}

// Signs of the grade automorphisms on a blade of grade k (thesis §4.1, equations 4.1–4.3).
[[nodiscard]] constexpr int reverse_sign(int k) noexcept { return ((k * (k - 1) / 2) & 1) ? -1 : 1; }
[[nodiscard]] constexpr int involute_sign(int k) noexcept { return (k & 1) ? -1 : 1; }
[[nodiscard]] constexpr int conjugate_sign(int k) noexcept { return ((k * (k + 1) / 2) & 1) ? -1 : 1; }

[[nodiscard]] constexpr bool contains(BladeSet s, Mask m) noexcept { return (s >> m) & 1u; }
[[nodiscard]] constexpr int set_size(BladeSet s) noexcept { return std::popcount(s); }

[[nodiscard]] constexpr BladeSet set_of(std::initializer_list<Mask> blades) noexcept {
  BladeSet s = 0;
  for (Mask m : blades) s |= BladeSet{1} << m;
  return s;
}

// All blades of grade k in an n-dimensional algebra.
[[nodiscard]] constexpr BladeSet grade_set(int n, int k) noexcept {
  BladeSet s = 0;
  for (Mask m = 0; m < (Mask{1} << n); ++m)
    if (grade(m) == k) s |= BladeSet{1} << m;
  return s;
}

[[nodiscard]] constexpr BladeSet full_set(int n) noexcept {
  return n >= 6 ? ~BladeSet{0} : (BladeSet{1} << (Mask{1} << n)) - 1;
}

// Blades of s whose grade is in the bit set `grades` (bit k = grade k).
[[nodiscard]] constexpr BladeSet select_grades(BladeSet s, unsigned grades) noexcept {
  BladeSet r = 0;
  for (Mask m = 0; m < 64; ++m)
    if (contains(s, m) && ((grades >> grade(m)) & 1u)) r |= BladeSet{1} << m;
  return r;
}

// The blades of s in canonical order: by grade, then by mask.
template <BladeSet S>
[[nodiscard]] constexpr auto blade_list() noexcept {
  std::array<Mask, set_size(S)> list{};
  std::size_t n = 0;
  for (int k = 0; k <= max_dimension; ++k)
    for (Mask m = 0; m < 64; ++m)
      if (contains(S, m) && grade(m) == k) list[n++] = m;
  return list;
}

// The position of every blade of s in canonical order (−1 for blades not in s), in one pass.
template <BladeSet S>
[[nodiscard]] constexpr std::array<int, 64> index_table() noexcept {
  std::array<int, 64> index{};
  for (auto& i : index) i = -1;
  int n = 0;
  for (int k = 0; k <= max_dimension; ++k)
    for (Mask m = 0; m < 64; ++m)
      if (contains(S, m) && grade(m) == k) index[m] = n++;
  return index;
}

// Position of blade m in the canonical order of s, or -1 when m is not in s.
[[nodiscard]] constexpr int blade_index(BladeSet s, Mask m) noexcept {
  if (!contains(s, m)) return -1;
  int index = 0;
  for (Mask x = 0; x < 64; ++x)
    if (contains(s, x) && (grade(x) < grade(m) || (grade(x) == grade(m) && x < m))) ++index;
  return index;
}

}  // namespace versor::ga
