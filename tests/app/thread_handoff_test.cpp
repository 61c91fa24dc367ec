// The snapshot hand-off and the command queue between a simulation thread
// and a drawing thread; run under ThreadSanitizer in CI.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "app/command_queue.h"
#include "app/snapshot_exchange.h"

namespace sulci {
namespace {

// A snapshot whose every element equals its sequence number, so a torn read
// (half old, half new) is detectable.
struct FakeSnapshot {
  std::int64_t sequence = -1;
  std::vector<std::int64_t> data = std::vector<std::int64_t>(512, -1);
};

TEST(ThreadHandoff, ReaderNeverSeesATornOrOlderSnapshot) {
  SnapshotExchange<FakeSnapshot> exchange;
  CommandQueue<int> commands;
  std::atomic<bool> stop{false};
  std::atomic<std::int64_t> applied{0};
  constexpr std::int64_t kSnapshots = 20000;

  std::thread simulation([&] {
    for (std::int64_t s = 0; s < kSnapshots; ++s) {
      for (int c : commands.drain()) applied += c;  // commands between steps
      FakeSnapshot& slot = exchange.back();
      slot.sequence = s;
      for (auto& d : slot.data) d = s;
      exchange.publish();
    }
    stop = true;
  });

  std::int64_t last = -1, taken = 0;
  int pushed = 0;
  auto read_newest = [&] {
    if (!exchange.take()) return;
    const FakeSnapshot& f = exchange.front();
    ASSERT_GT(f.sequence, last) << "snapshots must only move forward";
    for (auto d : f.data) ASSERT_EQ(d, f.sequence) << "torn snapshot";
    last = f.sequence;
    ++taken;
  };
  while (!stop.load()) {
    read_newest();
    if (pushed < 1000) {
      commands.push(1);
      ++pushed;
    }
  }
  simulation.join();
  read_newest();
  for (int c : commands.drain()) applied += c;
  EXPECT_EQ(last, kSnapshots - 1) << "the newest snapshot must arrive";
  EXPECT_GT(taken, 0);
  EXPECT_EQ(applied.load(), pushed) << "every command is applied exactly once";
}

TEST(ThreadHandoff, TakeWithoutPublishKeepsTheFront) {
  SnapshotExchange<int> exchange;
  EXPECT_FALSE(exchange.take());
  exchange.back() = 7;
  exchange.publish();
  exchange.back() = 8;  // written but not published
  EXPECT_TRUE(exchange.take());
  EXPECT_EQ(exchange.front(), 7);
  EXPECT_FALSE(exchange.take());
  EXPECT_EQ(exchange.front(), 7);
  exchange.publish();
  EXPECT_TRUE(exchange.take());
  EXPECT_EQ(exchange.front(), 8);
}

TEST(CommandQueue, DrainsInOrderAndEmpties) {
  CommandQueue<int> q;
  q.push(1);
  q.push(2);
  q.push(3);
  EXPECT_EQ(q.drain(), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(q.drain().empty());
}

}  // namespace
}  // namespace sulci
