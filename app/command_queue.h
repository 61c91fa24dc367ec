#pragma once
/// @file command_queue.h
/// Requests from the UI to the simulation thread (set lambda, reset, ...),
/// pushed from any thread and drained by the simulation thread between steps.

#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace sulci {

template <class Command>
class CommandQueue {
 public:
  void push(Command c) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(std::move(c));
    ++pushed_;
  }

  /// How many commands were pushed since construction.
  std::int64_t pushed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pushed_;
  }

  /// Everything pushed so far, oldest first; the queue is left empty.
  std::vector<Command> drain() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Command> out(std::make_move_iterator(pending_.begin()),
                             std::make_move_iterator(pending_.end()));
    pending_.clear();
    return out;
  }

 private:
  std::mutex mutex_;
  std::deque<Command> pending_;
  std::int64_t pushed_ = 0;
};

}  // namespace sulci
