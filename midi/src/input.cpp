// MidiInput (input.hpp): the ports through RtMidi, the drain, the bindings' values, learn.
#include "versor/midi/input.hpp"

#include <RtMidi.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <versor/runtime/error.hpp>

#include <versor/audio/spsc_ring.hpp>

namespace versor::midi {
namespace {

using scene::MidiSource;

bool contains_any_case(std::string_view text, std::string_view part) {
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  return std::search(text.begin(), text.end(), part.begin(), part.end(),
                     [&](char a, char b) { return lower(a) == lower(b); }) != text.end();
}

// An RtMidiIn of the API asked for; any: ALSA's sequencer when it opens (RtMidi throws when there is
// none), else JACK.
std::unique_ptr<RtMidiIn> make_in(Api api, const std::string& client, std::string& error) {
  std::vector<RtMidi::Api> apis;
  if (api != Api::jack) apis.push_back(RtMidi::LINUX_ALSA);
  if (api != Api::alsa) apis.push_back(RtMidi::UNIX_JACK);
  std::string why;
  for (const RtMidi::Api a : apis) {
    try {
      return std::make_unique<RtMidiIn>(a, client);
    } catch (const RtMidiError& e) {
      if (!why.empty()) why += "; ";
      why += e.getMessage();
    }
  }
  error = why.empty() ? "RtMidi has no ALSA or JACK support" : why;
  return nullptr;
}

// RtMidi's errors and warnings, kept instead of printed or thrown once a port exists.
void keep_error(RtMidiError::Type, const std::string& text, void* user) { *static_cast<std::string*>(user) = text; }

}  // namespace

struct MidiInput::Port {
  Port(std::uint8_t index, std::size_t queue) : decoder(index), ring(queue) {}
  std::string name;
  std::string error;  // RtMidi's last error on this port
  Decoder decoder;
  audio::SpscRing<Event> ring;
  // Written by the port's thread only; read by counts() from any.
  std::atomic<std::uint64_t> received{0}, dropped{0}, sysex{0}, realtime{0}, system{0}, truncated{0}, stray{0};
  std::unique_ptr<RtMidiIn> in;  // last: closed first, before the ring its callback fills

