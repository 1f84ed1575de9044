// The named types and constants of the 3D conformal model, for one scalar type `Real` (double or float). Included by
// <versor/cga.hpp> once per scalar namespace (versor::cga, versor::cgaf); not a header of its own.

using Algebra = ::versor::ga::CGA;
template <::versor::ga::BladeSet S>
using Type = ::versor::ga::MV<Algebra, S, Real>;

// clang-format off
using Sca = Type<ga::cga_sets::Sca>;  using Scalar = Sca;
using Vec = Type<ga::cga_sets::Vec>;  using Vector = Vec;
using Biv = Type<ga::cga_sets::Biv>;  using Bivector = Biv;
using Tri = Type<ga::cga_sets::Tri>;  using Trivector = Tri;
using Pnt = Type<ga::cga_sets::Pnt>;  using Point = Pnt;
using Dls = Pnt;                      using DualSphere = Dls;   // same blades as a point
using Par = Type<ga::cga_sets::Par>;  using PointPair = Par;
using Cir = Type<ga::cga_sets::Cir>;  using Circle = Cir;
using Sph = Type<ga::cga_sets::Sph>;  using Sphere = Sph;
using Flp = Type<ga::cga_sets::Flp>;  using FlatPoint = Flp;
using Lin = Type<ga::cga_sets::Lin>;  using Line = Lin;
using Dll = Type<ga::cga_sets::Dll>;  using DualLine = Dll;
using Pln = Type<ga::cga_sets::Pln>;  using Plane = Pln;
using Dlp = Type<ga::cga_sets::Dlp>;  using DualPlane = Dlp;
using Mnk = Type<ga::cga_sets::Mnk>;  using MinkowskiPlane = Mnk;
using Drv = Type<ga::cga_sets::Drv>;  using DirectionVector = Drv;
using Drb = Type<ga::cga_sets::Drb>;  using DirectionBivector = Drb;
using Drt = Type<ga::cga_sets::Drt>;  using DirectionTrivector = Drt;
using Tnv = Type<ga::cga_sets::Tnv>;  using TangentVector = Tnv;
using Tnb = Type<ga::cga_sets::Tnb>;  using TangentBivector = Tnb;
using Tnt = Type<ga::cga_sets::Tnt>;  using TangentTrivector = Tnt;
using Rot = Type<ga::cga_sets::Rot>;  using Rotor = Rot;
using Trs = Type<ga::cga_sets::Trs>;  using Translator = Trs;
using Mot = Type<ga::cga_sets::Mot>;  using Motor = Mot;
using Dil = Type<ga::cga_sets::Dil>;  using Dilator = Dil;
using Trv = Type<ga::cga_sets::Trv>;  using Transversor = Trv;
using Pss = Type<ga::cga_sets::Pss>;  using Pseudoscalar = Pss;
using Ori = Type<ga::cga_sets::Ori>;  using Origin = Ori;
using Inf = Type<ga::cga_sets::Inf>;  using Infinity = Inf;
using Bst = Type<ga::cga_sets::Bst>;  using Boost = Bst;
// clang-format on

inline constexpr Real pi = Real(3.14159265358979323846);

// The basis blades as values: e1 e2 e3, no (origin), ni (infinity), E = no∧ni, I = e1∧e2∧e3∧no∧ni.
inline constexpr Type<ga::set_of({ga::cga_blades::e1})> e1{Real(1)};
inline constexpr Type<ga::set_of({ga::cga_blades::e2})> e2{Real(1)};
inline constexpr Type<ga::set_of({ga::cga_blades::e3})> e3{Real(1)};
inline constexpr Ori no{Real(1)};
inline constexpr Inf ni{Real(1)};
inline constexpr Mnk E{Real(1)};
inline constexpr Pss I{Real(1)};
inline constexpr Tri I3{Real(1)};

// The conformal point of a Euclidean position (thesis Ro::null): no + x + ½|x|² ni.
[[nodiscard]] constexpr Pnt point(Real x, Real y, Real z) noexcept {
  return Pnt(x, y, z, Real(1), Real(0.5) * (x * x + y * y + z * z));
}
[[nodiscard]] constexpr Pnt point(const Vec& v) noexcept { return point(v[0], v[1], v[2]); }

using ga::conjugate;
using ga::dual;
using ga::dual_euclidean;
using ga::grade;
using ga::inverse;
using ga::inverse_checked;
using ga::involute;
using ga::norm;
using ga::norm2;
using ga::reflect;
using ga::reverse;
using ga::sandwich;
using ga::spin;
using ga::type_name;
using ga::undual;
using ga::undual_euclidean;
using ga::unit;
using ga::versor_map;
