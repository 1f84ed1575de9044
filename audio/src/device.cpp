// PortAudio streams.
#include <portaudio.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <versor/audio/device.hpp>
#include <versor/audio/rt_guard.hpp>

namespace versor::audio {
namespace {

struct PaSession {  // Pa_Initialize / Pa_Terminate are reference counted by PortAudio itself
  PaSession() {
    const PaError e = Pa_Initialize();
    if (e != paNoError) throw std::runtime_error(std::string("PortAudio: ") + Pa_GetErrorText(e));
  }
  ~PaSession() { Pa_Terminate(); }
};

std::vector<DeviceInfo> enumerate() {
  std::vector<DeviceInfo> out;
  const int n = Pa_GetDeviceCount();
  for (int i = 0; i < n; ++i) {
    const PaDeviceInfo* d = Pa_GetDeviceInfo(i);
    if (!d || d->maxOutputChannels <= 0) continue;
    const PaHostApiInfo* h = Pa_GetHostApiInfo(d->hostApi);
    out.push_back({i, d->name, h ? h->name : "?", d->maxOutputChannels, d->defaultSampleRate});
  }
  return out;
}

}  // namespace

// The exact PortAudio signature, forwarding to the class (no cast of function pointer types).
int pa_callback(const void* in, void* out, unsigned long frames, const PaStreamCallbackTimeInfo*,
                PaStreamCallbackFlags flags, void* user) {
  return DeviceStream::callback(in, out, frames, nullptr, flags, user);
}

std::vector<DeviceInfo> list_output_devices() {
  PaSession s;
  return enumerate();
}

std::string describe(const std::vector<DeviceInfo>& devices) {
  if (devices.empty()) return "  (no output devices)\n";
  std::string s;
  for (const auto& d : devices)
    s += "  " + std::to_string(d.index) + ": " + d.name + " [" + d.host_api + ", " +
         std::to_string(d.max_output_channels) + " out, " + std::to_string(static_cast<int>(d.default_sample_rate)) +
         " Hz]\n";
  return s;
}

DeviceStream::DeviceStream(Engine& engine, const std::string& device, const std::string& host_api, Recorder* recorder)
    : engine_(engine), recorder_(recorder) {
  const PaError init = Pa_Initialize();
  if (init != paNoError) throw std::runtime_error(std::string("PortAudio: ") + Pa_GetErrorText(init));
  initialised_ = true;
  const auto all = enumerate();
  std::vector<DeviceInfo> in_api;
  // "JACK" names "JACK Audio Connection Kit": a host API is matched by a case-insensitive prefix.
  auto api_matches = [&](const std::string& name) {
    if (host_api.size() > name.size()) return false;
    for (std::size_t i = 0; i < host_api.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(name[i])) != std::tolower(static_cast<unsigned char>(host_api[i])))
        return false;
    return true;
  };
  for (const auto& d : all)
    if (host_api.empty() || api_matches(d.host_api)) in_api.push_back(d);
  auto fail = [&](const std::string& why) {
    Pa_Terminate();
    initialised_ = false;
    throw std::runtime_error(why + "; available output devices:\n" + describe(all));
  };
  if (in_api.empty() && !host_api.empty()) fail("audio: no output devices on host API '" + host_api + "'");
  const DeviceInfo* pick = nullptr;
  const bool numeric = !device.empty() && std::all_of(device.begin(), device.end(), ::isdigit);
  for (const auto& d : in_api)
    if ((numeric && d.index == std::stoi(device)) || d.name == device) pick = &d;
  if (!pick && !numeric) {
    int hits = 0;
    for (const auto& d : in_api)
      if (d.name.find(device) != std::string::npos) pick = &d, ++hits;
    if (hits > 1) fail("audio: device '" + device + "' is ambiguous");
  }
  if (!pick) fail("audio: no output device '" + device + "'" + (host_api.empty() ? "" : " on " + host_api));
  info_ = *pick;
  const int channels = engine_.output_channels();
  if (info_.max_output_channels < channels)
    fail("audio: device '" + info_.name + "' has " + std::to_string(info_.max_output_channels) +
         " outputs, the engine needs " + std::to_string(channels));
  PaStreamParameters out{};
  out.device = info_.index;
  out.channelCount = channels;
  out.sampleFormat = paFloat32 | paNonInterleaved;
  out.suggestedLatency = Pa_GetDeviceInfo(info_.index)->defaultLowOutputLatency;
  const double rate = engine_.config().sample_rate;
  if (Pa_IsFormatSupported(nullptr, &out, rate) != paFormatIsSupported)
    fail("audio: device '" + info_.name + "' does not support " + std::to_string(channels) + " channels at " +
         std::to_string(static_cast<int>(rate)) + " Hz");
  PaStream* s = nullptr;
  const PaError e = Pa_OpenStream(&s, nullptr, &out, rate, static_cast<unsigned long>(engine_.config().block_size),
                                  paNoFlag, &pa_callback, this);
  if (e != paNoError) fail(std::string("audio: cannot open '") + info_.name + "': " + Pa_GetErrorText(e));
  stream_ = s;
}

DeviceStream::~DeviceStream() {
  stop();
  if (stream_) Pa_CloseStream(static_cast<PaStream*>(stream_));
  if (initialised_) Pa_Terminate();
}

void DeviceStream::start() {
  const PaError e = Pa_StartStream(static_cast<PaStream*>(stream_));
  if (e != paNoError)
    throw std::runtime_error(std::string("audio: cannot start '") + info_.name + "': " + Pa_GetErrorText(e));
}

void DeviceStream::stop() {
  if (stream_ && Pa_IsStreamActive(static_cast<PaStream*>(stream_)) == 1)
    Pa_StopStream(static_cast<PaStream*>(stream_));
}

int DeviceStream::callback(const void*, void* output, unsigned long frames, const void*, unsigned long flags,
                           void* user) {
  rt::AudioCallbackScope scope;  // the recorder's push counts as audio-thread work too
  auto* self = static_cast<DeviceStream*>(user);
  if (flags & (paOutputUnderflow | paOutputOverflow)) self->engine_.meters().xrun();
  auto** out = static_cast<float**>(output);
  const int channels = self->engine_.output_channels(), block = self->engine_.config().block_size;
  float* at[64];
  for (unsigned long done = 0; done < frames;) {  // PortAudio may hand a different count: in blocks
    const int n = static_cast<int>(std::min<unsigned long>(static_cast<unsigned long>(block), frames - done));
    for (int c = 0; c < channels && c < 64; ++c) at[c] = out[c] + done;
    self->engine_.process(at, n);
    if (self->recorder_) self->recorder_->push(at, n);
    self->tap_.push(at, n);
    done += static_cast<unsigned long>(n);
  }
  self->callbacks_.fetch_add(1, std::memory_order_relaxed);
  return paContinue;
}

}  // namespace versor::audio
