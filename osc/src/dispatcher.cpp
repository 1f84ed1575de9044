// The dispatcher (dispatcher.hpp): decode, match, validate, queue.
#include "versor/osc/dispatcher.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "versor/osc/devices.hpp"

namespace versor::osc {
namespace {

// Does argument a fit the signature's tag?
bool fits(char tag, const Arg& a) {
  switch (tag) {
    case 'f':
      return a.is_number();
    case 'i':
      return a.type == 'i' || a.type == 'h' ||
             ((a.type == 'f' || a.type == 'd') && std::isfinite(a.number) && a.number == std::round(a.number));
    case 'T':
      return a.type == 'T' || a.type == 'F' || ((a.type == 'i' || a.type == 'h') && (a.integer == 0 || a.integer == 1));
    case 's':
      return a.type == 's' || a.type == 'S';
    default:
      return false;
  }
}

std::string expected(const Node& n) {
  std::string s;
  for (const auto& sig : n.signatures) s += (s.empty() ? "," : " or ,") + sig;
  return s;
}

}  // namespace

class Dispatcher::Decoding : public Sink {
 public:
  Decoding(Dispatcher& d, Peer from) : d_(d), from_(from) {}
  void message(const Message& m) override { d_.message(m, from_); }
  void fault(const Fault& f) override {
    d_.counters_.received.fetch_add(1, std::memory_order_relaxed);
    d_.reject(from_, f.address.empty() ? std::string_view("?") : f.address, f.reason, f.detail);
  }

