// Recording a live session without losing a sample: the audio thread interleaves each block into a
// lock-free single-producer/single-consumer ring (two atomic counters, storage reserved up front,
// no system call), a writer thread drains it to a sound file. If the writer ever fell so far behind
// that the ring filled, the frames that did not fit would be counted in frames_lost(), not hidden.
//
//   versor::audio::Recorder rec("take.wav", 16, 48000);   // ring of 4 s by default
//   rec.start();
//   rec.push(planar, 128);                                  // in the audio callback
//   rec.stop();                                             // drains, closes
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace versor::audio {

class SoundFileWriter;

class Recorder {
 public:
  Recorder(const std::string& path, int channels, int sample_rate, double ring_seconds = 4.0);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void start();
  void stop();
  // Audio thread: never blocks, allocates or calls the system.
  void push(const float* const* planar, int frames) noexcept;

  [[nodiscard]] std::uint64_t frames_pushed() const noexcept { return pushed_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t frames_lost() const noexcept { return lost_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t frames_written() const noexcept { return written_.load(std::memory_order_relaxed); }

 private:
  void drain();
  int channels_;
  std::vector<float> ring_;
  std::size_t capacity_;                          // in samples, a multiple of channels
  alignas(64) std::atomic<std::size_t> head_{0};  // written by the audio thread
  alignas(64) std::atomic<std::size_t> tail_{0};  // written by the writer thread
  std::atomic<std::uint64_t> pushed_{0}, lost_{0}, written_{0};
  std::atomic<bool> running_{false};
  std::unique_ptr<SoundFileWriter> file_;
  std::thread writer_;
};

// A recording switched on and off while the audio runs (a live device's stream, /record/start and
// /record/stop): the audio thread pushes through a pointer it reads atomically, holding a flag while it
// does (no lock, allocation or system call); attach() is any other thread's, and returns the recorder it
// replaced once no push into it is in flight, so that the caller may stop and destroy it.
//
//   tap.attach(&rec);                 // from the next block on
//   tap.push(planar, 128);            // in the audio callback
//   tap.attach(nullptr)->stop();      // off, then drained and closed off the audio thread
class RecordingTap {
 public:
  void push(const float* const* planar, int frames) noexcept {
    // sequentially consistent: either attach() sees the flag, or this push sees attach()'s pointer
    busy_.store(true);
    if (Recorder* r = recorder_.load()) r->push(planar, frames);
    busy_.store(false, std::memory_order_release);
  }
  Recorder* attach(Recorder* r) noexcept {
    Recorder* old = recorder_.exchange(r);
    while (busy_.load()) std::this_thread::yield();
    return old;
  }
  [[nodiscard]] bool attached() const noexcept { return recorder_.load(std::memory_order_relaxed) != nullptr; }

 private:
  std::atomic<Recorder*> recorder_{nullptr};
  std::atomic<bool> busy_{false};
};

}  // namespace versor::audio
