// Scores (score.hpp): the text and NRT spellings read and written, the recorder, the offline render.
#include "versor/osc/score.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <versor/audio/offline.hpp>
#include <versor/audio/sound_file.hpp>

#include "versor/osc/clock.hpp"
#include "versor/osc/dispatcher.hpp"
#include "versor/osc/session.hpp"

namespace versor::osc {
namespace {

[[noreturn]] void fail_at(const std::string& where, const std::string& what) { throw ScoreError(where + ": " + what); }

std::uint32_t big32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
void put32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

// A text line's tokens: whitespace-separated, "quoted" with \" and \\ escapes, # outside quotes a comment.
struct Token {
  std::string text;
  bool quoted = false;
};
std::vector<Token> tokens(std::string_view line, const std::string& where) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') break;
    Token t;
    if (c == '"') {
      t.quoted = true;
      ++i;
      bool closed = false;
      while (i < line.size()) {
        const char d = line[i++];
        if (d == '"') {
          closed = true;
          break;
        }
        if (d == '\\' && i < line.size()) {
          const char e = line[i++];
          if (e != '"' && e != '\\') fail_at(where, std::string("unknown escape \\") + e + " (only \\\" and \\\\)");
          t.text.push_back(e);
        } else {
          t.text.push_back(d);
        }
      }
      if (!closed) fail_at(where, "a string with no closing quote");
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') t.text.push_back(line[i++]);
    }
    out.push_back(std::move(t));
  }
  return out;
}

bool parse_double(const std::string& s, double& x) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, x);
  return r.ec == std::errc() && r.ptr == end;
}
bool parse_int(const std::string& s, std::int64_t& x) {
  const char* b = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(b, end, x);
  return b != end && r.ec == std::errc() && r.ptr == end;
}
bool numeric_start(const std::string& s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+' || s[0] == '.');
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

// n(t) = round(t · sr), or an error for a time that is not a finite, non-negative number of seconds.
std::int64_t sample_at(const std::string& text, int rate, const std::string& where) {
  double t;
  if (!parse_double(text, t) || !std::isfinite(t))
    fail_at(where, "'" + text + "' is not a time (seconds from the start, e.g. 1.5)");
  if (t < 0) fail_at(where, "the time " + text + " is before the start");
  if (t * rate > 9e15) fail_at(where, "the time " + text + " is too far");
  return std::llround(t * rate);
}

}  // namespace

std::string Score::where(const ScoreEvent& e) const {
  if (nrt) return name + ": bundle " + std::to_string(e.line) + " (byte " + std::to_string(e.offset) + ")";
  return name + ":" + std::to_string(e.line);
}

Score parse_text_score(std::string_view text, const std::string& name, int sample_rate) {
  Score score;
  score.name = name;
  int number = 0;
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++number;
    const std::string where = name + ":" + std::to_string(number);
    const auto t = tokens(line, where);
    if (t.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (t.size() < 2) fail_at(where, "a time and an address are needed (<seconds> <address> <args...>)");
    ScoreEvent e;
    e.line = number;
    e.sample = sample_at(t[0].text, sample_rate, where);
    if (t[1].quoted || t[1].text.empty() || t[1].text[0] != '/')
      fail_at(where, "'" + t[1].text + "' is not an OSC address (they start with /)");
    if (!score.events.empty() && e.sample < score.events.back().sample)
      fail_at(where, "the time " + t[0].text + " is before the previous line's (a score is in time order)");
    Writer w(t[1].text);
    std::size_t k = 2;
    if (k < t.size() && !t[k].quoted && !t[k].text.empty() && t[k].text[0] == ',') {
      const std::string tags = t[k++].text.substr(1);
      for (char tag : tags) {
        if (tag == 'T' || tag == 'F') {
          w.t(tag == 'T');
          continue;
        }
        if (k >= t.size())
          fail_at(where, std::string("the type tag '") + tag + "' has no value (" + std::to_string(tags.size()) +
                             " tags, fewer values)");
        const Token& v = t[k++];
        std::int64_t i;
        double x;
        switch (tag) {
          case 'i':
            if (v.quoted || !parse_int(v.text, i) || i < std::numeric_limits<std::int32_t>::min() ||
                i > std::numeric_limits<std::int32_t>::max())
              fail_at(where, "'" + v.text + "' is not a 32-bit integer (type tag i)");
            w.i(static_cast<std::int32_t>(i));
            break;
          case 'h':
            if (v.quoted || !parse_int(v.text, i))
              fail_at(where, "'" + v.text + "' is not a 64-bit integer (type tag h)");
            w.h(i);
            break;
          case 'f':
          case 'd':
            if (v.quoted || !parse_double(v.text, x))
              fail_at(where, "'" + v.text + "' is not a number (type tag " + tag + ")");
            if (tag == 'f')
              w.f(static_cast<float>(x));
            else
              w.d(x);
            break;
          case 's':
          case 'S':
            w.s(v.text);
            break;
          default:
            fail_at(where, std::string("the type tag '") + tag + "' is not written in a text score (i h f d s S T F)");
        }
      }
      if (k < t.size())
        fail_at(where, std::to_string(t.size() - k) + " values more than the type tags ," + tags + " take");
    } else {
      for (; k < t.size(); ++k) {
        const Token& v = t[k];
        std::int64_t i;
        double x;
        if (v.quoted) {
          w.s(v.text);
        } else if (parse_int(v.text, i)) {
          if (i < std::numeric_limits<std::int32_t>::min() || i > std::numeric_limits<std::int32_t>::max())
            w.h(i);
          else
            w.i(static_cast<std::int32_t>(i));
        } else if (numeric_start(v.text)) {
          if (!parse_double(v.text, x))
            fail_at(where, "'" + v.text + "' is neither a number nor a word (quote a string that starts so)");
          w.f(static_cast<float>(x));
        } else {
          w.s(v.text);
        }
      }
    }
    e.message = w.bytes();
    score.events.push_back(std::move(e));
    if (end == text.size()) break;
  }
  return score;
}

