// Scores live (transport.hpp): the transport's position arithmetic and the recorded take.
#include "versor/osc/transport.hpp"

#include <algorithm>

namespace versor::osc {

void Transport::load(std::shared_ptr<const Score> score) {
  score_ = std::move(score);
  playing_ = false;
  position_ = 0;
  next_ = 0;
}

const std::string& Transport::name() const noexcept {
  static const std::string none;
  return score_ ? score_->name : none;
}

std::int64_t Transport::position(std::int64_t now) const noexcept {
  return playing_ ? now + ahead_ - origin_ : position_;
}

// The first event at or after score sample p.
static std::size_t first_at(const Score& s, std::int64_t p) {
  return static_cast<std::size_t>(
      std::lower_bound(s.events.begin(), s.events.end(), p,
                       [](const ScoreEvent& e, std::int64_t x) { return e.sample < x; }) -
      s.events.begin());
}

void Transport::play(std::int64_t now) {
  if (!score_ || playing_) return;
  origin_ = now + ahead_ - position_;
  next_ = first_at(*score_, position_);
  playing_ = true;
}

void Transport::stop(std::int64_t now) {
  if (!playing_) return;
  position_ = position(now);
  playing_ = false;
}

void Transport::seek(std::int64_t position, std::int64_t now) {
  position_ = std::max<std::int64_t>(0, position);
  if (!score_) return;
  next_ = first_at(*score_, position_);
  if (playing_) origin_ = now + ahead_ - position_;
}

void Transport::due(std::int64_t now, const std::function<void(std::int64_t, const std::string&)>& f) {
  if (!playing_ || !score_) return;
  const auto& events = score_->events;
  for (; next_ < events.size() && origin_ + events[next_].sample < now + ahead_; ++next_)
    f(origin_ + events[next_].sample, events[next_].message);
}

std::string ScoreTake::start(const std::filesystem::path& file) {
  std::lock_guard lock(mutex_);
  if (recorder_) return "already recording a score to " + file_.string();
  recorder_ = std::make_unique<ScoreRecorder>(rate_);
  file_ = file;
  return "";
}

std::string ScoreTake::start_from_osc(const std::string& file) {
  const std::filesystem::path p(file);
  bool up = false;
  for (const auto& part : p) up = up || part == "..";
  if (p.empty() || p.is_absolute() || up || p.extension() != ".score")
    return "a score is recorded to a .score file of the working folder, not " + file;
  return start(p);
}

std::string ScoreTake::stop() {
  std::unique_ptr<ScoreRecorder> r;
  std::filesystem::path file;
  {
    std::lock_guard lock(mutex_);
    if (!recorder_) return "not recording a score";
    r = std::move(recorder_);
    file = file_;
  }
  try {
    r->write(file);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool ScoreTake::recording() const {
  std::lock_guard lock(mutex_);
  return recorder_ != nullptr;
}

void ScoreTake::record(std::int64_t sample, const Message& m, Action action) {
  std::lock_guard lock(mutex_);
  if (recorder_) recorder_->record(sample, m, action);
}

}  // namespace versor::osc
