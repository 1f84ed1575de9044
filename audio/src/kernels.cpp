// The tables of the per-instruction-set loops (kernels.hpp), and EmissionHistory::render on the
// process's choice.
#include "kernels.hpp"

namespace versor::audio {
namespace detail {
namespace {
constexpr Kernels avx512{ga::Isa::avx512,          isa_avx512::render_emission, isa_avx512::mix_rows,
                         isa_avx512::render_voice, isa_avx512::render_delay,    isa_avx512::emission_geometry};
constexpr Kernels avx2{ga::Isa::avx2,          isa_avx2::render_emission, isa_avx2::mix_rows,
                       isa_avx2::render_voice, isa_avx2::render_delay,    isa_avx2::emission_geometry};
constexpr Kernels scalar{ga::Isa::scalar,          isa_scalar::render_emission, isa_scalar::mix_rows,
                         isa_scalar::render_voice, isa_scalar::render_delay,    isa_scalar::emission_geometry};
}  // namespace

const Kernels& kernels_for(ga::Isa isa) noexcept {
  return isa == ga::Isa::avx512 ? avx512 : isa == ga::Isa::avx2 ? avx2 : scalar;
}
const Kernels& chosen_kernels() noexcept { return kernels_for(ga::chosen_isa()); }
}  // namespace detail

bool EmissionHistory::render(float* out, std::int64_t now, int n, float tau0, float tau1) const noexcept {
  return detail::chosen_kernels().render_emission(*this, out, now, n, tau0, tau1);
}

}  // namespace versor::audio
