// The render side (session.hpp).
#include "versor/osc/session.hpp"

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <versor/cga.hpp>

#include "versor/osc/adm.hpp"
#include "versor/osc/dispatcher.hpp"
#include "versor/osc/packet.hpp"
#include "versor/osc/page.hpp"

namespace versor::osc {
namespace {

namespace vs = ::versor::scene;
using namespace std::chrono_literals;

bool identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string joined(const std::vector<std::string>& lines, std::size_t limit = 900) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  if (out.size() > limit) out = out.substr(0, limit) + " …";
  return out;
}

bool inside(const std::filesystem::path& folder, const std::filesystem::path& file) {
  const auto rel = file.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != ".." && rel.is_relative();
}

// Every error of the [osc] table's keys (ADM-OSC's binding, the navigation, the page, the bindings).
std::vector<std::string> osc_errors(const vs::Patch& p, const AddressSpace& space) {
  std::vector<std::string> out = adm_bindings(p).errors;
  for (const auto& e : navigation_spec(p).errors) out.push_back(e);
  for (const auto& e : page_layout(p).errors) out.push_back(e);  // the browser surface's [[osc.page]]
  for (const auto& e : space.errors()) out.push_back(e);         // [[osc.bind]], resolved with the tree
  return out;
}

// What of the engine's making a reloaded patch asks otherwise ("" when nothing): the engine is made once,
// so such a change is heard only after a restart, and the operator is told so.
std::string engine_change(const vs::OutputSpec& was, const vs::OutputSpec& now) {
  std::string out;
  const auto add = [&](const std::string& what) { out += (out.empty() ? "" : ", ") + what; };
  if (was.spatialiser != now.spatialiser)
    add("spatialiser " + std::string(vs::name(was.spatialiser)) + " -> " + std::string(vs::name(now.spatialiser)));
  else if (was.spatialiser != vs::SpatialiserName::stereo && was.order != now.order)
    add("order " + std::to_string(was.order) + " -> " + std::to_string(now.order));
  if (was.layout_file != now.layout_file || was.decode != now.decode) add("layout");
  if (was.sample_rate != now.sample_rate || was.block_size != now.block_size) add("sample rate or block size");
  return out;
}

}  // namespace

Session::Session(SessionOptions options, RenderQueue& queue, Outbox& outbox, Shared& shared)
    : options_(std::move(options)), queue_(queue), outbox_(outbox), shared_(shared) {
  source_ = std::make_unique<vs::PatchSource>(options_.patch, options_.watch ? options_.poll : std::chrono::hours(24),
                                              options_.adjust);
  auto first = source_->load();
  if (!first) throw std::runtime_error(joined(first.errors, 1 << 16));
  scene_ = std::move(first.scene);
  engine_output_ = scene_->patch().output;
  engine_ = vs::make_engine(scene_->patch(), options_.max_voices);
  sound_ = std::make_unique<vs::SceneSound>(*engine_);
  std::error_code ec;
  folder_ = std::filesystem::weakly_canonical(std::filesystem::absolute(options_.patch).parent_path(), ec);
  sound_->start(*scene_, 0);
  rebuild_space();
  // the [osc] table's own keys (ADM-OSC, navigation): checked here, as the loader leaves them to us
  if (const auto errors = osc_errors(scene_->patch(), *space_); !errors.empty())
    throw std::runtime_error(joined(errors, 1 << 16));
}

Session::~Session() {
  if (job_ && job_->result.valid()) job_->result.wait();
}

std::int64_t Session::frame_end(std::int64_t k) const noexcept {
  const double sr = engine_->config().sample_rate;
  return static_cast<std::int64_t>(std::floor(static_cast<double>(k + 1) * sr / scene_->fps()));
}

bool Session::busy() const noexcept { return job_ != nullptr || !reload_waiters_.empty() || !edits_.empty(); }

void Session::rebuild_space() {
  space_ = std::make_shared<const AddressSpace>(build_space(*scene_, sound_->ids(), version_++));
  shared_.entities.store(scene_->entity_count() - 1);
  shared_.voices.store(static_cast<int>(scene_->voices().size()));
  if (const auto g = scene_->params().find("output.gain_db")) shared_.output_gain_db.store(scene_->params().get(*g));
  if (on_space) on_space(space_);
}

