// Antipodal spherical t-designs: point sets {±x_1, …, ±x_K} on the unit sphere whose mean of every
// polynomial of degree ≤ t is its mean over the sphere (Delsarte, Goethals & Seidel 1977), so that
//   (1/2K) Σ_i (f(x_i) + f(−x_i)) = (1/4π) ∫ f dΩ     for deg f ≤ t.
// Generated once by audio/tools/t_design_gen.cpp into audio/src/t_designs.cpp (each table holds one point
// of every pair); tests/audio/field_test.cpp checks every moment of degree 1 … t is zero.
//
//   for (const auto& d : versor::audio::detail::t_designs()) { /* d.degree, d.pairs, d.points */ }
#pragma once
#include <span>

namespace versor::audio::detail {

struct TDesign {
  int degree = 0;                  // t (odd)
  int pairs = 0;                   // K: 2K points
  const double* points = nullptr;  // K × 3: x, y, z of one point of each pair
};

// Every embedded design, by increasing degree.
[[nodiscard]] std::span<const TDesign> t_designs() noexcept;

}  // namespace versor::audio::detail
