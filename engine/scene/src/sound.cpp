// The Scene's sound (sound.hpp): the engine for a patch's [output], and the voices carried to it.
#include "versor/scene/sound.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/binaural.hpp>
#include <versor/audio/layout.hpp>
#include <versor/audio/stereo.hpp>
#include <versor/audio/vbap.hpp>

namespace versor::scene {
namespace {

audio::Vec engine_vec(const cga::Vec& v) {
  return audio::Vec(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

audio::VoiceParams voice_params(const VoiceState& v) {
  audio::VoiceParams p;
  p.waveform = static_cast<audio::Waveform>(v.waveform);
  p.frequency = v.frequency;
  p.gain_db = v.gain_db;
  p.fm_ratio = v.fm_ratio;
  p.fm_index = v.fm_index;
  p.attack = v.attack;
  p.decay = v.decay;
  p.sustain = v.sustain;
  p.release = v.release;
  p.glide = v.glide;
  p.seed = v.seed;
  return p;
}

// Two voices sound alike when only their continuous parameters differ (those glide).
bool same_sound(const VoiceState& a, const VoiceState& b) {
  return a.waveform == b.waveform && a.seed == b.seed && a.attack == b.attack && a.decay == b.decay &&
         a.sustain == b.sustain && a.release == b.release && a.air_absorption == b.air_absorption;
}

}  // namespace

std::unique_ptr<audio::Engine> make_engine(const Patch& patch, int max_voices) {
  const OutputSpec& o = patch.output;
  audio::EngineConfig c;
  c.sample_rate = static_cast<float>(o.sample_rate);
  c.block_size = o.block_size;
  c.max_voices = std::max<int>(max_voices, std::max<int>(64, 2 * static_cast<int>(patch.voices.size())));
  c.max_sources = std::max(4096, 4 * c.max_voices);
  c.distance.law = static_cast<audio::DistanceLaw>(o.distance_law);
  c.distance.reference = static_cast<float>(o.reference_distance.value);
  c.distance.maximum = static_cast<float>(o.maximum_distance.value);
  c.speed_of_sound = static_cast<float>(o.speed_of_sound.value);
  c.propagation_delay = o.doppler;
  std::unique_ptr<audio::Spatialiser> spatialiser;
  const auto layout = [&] {
    if (o.layout_file.empty()) throw std::runtime_error("output: this spatialiser needs a layout");
    return audio::load_layout(o.layout_file.string());
  };
  switch (o.spatialiser) {
    case SpatialiserName::stereo:
      spatialiser = std::make_unique<audio::StereoPanner>();
      break;
    case SpatialiserName::vbap:
      spatialiser = std::make_unique<audio::Vbap>(layout());
      break;
    case SpatialiserName::ambisonics:
      if (o.decode)
        spatialiser = std::make_unique<audio::AmbisonicDecoder>(o.order, layout());
      else
        spatialiser = std::make_unique<audio::AmbisonicEncoder>(o.order);
      break;
    case SpatialiserName::binaural:
      spatialiser = std::make_unique<audio::BinauralRenderer>(
          o.order, o.sofa_file.empty() ? audio::BinauralRenderer::default_sofa_path() : o.sofa_file.string(),
          c.sample_rate, c.block_size);
      break;
  }
  return std::make_unique<audio::Engine>(c, std::move(spatialiser));
}

SceneSound::SceneSound(audio::Engine& engine, int queue, double crossfade)
    : engine_(engine), queue_(queue), crossfade_(std::min(crossfade, 0.05)) {
  const int n = engine.config().max_sources;
  sent_.assign(static_cast<std::size_t>(n), Sent{});
  free_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) free_[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(i);
  free_count_ = free_.size();
  pending_.reserve(256);
  releases_.reserve(static_cast<std::size_t>(engine.config().max_voices));
}

std::uint32_t SceneSound::take_id() {
  if (free_count_ == 0) throw std::runtime_error("sound: more voices than audio sources");
  const std::uint32_t id = free_[free_head_];
  free_head_ = (free_head_ + 1) % free_.size();
  --free_count_;
  return id;
}

bool SceneSound::send(const audio::Command& c) {
  if (engine_.command_queue(queue_).try_enqueue(c)) return true;
  ++dropped_;
  if (pending_.size() < pending_.capacity()) pending_.push_back(c);
  return false;
}

void SceneSound::voice_on(const VoiceState& v, std::uint32_t id, std::int64_t t, bool fade) {
  audio::VoiceParams p = voice_params(v);
  if (fade) p.fade_in = static_cast<float>(crossfade_);  // equal power: sin(π/2 · u) over the crossfade
  audio::SourceParams sp;
  sp.spread = v.spread;
  sp.directivity = v.directivity;
  sp.air_absorption = v.air_absorption;
  send(audio::Command::voice_on(id, t, p, engine_vec(v.position), sp));
  sent_[id] = {v.frequency, v.gain_db, v.fm_ratio, v.fm_index, v.glide, v.spread, v.directivity};
}

void SceneSound::start(const Scene& scene, std::int64_t t) {
  ids_.clear();
  for (const VoiceState& v : scene.voices()) {
    ids_.push_back(take_id());
    voice_on(v, ids_.back(), t, false);
  }
  frame_start_ = t;
  publish(scene, t);
}

bool SceneSound::publish(const Scene& scene, std::int64_t t) {
  bool ok = true;
  // what a full queue refused last time goes first
  std::size_t kept = 0;
  for (const audio::Command& c : pending_) {
    if (!engine_.command_queue(queue_).try_enqueue(c)) pending_[kept++] = c, ok = false;
  }
  pending_.resize(kept);
  std::size_t waiting = 0;
  for (const auto& [id, when] : releases_) {
    if (when <= t) {
      if (!send(audio::Command::voice_off(id, when))) ok = false;
    } else {
      releases_[waiting++] = {id, when};
    }
  }
  releases_.resize(waiting);
  audio::VoiceFrame& f = engine_.snapshots().writer();
  f.time = t;
  f.count = 0;
  const auto voices = scene.voices();
  for (std::size_t i = 0; i < voices.size() && i < ids_.size(); ++i) {
    const VoiceState& v = voices[i];
    const std::uint32_t id = ids_[i];
    if (f.count < static_cast<int>(f.sources.size())) {
      audio::SourceState& s = f.sources[static_cast<std::size_t>(f.count++)];
      s.id = id;
      s.position = engine_vec(v.position);
      s.velocity = engine_vec(v.velocity);
      s.orientation = audio::Rot(static_cast<float>(v.orientation[0]), static_cast<float>(v.orientation[1]),
                                 static_cast<float>(v.orientation[2]), static_cast<float>(v.orientation[3]));
      // frequency and gain stay NaN in the snapshot ("as is"): they go as commands, at their sample
    }
    Sent& was = sent_[id];
    const auto update = [&](float& last, float now, auto&& command) {
      if (last == now) return;
      if (send(command(now)))
        last = now;
      else
        ok = false;
    };
    const std::int64_t t0 = frame_start_;
    update(was.frequency, v.frequency,
           [&](float x) { return audio::Command::set(id, t0, audio::VoiceParam::frequency, x); });
    update(was.gain_db, v.gain_db, [&](float x) { return audio::Command::set(id, t0, audio::VoiceParam::gain_db, x); });
    update(was.fm_ratio, v.fm_ratio,
           [&](float x) { return audio::Command::set(id, t, audio::VoiceParam::fm_ratio, x); });
    update(was.fm_index, v.fm_index,
           [&](float x) { return audio::Command::set(id, t, audio::VoiceParam::fm_index, x); });
    update(was.glide, v.glide, [&](float x) { return audio::Command::set(id, t, audio::VoiceParam::glide, x); });
    update(was.spread, v.spread, [&](float x) { return audio::Command::set_spread(id, t, x); });
    update(was.directivity, v.directivity, [&](float x) { return audio::Command::set_directivity(id, t, x); });
  }
  engine_.snapshots().publish();
  frame_start_ = t;
  return ok;
}

void SceneSound::sent(int voice, audio::VoiceParam p, float value) noexcept {
  if (voice < 0 || static_cast<std::size_t>(voice) >= ids_.size()) return;
  Sent& s = sent_[ids_[static_cast<std::size_t>(voice)]];
  switch (p) {
    case audio::VoiceParam::frequency:
      s.frequency = value;
      break;
    case audio::VoiceParam::gain_db:
      s.gain_db = value;
      break;
    case audio::VoiceParam::fm_index:
      s.fm_index = value;
      break;
    case audio::VoiceParam::fm_ratio:
      s.fm_ratio = value;
      break;
    case audio::VoiceParam::glide:
      s.glide = value;
      break;
  }
}

void SceneSound::sent(int voice, audio::SourceParam p, float value) noexcept {
  if (voice < 0 || static_cast<std::size_t>(voice) >= ids_.size()) return;
  Sent& s = sent_[ids_[static_cast<std::size_t>(voice)]];
  (p == audio::SourceParam::spread ? s.spread : s.directivity) = value;
}

void SceneSound::switch_to(const Scene& from, const Scene& to, std::int64_t t) {
  const auto old_voices = from.voices();
  std::vector<std::uint32_t> ids;
  std::vector<bool> kept(old_voices.size(), false);
  for (const VoiceState& v : to.voices()) {
    std::uint32_t id = 0;
    bool found = false;
    for (std::size_t k = 0; k < old_voices.size() && k < ids_.size(); ++k)
      if (!kept[k] && old_voices[k].name == v.name && same_sound(old_voices[k], v)) {
        id = ids_[k];
        kept[k] = found = true;
        break;
      }
    if (!found) {
      id = take_id();
      voice_on(v, id, t, true);
    }
    ids.push_back(id);
  }
  // the old ones fade out with cos(π/2 · u) while the new ones fade in, and are released once silent
  const auto fade_end = t + static_cast<std::int64_t>(std::ceil(crossfade_ * engine_.config().sample_rate));
  for (std::size_t k = 0; k < old_voices.size() && k < ids_.size(); ++k)
    if (!kept[k]) {
      send(audio::Command::fade(ids_[k], t, 0.0f, static_cast<float>(crossfade_)));
      releases_.push_back({ids_[k], fade_end});  // sent by publish once its time has come (a queue is FIFO:
                                                 // a command for later would hold back the ones behind it)
      free_[(free_head_ + free_count_) % free_.size()] = ids_[k];
      ++free_count_;
    }
  ids_ = std::move(ids);
}

void SceneSound::stop(const Scene& scene, std::int64_t t) {
  for (std::size_t i = 0; i < scene.voices().size() && i < ids_.size(); ++i)
    send(audio::Command::voice_off(ids_[i], t));
}

}  // namespace versor::scene