void Session::done(const Command& c) {
  if (c.peer >= 0) outbox_.push({c.peer, Writer("/done").s(c.address).bytes(), false});
}

void Session::refuse(const Command& c, Reason r, const std::string& detail) {
  if (r == Reason::stale) shared_.stale.fetch_add(1, std::memory_order_relaxed);
  Dispatcher::fail(outbox_, c.peer, c.address, r, detail);
}

void Session::swap(std::unique_ptr<vs::Scene> next) {
  vs::swap_in(scene_, std::move(next), *sound_, start_);
#ifdef __GLIBC__
  // the old Scene was built on a loader thread, so its memory went back to that thread's malloc arena,
  // where it stays resident between the next Scene's chunks: give the free pages back (the soak's
  // resident memory then stays flat across reloads; docs/osc.md, Soak)
  malloc_trim(0);
#endif
  shared_.reloads.fetch_add(1, std::memory_order_relaxed);
  rebuild_space();
  if (on_scene) on_scene(*scene_);
  if (const std::string c = engine_change(engine_output_, scene_->patch().output); !c.empty() && log)
    log("reload: [output] " + c + ": the running sound keeps what it started with until a restart");
  if (const auto errors = osc_errors(scene_->patch(), *space_); !errors.empty() && log)
    log("[osc]: " + joined(errors, 1 << 16));
}

void Session::start_job(Command c, std::function<vs::SceneLoad()> build, std::unique_ptr<vs::PatchSource> source) {
  job_ = std::make_unique<Job>();
  job_->command = std::move(c);
  job_->source = std::move(source);
  job_->result = std::async(std::launch::async, std::move(build));
}

void Session::poll_jobs() {
  if (auto next = source_->take()) {
    swap(std::move(next));
    for (const auto& w : reload_waiters_) done(w);
    reload_waiters_.clear();
  }
  if (auto errors = source_->take_errors(); !errors.empty()) {
    if (reload_waiters_.empty() && log) log("reload: " + joined(errors, 1 << 16));
    for (const auto& w : reload_waiters_) refuse(w, Reason::refused, joined(errors));
    reload_waiters_.clear();
  }
  if (job_ && job_->result.wait_for(0s) == std::future_status::ready) {
    auto result = job_->result.get();
    const Command c = std::move(job_->command);
    auto source = std::move(job_->source);
    job_.reset();
    if (result.scene) {
      swap(std::move(result.scene));
      if (source) source_ = std::move(source);  // a /patch/load: watch the new patch from now on
      done(c);
    } else {
      refuse(c, Reason::refused, joined(result.errors));
    }
  }
  while (!job_ && !edits_.empty()) {
    Command c = std::move(edits_.front());
    edits_.pop_front();
    apply(c);
  }
  shared_.edits.store(edits_.size(), std::memory_order_relaxed);
}

