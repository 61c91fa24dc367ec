#pragma once
/// @file snapshot_maker.h
/// The window's figure thread: it turns copies of the simulation's state
/// into GuiSnapshots (energy, sulcus counts, the coloured surface) and
/// publishes them, so the simulation thread pays only for the copy. A job
/// handed over while one is being made waits; a newer one replaces it.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/gui/gui_snapshot.h"
#include "app/snapshot_exchange.h"
#include "sim/analysis/state_mirror.h"

namespace sulci {

/// One snapshot to make: its figures come from `copy`, the rest is given.
struct SnapshotJob {
  /// Everything but the surface, the diagnostics, the history and the serial.
  GuiSnapshot head;
  StateCopy copy;
  bool clear_history = false;  ///< the simulation started again: the history restarts
};

class SnapshotMaker {
 public:
  /// Publishes into `out`, whose writer it is from now on.
  explicit SnapshotMaker(SnapshotExchange<GuiSnapshot>& out);
  ~SnapshotMaker();  ///< finishes the job in hand, drops a waiting one, joins

  /// Make the snapshot on the calling thread (before start()).
  void make_now(SnapshotJob job);
  /// Start the thread; from then on jobs go through submit().
  void start();
  /// Hand over a job. One still waiting is replaced, its messages and
  /// history restart kept.
  void submit(SnapshotJob job);

 private:
  void loop();
  void make(SnapshotJob& job);

  SnapshotExchange<GuiSnapshot>& out_;
  StateMirror mirror_;
  std::vector<HistoryPoint> history_;
  std::int64_t serial_ = 0;
  std::string last_error_;  ///< the mirror's last refusal, reported once
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<SnapshotJob> waiting_;  ///< guarded by mutex_
  bool exit_ = false;                   ///< guarded by mutex_
  std::thread thread_;
};

}  // namespace sulci
