// The grouped voice loop: the per-voice loop's formulae (engine.cpp, Engine::render) in three passes,
// so the per-block work of each voice is not one long chain of dependent divisions and square roots
// between two loops over samples:
//   1. the emission geometry of every voice (τ, d, u): positions gathered into arrays, then one
//      loop across them that vectorises (emission_geometry.cpp);
//   2. every voice's gains in one call (Spatialiser::gains_batch, vectorised across voices), then
//      the direct-slot share, the distance law and directivity;
//   3. the signals, a group of voices at a time, into rows, mixed into the bus together
//      (mix_rows: the bus stays in registers across the group; it and the retarded sine run on the
//      instruction set chosen at run time, kernels.hpp).
// Same formulae, same order of additions into the bus: the same bytes as the per-voice loop.
#include <cmath>
#include <versor/audio/engine.hpp>

#include "kernels.hpp"
#include "retarded_block.hpp"

namespace versor::audio {

void Engine::retire_grouped(int k) noexcept {
  const int last = active_count_ - 1;
  if (k != last) {  // the last voice moves to k (retire): its scratch moves with it
    const auto to = static_cast<std::size_t>(k), from = static_cast<std::size_t>(last);
    tau_[to] = tau_[from];
    dist_[to] = dist_[from];
    const int nb = spatialiser_->bus_channels();
    for (int c = 0; c < nb; ++c)
      gains_all_[static_cast<std::size_t>(c * stride_) + to] = gains_all_[static_cast<std::size_t>(c * stride_) + from];
  }
  retire(k);
}

void Engine::render_grouped(int offset, int n) noexcept {
  const int nb = spatialiser_->bus_channels();
  for (int c = 0; c < nb; ++c) bus_at_[static_cast<std::size_t>(c)] = bus_[static_cast<std::size_t>(c)] + offset;
  const std::int64_t t_last = now_ + offset + n - 1;
  const float fs = config_.sample_rate, c_sound = config_.speed_of_sound, inv_n = 1.0f / static_cast<float>(n);
  const float max_delay_s = max_delay_samples_ / fs;
  const auto stride = static_cast<std::size_t>(stride_);
  const int count = active_count_;
  // 1. Geometry: each voice's position and velocity gathered, then emission_geometry across them.
  for (int k = 0; k < count; ++k) {
    const Slot& s = slots_[static_cast<std::size_t>(active_[static_cast<std::size_t>(k)])];
    const Track& tr = tracks_[s.id];
    const Vec p = tr.at(t_last);
    const auto i = static_cast<std::size_t>(k);
    px_[i] = p[0], py_[i] = p[1], pz_[i] = p[2];
    vx_[i] = tr.velocity[0], vy_[i] = tr.velocity[1], vz_[i] = tr.velocity[2];
    spread_[i] = s.spread, hints_[i] = s.hint;
  }
  kernels_->emission_geometry(px_.data(), py_.data(), pz_.data(), vx_.data(), vy_.data(), vz_.data(), ux_.data(),
                            uy_.data(), uz_.data(), dist_.data(), tau_.data(), count, config_.propagation_delay ? 1 : 0,
                            c_sound, max_delay_s, fs);
  // 2. Gains.
  float* g = gains_all_.data();
  spatialiser_->gains_batch(ux_.data(), uy_.data(), uz_.data(), spread_.data(), hints_.data(), count, g, stride_,
                            gains_next_.data());
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    Slot& s = slots_[static_cast<std::size_t>(active_[i])];
    const Vec u(ux_[i], uy_[i], uz_[i]);
    float* gk = g + i;
    if (s.direct >= 0) {  // on its direct slot's channel (the spatialiser told where), λ of it
      const float mix = s.direct_mix;
      if (mix < 1.0f) {
        for (int c = 0; c < nb; ++c) gk[static_cast<std::size_t>(c) * stride] *= 1.0f - mix;
        s.hint = hints_[i];
      } else {  // the per-voice loop does not ask for the bed's gains here (nor moves the hint)
        for (int c = 0; c < nb; ++c) gk[static_cast<std::size_t>(c) * stride] = 0.0f;
      }
      gk[static_cast<std::size_t>(spatialiser_->direct_channel(s.direct)) * stride] = mix;
      spatialiser_->direct(s.direct, u, s.direct_fresh);
      s.direct_fresh = false;
    } else {
      s.hint = hints_[i];
    }
    float att = config_.distance.gain(dist_[i]);
    if (s.directivity != 0.0f) {  // cos θ between the forward axis and the way to the listener (−u)
      const Track& tr = tracks_[s.id];
      const Turn& turn = turns_[s.id];
      const Rot r = rotor_lerp(turn.from, turn.to, tr.fraction(t_last));
      att *= directivity_gain(s.directivity, -dot(engine_to_adm(forward_axis(r)), u));
    }
    int reach[2];  // the direct channels it adds to (the other direct channels get 0 from it)
    const int nr = direct_reach(s, reach);
    for (int c = 0; c < mixed_; ++c) gk[static_cast<std::size_t>(c) * stride] *= att;
    for (int j = 0; j < nr; ++j) gk[static_cast<std::size_t>(reach[j]) * stride] *= att;
  }
  // 3. Signals, a group at a time, and the mix.
  const int b = config_.block_size;
  float* mono = mono_.data();
  int rows = 0;
  const int nm = mixed_;
  int reached = 0;  // the group's (row, direct channel) ramps, each mixed alone after the group's bed
  auto flush = [&] {
    kernels_->mix_rows(bus_at_.data(), nm, rows_.data(), b, rows, rows_g0_.data(), rows_dg_.data(), n);
    for (int j = 0; j < reached; ++j) {
      const auto e = static_cast<std::size_t>(j);
      const float* row = &rows_[static_cast<std::size_t>(reach_row_[e] * b)];
      kernels_->mix_rows(&bus_at_[static_cast<std::size_t>(reach_ch_[e])], 1, row, b, 1, &reach_g0_[e], &reach_dg_[e], n);
    }
    rows = reached = 0;
  };
  for (int k = 0; k < active_count_;) {
    const auto i = static_cast<std::size_t>(k);
    const int v = active_[i];
    Slot& s = slots_[static_cast<std::size_t>(v)];
    Voice& voice = pool_[v];
    if (config_.propagation_delay && k + 3 < active_count_) {  // three voices ahead
      const Slot& ahead = slots_[static_cast<std::size_t>(active_[static_cast<std::size_t>(k + 3)])];
      if (!ahead.retarded) ahead.delay.prefetch(ahead.tau, n);
    }
    const float tau = tau_[i];
    float* gp = &gains_prev_[static_cast<std::size_t>(v * nb)];
    if (s.fresh) {
      for (int c = 0; c < nb; ++c) gp[c] = g[static_cast<std::size_t>(c) * stride + i];
      s.tau = tau;
      s.fresh = false;
    }
    float* row = &rows_[static_cast<std::size_t>(rows * b)];
    bool finite = true;
    if (s.retarded) {  // sine: keep the block's formula, evaluate it at the retarded time
      finite = detail::render_retarded(*kernels_, s.emitted, s.tail, voice, row, now_ + offset, n, s.tau, tau);  // checked as it renders
    } else {
      float* to = config_.propagation_delay ? mono : row;
      if (voice.active()) {
        kernels_->render_voice(voice, to, n);
      } else {
        for (int j = 0; j < n; ++j) to[j] = 0.0f;
        s.tail -= n;
      }
      if (config_.propagation_delay) kernels_->render_delay(s.delay, mono, row, n, s.tau, tau);
      int bad = 0;  // x - x is 0 for every finite x, NaN for NaN and ±inf (an OR reduction vectorises)
      for (int j = 0; j < n; ++j) bad |= !(row[j] - row[j] == 0.0f);
      finite = bad == 0;
    }
    if (!finite) {  // a voice gone NaN/inf: muted, counted, never mixed
      meters_.muted();
      retire_grouped(k);
      continue;
    }
    if (s.air) {
      const float a = air_absorption_coeff(dist_[i], fs);
      float y = s.air_state;
      for (int j = 0; j < n; ++j) row[j] = y += a * (row[j] - y);
      s.air_state = y;
    }
    float* r0 = &rows_g0_[static_cast<std::size_t>(rows * nm)];
    float* rd = &rows_dg_[static_cast<std::size_t>(rows * nm)];
    for (int c = 0; c < nm; ++c) {
      const float gn = g[static_cast<std::size_t>(c) * stride + i], g0 = gp[c], dg = (gn - g0) * inv_n;
      r0[c] = g0, rd[c] = dg;
      if (!(g0 == 0.0f && dg == 0.0f)) gp[c] = gn;
    }
    int reach[2];
    const int nr = direct_reach(s, reach);
    for (int j = 0; j < nr; ++j) {  // the direct channels it reaches, each its own ramp
      const int c = reach[j];
      const float gn = g[static_cast<std::size_t>(c) * stride + i], g0 = gp[c], dg = (gn - g0) * inv_n;
      if (g0 == 0.0f && dg == 0.0f) continue;
      const auto e = static_cast<std::size_t>(reached++);
      reach_ch_[e] = c, reach_row_[e] = rows, reach_g0_[e] = g0, reach_dg_[e] = dg;
      gp[c] = gn;
    }
    s.direct_left = -1;  // its gain there has reached 0
    s.tau = tau;
    if (++rows == group_) flush();
    if (!voice.active() && s.tail <= 0) {
      retire_grouped(k);
      continue;
    }
    ++k;
  }
  if (rows > 0) flush();
}

}  // namespace versor::audio
