// The audio thread's promise: inside the callback nothing allocates, locks, logs or calls the
// system. AudioCallbackScope marks the callback's extent (a thread-local depth count, nothing
// else); the test build's malloc/free/new/delete hook asks in_audio_callback() and aborts if true.
//
//   void process(...) noexcept {
//     versor::audio::rt::AudioCallbackScope scope;   // allocation from here on aborts in tests
//     ...
//   }
#pragma once

namespace versor::audio::rt {

[[nodiscard]] bool in_audio_callback() noexcept;
void enter_audio_callback() noexcept;
void leave_audio_callback() noexcept;

struct AudioCallbackScope {
  AudioCallbackScope() noexcept { enter_audio_callback(); }
  ~AudioCallbackScope() { leave_audio_callback(); }
  AudioCallbackScope(const AudioCallbackScope&) = delete;
  AudioCallbackScope& operator=(const AudioCallbackScope&) = delete;
};

}  // namespace versor::audio::rt
