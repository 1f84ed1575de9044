// The audio graph: voices from a pool → per-source distance gain and directivity, propagation delay
// (Doppler) and optional air low-pass → spatialiser gains ramped per sample → bus → spatialiser
// finish → output.
// One process() call is one audio callback (live) or one block of the offline loop; it never
// allocates, locks, logs or calls the system (AudioCallbackScope marks it for the test hook).
//
// Positions come from the newest VoiceFrame snapshot and are interpolated over time: on a new
// snapshot a source's path becomes the segment from where it is now to the snapshot's position at
// the snapshot's time, so gains and delays glide. At each block's last sample, for the source at p
// moving at v, the sound heard left it τ ago from p_e = p − v τ (c τ = |p − v τ|):
//   τ = d / (u·v + √((u·v)² + c² − |v|²)),  d = |p|, u = p/d        (d/(c + ḋ) when radial)
//   d_e = |p_e|,  u_e = p_e/d_e,  g_c = spatialiser(u_e)_c · law(d_e) · D(θ_e),  delay τ · fs
// (D(θ) = (1 − a) + a cos θ, cos θ = −f·u_e with f the source's forward axis: directivity.hpp;
// a = 0, omni, by default; air absorption of d_e). The delay falls at ḋ/(c + ḋ), so the heard
// frequency is f / (1 + ḋ/c), the moving-source Doppler formula. Commands are applied at their
// exact sample: the block is split at each command's time. A spatialiser with direct paths
// (Spatialiser::direct_slots, the binaural renderer's) gets the K nearest point sources each block,
// each alone on its slot's channel, crossfaded from and back to the bed over ~20 ms.
//
//   versor::audio::Engine engine({.sample_rate = 48000, .block_size = 128, .max_voices = 256},
//                                std::make_unique<versor::audio::StereoPanner>());
//   auto& q = engine.command_queue(0);
//   q.try_enqueue(versor::audio::Command::voice_on(1, 0, {.frequency = 440}, {0, 0, -2}));
//   engine.process(outputs, 128);                         // outputs: 2 planar float*
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>
#include <versor/audio/commands.hpp>
#include <versor/audio/delay_line.hpp>
#include <versor/audio/directivity.hpp>
#include <versor/audio/distance.hpp>
#include <versor/audio/emission.hpp>
#include <versor/audio/meters.hpp>
#include <versor/audio/snapshot.hpp>
#include <versor/audio/spatialiser.hpp>
#include <versor/audio/voice_pool.hpp>
#include <versor/ga/isa.hpp>

namespace versor::audio {

class SoundField;
namespace detail {
struct Kernels;
}

struct EngineConfig {
  float sample_rate = 48000.0f;  // 44100, 48000, 88200 or 96000
  int block_size = 128;          // a power of two, 16 … 2048
  int max_voices = 256;
  int max_sources = 4096;    // source ids are 0 … max_sources-1
  float max_delay_s = 0.3f;  // longest propagation delay (≈ 100 m)
  DistanceModel distance{};
  bool propagation_delay = true;  // delay (and so Doppler) by distance
  bool retarded_sines = true;     // sine voices evaluated at retarded time rather than through a delay line
  float speed_of_sound = 343.0f;
  int command_queues = 2;
  int command_queue_capacity = 4096;
  // The voice loop: grouped (geometry and gains for all voices at once, then groups of voices mixed
  // with the bus in registers; engine_grouped.cpp) or per voice (one voice at a time, the reference
  // the grouped loop is tested against). Both give the same bytes.
  bool grouped_voices = true;
  // The instruction set of the per-sample loops (audio/src/kernels.hpp): unset, the best this CPU has
  // (ga::chosen_isa, VERSOR_ISA overriding); one the CPU lacks is refused by the constructor.
  std::optional<ga::Isa> isa{};
};

// Throws std::invalid_argument with one clear message for an unsupported rate, block size or instruction set.
void validate(const EngineConfig& config);

class Engine {
 public:
  Engine(const EngineConfig& config, std::unique_ptr<Spatialiser> spatialiser);
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // The audio callback: frames ≤ block_size, out has output_channels() planar buffers.
  void process(float* const* out, int frames) noexcept;

  [[nodiscard]] CommandQueue& command_queue(int i) noexcept { return *queues_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] SnapshotChannel& snapshots() noexcept { return snapshots_; }
  [[nodiscard]] Meters& meters() noexcept { return meters_; }
  [[nodiscard]] std::int64_t now() const noexcept { return clock_.load(std::memory_order_acquire); }
  [[nodiscard]] int output_channels() const noexcept { return spatialiser_->output_channels(); }
  [[nodiscard]] int bus_channels() const noexcept { return spatialiser_->bus_channels(); }
  [[nodiscard]] const EngineConfig& config() const noexcept { return config_; }
  // The instruction set the per-sample loops run on.
  [[nodiscard]] ga::Isa isa() const noexcept;
  [[nodiscard]] Spatialiser& spatialiser() noexcept { return *spatialiser_; }
  [[nodiscard]] int active_voices() const noexcept { return active_count_; }
  // The direct path (Spatialiser::direct_slots) the source's voice holds, −1 for none.
  [[nodiscard]] int direct_slot_of(std::uint32_t id) const noexcept;

