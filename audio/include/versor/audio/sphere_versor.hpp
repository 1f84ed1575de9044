// The versors that keep the unit sphere — the directions around the listener — to itself, and the map
// each makes of it (docs/audio.md, Sound fields).
//
// In the conformal model (docs/algebra.md) a direction u, |u| = 1, is the null vector
//     up(u) = no + u + ½ ni = u + e−                      (e− = no + ½ni, e+ = no − ½ni)
// and the unit sphere is the dual sphere e+. The even versors with V e+ Ṽ = e+ are those of the algebra
// of e1, e2, e3, e− alone (R^{3,1}): Spin⁺(3,1), whose sandwich is a Lorentz transformation Λ of
// (e−, e1, e2, e3) and whose action on the sphere is its conformal (Möbius) maps:
//     V up(u) Ṽ = D(u) up(u'),   D(u) = Λ₀₀ + Σⱼ Λ₀ⱼ uⱼ = −ni·(V up(u) Ṽ)
// u' = g(u) is the image direction, D the map's inverse linear scale at u (solid angles scale by 1/D²).
// Rotors R = exp(−θ/2 B) turn the sphere (D = 1). The boost
//     B(t) = exp(−½ |t| t̂∧e−) = cosh(|t|/2) − sinh(|t|/2) t̂∧e−      (Hyperbolic::translator, curved.hpp)
// — the translation of the Poincaré ball by |t| along t̂ — pulls every direction towards t̂ with rapidity
// φ = |t|, as a Lorentz boost warps the sky: with θ the angle from t̂ and β = tanh φ,
//     D = cosh φ + sinh φ cos θ,      cos θ' = (cos θ + β) / (1 + β cos θ)     (relativistic aberration)
// (so exp(+½ φ t̂∧e−) pulls towards −t̂). Products of versors compose their maps: Λ(V W) = Λ(V) Λ(W).
//
// Versors are in the engine's axes (x right, y up, z toward the viewer); Λ and the directions in ADM
// axes (coords.hpp: x front, y left, z up), the AmbiX convention, with row and column 0 the e− (time) part.
//
//   using namespace versor::audio;
//   SphereVersor v = sphere_boost({0.0, 0.0, -1.0}) * sphere_rotor(rot);   // pull towards the front
//   Lorentz l = lorentz_of(SphereVersor(v));
//   double u[3] = {0, 1, 0}, w[3];
//   double d = map_direction(l, u, w);          // the left moves towards the front; d = cosh(1) = 1.543
#pragma once
#include <array>
#include <versor/ga/cga_types.hpp>
#include <versor/ga/ga.hpp>

namespace versor::audio {

// The even sub-algebra of e1, e2, e3, e− in CGA's null-basis blades: 1, e_ij, e_i∧e− = e_i∧no + ½ e_i∧ni,
// e123∧e− (the pseudoscalar I₄ of R^{3,1}, I₄² = −1). The e_i∧ni coefficients are half the e_i∧no ones.
inline constexpr ga::BladeSet sphere_versor_set = [] {
  using namespace ga::cga_blades;
  return ga::set_of({s, e12, e13, e23, e1no, e2no, e3no, e1ni, e2ni, e3ni, e123no, e123ni});
}();
using SphereVersor = ga::MV<ga::CGA, sphere_versor_set, double>;

// A rotor as a sphere versor (its own blades).
[[nodiscard]] SphereVersor sphere_rotor(const ga::cga_t::Rot<double>& r) noexcept;
[[nodiscard]] SphereVersor sphere_rotor(const ga::cga_t::Rot<float>& r) noexcept;
// B(t) = cosh(|t|/2) − sinh(|t|/2) t̂∧e−: pulls the sphere towards t̂ with rapidity |t| (t = 0: 1).
[[nodiscard]] SphereVersor sphere_boost(const ga::cga_t::Vec<double>& t) noexcept;
// V / √(V Ṽ): V Ṽ = α + β I₄ for an even element of R^{3,1} (a complex number, I₄² = −1), so its square
// root is complex too; a zero or non-finite V gives the identity.
[[nodiscard]] SphereVersor sphere_normalised(const SphereVersor& v) noexcept;
// (1 − f) a + f b the shorter way (V and −V are one map), normalised: the path between two snapshots.
[[nodiscard]] SphereVersor sphere_lerp(const SphereVersor& a, const SphereVersor& b, double f) noexcept;

// The Lorentz matrix of a unit sphere versor, ADM axes, row-major: (t, x, y, z) with t the e− part.
struct Lorentz {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  [[nodiscard]] constexpr double operator()(int r, int c) const noexcept {
    return m[static_cast<std::size_t>(4 * r + c)];
  }
  // Λ₀₀ = cosh φ of the boost in the decomposition Λ = R₁ B(φ) R₂.
  [[nodiscard]] double rapidity() const noexcept;
  // True when Λ is a rotation (Λ₀₀ = 1 to 1e-12): the map keeps solid angles.
  [[nodiscard]] bool is_rotation() const noexcept;
};
// Λ from the sandwiches of e−, e1, e2, e3 (V assumed unit: V Ṽ = 1).
[[nodiscard]] Lorentz lorentz_of(const SphereVersor& v) noexcept;
// Λ₁ Λ₂: the map of V₁ V₂.
[[nodiscard]] Lorentz operator*(const Lorentz& a, const Lorentz& b) noexcept;
// u' = g(u) (unit, ADM) for a unit direction u; returns D(u) = (Λ (1, u))₀.
double map_direction(const Lorentz& l, const double u[3], double out[3]) noexcept;
// The 3 × 3 rotation of a rotation's Λ (row-major, ADM).
[[nodiscard]] std::array<double, 9> rotation_part(const Lorentz& l) noexcept;

}  // namespace versor::audio