Score parse_nrt_score(std::span<const std::uint8_t> bytes, const std::string& name, int sample_rate) {
  Score score;
  score.name = name;
  score.nrt = true;
  const auto clock = AudioClock::fixed(0, sample_rate);
  std::size_t at = 0;
  int number = 0;
  while (at < bytes.size()) {
    ++number;
    const std::string where = name + ": bundle " + std::to_string(number) + " (byte " + std::to_string(at) + ")";
    if (bytes.size() - at < 4) fail_at(where, "a size cut short (" + std::to_string(bytes.size() - at) + " bytes)");
    const std::uint32_t size = big32(bytes.data() + at);
    const std::size_t start = at + 4;
    if (size < 16 || size % 4 != 0 || size > bytes.size() - start)
      fail_at(where, "a bundle of " + std::to_string(size) + " bytes (" + std::to_string(bytes.size() - start) +
                         " left; a bundle is at least 16 and a multiple of 4)");
    const std::uint8_t* b = bytes.data() + start;
    if (std::memcmp(b, "#bundle", 8) != 0) fail_at(where, "not a bundle (an NRT score is bundles, each '#bundle')");
    const Timetag tag = (Timetag{big32(b + 8)} << 32) | big32(b + 12);
    const std::int64_t n = clock.sample(tag);
    if (!score.events.empty() && n < score.events.back().sample)
      fail_at(where, "its time is before the previous bundle's (a score is in time order)");
    std::size_t k = 16;
    while (k < size) {
      if (size - k < 4) fail_at(where, "an element's size cut short");
      const std::uint32_t m = big32(b + k);
      if (m == 0 || m % 4 != 0 || m > size - k - 4)
        fail_at(where, "an element of " + std::to_string(m) + " bytes at byte " + std::to_string(start + k));
      if (b[k + 4] != '/') fail_at(where, "an element that is not a message (nested bundles are not read)");
      ScoreEvent e;
      e.sample = n;
      e.line = number;
      e.offset = at;
      e.message.assign(reinterpret_cast<const char*>(b + k + 4), m);
      score.events.push_back(std::move(e));
      k += 4 + m;
    }
    at = start + size;
  }
  return score;
}

Score load_score(const std::filesystem::path& file, int sample_rate) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScoreError(file.string() + ": cannot read the score");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() >= 12 && std::memcmp(bytes.data() + 4, "#bundle", 8) == 0)
    return parse_nrt_score({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, file.string(),
                           sample_rate);
  return parse_text_score(bytes, file.string(), sample_rate);
}

std::string nrt_bytes(const Score& score, int sample_rate) {
  const auto clock = AudioClock::fixed(0, sample_rate);
  std::string out;
  for (const auto& e : score.events) {
    const std::string b = bundle(clock.timetag(e.sample), std::span(&e.message, 1));
    put32(out, static_cast<std::uint32_t>(b.size()));
    out += b;
  }
  return out;
}

std::string text_line(std::int64_t n, int sample_rate, const Message& m) {
  // the fewest decimals (from 6) whose time comes back as sample n
  char time[64];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(time, sizeof time, "%.*f", digits, static_cast<double>(n) / sample_rate);
    double t;
    if (parse_double(time, t) && std::llround(t * sample_rate) == n) break;
  }
  std::string line = time;
  line += ' ';
  line += m.address;
  std::string tags = " ,", values;
  char buf[64];
  for (const Arg& a : m.args) {
    switch (a.type) {
      case 'i':
      case 'h':
        tags += a.type;
        values += ' ' + std::to_string(a.integer);
        break;
      case 'f':
        tags += 'f';
        std::snprintf(buf, sizeof buf, "%.9g", a.number);
        values += ' ' + std::string(buf);
        break;
      case 'T':
      case 'F':
        tags += a.type;
        break;
      case 's':
      case 'S':
        tags += a.type;
        values += ' ' + quoted(a.text);
        break;
      default:  // d, and the other numbers a node takes (t c): their value as a double
        tags += 'd';
        std::snprintf(buf, sizeof buf, "%.17g", a.number);
        values += ' ' + std::string(buf);
        break;
    }
  }
  if (!m.args.empty()) line += tags + values;
  return line;
}

