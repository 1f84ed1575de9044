// A wait-free single-producer/single-consumer ring: Lamport's queue with cached counters. The producer
// owns `tail`, the consumer `head`, both counting up; value i lives in slot i mod size (a power of two);
// full when tail − head = size, empty when they are equal. Each side keeps a copy of the other's counter
// and reloads it (acquire) only when the copy says full or empty, so a push or a pop touches the other
// side's cache line only then. Storage is reserved at construction: nothing allocates after it (the audio
// thread's rule), and a push fails, changing nothing, when the ring is full.
//
// The one ring of the code base: the engine's commands (audio::CommandQueue), the render thread's
// (osc::RenderQueue), each MIDI port's events.
//
//   versor::audio::SpscRing<int> r(1024);
//   r.try_enqueue(7);                        // the producer's thread
//   int v;
//   while (r.try_dequeue(v)) { }             // the consumer's
//   if (const int* p = r.peek()) r.pop();    // or look first, then drop
#pragma once
#include <atomic>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>

namespace versor::audio {

template <class T>
class SpscRing {
 public:
  // Room for at least `capacity` values (the ring is the next power of two, at least 2).
  explicit SpscRing(std::size_t capacity) : size_(ring_size(capacity)), slots_(new T[size_]) {}
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer: false (and nothing changed) when full.
  [[nodiscard]] bool try_enqueue(const T& v) noexcept(std::is_nothrow_copy_assignable_v<T>) {
    T* slot = room();
    if (!slot) return false;
    *slot = v;
    tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    return true;
  }
  [[nodiscard]] bool try_enqueue(T&& v) noexcept(std::is_nothrow_move_assignable_v<T>) {
    T* slot = room();
    if (!slot) return false;
    *slot = std::move(v);
    tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    return true;
  }
  // Consumer: the oldest value, nullptr when empty; it stays queued until pop().
  [[nodiscard]] T* peek() noexcept {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (h == tail_cache_) return nullptr;
    }
    return &slots_[h & (size_ - 1)];
  }
  // Consumer: drops the oldest value; false when empty.
  bool pop() noexcept {
    if (!peek()) return false;
    head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    return true;
  }
  // Consumer: moves the oldest value into v; false when empty.
  [[nodiscard]] bool try_dequeue(T& v) noexcept(std::is_nothrow_move_assignable_v<T>) {
    T* p = peek();
    if (!p) return false;
    v = std::move(*p);
    return pop();
  }
  // Either side: the number queued at some moment of the call.
  [[nodiscard]] std::size_t size_approx() const noexcept {
    return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
  }
  [[nodiscard]] std::size_t max_capacity() const noexcept { return size_; }

 private:
  [[nodiscard]] static std::size_t ring_size(std::size_t capacity) noexcept {
    std::size_t n = 2;
    while (n < capacity) n *= 2;
    return n;
  }
  // Producer: the free slot at tail, nullptr when full.
  [[nodiscard]] T* room() noexcept {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (t - head_cache_ == size_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (t - head_cache_ == size_) return nullptr;
    }
    return &slots_[t & (size_ - 1)];
  }
  std::size_t size_;
  std::unique_ptr<T[]> slots_;
  alignas(64) std::atomic<std::size_t> head_{0};  // written by the consumer
  std::size_t tail_cache_ = 0;                    // the consumer's copy of tail_
  alignas(64) std::atomic<std::size_t> tail_{0};  // written by the producer
  std::size_t head_cache_ = 0;                    // the producer's copy of head_
};

}  // namespace versor::audio
