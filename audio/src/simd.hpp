// The library's own vector width for loops written with GCC's vector types (voice_mix.cpp,
// ambisonics.cpp): the widest the target has (AVX-512: 16 floats, AVX: 8, otherwise 4), so the
// portable build lowers them to SSE and the native one to zmm registers. Internal linkage: the file is
// compiled for several targets (kernels.hpp), each with its own width, and no copy may stand for another.
#pragma once
#include <cstring>

namespace versor::audio::simd {
namespace {

#if defined(__AVX512F__)
inline constexpr int width = 16;
#elif defined(__AVX__)
inline constexpr int width = 8;
#else
inline constexpr int width = 4;
#endif
using vf = float __attribute__((vector_size(width * sizeof(float))));

inline vf load(const float* p) noexcept {
  vf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, vf v) noexcept { std::memcpy(p, &v, sizeof v); }

}  // namespace
}  // namespace versor::audio::simd
