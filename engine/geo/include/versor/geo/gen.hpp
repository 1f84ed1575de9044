// Gen: versors and their generators (thesis §4.4–4.8, Table 17). Every exponential is exact —
// `Gen::rot(B) = exp(B)`, `Gen::mot(L) = exp(L)` — and `Gen::log` is its inverse on the principal
// branch, so `Gen::mot(Gen::log(M)) = M` and `Gen::log(Gen::mot(L)) = L` for |B| < π.
//
//     rot(B)      = cos|B| + sin|B| B/|B|                        B a Euclidean bivector, B² = −|B|²
//     rot(a, θ)   = exp(−θ/2 a I₃)        right-handed turn by θ about the unit axis a (docs/algebra.md)
//     trs(t)      = 1 − ½ t ni            translation by +t;   trs(d) = exp(d) = 1 + d for d ∈ Drv
//     mot(B + n∞) = cos θ + (sin θ/θ) B + [(sin θ/θ) n∥ + cos θ n⊥] ∞ + (sin θ/θ)(n·a) I₃∞
//                   with θ = |B|, a = −B I₃ (|a| = θ) the axis, n⊥ = (n·a) a/θ², n∥ = n − n⊥
//     dil(s)      = exp(½ ln s E) = cosh(½ ln s) + sinh(½ ln s) E      scale by s about the origin
//     trv(t)      = exp(no ∧ t) = 1 + no ∧ t                            the transversor (boost)
//     bst(P)      = exp(P) for a point-pair generator P with P² = λ scalar:
//                   cosh √λ + sinh √λ P/√λ (λ > 0), cos √−λ + sin √−λ P/√−λ (λ < 0), 1 + P (λ = 0)
//     ratio(a, b) = (1 + b a)/√(2(1 + a·b))                             the rotor taking a to b
//
//     using namespace versor::cga;
//     Mot m = Gen::mot(Dll(0, 0, -0.5 * pi / 2, 0, 0, -0.5));  // a quarter screw about e1... see docs
//     Dll l = Gen::log(m);                                       // back to the generator
//     Pnt q = point(1, 0, 0).spin(Gen::trs(Vec(0, 2, 0)));      // point(1, 2, 0)
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "versor/ga/ga.hpp"
#include "versor/geo/detail/series.hpp"
#include "versor/geo/detail/trig.hpp"

