// The instruction set a compiled loop runs on, chosen at run time: the library's loops that are built
// once per instruction set (the batch transform, batch_isa.hpp; the audio engine's per-sample loops,
// audio/src/kernels.hpp) take the best this CPU supports (__builtin_cpu_supports), so that a portable
// build still runs AVX-512 or AVX2 where the CPU has them. VERSOR_ISA=scalar|avx2|avx512 in the
// environment overrides the choice (a path the CPU lacks, or another word, falls back to the best it
// has, with one message on stderr).
//
//     versor::ga::Isa isa = versor::ga::chosen_isa();   // e.g. Isa::avx512
//     std::puts(versor::ga::isa_name(isa));              // "avx512"
#pragma once

#include <optional>
#include <string_view>

namespace versor::ga {

// scalar: baseline x86-64 (SSE2); avx2: x86-64-v3 (AVX2, FMA, BMI2); avx512: x86-64-v4 (AVX-512 F, VL, BW, DQ).
enum class Isa { scalar, avx2, avx512 };

[[nodiscard]] const char* isa_name(Isa) noexcept;
// "scalar", "avx2" or "avx512"; nullopt for anything else.
[[nodiscard]] std::optional<Isa> parse_isa(std::string_view) noexcept;
[[nodiscard]] bool isa_supported(Isa) noexcept;  // by this CPU
// VERSOR_ISA if set and supported, else the best supported; decided once per process.
[[nodiscard]] Isa chosen_isa() noexcept;

}  // namespace versor::ga
