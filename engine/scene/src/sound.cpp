// The Scene's sound (sound.hpp): the engine for a patch's [output], and the voices carried to it.
#include "versor/scene/sound.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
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

// V = R · exp(−½ φ t̂∧e−): the field's boost in its own axes, then its rotation (listener frame, engine axes).
audio::SphereVersor field_versor(const FieldState& f) {
  const ga::cga_t::Vec<double> t = f.rapidity * f.toward;
  return audio::sphere_normalised(audio::SphereVersor(audio::sphere_rotor(f.rotation) * audio::sphere_boost(t)));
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
  gain_shift_.assign(static_cast<std::size_t>(n), 0.0f);
  free_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) free_[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(i);
  free_count_ = free_.size();
  pending_.reserve(256);
  releases_.reserve(static_cast<std::size_t>(engine.config().max_voices));
}

SceneSound::~SceneSound() {
  if (fields_.empty() && retired_.empty()) return;
  for (auto& f : fields_) engine_.detach_field(f.get());
  for (auto& f : retired_) engine_.detach_field(f.get());
  // A live audio thread may be inside a block that holds one: let a block pass (offline, none runs).
  const auto t0 = engine_.now();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
  while (engine_.now() == t0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

std::unique_ptr<audio::SoundField> SceneSound::open_field(const FieldState& f) const {
  try {
    std::unique_ptr<audio::SoundField> field;
    const auto weight = static_cast<audio::hoa::Weight>(f.weight);
    if (f.input == FieldInput::bus) {
      const auto* ambi = dynamic_cast<const audio::AmbisonicEncoder*>(&engine_.spatialiser());
      field = std::make_unique<audio::SoundField>(ambi ? ambi->order() : 1, weight);
    } else {
      field = std::make_unique<audio::SoundField>(
          std::make_unique<audio::AmbixStream>(f.file.string(), static_cast<int>(engine_.config().sample_rate),
                                               f.repeat),
          weight);
    }
    field->set(field_versor(f), std::pow(10.0f, f.gain_db / 20.0f), engine_.now());
    if (!engine_.attach_field(field.get()))
      throw std::runtime_error("more than " + std::to_string(audio::Engine::max_fields) + " sound fields");
    return field;
  } catch (const std::exception& e) {
    throw std::runtime_error("field '" + f.name + "': " + e.what());
  }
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
  fields_.clear();
  for (const FieldState& f : scene.fields()) fields_.push_back(open_field(f));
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
  const std::size_t n = std::min({voices.size(), ids_.size(), f.sources.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const VoiceState& v = voices[i];
    audio::SourceState& s = f.sources[f.count++];
    s.id = ids_[i];
    s.position = engine_vec(v.position);
    s.velocity = engine_vec(v.velocity);
    s.orientation = audio::Rot(static_cast<float>(v.orientation[0]), static_cast<float>(v.orientation[1]),
                               static_cast<float>(v.orientation[2]), static_cast<float>(v.orientation[3]));
    // frequency and gain stay NaN in the snapshot ("as is"): they go as commands, at their sample
    gain_shift_[i] = 0;
  }
  // Sound fields: each its versor and gain at t; one that moves the voices maps their directions too, and
  // shifts their gains by the map's weight (sent with the voice's gain below).
  const auto fields = scene.fields();
  for (std::size_t i = 0; i < fields.size() && i < fields_.size(); ++i) {
    const FieldState& fs = fields[i];
    const audio::SphereVersor v = field_versor(fs);
    fields_[i]->set(v, std::pow(10.0f, fs.gain_db / 20.0f), t);
    if (!fs.moves_voices) continue;
    const audio::Lorentz l = audio::lorentz_of(v);
    const auto weight = static_cast<audio::hoa::Weight>(fs.weight);
    for (std::size_t k = 0; k < n; ++k) {
      audio::SourceState& s = f.sources[k];
      const float d = ga::norm(s.position);
      if (!(d > 0)) continue;
      const audio::Vec a = audio::engine_to_adm((1.0f / d) * s.position);
      const double u[3] = {a[0], a[1], a[2]};
      double g[3];
      const double scale = audio::map_direction(l, u, g);
      s.position = d * audio::adm_to_engine(
                           audio::Vec(static_cast<float>(g[0]), static_cast<float>(g[1]), static_cast<float>(g[2])));
      gain_shift_[k] += static_cast<float>(20 * std::log10(audio::hoa::weight_of(weight, scale, fields_[i]->order())));
    }
  }
  for (std::size_t i = 0; i < voices.size() && i < ids_.size(); ++i) {
    const VoiceState& v = voices[i];
    const std::uint32_t id = ids_[i];
    Sent& was = sent_[id];
    const auto update = [&](float& last, float now, auto&& command) {
      if (last == now) return;
      if (send(command(now)))
        last = now;
      else
        ok = false;
    };
    const std::int64_t t0 = frame_start_;
    const float gain_db = i < n ? v.gain_db + gain_shift_[i] : v.gain_db;
    update(was.frequency, v.frequency,
           [&](float x) { return audio::Command::set(id, t0, audio::VoiceParam::frequency, x); });
    update(was.gain_db, gain_db, [&](float x) { return audio::Command::set(id, t0, audio::VoiceParam::gain_db, x); });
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
  // Sound fields that keep name, input and file keep playing; the others are detached (freed at the end:
  // the audio thread may hold one this block) and the new ones opened.
  const auto old_fields = from.fields();
  std::vector<std::unique_ptr<audio::SoundField>> fields;
  for (const FieldState& f : to.fields()) {
    std::unique_ptr<audio::SoundField> kept_field;
    for (std::size_t k = 0; k < old_fields.size() && k < fields_.size(); ++k)
      if (fields_[k] && old_fields[k].name == f.name && old_fields[k].input == f.input &&
          old_fields[k].file == f.file) {
        kept_field = std::move(fields_[k]);
        kept_field->set_weight(static_cast<audio::hoa::Weight>(f.weight));
        break;
      }
    fields.push_back(kept_field ? std::move(kept_field) : open_field(f));
  }
  for (auto& old : fields_)
    if (old) {
      engine_.detach_field(old.get());
      retired_.push_back(std::move(old));
    }
  fields_ = std::move(fields);
}

void SceneSound::stop(const Scene& scene, std::int64_t t) {
  for (std::size_t i = 0; i < scene.voices().size() && i < ids_.size(); ++i)
    send(audio::Command::voice_off(ids_[i], t));
}

}  // namespace versor::scene