namespace versor::geo::Gen {

using namespace ::versor::ga::cga_t;
namespace cb = ::versor::ga::cga_blades;

// --- rotors ---------------------------------------------------------------------------------------

// exp(B) = cos|B| + sin|B| B/|B| for a Euclidean bivector B.
template <class T>
[[nodiscard]] Rot<T> rot(const Biv<T>& b) noexcept {
  const T theta = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const auto sc = detail::sin_cos(theta);
  const T s = std::abs(theta) < detail::sinc_series_bound<T> ? T(1) - theta * theta / T(6) : sc.sin / theta;
  return Rot<T>(sc.cos, s * b[0], s * b[1], s * b[2]);
}

// The unit bivector dual to a vector: a I₃ = a3 e12 − a2 e13 + a1 e23.
template <class T>
[[nodiscard]] constexpr Biv<T> plane_of(const Vec<T>& a) noexcept {
  return Biv<T>(a[2], -a[1], a[0]);
}
// The axis vector of a bivector: −B I₃, so that plane_of(axis_of(B)) = B.
template <class T>
[[nodiscard]] constexpr Vec<T> axis_of(const Biv<T>& b) noexcept {
  return Vec<T>(b[2], -b[1], b[0]);
}

// exp(−θ/2 a I₃): a right-handed turn by θ about the unit axis a (a = e3, θ = π/2 takes e1 to e2).
template <class T>
[[nodiscard]] Rot<T> rot(const Vec<T>& axis, T angle) noexcept {
  return rot(T(-0.5) * angle * plane_of(axis));
}

// log(R): the bivector B with exp(B) = R and |B| ≤ π. For R = −1 (a full turn, no plane) B = π e12.
template <class T>
[[nodiscard]] Biv<T> log(const Rot<T>& r) noexcept {
  const T sn = std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  const T theta = detail::atan2(sn, r[0]);
  if (sn == T(0)) return r[0] >= T(0) ? Biv<T>(0, 0, 0) : Biv<T>(std::numbers::pi_v<T>, 0, 0);
  const T k = theta / sn;
  return Biv<T>(k * r[1], k * r[2], k * r[3]);
}

// --- translators ------------------------------------------------------------------------------------

// 1 − ½ t ni: moves points by +t.
template <class T>
[[nodiscard]] constexpr Trs<T> trs(const Vec<T>& t) noexcept {
  return Trs<T>(T(1), T(-0.5) * t[0], T(-0.5) * t[1], T(-0.5) * t[2]);
}
template <class T>
[[nodiscard]] constexpr Trs<T> trs(T x, T y, T z) noexcept {
  return trs(Vec<T>(x, y, z));
}
// exp(d) = 1 + d for a direction vector d = d_i e_i∧ni (d² = 0).
template <class T>
[[nodiscard]] constexpr Trs<T> trs(const Drv<T>& d) noexcept {
  return Trs<T>(T(1), d[0], d[1], d[2]);
}
// log(T) = (T − 1)/⟨T⟩₀ as a direction vector.
template <class T>
[[nodiscard]] constexpr Drv<T> log(const Trs<T>& t) noexcept {
  return Drv<T>(t[1] / t[0], t[2] / t[0], t[3] / t[0]);
}
// The translation a translator performs: t = −2 (T − 1)/⟨T⟩₀.
template <class T>
[[nodiscard]] constexpr Vec<T> translation(const Trs<T>& t) noexcept {
  return Vec<T>(T(-2) * t[1] / t[0], T(-2) * t[2] / t[0], T(-2) * t[3] / t[0]);
}

// --- motors -------------------------------------------------------------------------------------------

// exp(L) for a dual line L = B + n∞ of any pitch (see the header for the formula). Every coefficient is
// sin θ · x + cos θ · y, with x and y computed while sincos runs (n⊥ = (n·a) a/θ², r = 1/θ):
//     x = (0, r B, r (n − n⊥), r (n·a)),   y = (1, 0, n⊥, 0)
// so after the call only one multiply and one fused multiply-add per coefficient are left, and no
// division: r = θ · (1/θ²), the division taken beside the square root, not after it. Nothing cancels
// (n − n⊥ = n∥ is n's part in B's plane), so no series is needed; only θ → 0 makes sin θ · r a 0 · ∞,
// and θ is raised to ε there, where sin θ/θ and cos θ are 1 to the last bit: no branch.
template <class T>
[[nodiscard]] Mot<T> mot(const Dll<T>& l) noexcept {
  const T a0 = l[2], a1 = -l[1], a2 = l[0];  // axis a = −B I₃, |a| = θ
  const T n0 = l[3], n1 = l[4], n2 = l[5];
  const T theta = std::sqrt(a0 * a0 + a1 * a1 + a2 * a2);
  const T th = theta < std::numeric_limits<T>::epsilon() ? std::numeric_limits<T>::epsilon() : theta;
  const T inv2 = T(1) / (th * th), r = th * inv2;
  const T p = n0 * a0 + n1 * a1 + n2 * a2, pa = p * inv2;  // n·a; |n⊥| ≤ |n| also when θ is raised
  const T m0 = pa * a0, m1 = pa * a1, m2 = pa * a2;        // n⊥
  alignas(Mot<T>) const T x[8] = {0, r * l[0], r * l[1], r * l[2], r * (n0 - m0), r * (n1 - m1), r * (n2 - m2), r * p};
  alignas(Mot<T>) const T y[8] = {1, 0, 0, 0, m0, m1, m2, 0};
  const auto sc = detail::sin_cos(th);  // one call for both
  Mot<T> m;
  for (std::size_t i = 0; i < 8; ++i) m.c[i] = sc.sin * x[i] + sc.cos * y[i];  // one vector FMA
  return m;
}

}  // namespace versor::geo::Gen
namespace versor::geo::detail {
// log(M) of a motor with no plane or a vanishing one (Gen::log), θ < 1e-2 (θ = 0 for sn = 0), with
// sn = |⟨M⟩₂|: f = (θ/sin θ)/norm and k a = g b', g = k0 p (f norm) f, from the series of θ/sin θ and
// (cos θ − sin θ/θ)/θ² (series.hpp).
template <class T>
[[nodiscard]] ga::cga_t::Dll<T> motor_log_series(const ga::cga_t::Mot<T>& m, T sn, T theta) noexcept {
  T sc = m[0], t0 = m[4], t1 = m[5], t2 = m[6], q = m[7];
  const T b12 = m[1], b13 = m[2], b23 = m[3];
  if (sn == T(0) && sc < T(0)) {  // −(translator): use −M
    sc = -sc, t0 = -t0, t1 = -t1, t2 = -t2, q = -q;
  }
  const T theta2 = theta * theta;
  const T norm = std::sqrt(sc * sc + sn * sn);
  const T inv_sinc = inverse_sinc_series(theta2);  // θ/sin θ
  const T f = inv_sinc / norm;
  const T g = cos_minus_sinc_over_sq_series(theta2) * (f * q) * inv_sinc * f;
  return ga::cga_t::Dll<T>(f * b12, f * b13, f * b23, f * t0 - g * b23, f * t1 + g * b13, f * t2 - g * b12);
}
}  // namespace versor::geo::detail
namespace versor::geo::Gen {

// log(M): the dual line L with exp(L) = M, |B| < π (M normalised: M M̃ = 1). For a motor whose rotor part
// is −1 (a full turn, θ = π) the plane is undefined: the log of −M (the same transformation) is returned.
//
// With cos θ = sc/norm, sin θ = sn/norm (norm = √(sc² + sn²), 1 for a normalised motor), f = θ/sn and
// b' = (b23, −b13, b12) the axis of the bivector part b, B = f b and the moment is f t − k a with
// a = f b', p = f q, k = (cos θ − sin θ/θ)/θ² · p · θ/sin θ. Multiplied out, norm and θ³ cancel:
//     B = θ e,   f t − k a = θ (u t − sc w) + sn w,   u = 1/sn, e = u b, w = q u² e'
// so every coefficient is θ x + y with x and y computed while atan2 runs, and no division is left after
// it. Nothing is lost to cancellation at small θ: sn w and θ sc w are both of the moment's size, and
// their difference is of the order of its rounding (the terms are the size of the result, not larger).
template <class T>
[[nodiscard]] Dll<T> log(const Mot<T>& m) noexcept {
  const T sc = m[0], sn = std::sqrt(m[1] * m[1] + m[2] * m[2] + m[3] * m[3]);
  // No plane, or one so small that 1/sn² would overflow: θ = sn/sc (atan2's value there) or 0, by the
  // series; sn = 0 with sc < 0 (−(translator)) takes −M. Decided before the call, so never mispredicted
  // on ordinary motors.
  if (sn < std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon() && (sn == T(0) || sc > T(0)))
    return detail::motor_log_series(m, sn, sn == T(0) ? T(0) : sn / sc);
  // before the call, so that their latency hides behind it; (q u) u rather than q u², to stay in range
  const T u = T(1) / sn, e12 = u * m[1], e13 = u * m[2], e23 = u * m[3], qu2 = (m[7] * u) * u;
  const T w0 = qu2 * e23, w1 = -qu2 * e13, w2 = qu2 * e12;
  const T x[6] = {e12, e13, e23, u * m[4] - sc * w0, u * m[5] - sc * w1, u * m[6] - sc * w2};
  const T y[6] = {0, 0, 0, sn * w0, sn * w1, sn * w2};
  // θ from the rotor part; cos θ = sc and sin θ = sn are already known, so no further trigonometry
  const T theta = detail::atan2(sn, sc);
  Dll<T> l;
  for (std::size_t i = 0; i < 6; ++i) l.c[i] = theta * x[i] + y[i];
  return l;
}

// --- dilators -----------------------------------------------------------------------------------------

// exp(λ E) = cosh λ + sinh λ E for a Minkowski-plane generator λ E.
template <class T>
[[nodiscard]] Dil<T> dil(const Mnk<T>& g) noexcept {
  return Dil<T>(std::cosh(g[0]), std::sinh(g[0]));
}
// exp(½ ln(s) E): D up(x) D̃ = (1/s) up(s x), a scaling by s > 0 about the origin.
template <class T>
[[nodiscard]] Dil<T> dil(T scale) noexcept {
  return dil(Mnk<T>(T(0.5) * std::log(scale)));
}
// The dilator by s about the point c: T D T̃ with T the translation to c.
template <class T>
[[nodiscard]] auto dil(const Pnt<T>& center, T scale) noexcept {
  const T w = -(Inf<T>(1) <= center)[0];
  const Trs<T> t = trs(Vec<T>(center[0] / w, center[1] / w, center[2] / w));
  return t * dil(scale) * ~t;
}
// log(D) = atanh(⟨D⟩_E / ⟨D⟩₀) E.
template <class T>
[[nodiscard]] Mnk<T> log(const Dil<T>& d) noexcept {
  return Mnk<T>(std::atanh(d[1] / d[0]));
}

// --- transversors -----------------------------------------------------------------------------------

// exp(no ∧ t) = 1 + no ∧ t; stored on e_i∧no, so the coefficients are −t.
template <class T>
[[nodiscard]] constexpr Trv<T> trv(const Vec<T>& t) noexcept {
  return Trv<T>(T(1), -t[0], -t[1], -t[2]);
}
// exp(τ) = 1 + τ for a tangent vector τ (τ² = 0).
template <class T>
[[nodiscard]] constexpr Trv<T> trv(const Tnv<T>& tangent) noexcept {
  return Trv<T>(T(1), tangent[0], tangent[1], tangent[2]);
}
template <class T>
[[nodiscard]] constexpr Tnv<T> log(const Trv<T>& k) noexcept {
  return Tnv<T>(k[1] / k[0], k[2] / k[0], k[3] / k[0]);
}

// --- boosts: exponentials of point pairs ---------------------------------------------------------------

// exp(P) for a point-pair generator whose square is a scalar λ (a 2-blade: real λ > 0, imaginary λ < 0,
// tangent λ = 0).
template <class T>
[[nodiscard]] Bst<T> bst(const Par<T>& p) noexcept {
  const T lambda = ::versor::ga::scalar_part(::versor::ga::scalar_product(p, p));
  T c, k;
  if (lambda > T(0)) {
    const T r = std::sqrt(lambda);
    c = std::cosh(r);
    k = detail::sinhc(r);
  } else if (lambda < T(0)) {
    const T r = std::sqrt(-lambda);
    c = std::cos(r);
    k = detail::sinc(r);
  } else {
    c = T(1);
    k = T(1);
  }
  return T(c) + k * p;
}

// True when P is (numerically) a 2-blade: P ∧ P = 0 relative to |P|².
template <class T>
[[nodiscard]] bool is_blade(const Par<T>& p) noexcept {
  T big = 0, scale = 0;
  for (T c : (p ^ p).c) big = std::max(big, std::abs(c));
  for (T c : p.c) scale = std::max(scale, std::abs(c));
  return big <= ::versor::ga::tolerance::coarse<T> * scale * scale;
}
// bst(P) when P is a 2-blade (a point pair); nullopt otherwise (use exp for a general bivector).
template <class T>
[[nodiscard]] std::optional<Bst<T>> bst_checked(const Par<T>& p) noexcept {
  if (!is_blade(p)) return std::nullopt;
  return bst(p);
}

// exp(P) for any bivector P of R^{4,1} (a sum of two commuting blades: Dorst 2016). With P² = α + β
// (β = ⟨P²⟩₄), P = P₁ + P₂, P₁P₂ = P₂P₁ = ½β, Pᵢ² = λᵢ the roots of λ² − αλ + ¼β² = 0,
// P₁ = (λ₁P − ½⟨Pβ⟩₂)/(λ₁ − λ₂), P₂ = P − P₁, and exp(P) = exp(P₁) exp(P₂): grades 0, 2 and 4.
template <class T>
[[nodiscard]] auto exp(const Par<T>& p) noexcept {
  const auto p2 = p * p;
  const T alpha = ::versor::ga::scalar_part(p2);
  const auto beta = ::versor::ga::grade<4>(p2);
  const T beta2 = ::versor::ga::scalar_part(::versor::ga::scalar_product(beta, beta));
  using Even = decltype(bst(p) * bst(p));
  const T disc = alpha * alpha - beta2;
  const T root = std::sqrt(std::max(disc, T(0)));
  const T l1 = T(0.5) * (alpha + root), l2 = T(0.5) * (alpha - root);
  const T size = std::abs(alpha) + std::sqrt(std::abs(beta2));
  if (!(root > ::versor::ga::tolerance::coarse<T> * size)) {
    return Even(bst(p));  // a blade (β = 0), or equal roots: one exponential
  }
  const Par<T> half_pb(::versor::ga::grade<2>(p * beta));
  const Par<T> p1 = (l1 * p - T(0.5) * half_pb) / (l1 - l2);
  const Par<T> p2b = p - p1;
  return Even(bst(p1) * bst(p2b));
}

// log(B) for B = exp(P), P a point-pair blade (the inverse of bst): from the scalar c and the
// bivector part Q = k P, with Q² = k²λ.
template <class T>
[[nodiscard]] Par<T> log(const Bst<T>& b) noexcept {
  const T c = b[0];
  const Par<T> q(b);
  const T q2 = ::versor::ga::scalar_part(::versor::ga::scalar_product(q, q));
  T k;
  if (q2 > T(0)) {                      // c = cosh r, |Q| = sinh r
    k = detail::asinhc(std::sqrt(q2));  // r / sinh r, r = asinh |Q|
  } else if (q2 < T(0)) {               // c = cos r, |Q| = sin r
    const T sn = std::sqrt(-q2);
    k = detail::inverse_sinc(std::atan2(sn, c));
  } else {
    k = T(1) / c;
  }
  return k * q;
}

// --- ratios ---------------------------------------------------------------------------------------------

// The rotor taking unit vector a to unit vector b: (1 + b a)/√(2(1 + a·b)). For opposite vectors (no
// unique plane) it turns by π in the plane of a and the coordinate axis least aligned with a.
template <class T>
[[nodiscard]] Rot<T> ratio(const Vec<T>& a, const Vec<T>& b) noexcept {
  const T d = (a <= b)[0];
  if (T(1) + d > ::versor::ga::tolerance::singular<T>) {
    const Rot<T> r = T(1) + (b * a);
    return r / std::sqrt(T(2) * (T(1) + d));
  }
  // a and b opposite: any plane containing a
  const T ax = std::abs(a[0]), ay = std::abs(a[1]), az = std::abs(a[2]);
  const Vec<T> other = (ax <= ay && ax <= az) ? Vec<T>(1, 0, 0) : (ay <= az ? Vec<T>(0, 1, 0) : Vec<T>(0, 0, 1));
  const Biv<T> plane = a ^ other;
  const T n = std::sqrt(plane[0] * plane[0] + plane[1] * plane[1] + plane[2] * plane[2]);
  return Rot<T>(T(0), plane[0] / n, plane[1] / n, plane[2] / n);
}
// The checked form: nullopt for (nearly) opposite vectors, where the rotor is not unique.
template <class T>
[[nodiscard]] std::optional<Rot<T>> ratio_checked(const Vec<T>& a, const Vec<T>& b) noexcept {
  const T d = (a <= b)[0];
  if (!(T(1) + d > ::versor::ga::tolerance::coarse<T>)) return std::nullopt;
  return ratio(a, b);
}

// The rotor taking rotor a to rotor b (b = R a), and the fraction t of it: exp(t log(b ã)).
template <class T>
[[nodiscard]] Rot<T> ratio(const Rot<T>& a, const Rot<T>& b, T t = T(1)) noexcept {
  const Rot<T> r = b * ~a;
  return t == T(1) ? r : rot(t * log(r));
}
// The motor taking motor a to motor b (b = M a), and the fraction t of it: exp(t log(b ã)).
template <class T>
[[nodiscard]] Mot<T> ratio(const Mot<T>& a, const Mot<T>& b, T t = T(1)) noexcept {
  const Mot<T> m = b * ~a;
  return t == T(1) ? m : mot(t * log(m));
}
// The motor taking unit dual line a to unit dual line b (M a M̃ = b), and the fraction t of it:
// √(b a⁻¹) = exp(½ log(−b a)), since a⁻¹ = −a for a unit dual line.
template <class T>
[[nodiscard]] Mot<T> ratio(const Dll<T>& a, const Dll<T>& b, T t = T(1)) noexcept {
  const Mot<T> m(T(-1) * (b * a));
  return mot(T(0.5) * t * log(m));
}
// The boost taking dual sphere a to dual sphere b (V a V⁻¹ ∝ b): with both scaled to S² = ±1,
// V = (1 + b a⁻¹)/√|2(1 + a·b/a²)|. Spheres of opposite kinds (real and imaginary) have no such boost:
// ratio_checked says so.
template <class T>
[[nodiscard]] std::optional<Bst<T>> ratio_checked(const Pnt<T>& a, const Pnt<T>& b) noexcept {
  const T a2 = (a <= a)[0], b2 = (b <= b)[0];
  if (a2 == T(0) || b2 == T(0) || (a2 > 0) != (b2 > 0)) return std::nullopt;
  const Pnt<T> an = a / std::sqrt(std::abs(a2)), bn = b / std::sqrt(std::abs(b2));
  const T sq = a2 > 0 ? T(1) : T(-1);  // an² = bn² = sq
  const Bst<T> v = T(1) + (bn * an) / sq;
  const T n2 = T(2) * (T(1) + (an <= bn)[0] / sq);
  if (!(std::abs(n2) > ::versor::ga::tolerance::singular<T>)) return std::nullopt;
  return v / std::sqrt(std::abs(n2));
}
template <class T>
[[nodiscard]] Bst<T> ratio(const Pnt<T>& a, const Pnt<T>& b) noexcept {
  return ratio_checked(a, b).value_or(Bst<T>(T(1), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
}

}  // namespace versor::geo::Gen
