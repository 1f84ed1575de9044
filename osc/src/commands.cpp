// The outbox (commands.hpp).
#include "versor/osc/commands.hpp"

namespace versor::osc {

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
