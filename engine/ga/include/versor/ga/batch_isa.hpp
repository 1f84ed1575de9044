// One motor on many points with the instruction set chosen at run time: the loop of transform_points
// (batch.hpp) compiled three times in one translation unit (engine/ga/src/batch_isa.cpp, GCC target
// attributes: AVX-512, AVX2 + FMA, baseline x86-64), and a function pointer picked once from what the
// CPU supports (__builtin_cpu_supports), so that a portable build still runs AVX-512 or AVX2 where the
// CPU has them; VERSOR_ISA overrides the choice (isa.hpp).
//
//     versor::ga::transform_points_dispatched(motor, xs, ys, zs, n);   // in place, double
//     versor::ga::transform_points_isa(versor::ga::Isa::scalar, motor, xs, ys, zs, n);   // one path
#pragma once

#include <cstddef>

#include "versor/ga/algebras.hpp"
#include "versor/ga/isa.hpp"
#include "versor/ga/multivector.hpp"

namespace versor::ga {

using MotD = MV<CGA, cga_sets::Mot, double>;
// n Euclidean points of three arrays moved by a unit motor, in place, on the given path (which must be
// supported: isa_supported) or on chosen_isa()'s.
void transform_points_isa(Isa, const MotD& m, double* x, double* y, double* z, std::size_t n) noexcept;
void transform_points_dispatched(const MotD& m, double* x, double* y, double* z, std::size_t n) noexcept;

}  // namespace versor::ga