 private:
  Dispatcher& d_;
  Peer from_;
};

Dispatcher::Dispatcher(audio::Engine& engine, int audio_queue, RenderQueue& render, Outbox& outbox, Shared& shared,
                       AudioClock clock, Limits limits)
    : engine_(engine),
      audio_queue_(audio_queue),
      render_(render),
      outbox_(outbox),
      shared_(shared),
      clock_(clock),
      limits_(limits),
      lead_(2 * engine.config().block_size),
      transport_(static_cast<int>(engine.config().sample_rate)) {
  space_ = std::make_shared<AddressSpace>();
  // a frame (at 30 fps, the slowest usual) and two blocks: the host sets the patch's own
  transport_.set_ahead(static_cast<std::int64_t>(engine.config().sample_rate) / 30 + 2 * engine.config().block_size);
}

Dispatcher::~Dispatcher() = default;

void Dispatcher::set_space(std::shared_ptr<const AddressSpace> space) {
  std::lock_guard lock(space_mutex_);
  next_space_ = std::move(space);
  space_changed_.store(true, std::memory_order_release);
}

bool Dispatcher::refresh_space() {
  if (!space_changed_.load(std::memory_order_acquire)) return false;
  std::lock_guard lock(space_mutex_);
  space_ = std::move(next_space_);
  space_changed_.store(false, std::memory_order_relaxed);
  return true;
}

void Dispatcher::not_allowed() noexcept {
  counters_.packets.fetch_add(1, std::memory_order_relaxed);
  counters_.received.fetch_add(1, std::memory_order_relaxed);
  counters_.rejected.fetch_add(1, std::memory_order_relaxed);
  counters_.by_reason[static_cast<std::size_t>(Reason::not_allowed)].fetch_add(1, std::memory_order_relaxed);
}

void Dispatcher::fail(Outbox& out, Peer to, std::string_view address, Reason r, std::string_view detail) {
  if (to < 0) return;
  std::string text(reason_name(r));
  text += ": ";
  text += detail;
  out.push({to, Writer("/fail").s(address).s(text).bytes(), false});
}

void Dispatcher::reject(Peer to, std::string_view address, Reason r, const std::string& detail) {
  counters_.rejected.fetch_add(1, std::memory_order_relaxed);
  counters_.by_reason[static_cast<std::size_t>(r)].fetch_add(1, std::memory_order_relaxed);
  fail(outbox_, to, address, r, detail);
}

void Dispatcher::packet(std::span<const std::uint8_t> bytes, Peer from) {
  refresh_space();
  counters_.packets.fetch_add(1, std::memory_order_relaxed);
  Decoding sink(*this, from);
  decode(bytes, limits_, sink);
}

std::int64_t Dispatcher::sample_of(const Message& m, bool& late) const noexcept {
  // a timetag becomes a sample of the audio clock; one already past is late (next block's start)
  late = false;
  if (m.time == immediately || m.time == 0 || !clock_.ready()) return -1;
  const std::int64_t at = clock_.sample(m.time);
  if (at < engine_.now()) {
    late = true;
    return -1;
  }
  return at;
}

void Dispatcher::message(const Message& m, Peer from) {
  counters_.received.fetch_add(1, std::memory_order_relaxed);
  const AddressSpace& space = *space_;
  Reason why = Reason::unknown_address;
  std::string detail;
  bool any = false, late = false;
  const std::int64_t at = sample_of(m, late);
  Action first_action = Action::param;
  if (is_pattern(m.address)) {
    space.match(m.address, matches_);
    if (matches_.empty()) detail = "the pattern " + std::string(m.address) + " matches no address";
    bool first = true;
    for (int i : matches_) {
      Reason r;
      std::string d;
      if (apply(space[i], m, at, from, r, d)) {
        if (!any) first_action = space[i].action;
        any = true;
      } else if (first) {
        why = r, detail = std::move(d), first = false;
      } else {
        fail(outbox_, from, space[i].address, r, d);  // each node that refused, told (counted once below)
      }
    }
  } else {
    const int i = space.find(m.address);
    if (i < 0) {
      detail = unknown(space, m.address);
    } else {
      any = apply(space[i], m, at, from, why, detail);
      first_action = space[i].action;
    }
  }
  if (any) {
    counters_.accepted.fetch_add(1, std::memory_order_relaxed);
    if (late) counters_.late.fetch_add(1, std::memory_order_relaxed);
    // untimed: the engine's clock now, the start of the next block it renders (docs/osc.md, Scores)
    if (on_accept) on_accept(at >= 0 ? at : engine_.now(), m, first_action);
  } else {
    reject(from, m.address, why, detail);
  }
}

std::string Dispatcher::unknown(const AddressSpace& space, std::string_view address) {
  // the nearest address costs an edit distance to every node: at most 200 a second (a flood of unknown
  // addresses then costs what any refusal costs)
  const auto t = std::chrono::steady_clock::now();
  hints_ = std::min(50.0, hints_ + 200.0 * std::chrono::duration<double>(t - hint_time_).count());
  hint_time_ = t;
  const bool hint = hints_ >= 1;
  if (hint) hints_ -= 1;
  const std::string near = hint ? space.nearest(address) : std::string();
  return "no node at " + std::string(address) + (near.empty() ? "" : " (nearest: " + near + ")");
}

bool Dispatcher::validate(const Node& n, const Message& m, Command& c, Reason& why, std::string& detail) const {
  // the argument list: the first signature that fits
  const std::string* sig = nullptr;
  for (const auto& s : n.signatures) {
    if (s.size() != m.args.size()) continue;
    bool ok = true;
    for (std::size_t k = 0; k < s.size() && ok; ++k) ok = fits(s[k], m.args[k]);
    if (ok) {
      sig = &s;
      break;
    }
  }
  if (!sig) {
    why = Reason::wrong_types;
    detail = n.signatures.empty() ? n.address + " is read only (ask /get " + n.address + ")"
                                  : n.address + " expects " + expected(n) + ", got ," + std::string(m.types);
    return false;
  }
  c.kind = n.action;
  c.index = n.index;
  c.part = n.part;
  c.address = n.address;
  c.version = space_->version();
  int numeric = 0;
  for (std::size_t k = 0; k < sig->size(); ++k) {
    const Arg& a = m.args[k];
    if ((*sig)[k] == 's') {
      c.strings.emplace_back(a.text);
      continue;
    }
    if (!std::isfinite(a.number)) {
      why = Reason::not_finite;
      detail =
          "argument " + std::to_string(k) + " of " + n.address + " is " + (std::isnan(a.number) ? "NaN" : "infinite");
      return false;
    }
    if (static_cast<std::size_t>(numeric) < n.ranges.size()) {
      const auto [lo, hi] = n.ranges[static_cast<std::size_t>(numeric)];
      if (a.number < lo || a.number > hi) {
        why = Reason::out_of_range;
        detail = "argument " + std::to_string(k) + " of " + n.address + " is " + number_text(a.number) + ", outside [" +
                 number_text(lo) + ", " + number_text(hi) + "]" + (n.unit.empty() ? "" : " " + n.unit);
        return false;
      }
    }
    if (numeric < static_cast<int>(c.v.size())) c.v[static_cast<std::size_t>(numeric)] = a.number;
    ++numeric;
  }
  c.count = numeric;
  if (n.action == Action::get && space_->find(c.strings[0]) < 0) {
    why = Reason::unknown_address;
    const std::string near = space_->nearest(c.strings[0]);
    detail = "no node at " + c.strings[0] + (near.empty() ? "" : " (nearest: " + near + ")");
    return false;
  }
  return true;
}

bool Dispatcher::check(const Message& m, Reason& why, std::string& detail, std::vector<Action>* actions) {
  refresh_space();
  const AddressSpace& space = *space_;
  std::vector<int> nodes;
  if (is_pattern(m.address)) {
    space.match(m.address, nodes);
    if (nodes.empty()) {
      why = Reason::unknown_address;
      detail = "the pattern " + std::string(m.address) + " matches no address";
      return false;
    }
  } else if (const int i = space.find(m.address); i >= 0) {
    nodes.push_back(i);
  } else {
    why = Reason::unknown_address;
    const std::string near = space.nearest(m.address);
    detail = "no node at " + std::string(m.address) + (near.empty() ? "" : " (nearest: " + near + ")");
    return false;
  }
  bool any = false;
  Reason first_why = Reason::unknown_address;
  std::string first_detail;
  for (int i : nodes) {
    Command c;
    Reason r;
    std::string d;
    if (validate(space[i], m, c, r, d)) {
      any = true;
      if (actions) actions->push_back(space[i].action);
    } else if (first_detail.empty()) {
      first_why = r, first_detail = std::move(d);
    }
  }
  if (!any) why = first_why, detail = std::move(first_detail);
  return any;
}

bool Dispatcher::apply(const Node& n, const Message& m, std::int64_t at, Peer from, Reason& why, std::string& detail) {
  Command c;
  c.peer = from;
  if (!validate(n, m, c, why, detail)) return false;
  const std::int64_t now = engine_.now();
  c.time = at;
  // a timetag far ahead waits in memory: at most limits_.max_waiting of them (the audio heap; the render
  // thread's, whose count it publishes each frame, plus what its queue holds)
  if (at >= 0 && (heap_.size() >= limits_.max_waiting ||
                  shared_.held.load(std::memory_order_relaxed) + render_.size_approx() >= limits_.max_waiting)) {
    why = Reason::queue_full;
    detail = std::to_string(limits_.max_waiting) + " timed commands already wait for their time";
    return false;
  }
  // edits wait while one is built (a flood of /entity/new during a reload): at most limits_.max_edits
  if ((n.action == Action::entity_new || n.action == Action::entity_remove || n.action == Action::patch_load) &&
      shared_.edits.load(std::memory_order_relaxed) >= limits_.max_edits) {
    why = Reason::queue_full;
    detail = std::to_string(limits_.max_edits) + " edits already wait for the one being built";
    return false;
  }

  switch (n.action) {
    case Action::status:
      status_reply(from);
      return true;
    case Action::notify: {
      const bool on = c.v[0] != 0;
      const int port = c.count > 1 ? static_cast<int>(c.v[1]) : 0;
      if (!on_notify || !on_notify(from, on, port)) {
        why = Reason::refused;
        detail = "no state stream in this server";
        return false;
      }
      if (from >= 0) outbox_.push({from, Writer("/done").s("/notify").bytes(), false});
      return true;
    }
    case Action::handshake:
    case Action::handshake_bye: {
      // a controller app registering: the address space, then the stream, to its host at that port
      const bool on = n.action == Action::handshake;
      const int port = c.count > 0 ? static_cast<int>(c.v[0]) : 0;
      if (!on_notify || !on_notify(from, on, port)) {
        why = Reason::refused;
        detail = on ? "no state stream in this server" : "nothing registered from there";
        return false;
      }
      if (!on) return true;
      // the listing with the values, written by the render thread (which reads the Scene) before its stream
      c.strings = {hub_name};
      break;
    }
    case Action::transport_load:
    case Action::transport_play:
    case Action::transport_stop:
    case Action::transport_seek:
    case Action::record_score_start:
    case Action::record_score_stop:
      if (!live_score(n.action, c, now, why, detail)) return false;
      if (from >= 0) outbox_.push({from, Writer("/done").s(n.address).bytes(), false});
      return true;
    case Action::bind:  // each argument onto its target's range, applied there as if sent to it (bind.hpp)
      for (std::size_t k = 0; k < n.targets.size(); ++k) {
        const auto [a0, a1] = n.bound_in;
        const auto [b0, b1] = n.bound_out[k];
        const Node& t = (*space_)[n.targets[k]];
        // y = b₀ + (x − a₀)(b₁ − b₀)/(a₁ − a₀), kept within [b₀, b₁] against rounding at the ends
        const double y = std::clamp(b0 + (c.v[k] - a0) * (b1 - b0) / (a1 - a0), std::min(b0, b1), std::max(b0, b1));
        const bool integer = std::find(t.signatures.begin(), t.signatures.end(), "f") == t.signatures.end();
        Arg arg;
        arg.type = integer ? 'i' : 'd';
        arg.number = integer ? std::round(y) : y;
        arg.integer = std::llround(y);
        const Message sub{t.address, integer ? "i" : "d", std::span<const Arg>(&arg, 1), m.time, m.depth};
        if (!apply(t, sub, at, from, why, detail)) return false;
      }
      return true;
    case Action::get:
      c.index = space_->find(c.strings[0]);
      break;
    case Action::sync:
      // every engine command queued before it is applied by the end of the next block
      c.horizon = now + engine_.config().block_size;
      break;
    case Action::param:
      if (n.voice >= 0) {
        // straight to the engine at its sample; the render thread records it (SceneSound::sent)
        float value = static_cast<float>(c.v[0]);
        if (n.output_gain) value = static_cast<float>(c.v[0] + shared_.output_gain_db.load(std::memory_order_relaxed));
        audio::Command ac;
        if (n.audio_param == static_cast<std::uint8_t>(audio::SourceParam::spread))
          ac = audio::Command::set_spread(n.source, 0, value);
        else if (n.audio_param == static_cast<std::uint8_t>(audio::SourceParam::directivity))
          ac = audio::Command::set_directivity(n.source, 0, value);
        else
          ac = audio::Command::set(n.source, 0, static_cast<audio::VoiceParam>(n.audio_param), value);
        if (at >= 0) {
          ac.time = at;
          heap_.push({at, seq_++, ac});
        } else if (!engine_.command_queue(audio_queue_).try_enqueue(ac)) {
          why = Reason::queue_full;
          detail = "the audio engine's command queue is full";
          return false;
        }
        c.voice = n.voice;
        c.audio_param = n.audio_param;
        c.sent = value;
        c.sent_to_audio = true;
      }
      break;
    default:
      break;
  }
  if (!render_.try_enqueue(std::move(c))) {
    why = Reason::queue_full;
    detail = "the render thread's queue is full";
    return false;
  }
  return true;
}

bool Dispatcher::live_score(Action a, const Command& c, std::int64_t now, Reason& why, std::string& detail) {
  why = Reason::refused;
  switch (a) {
    case Action::transport_load: {
      std::error_code ec;
      const auto folder = std::filesystem::weakly_canonical(score_folder, ec);
      auto p = std::filesystem::path(c.strings[0]);
      if (p.is_relative()) p = folder / p;
      p = std::filesystem::weakly_canonical(p, ec);
      const auto rel = p.lexically_relative(folder);
      if (score_folder.empty() || ec || rel.empty() || *rel.begin() == ".." || !rel.is_relative()) {
        detail = c.strings[0] + " is not a file of the patch's folder " + folder.string();
        return false;
      }
      detail = load_score(p);
      return detail.empty();
    }
    case Action::transport_play:
    case Action::transport_stop:
    case Action::transport_seek:
      if (!transport_.loaded()) {
        detail = "no score is loaded (versor run --score FILE, or /transport/load FILE)";
        return false;
      }
      if (a == Action::transport_play) transport_.play(now);
      if (a == Action::transport_stop) transport_.stop(now);
      if (a == Action::transport_seek) transport_.seek(std::llround(c.v[0] * engine_.config().sample_rate), now);
      return true;
    case Action::record_score_start:
    case Action::record_score_stop:
      if (!score_take) {
        detail = "no score recorder in this server";
        return false;
      }
      detail = a == Action::record_score_start ? score_take->start_from_osc(c.strings[0]) : score_take->stop();
      return detail.empty();
    default:
      return false;
  }
}

std::string Dispatcher::load_score(const std::filesystem::path& file) {
  try {
    auto score = std::make_shared<Score>(osc::load_score(file, static_cast<int>(engine_.config().sample_rate)));
    check_score(*this, *score);
    transport_.load(std::move(score));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::int64_t Dispatcher::pump(std::int64_t now) {
  refresh_space();
  // the score's events due, as bundles stamped with their samples (no one to answer: peer −1)
  transport_.due(now, [this](std::int64_t at, const std::string& message) {
    const std::string b = bundle(clock_.timetag(at), std::span(&message, 1));
    packet({reinterpret_cast<const std::uint8_t*>(b.data()), b.size()}, -1);
  });
  auto& q = engine_.command_queue(audio_queue_);
  while (!heap_.empty() && heap_.top().time < now + lead_) {
    if (!q.try_enqueue(heap_.top().command)) return 0;  // full: again at the next wake-up
    heap_.pop();
  }
  return heap_.empty() ? -1 : heap_.top().time - lead_ - now;
}

void Dispatcher::status_reply(Peer to) {
  if (to < 0) return;
  const float peak = shared_.peak_load.exchange(0.0f, std::memory_order_relaxed);
  Writer w("/status.reply");
  w.i(shared_.voices.load()).i(shared_.entities.load());
  w.f(100.0f * shared_.average_load.load()).f(100.0f * peak);
  w.h(static_cast<std::int64_t>(shared_.deadline_misses.load())).h(static_cast<std::int64_t>(shared_.xruns.load()));
  w.d(engine_.config().sample_rate);
  w.h(static_cast<std::int64_t>(counters_.received.load())).h(static_cast<std::int64_t>(counters_.rejected.load()));
  w.h(static_cast<std::int64_t>(counters_.late.load()));
  w.i(shared_.clients.load() + shared_.web_clients.load()).i(static_cast<std::int32_t>(space_->version()));
  w.h(static_cast<std::int64_t>(shared_.stale.load()));  // appended: older clients keep their fields
  w.h(static_cast<std::int64_t>(shared_.overruns.load()));
  outbox_.push({to, w.bytes(), false});
}

}  // namespace versor::osc
