// The render queue and the outbox (commands.hpp).
#include "versor/osc/commands.hpp"

namespace versor::osc {

RenderQueue::RenderQueue(std::size_t capacity) : size_(2) {
  while (size_ < capacity) size_ *= 2;
  slots_ = std::make_unique<Command[]>(size_);
}

bool RenderQueue::try_push(Command&& c) {
  const std::size_t t = tail_.load(std::memory_order_relaxed);
  if (t - head_.load(std::memory_order_acquire) == size_) return false;
  slots_[t & (size_ - 1)] = std::move(c);
  tail_.store(t + 1, std::memory_order_release);
  return true;
}

bool RenderQueue::try_pop(Command& c) {
  const std::size_t h = head_.load(std::memory_order_relaxed);
  if (h == tail_.load(std::memory_order_acquire)) return false;
  c = std::move(slots_[h & (size_ - 1)]);
  head_.store(h + 1, std::memory_order_release);
  return true;
}

std::size_t RenderQueue::size_approx() const noexcept {
  return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
}

void Outbox::push(Packet p) {
  std::lock_guard lock(mutex_);  // the wake-up under the lock too: on_push(nullptr) then means no more calls
  packets_.push_back(std::move(p));
  if (wake_) wake_();
}

void Outbox::on_push(std::function<void()> f) {
  std::lock_guard lock(mutex_);
  wake_ = std::move(f);
}

void Outbox::take(std::vector<Packet>& out) {
  out.clear();
  std::lock_guard lock(mutex_);
  out.swap(packets_);
}

}  // namespace versor::osc
