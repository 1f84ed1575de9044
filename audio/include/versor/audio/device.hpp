// Live output through PortAudio: the engine's process() is the stream callback (non-interleaved
// float, the engine's block size), optionally feeding a Recorder given at the open, and a RecordingTap
// (tap()) that a recording can be attached to and detached from while the stream runs. Devices are chosen by exact
// name, by a unique part of the name, or by index, within a host API ("JACK", "ALSA", or any).
// Anything that does not fit — no such device or host API, too few output channels, a rate the
// device refuses — is one std::runtime_error whose message lists what is available.
//
//   auto devices = versor::audio::list_output_devices();
//   versor::audio::DeviceStream s(engine, "system", "JACK");
//   s.start(); ...; s.stop();
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include <versor/audio/engine.hpp>
#include <versor/audio/recorder.hpp>

namespace versor::audio {

struct DeviceInfo {
  int index = -1;
  std::string name, host_api;
  int max_output_channels = 0;
  double default_sample_rate = 0;
};

[[nodiscard]] std::vector<DeviceInfo> list_output_devices();
[[nodiscard]] std::string describe(const std::vector<DeviceInfo>& devices);

class DeviceStream {
 public:
  DeviceStream(Engine& engine, const std::string& device, const std::string& host_api = "",
               Recorder* recorder = nullptr);
  ~DeviceStream();
  DeviceStream(const DeviceStream&) = delete;
  DeviceStream& operator=(const DeviceStream&) = delete;
  void start();
  void stop();
  [[nodiscard]] const DeviceInfo& device() const noexcept { return info_; }
  [[nodiscard]] std::uint64_t callbacks() const noexcept { return callbacks_.load(std::memory_order_relaxed); }
  // Recordings switched while the stream runs.
  [[nodiscard]] RecordingTap& tap() noexcept { return tap_; }

 public:
  // The stream callback (called through PortAudio's exact signature in device.cpp).
  static int callback(const void*, void*, unsigned long, const void*, unsigned long, void*);

 private:
  Engine& engine_;
  Recorder* recorder_;
  RecordingTap tap_;
  DeviceInfo info_;
  void* stream_ = nullptr;
  std::atomic<std::uint64_t> callbacks_{0};
  bool initialised_ = false;
};

}  // namespace versor::audio
