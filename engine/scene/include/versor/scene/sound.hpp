// The Scene heard: the audio engine a patch's [output] asks for, and the bridge that carries the
// Scene's voices to it — voice starts and stops through the command queue, and every frame a snapshot
// of every voice's position, velocity and orientation in the listener's frame, stamped with the sample
// time the frame ends at (the engine glides between snapshots, and Doppler and distance follow from the
// motion). A voice's parameters (frequency, gain, FM, glide, spread, directivity) go as commands when
// they change, stamped with the frame's start (the previous frame's end): a command is applied at its
// exact sample, so a change the control surface sent at its own sample (a timetagged OSC bundle) is
// recorded with sent() and not sent again, late, by the next frame.
//
// A hot reload (switch_to) keeps every voice that keeps its name and its sound (waveform, seed,
// envelope): it glides to its new parameters. Others are crossfaded: the old one fades out and the
// new one in over `crossfade` seconds (≤ 50 ms), with equal-power curves.
//
//     auto engine = versor::scene::make_engine(patch);            // throws std::runtime_error
//     versor::scene::SceneSound sound(*engine);
//     sound.start(scene, 0);                                      // voice_on for every voice
//     scene.step();
//     sound.publish(scene, frame_end_sample);
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>
#include <versor/audio/engine.hpp>
#include <versor/audio/field.hpp>

#include "versor/scene/patch.hpp"
#include "versor/scene/scene.hpp"

namespace versor::scene {

// The engine for a patch's [output]: its spatialiser (stereo, VBAP or an Ambisonic decode on the
// layout, AmbiX out, binaural with the SOFA set), rate, block, distance law, Doppler. Throws
// std::runtime_error with what is wrong (a layout VBAP cannot use, a missing SOFA file).
[[nodiscard]] std::unique_ptr<audio::Engine> make_engine(const Patch& patch, int max_voices = 0);

class SceneSound {
 public:
  explicit SceneSound(audio::Engine& engine, int queue = 0, double crossfade = 0.05);
  // Detaches its sound fields, and waits (at most 50 ms) for the audio thread to let them go.
  ~SceneSound();
  SceneSound(const SceneSound&) = delete;
  SceneSound& operator=(const SceneSound&) = delete;

  // voice_on for every voice of the scene, at sample time t; every sound field opened and attached (throws
  // std::runtime_error naming the field: a bad file, a bus field on a bus that is not Ambisonic, too many).
  void start(const Scene& scene, std::int64_t t);
  // The frame's snapshot, stamped t (the sample time the scene's state describes), and the commands
  // for parameters that changed. False when the command queue was full (the command is counted in
  // dropped() and sent again next frame).
  bool publish(const Scene& scene, std::int64_t t);
  // From the voices of `from` to those of `to` (a reload) at sample time t; `to` has adopted `from`. Sound
  // fields that keep their name, input and file keep playing; the others stop and the new ones start.
  void switch_to(const Scene& from, const Scene& to, std::int64_t t);
  // Every voice released at t.
  void stop(const Scene& scene, std::int64_t t);
  // The control surface has itself sent the engine this value of the current scene's voice `voice`
  // (any of its parameters; gain_db as the engine hears it: the voice's plus the output's): publish sends it
  // only when the Scene's value differs from it.
  void sent(int voice, audio::VoiceParam p, float value) noexcept;
  void sent(int voice, audio::SourceParam p, float value) noexcept;  // spread, directivity
  // The source id of each voice of the current scene (changes at a reload that crossfades a voice).
  [[nodiscard]] const std::vector<std::uint32_t>& ids() const noexcept { return ids_; }

  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }
  // The engine's field for the scene's field i (Scene::fields()), for meters and tests.
  [[nodiscard]] audio::SoundField* field(std::size_t i) const noexcept {
    return i < fields_.size() ? fields_[i].get() : nullptr;
  }

 private:
  struct Sent {  // what the engine was last told, per source id
    float frequency = 440, gain_db = -12, fm_ratio = 1, fm_index = 0, glide = 0, spread = 0, directivity = 0;
  };
  bool send(const audio::Command& c);
  std::uint32_t take_id();
  void voice_on(const VoiceState& v, std::uint32_t id, std::int64_t t, bool fade);

  audio::Engine& engine_;
  int queue_;
  double crossfade_;
  std::vector<std::uint32_t> ids_;   // the source id of each voice of the current scene
  std::vector<Sent> sent_;           // per source id
  std::vector<std::uint32_t> free_;  // ids to take, oldest released first (a ring)
  std::size_t free_head_ = 0, free_count_ = 0;
  std::vector<audio::Command> pending_;  // commands the full queue refused, sent first next frame
  std::vector<std::pair<std::uint32_t, std::int64_t>> releases_;  // voices fading out: released at that time
  std::uint64_t dropped_ = 0;
  std::unique_ptr<audio::SoundField> open_field(const FieldState& f) const;
  std::vector<std::unique_ptr<audio::SoundField>> fields_;   // one per field of the current scene
  std::vector<std::unique_ptr<audio::SoundField>> retired_;  // detached by a reload, freed at the end
  std::vector<float> gain_shift_;  // per voice this frame: the dB the fields that move it add to its gain
  std::int64_t frame_start_ = 0;   // the previous publish's t: the frame's start
};

}  // namespace versor::scene
