#include "app/gui/snapshot_maker.h"

#include <omp.h>

#include <cmath>
#include <string>
#include <utility>

namespace sulci {

SnapshotMaker::SnapshotMaker(SnapshotExchange<GuiSnapshot>& out) : out_(out) {}

SnapshotMaker::~SnapshotMaker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    exit_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void SnapshotMaker::make_now(SnapshotJob job) {
  make(job);
}

void SnapshotMaker::start() {
  thread_ = std::thread([this] { loop(); });
}

void SnapshotMaker::submit(SnapshotJob job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (waiting_) {
      // The replaced job's messages are still news; a restart stays a restart.
      std::vector<std::string>& older = waiting_->head.messages;
      older.insert(older.end(), job.head.messages.begin(), job.head.messages.end());
      job.head.messages = std::move(older);
      job.clear_history = job.clear_history || waiting_->clear_history;
    }
    waiting_ = std::move(job);
  }
  wake_.notify_one();
}

void SnapshotMaker::loop() {
  // One core at most: the simulation's threads keep the others.
  omp_set_num_threads(1);
  for (;;) {
    SnapshotJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return exit_ || waiting_.has_value(); });
      if (exit_) return;
      job = std::move(*waiting_);
      waiting_.reset();
    }
    make(job);
  }
}

void SnapshotMaker::make(SnapshotJob& job) {
  GuiSnapshot& g = out_.back();
  g = std::move(job.head);
  try {
    StateFigures f = mirror_.measure(job.copy);
    g.diagnostics = f.diagnostics;
    g.surface = std::move(f.surface);
    last_error_.clear();
  } catch (const std::exception& e) {
    // A copy the mirror cannot take (no memory for a second layer): said
    // once, and the window goes on with empty figures.
    const std::string text = std::string("error: figures not measured: ") + e.what();
    if (text != last_error_) g.messages.push_back(text);
    last_error_ = text;
  }
  if (job.clear_history) history_.clear();
  const Diagnostics& d = g.diagnostics;
  if (history_.empty() || history_.back().time != d.time)
    history_.push_back({d.time, std::sqrt(d.lambda_x * d.lambda_y), d.energy / d.energy_ref});
  if (history_.size() > 4000) history_.erase(history_.begin(), history_.begin() + 2000);
  g.history = history_;
  g.serial = ++serial_;
  out_.publish();
}

}  // namespace sulci
