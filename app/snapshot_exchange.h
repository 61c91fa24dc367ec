#pragma once
/// @file snapshot_exchange.h
/// Hand-off of the newest snapshot from the simulation thread to the drawing
/// thread without either waiting: a triple buffer. The writer fills its own
/// slot and publishes it; the reader takes the newest published slot and
/// reads it for as long as it likes while the writer goes on.

#include <atomic>
#include <cstdint>

namespace sulci {

template <class T>
class SnapshotExchange {
 public:
  /// The writer's slot: fill it, then publish().
  T& back() { return slots_[back_]; }

  /// Make the back slot the newest one; the writer gets a free slot back.
  void publish() {
    const std::uint8_t old =
        middle_.exchange(std::uint8_t(back_ | kFresh), std::memory_order_acq_rel);
    back_ = old & kIndex;
  }

  /// If a newer snapshot was published since the last take, make it the
  /// front one and return true. The front slot then stays untouched by the
  /// writer until the next take().
  bool take() {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndex;
    return true;
  }

  /// The reader's current snapshot (default-constructed before the first take).
  const T& front() const { return slots_[front_]; }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  T slots_[3];
  std::uint8_t back_ = 0, front_ = 1;  // each owned by one thread
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace sulci
