// Inputs of the benchmarks: n multivectors of type X with every coefficient uniform in [-1, 1),
// repeatable by seed, so each iteration works on values the compiler cannot know.
//
//     const auto a = versor::bench::random_values<Mot>(1, 1024);
#pragma once

#include <cstddef>
#include <random>
#include <vector>

namespace versor::bench {

template <class X>
[[nodiscard]] std::vector<X> random_values(unsigned seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<X> v(n);
  for (auto& x : v)
    for (auto& c : x.c) c = static_cast<typename X::value_type>(u(rng));
  return v;
}

}  // namespace versor::bench
