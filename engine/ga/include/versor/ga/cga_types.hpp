// The named types of the 3D conformal model as templates of the scalar type, for generic code
// (the garden's functions take and return these): cga_t::Pnt<T> is versor::cga::Pnt for T = double
// and versor::cgaf::Pnt for T = float.
//
//     template <class T> cga_t::Pnt<T> centre(const cga_t::Cir<T>& c);
#pragma once

#include "versor/ga/algebras.hpp"
#include "versor/ga/multivector.hpp"

namespace versor::ga::cga_t {
// clang-format off
template <class T> using Sca = MV<CGA, cga_sets::Sca, T>;
template <class T> using Vec = MV<CGA, cga_sets::Vec, T>;
template <class T> using Biv = MV<CGA, cga_sets::Biv, T>;
template <class T> using Tri = MV<CGA, cga_sets::Tri, T>;
template <class T> using Pnt = MV<CGA, cga_sets::Pnt, T>;
template <class T> using Par = MV<CGA, cga_sets::Par, T>;
template <class T> using Cir = MV<CGA, cga_sets::Cir, T>;
template <class T> using Sph = MV<CGA, cga_sets::Sph, T>;
template <class T> using Flp = MV<CGA, cga_sets::Flp, T>;
template <class T> using Lin = MV<CGA, cga_sets::Lin, T>;
template <class T> using Dll = MV<CGA, cga_sets::Dll, T>;
template <class T> using Pln = MV<CGA, cga_sets::Pln, T>;
template <class T> using Dlp = MV<CGA, cga_sets::Dlp, T>;
template <class T> using Mnk = MV<CGA, cga_sets::Mnk, T>;
template <class T> using Drv = MV<CGA, cga_sets::Drv, T>;
template <class T> using Drb = MV<CGA, cga_sets::Drb, T>;
template <class T> using Drt = MV<CGA, cga_sets::Drt, T>;
template <class T> using Tnv = MV<CGA, cga_sets::Tnv, T>;
template <class T> using Tnb = MV<CGA, cga_sets::Tnb, T>;
template <class T> using Tnt = MV<CGA, cga_sets::Tnt, T>;
template <class T> using Rot = MV<CGA, cga_sets::Rot, T>;
template <class T> using Trs = MV<CGA, cga_sets::Trs, T>;
template <class T> using Mot = MV<CGA, cga_sets::Mot, T>;
template <class T> using Dil = MV<CGA, cga_sets::Dil, T>;
template <class T> using Trv = MV<CGA, cga_sets::Trv, T>;
template <class T> using Pss = MV<CGA, cga_sets::Pss, T>;
template <class T> using Ori = MV<CGA, cga_sets::Ori, T>;
template <class T> using Inf = MV<CGA, cga_sets::Inf, T>;
template <class T> using Bst = MV<CGA, cga_sets::Bst, T>;
// clang-format on

// True for multivector types of the 3D conformal model.
template <class X>
concept Conformal = Multivector<X> && std::is_same_v<typename X::algebra, CGA>;

// The conformal point of a Euclidean position: no + x + ½|x|² ni.
template <class T>
[[nodiscard]] constexpr Pnt<T> point(T x, T y, T z) noexcept {
  return Pnt<T>(x, y, z, T(1), T(0.5) * (x * x + y * y + z * z));
}
template <class T>
[[nodiscard]] constexpr Pnt<T> point(const Vec<T>& v) noexcept {
  return point(v[0], v[1], v[2]);
}
}  // namespace versor::ga::cga_t
