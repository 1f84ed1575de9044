// Random conformal inputs of the algebra benchmarks, repeatable by seed: points in [-10, 10)³, unit
// rotors about random axes, unit motors (a random rotor, then a random translation).
//
//     const auto motors = ga_bench::random_motors(1, 1024);
#pragma once

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>
#include <versor/cga.hpp>

namespace ga_bench {
using namespace versor::cga;

inline std::vector<Pnt> random_points(unsigned seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Pnt> v(n);
  for (auto& p : v) p = point(u(rng), u(rng), u(rng));
  return v;
}
// exp(−θ/2 B) for a random unit plane B and θ in [-3, 3)
inline Rot unit_rotor(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Biv b(u(rng), u(rng), u(rng));
  const double n = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double half = 0.5 * (3 * u(rng));
  const double s = std::sin(half) / n;
  return Rot(std::cos(half), -s * b[0], -s * b[1], -s * b[2]);
}
inline std::vector<Rot> random_rotors(unsigned seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::vector<Rot> v(n);
  for (auto& r : v) r = unit_rotor(rng);
  return v;
}
inline std::vector<Mot> random_motors(unsigned seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<Mot> v(n);
  for (auto& m : v) m = Trs(1, -0.5 * u(rng), -0.5 * u(rng), -0.5 * u(rng)) * unit_rotor(rng);
  return v;
}
}  // namespace ga_bench
