// Scores: timed OSC messages, each applied at its sample of the audio clock. A message at t seconds is
// for the sample
//     n(t) = round(t · sr)
// and goes through the same Dispatcher and validation as the live server's (docs/osc.md, Scores), so an
// offline render of a score is, sample for sample, the session it describes. Two spellings:
//
// - text, one message a line: `<seconds> <address> <args...>`, `#` to the end of the line a comment.
//   Arguments are typed by their spelling (`1` an int, `1.5` or `1e3` a float, `"a b"` or a bare word a
//   string), or by explicit OSC type tags first (`,if 1 2.5`; i h f d s S, and T F that take no value).
// - scsynth's NRT file: a sequence of bundles, each preceded by its size (a 32-bit big-endian count);
//   a bundle's timetag is seconds from the start in NTP's 32.32 form (SuperCollider's "Non-Realtime
//   Synthesis (NRT)"), so n = round(τ · sr / 2³²). Its elements are messages.
//
// Times never go back. Anything wrong is one ScoreError naming the file, the line (or bundle) and what.
//
//     auto score = versor::osc::load_score("take.score", 48000);            // throws ScoreError
//     versor::osc::render_score({.patch = "patches/tone.toml", .seconds = 4, .file = "out.wav"}, score);
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include <versor/scene/reload.hpp>

#include "versor/osc/packet.hpp"
#include "versor/osc/space.hpp"

namespace versor::scene {
class Scene;
}

namespace versor::osc {

struct ScoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ScoreEvent {
  std::int64_t sample = 0;  // n(t)
  std::string message;      // one OSC message, encoded
  int line = 0;             // text: its line (from 1); NRT: its bundle (from 1)
  std::size_t offset = 0;   // NRT: the byte its bundle's size starts at
};

struct Score {
  std::string name;  // the file, for errors
  bool nrt = false;
  std::vector<ScoreEvent> events;  // in time order
  // "take.score:12", or "take.osc: bundle 3 (byte 120)"
  [[nodiscard]] std::string where(const ScoreEvent& e) const;
};

[[nodiscard]] Score parse_text_score(std::string_view text, const std::string& name, int sample_rate);
[[nodiscard]] Score parse_nrt_score(std::span<const std::uint8_t> bytes, const std::string& name, int sample_rate);
// The file's spelling by its content: NRT when it opens with a size and "#bundle", else text.
[[nodiscard]] Score load_score(const std::filesystem::path& file, int sample_rate);

// A score's events as an NRT file: one bundle per event, τ = round(n · 2³² / sr).
[[nodiscard]] std::string nrt_bytes(const Score& score, int sample_rate);
// One text line (no newline) for message m at sample n: explicit type tags, values that read back
// exactly (floats to 9 significant digits, doubles to 17), the time to the digits that give n back.
[[nodiscard]] std::string text_line(std::int64_t n, int sample_rate, const Message& m);

// Whether an action may be in a score: parameters, poses, generators and mappings. Reloads, loads and
// edits are built on threads of their own (their frame would depend on the machine), and replies,
// recording and the transport have no one to answer.
[[nodiscard]] bool scored(Action a) noexcept;

// A live session written down: every accepted message with its sample (Dispatcher::on_accept), as a
// text score, sorted by time (stably: messages of one sample keep their order of arrival). What a score
// cannot hold is kept as a comment.
class ScoreRecorder {
 public:
  explicit ScoreRecorder(int sample_rate) : rate_(sample_rate) {}
  // Any thread (the OSC thread's on_accept).
  void record(std::int64_t sample, const Message& m, Action action);
  [[nodiscard]] std::string text() const;
  void write(const std::filesystem::path& file) const;  // throws std::runtime_error
  [[nodiscard]] std::size_t events() const;

 private:
  int rate_;
  mutable std::mutex mutex_;
  std::vector<std::pair<std::int64_t, std::string>> lines_;
};

class Dispatcher;
// Every event checked against the dispatcher's address space as it would be dispatched: a ScoreError for
// the first that would be refused, or that a score cannot hold (scored()), naming where and why.
void check_score(Dispatcher& dispatcher, const Score& score);

struct ScoreRender {
  std::filesystem::path patch;
  scene::PatchAdjust adjust = {};  // applied to the patch before it is built (versor render's --fps, --spatialiser)
  double seconds = 10;
  std::string file;                                    // a .wav or .flac file ("" with a sink: no file)
  const std::atomic<bool>* stop = nullptr;             // set: stop at the next block
  std::function<void(double)> progress;                // fraction done
  std::function<void(const float* const*, int)> sink;  // every block, as well as (or instead of) the file
  // After each frame's step and snapshot: the Scene as frame k leaves it (its picture: versor render).
  std::function<void(const scene::Scene& scene, std::int64_t frame)> on_frame;
};
struct ScoreRenderResult {
  std::int64_t frames = 0;
  std::uint64_t applied = 0, rejected = 0;
  bool stopped = false;
  std::vector<std::string> reports;  // the Scene's
};
// The patch rendered offline with the score's messages at their samples: every event checked first
// against the patch's address space (a ScoreError for the first that would be refused: where and why),
// then fed to a Dispatcher on the fixed clock, ahead of its sample by a frame and two blocks. Throws
// ScoreError, or std::runtime_error for the patch or the file.
ScoreRenderResult render_score(const ScoreRender& options, const Score& score);

}  // namespace versor::osc
