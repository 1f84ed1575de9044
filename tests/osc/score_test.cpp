// Scores: the text spelling (types by spelling and by tags, comments, every fault named with its line), the
// NRT spelling written here by hand from SuperCollider's description (sizes, "#bundle", seconds in 32.32),
// the recorder's lines read back, and offline renders — a frequency change at 1.0 s found in the output
// at sample 48000 plus the sound's travel from the voice to the listener, and equal to the change given to the engine
// itself at that sample, the same score as text and as NRT rendering the same bytes, and the same bytes a wall-clock
// second later.
#include <versor/audio/offline.hpp>
#include <versor/osc/score.hpp>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;
namespace va = versor::audio;

constexpr int rate = 48000;

struct Decoded : Sink {
  std::vector<Reply> m;
  void message(const Message& x) override {
    Collect c;
    c.message(x);
    m.push_back(c.replies[0]);
    types.emplace_back(x.types);
  }
  void fault(const Fault& f) override { ADD_FAILURE() << f.detail; }
  std::vector<std::string> types;
};
Decoded decoded(const Score& s) {
  Decoded d;
  for (const auto& e : s.events)
    decode({reinterpret_cast<const std::uint8_t*>(e.message.data()), e.message.size()}, {}, d);
  return d;
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_text_score(text, "t.score", rate);
  } catch (const ScoreError& e) {
    return e.what();
  }
  return "";
}

TEST(Score, TextArgumentsAreTypedByTheirSpellingOrByTags) {
  const auto s = parse_text_score(
      "# a comment\n"
      "0 /voice/tone/frequency 330.5   # trailing comment\n"
      "\n"
      "0.25 /a 1 -2 1.5 1e3 word \"two words\" \"q\\\"\"\n"
      "1 /b ,ifdsTFh 7 2.5 0.1 x 9000000000\n"
      "1 /c 9000000000\n",
      "t.score", rate);
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].sample, 0);
  EXPECT_EQ(s.events[1].sample, 12000);
  EXPECT_EQ(s.events[1].line, 4);
  EXPECT_EQ(s.events[2].sample, 48000);
  const auto d = decoded(s);
  EXPECT_EQ(d.types[0], "f");
  EXPECT_EQ(d.m[0].numbers, std::vector<double>{330.5});
  EXPECT_EQ(d.types[1], "iiffsss");
  EXPECT_EQ(d.m[1].numbers, (std::vector<double>{1, -2, 1.5, 1000}));
  EXPECT_EQ(d.m[1].strings, (std::vector<std::string>{"word", "two words", "q\""}));
  EXPECT_EQ(d.types[2], "ifdsTFh");
  EXPECT_EQ(d.m[2].numbers, (std::vector<double>{7, 2.5, 0.1, 1, 0, 9e9}));
  EXPECT_EQ(d.types[3], "h");  // beyond 32 bits
}

TEST(Score, EveryFaultNamesItsLine) {
  EXPECT_NE(error_of("0 /a 1\nsoon /a 1\n").find("t.score:2: 'soon' is not a time"), std::string::npos);
  EXPECT_NE(error_of("-1 /a\n").find("t.score:1: the time -1 is before the start"), std::string::npos);
  EXPECT_NE(error_of("1 a 2\n").find("t.score:1: 'a' is not an OSC address"), std::string::npos);
  EXPECT_NE(error_of("2 /a\n1 /a\n").find("t.score:2: the time 1 is before the previous line's"), std::string::npos);
  EXPECT_NE(error_of("0 /a ,ib 1 2\n").find("t.score:1: the type tag 'b'"), std::string::npos);
  EXPECT_NE(error_of("0 /a ,ii 1\n").find("t.score:1: the type tag 'i' has no value"), std::string::npos);
  EXPECT_NE(error_of("0 /a ,i 1 2\n").find("t.score:1: 1 values more"), std::string::npos);
  EXPECT_NE(error_of("0 /a ,i 1.5\n").find("'1.5' is not a 32-bit integer"), std::string::npos);
  EXPECT_NE(error_of("0 /a \"open\n").find("t.score:1: a string with no closing quote"), std::string::npos);
  EXPECT_NE(error_of("0 /a 1.5x\n").find("'1.5x' is neither a number nor a word"), std::string::npos);
  EXPECT_NE(error_of("0\n").find("t.score:1: a time and an address are needed"), std::string::npos);
}