void Session::frame(std::int64_t end) {
  poll_jobs();
  Command c;
  while (queue_.try_dequeue(c)) held_.push_back(std::move(c));
  std::size_t kept = 0;
  for (std::size_t i = 0; i < held_.size(); ++i) {
    if (held_[i].time >= 0 && held_[i].time >= end) {
      if (kept != i) held_[kept] = std::move(held_[i]);
      ++kept;
      continue;
    }
    apply(held_[i]);
  }
  held_.resize(kept);
  shared_.held.store(kept, std::memory_order_relaxed);
  // /sync: the engine's commands before it applied, no reload or edit in flight
  const std::int64_t now = engine_->now();
  std::size_t waiting = 0;
  for (auto& s : syncs_) {
    if (s.horizon <= now && !busy()) {
      if (s.command.peer >= 0)
        outbox_.push({s.command.peer, Writer("/synced").i(static_cast<std::int32_t>(s.command.v[0])).bytes(), false});
    } else {
      syncs_[waiting++] = std::move(s);
    }
  }
  syncs_.resize(waiting);

  navigation_.frame(*scene_);
  if (before_step) before_step(*scene_);
  scene_->step();
  sound_->publish(*scene_, end);
  start_ = end;
  ++frames_;
  shared_.frames.fetch_add(1, std::memory_order_relaxed);
  if (const auto g = scene_->params().find("output.gain_db"))
    shared_.output_gain_db.store(scene_->params().get(*g), std::memory_order_relaxed);

  const auto m = engine_->meters().read();
  shared_.average_load.store(m.average_load, std::memory_order_relaxed);
  float p = shared_.peak_load.load(std::memory_order_relaxed);
  while (m.peak_load > p && !shared_.peak_load.compare_exchange_weak(p, m.peak_load)) {
  }
  shared_.xruns.store(m.xruns, std::memory_order_relaxed);
  if (log)
    for (const auto& r : scene_->take_reports()) log(r);
  if (shared_.subscribers.load(std::memory_order_relaxed) > 0) {
    std::vector<std::string> messages;
    for (int e = 0; e < scene_->entity_count(); ++e) {
      const cga::Mot mot = vs::motor_part(scene_->entity(e).world);
      Writer w("/scene/" + scene_->entity(e).name + "/pose");
      for (int k = 0; k < 8; ++k) w.f(static_cast<float>(mot[k]));
      messages.push_back(w.bytes());
    }
    Writer meters("/meters");
    meters.f(m.average_load).f(m.peak_load);
    for (float x : m.channel_peak) meters.f(x);
    messages.push_back(meters.bytes());
    // bundles of at most ~8 KB, so that each fits a UDP datagram anywhere
    std::vector<std::string> part;
    std::size_t bytes = 16;
    for (auto& msg : messages) {
      if (bytes + msg.size() + 4 > 8192 && !part.empty()) {
        outbox_.push({-1, bundle(immediately, part), true});
        part.clear(), bytes = 16;
      }
      bytes += msg.size() + 4;
      part.push_back(std::move(msg));
    }
    if (!part.empty()) outbox_.push({-1, bundle(immediately, part), true});
  }
}

void Session::stop(std::int64_t t) { sound_->stop(*scene_, t); }