  // On RtMidi's thread: decode, queue, count; never blocks or allocates.
  void receive(std::span<const std::uint8_t> bytes) noexcept {
    decoder.decode(bytes, [this](const Event& e) {
      if (!ring.try_enqueue(e)) dropped.fetch_add(1, std::memory_order_relaxed);
    });
    const DecoderCounts& c = decoder.counts();
    received.store(c.messages, std::memory_order_relaxed);
    sysex.store(c.sysex, std::memory_order_relaxed);
    realtime.store(c.realtime, std::memory_order_relaxed);
    system.store(c.system, std::memory_order_relaxed);
    truncated.store(c.truncated, std::memory_order_relaxed);
    stray.store(c.stray, std::memory_order_relaxed);
  }
  static void callback(double, std::vector<unsigned char>* message, void* user) {
    if (message) static_cast<Port*>(user)->receive(std::span<const std::uint8_t>(message->data(), message->size()));
  }
};

std::vector<PortInfo> list_ports(Api api, std::string* error) {
  std::string why;
  std::vector<PortInfo> out;
  const auto in = make_in(api, "versor", why);
  if (!in) {
    if (error) *error = why;
    return out;
  }
  in->setErrorCallback(keep_error, &why);
  const unsigned n = in->getPortCount();
  for (unsigned i = 0; i < n; ++i) out.push_back({static_cast<int>(i), in->getPortName(i)});
  if (error) *error = why;
  return out;
}

MidiInput::MidiInput() : MidiInput(Options{}) {}
MidiInput::MidiInput(Options options) : options_(std::move(options)) {}

MidiInput::~MidiInput() {
  for (auto& p : ports_)
    if (p->in) {
      p->in->cancelCallback();
      p->in->closePort();
    }
}

int MidiInput::port_count() const noexcept { return static_cast<int>(ports_.size()); }

const std::string& MidiInput::port_name(int port) const noexcept {
  static const std::string none;
  return port >= 0 && port < port_count() ? ports_[static_cast<std::size_t>(port)]->name : none;
}

MidiInput::Opened MidiInput::open(std::string_view name) { return add_port(name, -1, false); }
MidiInput::Opened MidiInput::open(int index) { return add_port({}, index, false); }
MidiInput::Opened MidiInput::open_virtual(std::string_view name) { return add_port(name, -1, true); }

MidiInput::Opened MidiInput::open_feed(std::string_view name) { return add_port(name, -1, false, true); }

void MidiInput::feed(int port, std::span<const std::uint8_t> bytes) noexcept {
  if (port >= 0 && port < port_count() && !ports_[static_cast<std::size_t>(port)]->in)
    ports_[static_cast<std::size_t>(port)]->receive(bytes);
}

MidiInput::Opened MidiInput::add_port(std::string_view name, int index, bool virtual_port, bool fed) {
  Opened out;
  if (ports_.size() >= 32) {
    out.error = "at most 32 MIDI ports";
    return out;
  }
  auto port = std::make_unique<Port>(static_cast<std::uint8_t>(ports_.size()), options_.queue);
  if (fed) {
    port->name = std::string(name);
    out.port = static_cast<int>(ports_.size());
    out.name = port->name;
    ports_.push_back(std::move(port));
    for (Binding& b : bindings_) match_ports(b);
    return out;
  }
  port->in = make_in(options_.api, options_.client, out.error);
  if (!port->in) return out;
  RtMidiIn& in = *port->in;
  in.setErrorCallback(keep_error, &port->error);
  in.ignoreTypes(false, false, false);  // SysEx, clock and active sensing reach the decoder, to be counted
  in.setCallback(&Port::callback, port.get());
  if (virtual_port) {
    port->name = std::string(name);
    in.openVirtualPort(port->name);
  } else {
    const unsigned n = in.getPortCount();
    std::string names;
    for (unsigned i = 0; i < n; ++i) {
      const std::string p = in.getPortName(i);
      if (index < 0 && contains_any_case(p, name)) index = static_cast<int>(i);
      names += (names.empty() ? "" : ", ") + ("'" + p + "'");
    }
    if (index < 0 || index >= static_cast<int>(n)) {
      out.error =
          (index < 0 ? "no MIDI port named '" + std::string(name) + "'" : "no MIDI port " + std::to_string(index)) +
          (n ? ": the ports are " + names : ": there are no MIDI ports") +
          (port->error.empty() ? "" : " (" + port->error + ")");
      return out;
    }
    port->name = in.getPortName(static_cast<unsigned>(index));
    in.openPort(static_cast<unsigned>(index), "in");
  }
  if (!in.isPortOpen() && !virtual_port) {
    out.error = "cannot open MIDI port '" + port->name + "'" + (port->error.empty() ? "" : ": " + port->error);
    return out;
  }
  if (!port->error.empty()) {
    out.error = "cannot open MIDI port '" + port->name + "': " + port->error;
    return out;
  }
  out.port = static_cast<int>(ports_.size());
  out.name = port->name;
  ports_.push_back(std::move(port));
  for (Binding& b : bindings_) match_ports(b);
  return out;
}

void MidiInput::match_ports(Binding& b) const {
  if (b.spec.port.empty()) {
    b.ports = ~0u;
    return;
  }
  b.ports = 0;
  for (std::size_t p = 0; p < ports_.size(); ++p)
    if (contains_any_case(ports_[p]->name, b.spec.port)) b.ports |= 1u << p;
}

namespace {

bool same_binding(const scene::MidiSpec& a, const scene::MidiSpec& b) {
  return a.source == b.source && a.number == b.number && a.channel == b.channel && a.port == b.port && a.to == b.to &&
         a.gain == b.gain;
}

Binding make_binding(const scene::MidiSpec& m, const scene::ParamTable& params) {
  Binding b;
  b.spec = m;
  if (const auto i = params.find(m.to)) b.to = *i;
  if (!m.gain.empty())
    if (const auto i = params.find(m.gain)) b.gain = *i;
  b.transfer.in = {0, 1};
  b.transfer.out = {m.out[0].value, m.out[1].value};
  b.transfer.curve = m.curve;
  b.transfer.exponent = m.exponent.value;
  b.transfer.clamp = true;
  b.pitch.smoothing.set_tau(m.smooth.value);
  b.level.smoothing.set_tau(m.smooth.value);
  return b;
}

// A value for a parameter: its smoother starts from the parameter's value when the target was at rest.
void aim(Binding::Target& t, double value, int param, const scene::ParamTable& params) noexcept {
  if (param < 0) return;
  if (!t.active) t.smoothing.reset(params.get(param));
  t.value = value;
  t.active = true;
}

// One frame of a target: s ← s + (1 − e^(−Δt/τ)) (y − s) into the parameter; at rest once within 1e-9.
void advance(Binding::Target& t, int param, scene::ParamTable& params, double dt) noexcept {
  if (!t.active || param < 0) return;
  const double s = t.smoothing.step(t.value, dt);
  if (std::fabs(s - t.value) <= 1e-9 * std::max(1.0, std::fabs(t.value))) {
    params.set(param, t.value);
    t.active = false;
    return;
  }
  params.set(param, s);
}

bool learnable(const Event& e) noexcept { return e.kind != EventKind::note_off; }

}  // namespace

void MidiInput::bind(const scene::Scene& scene) {
  std::vector<Binding> next;
  next.reserve(scene.patch().midi.size());
  for (const scene::MidiSpec& m : scene.patch().midi) {
    Binding b = make_binding(m, scene.params());
    if (b.to < 0) continue;  // Scene::build refuses these: a Scene built otherwise loses the binding
    match_ports(b);
    for (const Binding& old : bindings_)
      if (same_binding(old.spec, m)) {
        b.pitch = old.pitch, b.level = old.level;
        b.pitch.smoothing.set_tau(m.smooth.value);
        b.level.smoothing.set_tau(m.smooth.value);
        b.held = old.held, b.held_count = old.held_count;
        break;
      }
    next.push_back(std::move(b));
  }
  bindings_ = std::move(next);
}

void MidiInput::take(Binding& b, const Event& e, const scene::ParamTable& params) noexcept {
  const scene::MidiSpec& m = b.spec;
  const bool on = e.kind == EventKind::note_on;
  switch (m.source) {
    case MidiSource::note:
      if (on)
        aim(b.level, m.on.given ? m.on.value : b.transfer(unit_value(m.source, e)), b.to, params);
      else if (m.off.given)
        aim(b.level, m.off.value, b.to, params);
      return;
    case MidiSource::notes: {
      // The latest note held sounds (last-note priority); the note before it returns when it ends.
      const auto begin = b.held.begin(), end = begin + b.held_count;
      const auto at = std::find(begin, end, e.number);
      const bool was_top = b.held_count > 0 && at == end - 1;
      if (at != end) {
        std::copy(at + 1, end, at);
        --b.held_count;
      }
      if (on) {
        if (b.held_count == static_cast<int>(b.held.size())) {  // full: the oldest goes
          std::copy(b.held.begin() + 1, b.held.end(), b.held.begin());
          --b.held_count;
        }
        b.held[static_cast<std::size_t>(b.held_count++)] = e.number;
        aim(b.pitch, note_frequency(e.number), b.to, params);
        aim(b.level, m.on.given ? m.on.value : b.transfer(unit_value(m.source, e)), b.gain, params);
      } else if (was_top) {
        if (b.held_count > 0)
          aim(b.pitch, note_frequency(b.held[static_cast<std::size_t>(b.held_count - 1)]), b.to, params);
        else if (m.off.given)
          aim(b.level, m.off.value, b.gain, params);
      }
      return;
    }
    default:
      aim(b.level, b.transfer(unit_value(m.source, e)), b.to, params);
  }
}

void MidiInput::apply(scene::Scene& scene) {
  scene::ParamTable& params = scene.params();
  for (auto& port : ports_) {
    Event e;
    // At most one ring's worth a frame: a flood cannot hold the render thread.
    for (std::size_t n = port->ring.max_capacity(); n > 0 && port->ring.try_dequeue(e); --n) {
      if (learning_ >= 0) {
        Candidate& c = candidate_;
        if (!c.found && learnable(e)) {
          c = {e, false, true};
          applied_.fetch_add(1, std::memory_order_relaxed);
          continue;
        }
        // The LSB of the learned MSB, in the same frame: a 14-bit pair (its event holds the whole value).
        if (c.found && !c.wide && c.event.kind == EventKind::control && c.event.number < 32 &&
            e.kind == EventKind::control && e.number == c.event.number + 32 && e.channel == c.event.channel &&
            e.port == c.event.port) {
          c.event.value = e.value;
          c.event.wide = e.wide;
          c.wide = true;
          applied_.fetch_add(1, std::memory_order_relaxed);
          continue;
        }
      }
      bool taken = false;
      for (Binding& b : bindings_) {
        if (!(b.ports >> e.port & 1u) || (b.spec.channel != 0 && b.spec.channel != e.channel + 1) ||
            !takes(b.spec.source, b.spec.number, e))
          continue;
        take(b, e, params);
        taken = true;
      }
      (taken ? applied_ : unbound_).fetch_add(1, std::memory_order_relaxed);
    }
  }
  if (candidate_.found) finish_learn(scene);
  const double dt = 1.0 / scene.fps();
  for (Binding& b : bindings_) {
    const bool notes = b.spec.source == MidiSource::notes;
    advance(b.pitch, notes ? b.to : -1, params, dt);
    advance(b.level, notes ? b.gain : b.to, params, dt);
  }
}

bool MidiInput::learn(std::string_view parameter, const scene::Scene& scene, std::string* error) {
  const auto i = scene.params().find(parameter);
  if (!i) {
    if (error) {
      const auto names = scene.params().names();
      const std::string_view near = runtime::nearest_name(parameter, names.data(), names.size());
      *error = "unknown parameter '" + std::string(parameter) + "'" +
               (near.empty() ? std::string() : " (did you mean '" + std::string(near) + "'?)");
    }
    return false;
  }
  learning_ = *i;
  candidate_ = {};
  return true;
}

namespace {

// The [[midi]] table of a learned binding, as TOML text (its keys in the key table's order).
std::string binding_text(const scene::MidiSpec& m) {
  std::ostringstream out;
  out << "[[midi]]  # learned\n";
  out << "from = \"" << scene::midi_source_name(m.source);
  if (m.number >= 0) out << ' ' << m.number;
  out << "\"\n";
  if (m.channel) out << "channel = " << m.channel << '\n';
  if (!m.port.empty()) {
    std::string port;
    for (const char c : m.port) {
      if (c == '"' || c == '\\') port += '\\';
      port += c;
    }
    out << "port = \"" << port << "\"\n";
  }
  out << "to = \"" << m.to << "\"\n";
  if (m.curve == scene::Curve::exponential) out << "curve = \"exponential\"\n";
  return out.str();
}

std::string read_file(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void MidiInput::finish_learn(scene::Scene& scene) {
  scene::ParamTable& params = scene.params();
  const Event e = candidate_.event;
  const scene::Param& p = params[learning_];
  scene::MidiSpec m;
  switch (e.kind) {
    case EventKind::control:
      m.source = candidate_.wide ? MidiSource::cc14 : MidiSource::cc;
      m.number = candidate_.wide ? e.number & 31 : e.number;
      break;
    case EventKind::note_on:
    case EventKind::note_off:
      m.source = MidiSource::note, m.number = e.number;
      break;
    case EventKind::poly:
      m.source = MidiSource::poly, m.number = e.number;
      break;
    case EventKind::program:
      m.source = MidiSource::program;
      break;
    case EventKind::aftertouch:
      m.source = MidiSource::aftertouch;
      break;
    case EventKind::bend:
      m.source = MidiSource::bend;
      break;
  }
  m.channel = e.channel + 1;
  if (ports_.size() > 1) m.port = ports_[e.port]->name;  // with one port open, any port: the device may be renamed
  m.to = p.name;
  // A frequency is heard in ratios: an exponential curve over a range above 0.
  m.curve = p.unit == "Hz" && p.min > 0 ? scene::Curve::exponential : scene::Curve::linear;
  m.out[0].value = p.min, m.out[1].value = p.max;
  m.exponent.value = 1;
  Binding b = make_binding(m, params);
  match_ports(b);
  take(b, e, params);
  bindings_.push_back(std::move(b));

  Learned l;
  l.toml = binding_text(m);
  const std::string file = scene.patch().file.string();
  bool ok = false;
  const std::string text = file.empty() ? std::string() : read_file(file, ok);
  if (file.empty() || !ok) {
    l.error = file.empty() ? "the scene has no patch file" : "cannot read the patch file '" + file + "'";
  } else {
    // A blank line before the table (two when the file does not end its last line).
    const std::string suffix = (text.empty() || text.back() == '\n' ? "\n" : "\n\n") + l.toml;
    const scene::LoadedPatch check = scene::parse_patch(text + suffix, file, scene.patch().file.parent_path());
    if (!check) {
      l.error = "the learned binding would make the patch invalid" +
                (check.errors.empty() ? std::string() : ": " + check.errors[0].to_string());
    } else {
      std::ofstream out(file, std::ios::binary | std::ios::app);
      out << suffix;
      out.flush();
      if (out)
        l.file = file;
      else
        l.error = "cannot write the patch file '" + file + "'";
    }
  }
  learned_.push_back(std::move(l));
  learned_count_.fetch_add(1, std::memory_order_relaxed);
  learning_ = -1;
  candidate_ = {};
}

std::vector<Learned> MidiInput::take_learned() {
  std::vector<Learned> out;
  out.swap(learned_);
  return out;
}

Counts MidiInput::counts() const noexcept {
  Counts c;
  for (const auto& p : ports_) {
    c.received += p->received.load(std::memory_order_relaxed);
    c.dropped += p->dropped.load(std::memory_order_relaxed);
    c.sysex += p->sysex.load(std::memory_order_relaxed);
    c.realtime += p->realtime.load(std::memory_order_relaxed);
    c.system += p->system.load(std::memory_order_relaxed);
    c.truncated += p->truncated.load(std::memory_order_relaxed);
    c.stray += p->stray.load(std::memory_order_relaxed);
  }
  c.applied = applied_.load(std::memory_order_relaxed);
  c.unbound = unbound_.load(std::memory_order_relaxed);
  c.learned = learned_count_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace versor::midi