  // Sound fields (field.hpp), up to max_fields, mixed into the bus each block after the voices (fields
  // on the bus itself first). attach_field prepares the field for the spatialiser (throws what
  // SoundField::prepare throws) and hands it to the audio thread; false when every slot is taken.
  // detach_field takes it back: the caller keeps the field alive until now() has moved on by a block
  // (or the engine no longer runs). Neither is for the audio thread.
  static constexpr int max_fields = 8;
  bool attach_field(SoundField* field);
  void detach_field(SoundField* field) noexcept;
  // Offline renders, before each process(): waits until every file field holds the next `frames`.
  void wait_for_fields(int frames) const noexcept;

 private:
  struct Track {                   // per source id
    Vec from{}, to{}, velocity{};  // ADM axes
    std::int64_t t_from = 0, t_to = 0;
    int voice = -1;
    bool known = false;
    [[nodiscard]] Vec at(std::int64_t t) const noexcept;
    [[nodiscard]] float fraction(std::int64_t t) const noexcept;  // of the way from `from` to `to` at t
  };
  struct Turn {  // per source id: the orientation's path, over the Track's times
    Rot from{1, 0, 0, 0}, to{1, 0, 0, 0};
  };
  struct Slot {  // per pool voice
    std::uint32_t id = 0;
    DelayLine delay;          // the general path
    EmissionHistory emitted;  // sine voices: evaluated at retarded time instead (emission.hpp)
    float tau = 0, air_state = 0, spread = 0, directivity = 0;
    int hint = 0, tail = 0;
    int direct = -1;       // the spatialiser's direct slot this voice holds
    int direct_left = -1;  // the bus channel of the slot it gave up, whose gain still ramps to 0
    float direct_mix = 0;  // λ at the block's end: gains (1 − λ) bed + λ direct
    bool fresh = true, air = false, releasing = false, retarded = false, direct_fresh = false, direct_leaving = false;
  };

  void take_snapshot() noexcept;
  void apply(const Command& c) noexcept;
  void render(int offset, int n) noexcept;
  void render_grouped(int offset, int n) noexcept;
  void retire_grouped(int active_index) noexcept;  // retire() keeping the block's per-voice scratch in step
  void retire(int active_index) noexcept;
  void assign_direct(int frames) noexcept;
  void release_direct(Slot& s) noexcept;
  // The direct channels (beyond the mixed_ first) voice s reaches this segment, into ch[2]; their count.
  int direct_reach(const Slot& s, int* ch) const noexcept {
    return s.direct < 0 && s.direct_left < 0 ? 0 : direct_reach_held(s, ch);  // most voices: none
  }
  int direct_reach_held(const Slot& s, int* ch) const noexcept;

  EngineConfig config_;
  const detail::Kernels* kernels_;  // the per-sample loops of config_.isa or of ga::chosen_isa()
  std::unique_ptr<Spatialiser> spatialiser_;
  VoicePool pool_;
  std::vector<Slot> slots_;
  std::vector<Track> tracks_;
  std::vector<Turn> turns_;  // apart from tracks_: read only for directive sources
  std::vector<int> active_;
  int active_count_ = 0;
  std::vector<float> gains_prev_, gains_next_;  // voices × bus, bus
  std::vector<float> bus_storage_, mono_, delayed_;
  std::vector<float*> bus_, bus_at_;
  // The grouped loop's scratch, by active index (stride_ ≥ max_voices): the emission direction,
  // distance and delay of each voice at the segment's end, its gains (channel-major, g[c·stride_ + k]),
  // and a group's rendered blocks (group × block_size) with their ramps (group × bus, from, step).
  static constexpr int group_ = 16;
  int stride_ = 0;
  std::vector<float> px_, py_, pz_, vx_, vy_, vz_, ux_, uy_, uz_, dist_, tau_, spread_, gains_all_, rows_, rows_g0_,
      rows_dg_;
  std::vector<int> hints_;
  std::vector<int> reach_ch_, reach_row_;  // a group's ramps on direct channels: 2 a row at most
  std::vector<float> reach_g0_, reach_dg_;
  std::vector<std::unique_ptr<CommandQueue>> queues_;
  SnapshotChannel snapshots_;
  Meters meters_;
  std::atomic<std::int64_t> clock_{0};
  std::int64_t now_ = 0;
  float max_delay_samples_ = 0;
  int tail_samples_ = 0;
  // Direct slots: the pool voice holding each (−1 none), and the block from which a given-up one
  // may be given again (its tail has played out); with the candidates' scratch.
  std::vector<int> direct_owner_;
  std::vector<std::int64_t> direct_free_at_;
  std::vector<int> nearest_;
  std::vector<float> nearest_d2_;
  std::int64_t blocks_ = 0;
  float direct_step_ = 1;  // λ's change per block: the bed ↔ direct crossfade takes ~20 ms
  // The channels every voice mixes: the bus less the direct slots' channels when they are its last
  // K (each carries one source: only its holder, or the one ramping out of it, adds to it).
  int mixed_ = 0;
  std::atomic<SoundField*> fields_[max_fields] = {};
};

}  // namespace versor::audio