void Session::apply(Command& c) {
  const bool indexed = c.kind == Action::param || (c.kind >= Action::pose && c.kind <= Action::mapping_to) ||
                       c.kind == Action::get || c.kind == Action::adm || c.kind == Action::navigate;
  if (indexed && c.version != space_->version()) {
    refuse(c, Reason::stale,
           "the patch was reloaded since this was sent (address space version " + std::to_string(c.version) + ", now " +
               std::to_string(space_->version()) + ")");
    return;
  }
  const bool edit = c.kind == Action::entity_new || c.kind == Action::entity_remove || c.kind == Action::patch_load;
  if (edit && job_) {
    edits_.push_back(std::move(c));
    shared_.edits.store(edits_.size(), std::memory_order_relaxed);
    return;
  }
  vs::Scene& s = *scene_;
  const auto& v = c.v;
  const auto vec = [&](int k) {
    return cga::Vec(v[static_cast<std::size_t>(k)], v[static_cast<std::size_t>(k + 1)],
                    v[static_cast<std::size_t>(k + 2)]);
  };
  bool ok = true;
  std::string why;
  switch (c.kind) {
    case Action::param:
      ok = s.params().set(c.index, v[0]);
      if (ok && c.sent_to_audio) {
        if (c.audio_param >= 200)
          sound_->sent(c.voice, static_cast<audio::SourceParam>(c.audio_param), c.sent);
        else
          sound_->sent(c.voice, static_cast<audio::VoiceParam>(c.audio_param), c.sent);
      }
      break;
    case Action::pose:
      ok = s.set_pose(c.index, cga::Mot(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]));
      break;
    case Action::position: {
      const cga::Rot r = s.entity(c.index).placement.rotation;
      ok = s.set_pose(c.index, cga::Gen::trs(vec(0)) * r);
      break;
    }
    case Action::orientation: {
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      if (!(n > 1e-9)) {
        ok = false, why = "a zero rotor";
        break;
      }
      const cga::Rot r(v[0] / n, v[1] / n, v[2] / n, v[3] / n);
      ok = s.set_pose(c.index, cga::Gen::trs(s.entity(c.index).placement.position) * r);
      break;
    }
    case Action::twist:
      ok = s.set_twist(c.index, cga::Dll(v[0], v[1], v[2], v[3], v[4], v[5]));
      break;
    case Action::spin:
      ok = s.set_spin(c.index, vec(0), v[3]);
      if (!ok) why = "the axis must not be zero";
      break;
    case Action::move:
      ok = s.set_move(c.index, vec(0));
      break;
    case Action::boost:
      ok = s.set_boost(c.index, vec(0));
      break;
    case Action::mapping_in:
    case Action::mapping_out:
    case Action::mapping_curve:
    case Action::mapping_exponent:
    case Action::mapping_clamp: {
      vs::Transfer t = s.transfer(c.index);
      if (c.kind == Action::mapping_in) t.in = {v[0], v[1]};
      if (c.kind == Action::mapping_out) t.out = {v[0], v[1]};
      if (c.kind == Action::mapping_exponent) t.exponent = v[0];
      if (c.kind == Action::mapping_clamp) t.clamp = v[0] != 0;
      if (c.kind == Action::mapping_curve) {
        const std::string& n = c.strings[0];
        if (n == "linear")
          t.curve = vs::Curve::linear;
        else if (n == "exponential")
          t.curve = vs::Curve::exponential;
        else if (n == "db")
          t.curve = vs::Curve::db;
        else if (n == "power")
          t.curve = vs::Curve::power;
        else {
          ok = false, why = "the curve is linear, exponential, db or power, not " + n;
          break;
        }
      }
      ok = s.set_transfer(c.index, t);
      if (!ok) why = "an exponential curve's output range must not hold or cross 0";
      break;
    }
    case Action::mapping_smooth:
      ok = s.set_smoothing(c.index, v[0]);
      break;
    case Action::adm:
      ok = adm_apply(s, c, why);
      break;
    case Action::navigate:
      ok = navigation_.apply(s, c, why);
      break;
    case Action::get: {
      const Node& n = (*space_)[c.index];
      const Value value = space_->read(n, s);
      Writer w("/get.reply");
      w.s(n.address);
      append_value(w, n, value);
      if (c.peer >= 0) outbox_.push({c.peer, w.bytes(), false});
      return;
    }
    case Action::sync:
      syncs_.push_back({c.horizon, std::move(c)});
      return;
    case Action::patch_reload:
      reload_waiters_.push_back(std::move(c));
      source_->request();
      return;
    case Action::patch_load: {
      std::filesystem::path p = c.strings[0];
      if (p.is_relative()) p = folder_ / p;
      std::error_code ec;
      p = std::filesystem::weakly_canonical(p, ec);
      if (ec || !inside(folder_, p)) {
        refuse(c, Reason::refused, c.strings[0] + " is outside the patch folder " + folder_.string());
        return;
      }
      if (!std::filesystem::is_regular_file(p, ec)) {
        refuse(c, Reason::refused, "no patch file " + p.string());
        return;
      }
      auto source = std::make_unique<vs::PatchSource>(p, options_.watch ? options_.poll : std::chrono::hours(24),
                                                      options_.adjust);
      vs::PatchSource* raw = source.get();
      start_job(
          std::move(c), [raw] { return raw->load(); }, std::move(source));
      return;
    }
    case Action::entity_new: {
      const std::string& name = c.strings[0];
      const std::string& kind = c.strings[1];
      if (!identifier(name) || name == "listener" || name == "output" || name == "t") {
        refuse(c, Reason::refused, "an entity's name is an identifier (letters, digits, _), not " + name);
        return;
      }
      if (s.find_entity(name)) {
        refuse(c, Reason::refused, "an entity named " + name + " exists");
        return;
      }
      if (kind != "frame" && kind != "element") {
        refuse(c, Reason::refused, "an entity made from OSC is a frame or an element, not " + kind);
        return;
      }
      const bool element = kind == "element";
      if (element != (c.strings.size() == 3)) {
        refuse(
            c, Reason::refused,
            element ? "an element needs its expression (sss or sssfff)" : "a frame takes no expression (ss or ssfff)");
        return;
      }
      if (element && c.strings[2].find_first_of("'\n\r") != std::string::npos) {
        refuse(c, Reason::refused, "the expression may not hold ' or a line break");
        return;
      }
      // the entity written as a patch would write it, so that every default is the loader's
      std::string toml = "[[entity]]\nname = \"" + name + "\"\n";
      if (element) toml += "element = '" + c.strings[2] + "'\n";
      if (c.count == 3)
        toml +=
            "position = [" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + "]\n";
      vs::Patch patch = s.patch();
      start_job(
          std::move(c),
          [patch = std::move(patch), toml]() mutable {
            vs::SceneLoad out;
            auto parsed = vs::parse_patch(toml, "/entity/new", patch.file.parent_path());
            if (!parsed) {
              for (const auto& d : parsed.errors) out.errors.push_back(d.to_string());
              return out;
            }
            patch.entities.push_back(parsed.patch->entities.at(0));
            auto built = vs::Scene::build(patch);
            for (const auto& d : built.errors) out.errors.push_back(d.to_string());
            if (built) out.scene = std::move(built.scene);
            return out;
          },
          nullptr);
      return;
    }
    case Action::entity_remove: {
      const std::string& name = c.strings[0];
      vs::Patch patch = s.patch();
      const auto it = std::find_if(patch.entities.begin(), patch.entities.end(),
                                   [&](const vs::EntitySpec& e) { return e.name == name; });
      if (it == patch.entities.end()) {
        refuse(c, Reason::refused, "no entity named " + name + (name == "listener" ? " can be removed" : ""));
        return;
      }
      for (const auto& e : patch.entities)
        if (e.parent == name || e.carrier == name) {
          refuse(c, Reason::refused, name + " carries " + e.name + " (remove that first)");
          return;
        }
      patch.entities.erase(it);
      std::vector<std::string> gone{name};
      std::erase_if(patch.voices, [&](const vs::VoiceSpec& vo) {
        if (vo.entity != name) return false;
        gone.push_back(vo.name);
        return true;
      });
      std::erase_if(patch.mappings, [&](const vs::MappingSpec& m) {
        return std::any_of(gone.begin(), gone.end(), [&](const std::string& g) { return m.to.rfind(g + ".", 0) == 0; });
      });
      start_job(
          std::move(c),
          [patch = std::move(patch)] {
            vs::SceneLoad out;
            auto built = vs::Scene::build(patch);
            for (const auto& d : built.errors) out.errors.push_back(d.to_string());
            if (built) out.scene = std::move(built.scene);
            return out;
          },
          nullptr);
      return;
    }
    case Action::record_start: {
      const std::string r = record_start ? record_start(c.strings.empty() ? std::string() : c.strings[0])
                                         : std::string("no recorder in this server");
      if (r.empty())
        done(c);
      else
        refuse(c, Reason::refused, r);
      return;
    }
    case Action::record_stop: {
      const std::string r = record_stop ? record_stop() : std::string("no recorder in this server");
      if (r.empty())
        done(c);
      else
        refuse(c, Reason::refused, r);
      return;
    }
    case Action::handshake:  // a hub client registered: the address space with every value, to its port
      if (c.peer >= 0)
        for (auto& p : hub_listing(*space_, c.strings.empty() ? "versor" : c.strings[0], &s))
          outbox_.push({c.peer, std::move(p), true});
      return;
    case Action::midi_learn: {
      const std::string r = midi_learn ? midi_learn(c.strings[0], c.peer)
                                       : std::string("no MIDI input in this server (--midi-port, --midi-virtual)");
      if (r.empty())
        done(c);
      else
        refuse(c, Reason::refused, r);
      return;
    }
    default:
      return;
  }
  if (ok)
    shared_.applied.fetch_add(1, std::memory_order_relaxed);
  else
    refuse(c, Reason::refused, why.empty() ? "the Scene refused the value" : why);
}

}  // namespace versor::osc