// scsynth's NRT file, written here from its description: each bundle preceded by its size (32-bit big
// endian), "#bundle\0", the time in seconds as NTP 32.32, then each element's size and the message.
void be32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>(v >> (8 * k)));
}
std::string nrt(const std::vector<std::pair<double, std::vector<std::string>>>& bundles) {
  std::string out;
  for (const auto& [seconds, messages] : bundles) {
    std::string b("#bundle\0", 8);
    const double whole = std::floor(seconds);
    be32(b, static_cast<std::uint32_t>(whole));
    be32(b, static_cast<std::uint32_t>(std::llround((seconds - whole) * 4294967296.0)));
    for (const auto& m : messages) be32(b, static_cast<std::uint32_t>(m.size())), b += m;
    be32(out, static_cast<std::uint32_t>(b.size()));
    out += b;
  }
  return out;
}
Score nrt_score(const std::string& bytes) {
  return parse_nrt_score({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, "t.osc", rate);
}

TEST(Score, NrtBundlesAreReadWithTheirTimes) {
  const std::string a = Writer("/voice/tone/frequency").f(880).bytes(), b = Writer("/voice/hum/gain_db").f(-20).bytes();
  const auto s = nrt_score(nrt({{0.0, {a}}, {1.0, {a, b}}, {2.5, {b}}}));
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].sample, 0);
  EXPECT_EQ(s.events[1].sample, 48000);
  EXPECT_EQ(s.events[2].sample, 48000);
  EXPECT_EQ(s.events[2].line, 2);
  EXPECT_EQ(s.events[3].sample, 120000);
  EXPECT_EQ(s.events[2].message, b);
  EXPECT_EQ(s.where(s.events[3]), "t.osc: bundle 3 (byte " + std::to_string(s.events[3].offset) + ")");
  // faults: cut short, not a bundle, time going back
  std::string cut = nrt({{0.0, {a}}});
  cut.resize(cut.size() - 4);
  EXPECT_THROW((void)nrt_score(cut), ScoreError);
  std::string not_bundle = nrt({{0.0, {a}}});
  not_bundle[5] = 'x';
  EXPECT_THROW((void)nrt_score(not_bundle), ScoreError);
  try {
    (void)nrt_score(nrt({{1.0, {a}}, {0.5, {a}}}));
    ADD_FAILURE() << "a time going back was read";
  } catch (const ScoreError& e) {
    EXPECT_NE(std::string(e.what()).find("t.osc: bundle 2"), std::string::npos) << e.what();
  }
  // our own writer reads back to the same events
  const auto again = nrt_score(nrt_bytes(s, rate));
  ASSERT_EQ(again.events.size(), s.events.size());
  for (std::size_t k = 0; k < s.events.size(); ++k) {
    EXPECT_EQ(again.events[k].sample, s.events[k].sample);
    EXPECT_EQ(again.events[k].message, s.events[k].message);
  }
}

TEST(Score, RecordedLinesReadBackToTheSameMessages) {
  ScoreRecorder rec(rate);
  struct Feed : Sink {
    ScoreRecorder& r;
    std::int64_t n;
    Action a = Action::param;
    Feed(ScoreRecorder& rr, std::int64_t nn) : r(rr), n(nn) {}
    void message(const Message& m) override { r.record(n, m, a); }
    void fault(const Fault&) override {}
  };
  const std::vector<std::pair<std::int64_t, std::string>> sent = {
      {48001, Writer("/voice/tone/frequency").f(0.1f).bytes()},  // recorded before the next one: sorted
      {7, Writer("/mapping/0/curve").s("power \"x\"").bytes()},
      {7, Writer("/x").i(-3).h(1LL << 40).d(0.1).t(true).bytes()},
      {123456789, Writer("/scene/ball/position").f(1.0f / 3).f(-2e-7f).f(1e30f).bytes()}};
  for (const auto& [n, bytes] : sent) {
    Feed f(rec, n);
    decode({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, {}, f);
  }
  {
    Feed f(rec, 48);
    f.a = Action::status;
    const std::string st = Writer("/status").bytes();
    decode({reinterpret_cast<const std::uint8_t*>(st.data()), st.size()}, {}, f);
  }
  const std::string text = rec.text();
  EXPECT_NE(text.find("# 0.001000 /status  (not replayed"), std::string::npos) << text;
  const auto s = parse_text_score(text, "rec.score", rate);
  ASSERT_EQ(s.events.size(), 4u);
  const std::vector<std::size_t> order = {1, 2, 0, 3};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s.events[k].sample, sent[order[k]].first);
    EXPECT_EQ(s.events[k].message, sent[order[k]].second) << k;  // the same bytes: every value exact
  }
}

// Renders `seconds` of the test patch with the score; channel 0.
std::vector<float> render(const Score& score, double seconds = 1.5) {
  std::vector<float> out;
  ScoreRender o;
  o.patch = tone_patch;
  o.seconds = seconds;
  o.sink = [&](const float* const* x, int n) { out.insert(out.end(), x[0], x[0] + n); };
  const auto r = render_score(o, score);
  EXPECT_EQ(r.rejected, 0u);
  return out;
}

