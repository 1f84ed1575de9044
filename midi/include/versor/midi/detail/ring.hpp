// A wait-free single-producer/single-consumer ring of trivially copyable values: Lamport's queue, as
// audio::CommandQueue (docs/audio.md) but over any element. The producer owns `tail`, the consumer
// `head`, both counting up; slot i mod size holds the i-th value; full when tail − head = size. Each
// side caches the other's counter and reloads it (acquire) only when the cache says full or empty.
// Storage is reserved at construction; push never allocates and fails when full.
//
//     versor::midi::detail::Ring<int> r(1024);
//     r.try_push(7);                    // the producer's thread
//     int v;
//     while (r.try_pop(v)) { }          // the consumer's
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <type_traits>

namespace versor::midi::detail {

template <class T>
class Ring {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  // Room for at least `capacity` values (the ring is the next power of two, at least 2).
  explicit Ring(std::size_t capacity) : size_(ring_size(capacity)), slots_(new T[size_]) {}
  Ring(const Ring&) = delete;
  Ring& operator=(const Ring&) = delete;

  // Producer: false (and nothing changed) when full.
  [[nodiscard]] bool try_push(const T& v) noexcept {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (t - head_cache_ == size_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (t - head_cache_ == size_) return false;
    }
    slots_[t & (size_ - 1)] = v;
    tail_.store(t + 1, std::memory_order_release);
    return true;
  }
  // Consumer: the oldest value into v; false when empty.
  [[nodiscard]] bool try_pop(T& v) noexcept {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (h == tail_cache_) return false;
    }
    v = slots_[h & (size_ - 1)];
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  [[nodiscard]] std::size_t capacity() const noexcept { return size_; }

 private:
  [[nodiscard]] static std::size_t ring_size(std::size_t capacity) noexcept {
    std::size_t n = 2;
    while (n < capacity) n *= 2;
    return n;
  }
  std::size_t size_;
  std::unique_ptr<T[]> slots_;
  alignas(64) std::atomic<std::size_t> head_{0};  // written by the consumer
  std::size_t tail_cache_ = 0;                    // the consumer's copy of tail_
  alignas(64) std::atomic<std::size_t> tail_{0};  // written by the producer
  std::size_t head_cache_ = 0;                    // the producer's copy of head_
};

}  // namespace versor::midi::detail
