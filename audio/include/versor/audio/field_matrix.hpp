// The matrices that move an Ambisonic field (AmbiX: ACN, SN3D, no Condon–Shortley phase; ADM axes,
// coords.hpp) by a versor that keeps the sphere of directions (sphere_versor.hpp): b' = M b, with
// K = (N+1)² channels at order N.
//
// Rotation. For a rotation R, the field of a plane wave from u, Y(u), becomes the field from R u:
//   M Y(u) = Y(R u)   for every u, exactly,
// built degree by degree from the 3 × 3 block of degree 1 (R in the order y, z, x of ACN 1–3) by the
// recursion of Ivanic & Ruedenberg (J. Phys. Chem. 100, 6342 (1996); erratum 102, 9099 (1998)):
//   M^ℓ_{mm'} = u U + v V + w W,   U, V, W products of M¹ with M^{ℓ−1} (rotation_matrix below).
// The recursion is for orthonormal real harmonics; SN3D scales degree ℓ by a constant 1/√(2ℓ+1), which
// commutes with the block of that degree, so the same matrix rotates SN3D (tested against Y(R u)).
//
// Sphere maps. A sphere versor V (a rotor, a boost exp(∓½ φ t̂∧e−), any product) maps the directions
// by the Möbius map u ↦ g(u) with D(u) = (Λ (1, u))₀ (sphere_versor.hpp). The field of a plane wave from
// u should become w(u) times the field from g(u); the order-N matrix doing so in the mean over the
// sphere is the projection
//   M_kj = (2n_j + 1)/(4π) ∫ w(u) Y_k(g(u)) Y_j(u) dΩ(u)  ≈  (2n_j + 1)/P Σ_i w(u_i) Y_k(g(u_i)) Y_j(u_i)
// by quadrature on a spherical t-design of P points (detail/t_design.hpp). The weight w is a choice:
//   dominance  w = D        the Lorentz transformation itself: at order 1, M = Λ (in W, Y, Z, X), which
//                           is Gerzon's dominance with λ = e^φ; the pulled-to direction gains D = e^φ.
//   level      w = 1        every plane wave keeps its amplitude: the power of incoherent sources is kept.
//   diffuse    w = 1/D      √ of the Jacobian dΩ'/dΩ = 1/D²: the power per solid angle is kept, so a
//                           diffuse field stays diffuse (energy preserving for a diffuse field).
//   tensor     w = D^N      exact at every order: D^N Y_k(g(u)) is a polynomial of degree ≤ N in u (a
//                           homogeneous polynomial of degree N in (1, u), moved by Λ), so the quadrature
//                           of degree 2N is exact and M(V₁V₂) = M(V₁)M(V₂); but gains reach e^{Nφ}.
// For the others Y_k(g(u)) w(u) is rational in u and the order-N projection is not a representation:
// M(B(φ))M(B(−φ)) ≠ 1 (the truncation loses what the warp moved beyond order N). The quadrature's error
// against the exact integral (docs/audio.md, Sound fields: measured against a Gauss–Legendre product rule
// of degree 199) grows with φ; the mapper picks the design for the rapidity.
//
//   versor::audio::hoa::SphereMapper mapper(3);                     // tables: set-up only, allocates
//   double m[256];
//   versor::audio::hoa::rotation_matrix(3, rotation_part(l), m);    // l: a rotation's Lorentz
//   mapper.matrix(l, versor::audio::hoa::Weight::dominance, m);     // any sphere map, no allocation
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>
#include <versor/audio/sphere_versor.hpp>

namespace versor::audio::hoa {

inline constexpr int max_field_order = 3;
inline constexpr int max_field_channels = (max_field_order + 1) * (max_field_order + 1);

// The SN3D harmonics of order ≤ 3 at the unit direction u (ADM), ACN order, in double.
void sn3d(int order, const double u[3], double* y) noexcept;

// M (K × K, row-major, K = (order+1)²) with M Y(u) = Y(R u); r the 3 × 3 rotation (row-major, ADM).
void rotation_matrix(int order, const std::array<double, 9>& r, double* m) noexcept;

enum class Weight : std::uint8_t { dominance, level, diffuse, tensor };
[[nodiscard]] std::string_view weight_name(Weight w) noexcept;
// w(u) for the map's D(u) at order N.
[[nodiscard]] double weight_of(Weight w, double d, int order) noexcept;

class SphereMapper {
 public:
  // Tables of every embedded design of degree ≥ 2·order + 1 (set-up: allocates).
  explicit SphereMapper(int order);
  [[nodiscard]] int order() const noexcept { return order_; }
  [[nodiscard]] int channels() const noexcept { return channels_; }

  // M for the unit sphere versor's Λ (K × K row-major): rotations by rotation_matrix (exact), other maps
  // by quadrature on the design design_for(Λ) picks. No allocation.
  void matrix(const Lorentz& l, Weight w, double* m) const noexcept;
  // The quadrature alone on the design of degree t (an embedded degree; otherwise the largest).
  void matrix_on(const Lorentz& l, Weight w, int t, double* m) const noexcept;
  // The degree matrix() uses for Λ: the smallest whose quadrature error at this rapidity, measured for
  // each embedded design (docs/audio.md), is below 1e-6 relative, else the largest.
  [[nodiscard]] int design_for(const Lorentz& l, Weight w) const noexcept;
  [[nodiscard]] std::vector<int> degrees() const;

 private:
  struct Table {
    int degree = 0, points = 0;
    std::vector<double> u;  // points × 3 (both of each antipodal pair)
    std::vector<double> a;  // points × K: (2n_j + 1)/P · Y_j(u_i)
  };
  int order_, channels_;
  std::vector<Table> tables_;
};

}  // namespace versor::audio::hoa