// The reference: the same loop (a block: the frames it reaches stepped, then the block), the change given to
// the engine itself at sample n.
std::vector<float> reference(std::int64_t n, std::int64_t frames) {
  Rig rig;
  va::Engine& e = rig.session->engine();
  const auto id = rig.session->space()->operator[](rig.session->space()->find("/voice/tone/frequency")).source;
  EXPECT_TRUE(e.command_queue(1).try_enqueue(va::Command::set(id, n, va::VoiceParam::frequency, 880.0f)));
  va::OfflineRenderer r(e, rig.session->scene().fps());
  std::vector<float> out;
  while (static_cast<std::int64_t>(out.size()) < frames)
    r.render(
        256, [&](std::int64_t, std::int64_t end) { rig.session->frame(end); },
        [&](const float* const* o, int k) { out.insert(out.end(), o[0], o[0] + k); });
  out.resize(static_cast<std::size_t>(frames));
  return out;
}

// Zero crossings (upward) in [from, to): their mean spacing, in samples.
double period(const std::vector<float>& x, std::size_t from, std::size_t to) {
  std::vector<double> at;
  for (std::size_t i = from + 1; i < to; ++i)
    if (x[i - 1] < 0 && x[i] >= 0) at.push_back(static_cast<double>(i - 1) + x[i - 1] / (x[i - 1] - x[i]));
  return (at.back() - at.front()) / static_cast<double>(at.size() - 1);
}

TEST(Score, AFrequencyChangeAtOneSecondIsAtSample48000) {
  const auto plain = render(parse_text_score("", "empty.score", rate));
  const auto changed = render(parse_text_score("1.0 /voice/tone/frequency 880\n", "t.score", rate));
  ASSERT_EQ(changed.size(), 72000u);
  // the first sample that differs from the render without the score: the voice changes at 48000 and the
  // listener, 2 m away, hears it 2 m / 343 m/s later (the engine's speed of sound): 279.88 samples, so
  // from sample 48280
  std::size_t first = 0;
  while (first < changed.size() && changed[first] == plain[first]) ++first;
  const double delay = 2.0 / 343.0 * 48000;
  EXPECT_EQ(first, static_cast<std::size_t>(std::ceil(48000 + delay)));
  // 440 Hz before, 880 Hz after, by the zero crossings
  EXPECT_NEAR(period(changed, 24000, 48280), 48000.0 / 440, 0.01);
  EXPECT_NEAR(period(changed, 48400, 72000), 48000.0 / 880, 0.01);
  // byte for byte the change given to the engine at sample 48000, and not at ±1
  EXPECT_EQ(changed, reference(48000, 72000));
  EXPECT_NE(changed, reference(47999, 72000));
  EXPECT_NE(changed, reference(48001, 72000));
}

TEST(Score, TextAndNrtRenderTheSameBytesAndSoDoesASecondLater) {
  const std::string text =
      "0.1 /voice/tone/frequency 660\n"
      "0.1 /voice/hum/gain_db -6\n"
      "0.5 /scene/ball/position 1 0 -2\n"
      "0.75 /voice/*/gain_db -20\n"
      "1.0 /mapping/0/out 0 0.5\n"
      "1.2 /voice/tone/frequency ,i 220\n";
  const std::string a = Writer("/voice/tone/frequency").f(660).bytes(), b = Writer("/voice/hum/gain_db").f(-6).bytes();
  const std::string bytes = nrt({{0.1, {a, b}},
                                 {0.5, {Writer("/scene/ball/position").f(1).f(0).f(-2).bytes()}},
                                 {0.75, {Writer("/voice/*/gain_db").f(-20).bytes()}},
                                 {1.0, {Writer("/mapping/0/out").f(0).f(0.5f).bytes()}},
                                 {1.2, {Writer("/voice/tone/frequency").i(220).bytes()}}});
  const auto from_text = render(parse_text_score(text, "t.score", rate));
  const auto from_nrt = render(nrt_score(bytes));
  EXPECT_EQ(from_text, from_nrt);
  EXPECT_NE(from_text, render(parse_text_score("", "empty.score", rate)));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_EQ(render(parse_text_score(text, "t.score", rate)), from_text);
}

TEST(Score, ABadMessageIsOneErrorBeforeRendering) {
  const auto error = [](const std::string& text) {
    ScoreRender o;
    o.patch = tone_patch;
    o.seconds = 1;
    bool rendered = false;
    o.sink = [&](const float* const*, int) { rendered = true; };
    try {
      (void)render_score(o, parse_text_score(text, "t.score", rate));
    } catch (const ScoreError& e) {
      EXPECT_FALSE(rendered);
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("0 /voice/tone/frequency 440\n0.5 /voice/tone/frequency 99999\n")
                .find("t.score:2: /voice/tone/frequency: out_of_range: argument 0 of /voice/tone/frequency is 99999"),
            std::string::npos);
  EXPECT_NE(error("\n\n0 /voice/tone/frequncy 440\n").find("t.score:3: /voice/tone/frequncy: unknown_address"),
            std::string::npos);
  EXPECT_NE(error("0 /voice/tone/frequency hi\n").find("t.score:1: /voice/tone/frequency: wrong_types"),
            std::string::npos);
  EXPECT_NE(error("0 /patch/reload\n").find("t.score:1: /patch/reload is not a score's message"), std::string::npos);
}

}  // namespace
