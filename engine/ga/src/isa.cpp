// The run-time choice of instruction set (versor/ga/isa.hpp): what the CPU supports, by
// __builtin_cpu_supports, and VERSOR_ISA's override, read once.
#include "versor/ga/isa.hpp"

#include <cstdio>
#include <cstdlib>

namespace versor::ga {
namespace {

Isa best_supported() noexcept {
  if (isa_supported(Isa::avx512)) return Isa::avx512;
  if (isa_supported(Isa::avx2)) return Isa::avx2;
  return Isa::scalar;
}
Isa choose() noexcept {
  const char* env = std::getenv("VERSOR_ISA");
  if (env == nullptr || *env == '\0') return best_supported();
  const auto want = parse_isa(env);
  if (!want) {
    std::fprintf(stderr, "versor: VERSOR_ISA=%s is not scalar, avx2 or avx512; using %s\n", env,
                 isa_name(best_supported()));
    return best_supported();
  }
  if (!isa_supported(*want)) {
    std::fprintf(stderr, "versor: VERSOR_ISA=%s: this CPU lacks it; using %s\n", env, isa_name(best_supported()));
    return best_supported();
  }
  return *want;
}
}  // namespace

const char* isa_name(Isa isa) noexcept { return isa == Isa::avx512 ? "avx512" : isa == Isa::avx2 ? "avx2" : "scalar"; }
std::optional<Isa> parse_isa(std::string_view s) noexcept {
  if (s == "scalar") return Isa::scalar;
  if (s == "avx2") return Isa::avx2;
  if (s == "avx512") return Isa::avx512;
  return std::nullopt;
}
bool isa_supported(Isa isa) noexcept {
  __builtin_cpu_init();
  switch (isa) {
    case Isa::avx512:  // x86-64-v4
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Isa::avx2:  // x86-64-v3
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2");
    case Isa::scalar:
      return true;
  }
  return false;
}
Isa chosen_isa() noexcept {
  static const Isa chosen = choose();  // once
  return chosen;
}

}  // namespace versor::ga
