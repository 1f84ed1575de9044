// Scores live (docs/osc.md, Transport): a loaded score played on the audio clock — /transport/play,
// /transport/stop, /transport/seek s — and the session recorded as a score (/record/score/start file,
// /record/score/stop, and --record-score). Both live on the OSC thread (the Dispatcher's).
//
// Playing from score position p (samples), started when the engine's clock reads `now`, event e (at score
// sample s ≥ p) is for the engine's sample
//     n = origin + s,   origin = now + ahead − p
// and is handed to the dispatcher as a bundle stamped n (a timetagged message, validation and all) once
// n < now' + ahead, so that a Scene-side message is queued before the frame it falls in is stepped
// (`ahead`: a frame and two blocks, as an offline render feeds a score).
//
//     versor::osc::Transport t(48000);
//     t.load(std::make_shared<versor::osc::Score>(versor::osc::load_score("a.score", 48000)));
//     t.play(engine.now());
//     t.due(engine.now(), [&](std::int64_t n, const std::string& message) { /* bundle stamped n */ });
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "versor/osc/score.hpp"

namespace versor::osc {

class Transport {
 public:
  explicit Transport(int sample_rate) : rate_(sample_rate) {}
  void set_ahead(std::int64_t samples) noexcept { ahead_ = samples; }
  [[nodiscard]] std::int64_t ahead() const noexcept { return ahead_; }
  // A new score, stopped at its start.
  void load(std::shared_ptr<const Score> score);
  [[nodiscard]] bool loaded() const noexcept { return score_ != nullptr; }
  [[nodiscard]] bool playing() const noexcept { return playing_; }
  [[nodiscard]] const std::string& name() const noexcept;
  void play(std::int64_t now);
  void stop(std::int64_t now);
  void seek(std::int64_t position, std::int64_t now);
  // The score position (samples) that plays at `now` + ahead.
  [[nodiscard]] std::int64_t position(std::int64_t now) const noexcept;
  // Every event due before now + ahead, in order, with the engine's sample it is for.
  void due(std::int64_t now, const std::function<void(std::int64_t sample, const std::string& message)>& f);

 private:
  int rate_;
  std::int64_t ahead_ = 0;
  std::shared_ptr<const Score> score_;
  bool playing_ = false;
  std::int64_t origin_ = 0, position_ = 0;  // origin while playing; the position while stopped
  std::size_t next_ = 0;                    // the next event to hand over
};

// The session written as a score: every accepted message with its sample (ScoreRecorder), from start()
// to stop(), which writes the file. Any thread.
class ScoreTake {
 public:
  explicit ScoreTake(int sample_rate) : rate_(sample_rate) {}
  // "" when started, else why not (already recording).
  [[nodiscard]] std::string start(const std::filesystem::path& file);
  // From OSC: a .score file of the working folder (relative, no ..), else why not.
  [[nodiscard]] std::string start_from_osc(const std::string& file);
  // Writes the file: "" when written, else why not (not recording, cannot write).
  [[nodiscard]] std::string stop();
  [[nodiscard]] bool recording() const;
  void record(std::int64_t sample, const Message& m, Action action);

 private:
  int rate_;
  mutable std::mutex mutex_;
  std::unique_ptr<ScoreRecorder> recorder_;
  std::filesystem::path file_;
};

}  // namespace versor::osc
