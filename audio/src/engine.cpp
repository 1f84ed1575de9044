// The audio graph's block loop.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <versor/audio/engine.hpp>
#include <versor/audio/field.hpp>
#include <versor/audio/rt_guard.hpp>

#include "kernels.hpp"
#include "retarded_block.hpp"

namespace versor::audio {

std::size_t command_queue_size_in_library() noexcept { return sizeof(CommandQueue); }

ga::Isa Engine::isa() const noexcept { return kernels_->isa; }

void validate(const EngineConfig& c) {
  const float rates[] = {44100.0f, 48000.0f, 88200.0f, 96000.0f};
  if (std::find(std::begin(rates), std::end(rates), c.sample_rate) == std::end(rates))
    throw std::invalid_argument("audio: unsupported sample rate " + std::to_string(static_cast<int>(c.sample_rate)) +
                                " Hz (supported: 44100, 48000, 88200, 96000)");
  if (c.block_size < 16 || c.block_size > 2048 || (c.block_size & (c.block_size - 1)) != 0)
    throw std::invalid_argument("audio: unsupported block size " + std::to_string(c.block_size) +
                                " (a power of two from 16 to 2048)");
  if (c.max_voices < 1 || c.max_sources < 1)
    throw std::invalid_argument("audio: max_voices and max_sources must be positive");
  if (c.distance.reference <= 0 || c.distance.maximum < c.distance.reference)
    throw std::invalid_argument("audio: distance model needs 0 < reference <= maximum");
  if (c.isa && !ga::isa_supported(*c.isa))
    throw std::invalid_argument(std::string("audio: this CPU lacks the instruction set ") + ga::isa_name(*c.isa) +
                                " (isa)");
}

Vec Engine::Track::at(std::int64_t t) const noexcept {
  if (t >= t_to || t_to <= t_from) return to;
  if (t <= t_from) return from;
  const float a = static_cast<float>(static_cast<double>(t - t_from) / static_cast<double>(t_to - t_from));
  return from + a * (to - from);
}

float Engine::Track::fraction(std::int64_t t) const noexcept {
  if (t >= t_to || t_to <= t_from) return 1.0f;
  if (t <= t_from) return 0.0f;
  return static_cast<float>(static_cast<double>(t - t_from) / static_cast<double>(t_to - t_from));
}

namespace {
// R/√(R R̃); a zero (R R̃ negligible) or non-finite rotor is the identity.
Rot unit_or_identity(const Rot& r) noexcept {
  const float n = ga::norm2(r);
  if (!(n > ga::tolerance::negligible<float>) || !std::isfinite(n)) return Rot(1, 0, 0, 0);
  return (1.0f / std::sqrt(n)) * r;
}
}  // namespace

Engine::Engine(const EngineConfig& config, std::unique_ptr<Spatialiser> spatialiser)
    : config_(config), kernels_(nullptr), spatialiser_(std::move(spatialiser)), snapshots_(config.max_sources) {
  validate(config_);
  kernels_ = config_.isa ? &detail::kernels_for(*config_.isa) : &detail::chosen_kernels();
  if (!spatialiser_) throw std::invalid_argument("audio: no spatialiser");
  const int b = config_.block_size, nb = spatialiser_->bus_channels();
  pool_.init(config_.sample_rate, config_.max_voices);
  max_delay_samples_ = config_.max_delay_s * config_.sample_rate;
  tail_samples_ = config_.propagation_delay ? static_cast<int>(std::ceil(max_delay_samples_)) + 2 : 0;
  slots_.resize(static_cast<std::size_t>(config_.max_voices));
  for (auto& s : slots_) {
    s.delay.init(static_cast<int>(std::ceil(max_delay_samples_)) + 2, b);
    s.emitted.init(static_cast<int>(std::ceil(max_delay_samples_)) + 2, b);
  }
  tracks_.resize(static_cast<std::size_t>(config_.max_sources));
  turns_.resize(static_cast<std::size_t>(config_.max_sources));
  active_.assign(static_cast<std::size_t>(config_.max_voices), 0);
  gains_prev_.assign(static_cast<std::size_t>(config_.max_voices * nb), 0.0f);
  gains_next_.assign(static_cast<std::size_t>(nb), 0.0f);
  bus_storage_.assign(static_cast<std::size_t>(nb * b), 0.0f);
  bus_.resize(static_cast<std::size_t>(nb));
  bus_at_.resize(static_cast<std::size_t>(nb));
  for (int c = 0; c < nb; ++c) bus_[static_cast<std::size_t>(c)] = &bus_storage_[static_cast<std::size_t>(c * b)];
  mono_.assign(static_cast<std::size_t>(b), 0.0f);
  stride_ = ((config_.max_voices + 15) & ~15) + 16;  // + one cache line: no power-of-two stride between channels (4K aliasing)
  for (auto* a : {&px_, &py_, &pz_, &vx_, &vy_, &vz_, &ux_, &uy_, &uz_, &dist_, &tau_, &spread_}) a->assign(static_cast<std::size_t>(stride_), 0.0f);
  hints_.assign(static_cast<std::size_t>(stride_), 0);
  gains_all_.assign(static_cast<std::size_t>(stride_ * nb), 0.0f);
  rows_.assign(static_cast<std::size_t>(group_ * b), 0.0f);
  rows_g0_.assign(static_cast<std::size_t>(group_ * nb), 0.0f);
  rows_dg_.assign(static_cast<std::size_t>(group_ * nb), 0.0f);
  for (auto* a : {&reach_ch_, &reach_row_}) a->assign(2 * group_, 0);
  for (auto* a : {&reach_g0_, &reach_dg_}) a->assign(2 * group_, 0.0f);
  delayed_.assign(static_cast<std::size_t>(b), 0.0f);
  for (int q = 0; q < config_.command_queues; ++q)
    queues_.push_back(std::make_unique<CommandQueue>(static_cast<std::size_t>(config_.command_queue_capacity)));
  const int k = spatialiser_->direct_slots();
  direct_owner_.assign(static_cast<std::size_t>(k), -1);
  direct_free_at_.assign(static_cast<std::size_t>(k), 0);
  nearest_.assign(static_cast<std::size_t>(k), -1);
  nearest_d2_.assign(static_cast<std::size_t>(k), 0.0f);
  direct_step_ = 1.0f / std::max(1.0f, std::ceil(0.02f * config_.sample_rate / static_cast<float>(b)));
  mixed_ = nb - k;
  for (int j = 0; j < k; ++j)
    if (spatialiser_->direct_channel(j) != nb - k + j) mixed_ = nb;  // elsewhere: every voice mixes all
  meters_.init(spatialiser_->output_channels());
  // 1 s time constant for the load average
  meters_.set_average_coeff(1.0f - std::exp(-static_cast<float>(b) / config_.sample_rate));
}

void Engine::take_snapshot() noexcept {
  if (!snapshots_.update()) return;
  const VoiceFrame& f = snapshots_.reader();
  const int n = std::min(f.count, static_cast<int>(f.sources.size()));
  for (int i = 0; i < n; ++i) {
    const SourceState& s = f.sources[static_cast<std::size_t>(i)];
    if (s.id >= tracks_.size()) continue;
    Track& t = tracks_[s.id];
    Turn& r = turns_[s.id];
    const Vec p = engine_to_adm(s.position);
    if (!t.known || f.time <= now_) {
      t.from = t.to = p;
      t.t_from = t.t_to = now_;
      t.known = true;
      r.from = r.to = unit_or_identity(s.orientation);
    } else {
      r.from = unit_or_identity(rotor_lerp(r.from, r.to, t.fraction(now_)));  // turned now (t: the old path)
      r.to = unit_or_identity(s.orientation);
      t.from = t.at(now_);
      t.t_from = now_;
      t.to = p;
      t.t_to = f.time;
    }
    t.velocity = engine_to_adm(s.velocity);
    if (t.voice >= 0) {
      Voice& v = pool_[t.voice];
      if (!std::isnan(s.frequency)) v.set(VoiceParam::frequency, s.frequency);
      if (!std::isnan(s.gain_db)) v.set(VoiceParam::gain_db, s.gain_db);
    }
  }
}

void Engine::apply(const Command& c) noexcept {
  if (c.id >= tracks_.size()) {
    meters_.refused();
    return;
  }
  Track& t = tracks_[c.id];
  switch (c.kind) {
    case Command::Kind::voice_on: {
      if (!t.known) {
        t.from = t.to = engine_to_adm(c.position);
        t.t_from = t.t_to = now_;
        t.known = true;
      }
      int v = t.voice;
      if (v < 0) {
        v = pool_.acquire();
        if (v < 0) {
          meters_.refused();
          return;
        }
        t.voice = v;
        active_[static_cast<std::size_t>(active_count_++)] = v;
        Slot& s = slots_[static_cast<std::size_t>(v)];
        s.delay.clear();
        s.emitted.clear();
        s.fresh = true;
        s.hint = 0;
        s.air_state = 0;
        s.direct_left = -1;
      }
      Slot& s = slots_[static_cast<std::size_t>(v)];
      s.id = c.id;
      s.spread = c.source.spread;
      s.directivity = std::clamp(c.source.directivity, 0.0f, 1.0f);
      s.air = c.source.air_absorption;
      s.releasing = false;
      s.tail = tail_samples_;
      const bool retarded = config_.propagation_delay && config_.retarded_sines && c.voice.waveform == Waveform::sine;
      if (retarded != s.retarded) {  // a retriggered voice changing path starts from silence
        s.delay.clear();
        s.emitted.clear();
      }
      s.retarded = retarded;
      pool_[v].start(c.voice);
      break;
    }
    case Command::Kind::voice_off:
      if (t.voice >= 0) {
        pool_[t.voice].release();
        slots_[static_cast<std::size_t>(t.voice)].releasing = true;
      }
      break;
    case Command::Kind::fade:
      if (t.voice >= 0) pool_[t.voice].fade(c.value, c.duration);
      break;
    case Command::Kind::set:
      if (t.voice < 0) break;
      if (c.param == static_cast<std::uint8_t>(SourceParam::spread))
        slots_[static_cast<std::size_t>(t.voice)].spread = c.value;
      else if (c.param == static_cast<std::uint8_t>(SourceParam::directivity))
        slots_[static_cast<std::size_t>(t.voice)].directivity =
            std::isnan(c.value) ? 0.0f : std::clamp(c.value, 0.0f, 1.0f);
      else
        pool_[t.voice].set(static_cast<VoiceParam>(c.param), c.value);
      break;
  }
}

int Engine::direct_slot_of(std::uint32_t id) const noexcept {
  if (id >= tracks_.size() || tracks_[id].voice < 0) return -1;
  return slots_[static_cast<std::size_t>(tracks_[id].voice)].direct;
}

void Engine::release_direct(Slot& s) noexcept {
  if (s.direct < 0) return;
  s.direct_left = spatialiser_->direct_channel(s.direct);
  direct_owner_[static_cast<std::size_t>(s.direct)] = -1;
  direct_free_at_[static_cast<std::size_t>(s.direct)] = blocks_ + spatialiser_->direct_tail_blocks();
  s.direct = -1;
  s.direct_mix = 0;
  s.direct_leaving = false;
}

// The K nearest point sources (spread 0) hold the direct slots; a holder counts as 10 % nearer, so
// two sources at about the same distance do not trade places every block. A source entering the set
// takes a free slot and crossfades from the bed to it over ~20 ms (λ: 0 → 1, its gains (1 − λ) bed
// + λ slot); one leaving crossfades back, then gives the slot up, which rests while its tail plays.
void Engine::assign_direct(int frames) noexcept {
  const int k_slots = static_cast<int>(direct_owner_.size());
  int found = 0;
  const std::int64_t t = now_ + frames - 1;
  for (int a = 0; a < active_count_; ++a) {
    const int v = active_[static_cast<std::size_t>(a)];
    const Slot& s = slots_[static_cast<std::size_t>(v)];
    if (s.spread > 0.0f) continue;
    const Vec p = tracks_[s.id].at(t);
    const float d2 = dot(p, p) * (s.direct >= 0 ? 0.81f : 1.0f);
    if (found == k_slots && d2 >= nearest_d2_[static_cast<std::size_t>(found - 1)]) continue;
    int at = found < k_slots ? found++ : found - 1;  // insertion into the sorted list
    for (; at > 0 && nearest_d2_[static_cast<std::size_t>(at - 1)] > d2; --at) {
      nearest_d2_[static_cast<std::size_t>(at)] = nearest_d2_[static_cast<std::size_t>(at - 1)];
      nearest_[static_cast<std::size_t>(at)] = nearest_[static_cast<std::size_t>(at - 1)];
    }
    nearest_d2_[static_cast<std::size_t>(at)] = d2, nearest_[static_cast<std::size_t>(at)] = v;
  }
  auto chosen = [&](int v) {
    for (int i = 0; i < found; ++i)
      if (nearest_[static_cast<std::size_t>(i)] == v) return true;
    return false;
  };
  for (int j = 0; j < k_slots; ++j) {
    const int v = direct_owner_[static_cast<std::size_t>(j)];
    if (v < 0) continue;
    Slot& s = slots_[static_cast<std::size_t>(v)];
    s.direct_leaving = !chosen(v);
    s.direct_mix = std::clamp(s.direct_mix + (s.direct_leaving ? -direct_step_ : direct_step_), 0.0f, 1.0f);
    if (s.direct_leaving && s.direct_mix == 0.0f) release_direct(s);
  }
  for (int i = 0; i < found; ++i) {
    Slot& s = slots_[static_cast<std::size_t>(nearest_[static_cast<std::size_t>(i)])];
    if (s.direct >= 0) continue;
    for (int j = 0; j < k_slots; ++j)
      if (direct_owner_[static_cast<std::size_t>(j)] < 0 && blocks_ >= direct_free_at_[static_cast<std::size_t>(j)]) {
        direct_owner_[static_cast<std::size_t>(j)] = nearest_[static_cast<std::size_t>(i)];
        s.direct = j;
        s.direct_fresh = true;
        s.direct_leaving = false;
        // A voice's first block starts on its slot; one already sounding crossfades from the bed.
        s.direct_mix = s.fresh ? 1.0f : direct_step_;
        break;
      }
  }
}

int Engine::direct_reach_held(const Slot& s, int* ch) const noexcept {
  if (mixed_ == spatialiser_->bus_channels()) return 0;  // mixed with the rest
  int n = 0;
  if (s.direct >= 0) ch[n++] = spatialiser_->direct_channel(s.direct);
  if (s.direct_left >= 0 && (n == 0 || ch[0] != s.direct_left)) ch[n++] = s.direct_left;
  return n;
}

void Engine::retire(int k) noexcept {
  const int v = active_[static_cast<std::size_t>(k)];
  Slot& s = slots_[static_cast<std::size_t>(v)];
  release_direct(s);
  tracks_[s.id].voice = -1;
  pool_.free(v);
  active_[static_cast<std::size_t>(k)] = active_[static_cast<std::size_t>(--active_count_)];
}

void Engine::render(int offset, int n) noexcept {
  if (config_.grouped_voices) return render_grouped(offset, n);
  const int nb = spatialiser_->bus_channels();
  for (int c = 0; c < nb; ++c) bus_at_[static_cast<std::size_t>(c)] = bus_[static_cast<std::size_t>(c)] + offset;
  // The segment's last sample: the gains and delay computed for it are reached exactly there (the
  // ramps run from the previous segment's last sample to this one's).
  const std::int64_t t_last = now_ + offset + n - 1;
  const float fs = config_.sample_rate, c_sound = config_.speed_of_sound, inv_n = 1.0f / static_cast<float>(n);
  const float max_delay_s = max_delay_samples_ / fs;
  float* mono = mono_.data();
  float* delayed = delayed_.data();
  float* gn = gains_next_.data();
  for (int k = 0; k < active_count_;) {
    const int v = active_[static_cast<std::size_t>(k)];
    Slot& s = slots_[static_cast<std::size_t>(v)];
    Voice& voice = pool_[v];
    if (config_.propagation_delay && k + 3 < active_count_) {  // three voices ahead
      const Slot& ahead = slots_[static_cast<std::size_t>(active_[static_cast<std::size_t>(k + 3)])];
      if (!ahead.retarded) ahead.delay.prefetch(ahead.tau, n);
    }
    const Track& tr = tracks_[s.id];
    // Heard now, the sound left the source τ ago, from p − v τ (v the snapshot's velocity): τ solves
    // c τ = |p − v τ|, i.e. τ = d / (u·v + √((u·v)² + c² − |v|²)) — d/(c + ḋ) for radial motion —
    // the closing speed in the denominator kept ≥ c/2. Level, direction, directivity and air all
    // come from that emission position, as the phase does (docs/audio.md, Per-source path).
    const Vec p = tr.at(t_last);
    const float px = p[0], py = p[1], pz = p[2], vx = tr.velocity[0], vy = tr.velocity[1], vz = tr.velocity[2];
    float ux, uy, uz, d, tau;
    kernels_->emission_geometry(&px, &py, &pz, &vx, &vy, &vz, &ux, &uy, &uz, &d, &tau, 1, config_.propagation_delay ? 1 : 0,
                              c_sound, max_delay_s, fs);
    const Vec u(ux, uy, uz);
    if (s.direct >= 0) {  // on its direct slot's channel (the spatialiser told where), λ of it
      const float mix = s.direct_mix;
      if (mix < 1.0f) {
        spatialiser_->gains(u, s.spread, gn, s.hint);
        for (int c = 0; c < nb; ++c) gn[c] *= 1.0f - mix;
      } else {
        for (int c = 0; c < nb; ++c) gn[c] = 0.0f;
      }
      gn[spatialiser_->direct_channel(s.direct)] = mix;
      spatialiser_->direct(s.direct, u, s.direct_fresh);
      s.direct_fresh = false;
    } else {
      spatialiser_->gains(u, s.spread, gn, s.hint);
    }
    float att = config_.distance.gain(d);
    if (s.directivity != 0.0f) {  // cos θ between the forward axis and the way to the listener (−u)
      const Turn& turn = turns_[s.id];
      const Rot r = rotor_lerp(turn.from, turn.to, tr.fraction(t_last));  // forward_axis divides by R R̃
      att *= directivity_gain(s.directivity, -dot(engine_to_adm(forward_axis(r)), u));
    }
    int reach[2];  // the direct channels it adds to; the other direct channels get 0 from it
    const int nr = direct_reach(s, reach);
    for (int c = 0; c < mixed_; ++c) gn[c] *= att;
    for (int j = 0; j < nr; ++j) gn[reach[j]] *= att;
    float* gp = &gains_prev_[static_cast<std::size_t>(v * nb)];
    if (s.fresh) {
      for (int c = 0; c < nb; ++c) gp[c] = gn[c];
      s.tau = tau;
      s.fresh = false;
    }
    const float* sig = mono;
    if (s.retarded) {  // sine: keep the block's formula, evaluate it at the retarded time
      (void)detail::render_retarded(*kernels_, s.emitted, s.tail, voice, delayed, now_ + offset, n, s.tau, tau);  // checked below, as the other paths
      sig = delayed;
    } else {
      if (voice.active()) {
        kernels_->render_voice(voice, mono, n);
      } else {
        for (int i = 0; i < n; ++i) mono[i] = 0.0f;
        s.tail -= n;
      }
      if (config_.propagation_delay) {
        kernels_->render_delay(s.delay, mono, delayed, n, s.tau, tau);
        sig = delayed;
      }
    }
    int bad = 0;  // x - x is 0 for every finite x, NaN for NaN and ±inf (an OR reduction vectorises)
    for (int i = 0; i < n; ++i) bad |= !(sig[i] - sig[i] == 0.0f);
    if (bad) {  // a voice gone NaN/inf: muted, counted, never mixed
      meters_.muted();
      retire(k);
      continue;
    }
    if (s.air) {
      const float a = air_absorption_coeff(d, fs);
      float y = s.air_state;
      for (int i = 0; i < n; ++i) delayed[i] = y += a * (sig[i] - y);
      s.air_state = y;
      sig = delayed;
    }
    auto mix = [&](int c) {
      const float g0 = gp[c], dg = (gn[c] - g0) * inv_n;
      if (g0 == 0.0f && dg == 0.0f) return;
      float* o = bus_at_[static_cast<std::size_t>(c)];
      for (int i = 0; i < n; ++i) o[i] += sig[i] * (g0 + dg * static_cast<float>(i + 1));
      gp[c] = gn[c];
    };
    for (int c = 0; c < mixed_; ++c) mix(c);
    for (int j = 0; j < nr; ++j) mix(reach[j]);  // then the direct channels it reaches
    s.direct_left = -1;                          // its gain there has reached 0
    s.tau = tau;
    if (!voice.active() && s.tail <= 0) {
      retire(k);
      continue;
    }
    ++k;
  }
}

void Engine::process(float* const* out, int frames) noexcept {
  rt::AudioCallbackScope scope;
  const auto start = std::chrono::steady_clock::now();  // vDSO clock read, no system call
  const int nb = spatialiser_->bus_channels(), no = spatialiser_->output_channels();
  if (frames <= 0 || frames > config_.block_size) {
    for (int c = 0; c < no; ++c)
      for (int i = 0; i < std::max(frames, 0); ++i) out[c][i] = 0.0f;
    return;
  }
  take_snapshot();
  if (!direct_owner_.empty()) assign_direct(frames);
  for (int c = 0; c < nb; ++c)
    std::fill(bus_[static_cast<std::size_t>(c)], bus_[static_cast<std::size_t>(c)] + frames, 0.0f);
  int done = 0;
  while (done < frames) {
    // Apply everything due by now + done; find the next command time inside the block.
    std::int64_t next = now_ + frames;
    for (auto& q : queues_) {
      while (const Command* c = q->peek()) {
        if (c->time > now_ + done) {
          next = std::min(next, c->time);
          break;
        }
        apply(*c);
        q->pop();
      }
    }
    const int seg = static_cast<int>(std::min<std::int64_t>(next - now_, frames)) - done;
    render(done, seg);
    done += seg;
  }
  // Fields on the bus first (they move the voices' mix), then those from files.
  for (int pass = 0; pass < 2; ++pass)
    for (auto& slot : fields_)
      if (SoundField* f = slot.load(std::memory_order_acquire))
        if ((f->input() == SoundField::Input::bus) == (pass == 0)) f->render(bus_.data(), now_, frames);
  spatialiser_->finish(bus_.data(), out, frames);
  for (int c = 0; c < no; ++c) {
    float peak = 0;
    for (int i = 0; i < frames; ++i) peak = std::max(peak, std::fabs(out[c][i]));
    meters_.channel(c, peak);
  }
  now_ += frames;
  ++blocks_;
  clock_.store(now_, std::memory_order_release);
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  meters_.block(static_cast<float>(spent * config_.sample_rate / frames), active_count_);
}

bool Engine::attach_field(SoundField* field) {
  if (!field) return false;
  field->prepare(*spatialiser_, config_.block_size);
  for (auto& slot : fields_) {
    SoundField* empty = nullptr;
    if (slot.compare_exchange_strong(empty, field, std::memory_order_acq_rel)) return true;
  }
  return false;
}

void Engine::detach_field(SoundField* field) noexcept {
  for (auto& slot : fields_) {
    SoundField* f = field;
    slot.compare_exchange_strong(f, nullptr, std::memory_order_acq_rel);
  }
}

void Engine::wait_for_fields(int frames) const noexcept {
  for (const auto& slot : fields_)
    if (SoundField* f = slot.load(std::memory_order_acquire))
      if (AmbixStream* s = f->stream()) s->wait_ready(frames);
}

}  // namespace versor::audio