bool scored(Action a) noexcept { return a == Action::param || (a >= Action::pose && a <= Action::mapping_smooth); }

void ScoreRecorder::record(std::int64_t sample, const Message& m, Action action) {
  std::string line = text_line(sample, rate_, m);
  if (!scored(action)) line = "# " + line + "  (not replayed: not a score's message)";
  std::lock_guard lock(mutex_);
  lines_.emplace_back(sample, std::move(line));
}

std::string ScoreRecorder::text() const {
  std::lock_guard lock(mutex_);
  auto sorted = lines_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out =
      "# versor score: <seconds> <address> ,<types> <values> (docs/osc.md, Scores); " + std::to_string(rate_) + " Hz\n";
  for (const auto& [n, line] : sorted) out += line + "\n";
  return out;
}

void ScoreRecorder::write(const std::filesystem::path& file) const {
  const std::string t = text();
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << t;
  out.close();
  if (!out) throw std::runtime_error("cannot write the score " + file.string());
}

std::size_t ScoreRecorder::events() const {
  std::lock_guard lock(mutex_);
  return lines_.size();
}

void check_score(Dispatcher& dispatcher, const Score& score) {
  struct Check : Sink {
    Dispatcher& d;
    const Score& score;
    const ScoreEvent* e = nullptr;
    explicit Check(Dispatcher& dd, const Score& s) : d(dd), score(s) {}
    void message(const Message& m) override {
      Reason why;
      std::string detail;
      std::vector<Action> actions;
      if (!d.check(m, why, detail, &actions))
        fail_at(score.where(*e), std::string(m.address) + ": " + std::string(reason_name(why)) + ": " + detail);
      for (Action a : actions)
        if (!scored(a))
          fail_at(score.where(*e), std::string(m.address) +
                                       " is not a score's message (a score holds parameters, poses, generators and "
                                       "mappings; reloads, edits, replies and recording are live only)");
    }
    void fault(const Fault& f) override {
      fail_at(score.where(*e), std::string(reason_name(f.reason)) + ": " + f.detail);
    }
  } check(dispatcher, score);
  for (const auto& e : score.events) {
    check.e = &e;
    decode({reinterpret_cast<const std::uint8_t*>(e.message.data()), e.message.size()}, {}, check);
  }
}

ScoreRenderResult render_score(const ScoreRender& o, const Score& score) {
  RenderQueue queue(1 << 15);
  Outbox outbox;
  Shared shared;
  Session session(SessionOptions{.patch = o.patch, .watch = false, .adjust = o.adjust}, queue, outbox, shared);
  audio::Engine& engine = session.engine();
  const int rate = static_cast<int>(engine.config().sample_rate), block = engine.config().block_size;
  constexpr Timetag origin = Timetag{1} << 32;  // any time after "immediately"
  const auto clock = AudioClock::fixed(origin, rate);
  Dispatcher dispatcher(engine, 1, queue, outbox, shared, clock);
  dispatcher.set_space(session.space());

  check_score(dispatcher, score);  // every event, before anything renders

  const std::int64_t frames = std::llround(o.seconds * rate);
  std::unique_ptr<audio::SoundFileWriter> writer;
  if (!o.file.empty())
    writer = std::make_unique<audio::SoundFileWriter>(o.file, engine.output_channels(), rate, block,
                                                      engine.spatialiser().channel_labels());
  audio::OfflineRenderer r(engine, session.scene().fps());
  // a Scene-side message must be queued before the frame it falls in is stepped: up to a frame and a block
  // before its sample
  const std::int64_t ahead = static_cast<std::int64_t>(std::ceil(rate / session.scene().fps())) + 2 * block;
  ScoreRenderResult result;
  std::size_t next = 0;
  std::int64_t done = 0;
  const auto sink = [&](const float* const* out, int n) {
    if (writer) writer->write(out, n);
    if (o.sink) o.sink(out, n);
  };
  while (done < frames) {
    if (o.stop && o.stop->load()) {
      result.stopped = true;
      break;
    }
    const std::int64_t now = engine.now();
    for (; next < score.events.size() && score.events[next].sample < now + block + ahead; ++next) {
      // as a bundle stamped with its sample: the path of a live timetag (docs/osc.md, Timing)
      const auto& e = score.events[next];
      const std::string b = bundle(clock.timetag(e.sample), std::span(&e.message, 1));
      dispatcher.packet({reinterpret_cast<const std::uint8_t*>(b.data()), b.size()}, -1);
    }
    dispatcher.pump(now);
    const int n = static_cast<int>(std::min<std::int64_t>(block, frames - done));
    r.render(
        n,
        [&](std::int64_t k, std::int64_t end) {
          session.frame(end);
          if (o.on_frame) o.on_frame(session.scene(), k);
        },
        sink);
    done += n;
    if (o.progress) o.progress(static_cast<double>(done) / static_cast<double>(frames));
  }
  if (writer) writer->close();
  result.frames = done;
  result.applied = dispatcher.counters().accepted.load();
  result.rejected = dispatcher.counters().rejected.load();
  result.reports = session.scene().take_reports();
  return result;
}

}  // namespace versor::osc
