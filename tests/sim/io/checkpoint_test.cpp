#include "sim/io/checkpoint.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

using testing::small_layer;

std::string expect_refused(const std::string& bytes) {
  try {
    decode_checkpoint(bytes, "test.ckpt");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  ADD_FAILURE() << "a damaged checkpoint was accepted";
  return "";
}

class CheckpointTest : public ::testing::Test {
 protected:
  CheckpointTest() : sim(small_layer(8, 6, 4, 0.6, 0.01)) {
    sim.set_stretch(0.61, 0.58);
    sim.advance(37);
    bytes = encode_checkpoint(sim.scenario(), sim.state());
  }
  Simulation sim;
  std::string bytes;
};

TEST_F(CheckpointTest, RoundTripIsBitExact) {
  const Checkpoint c = decode_checkpoint(bytes, "test.ckpt");
  EXPECT_EQ(to_json(c.scenario), to_json(sim.scenario()));
  EXPECT_EQ(c.state.step, 37);
  EXPECT_EQ(c.state.time, sim.state().time);
  EXPECT_EQ(c.state.lambda_x, 0.61);
  EXPECT_EQ(c.state.lambda_y, 0.58);
  ASSERT_EQ(c.state.x.size(), sim.state().x.size());
  EXPECT_EQ(std::memcmp(c.state.x.data(), sim.state().x.data(), c.state.x.size() * 8), 0);
  EXPECT_EQ(std::memcmp(c.state.v.data(), sim.state().v.data(), c.state.v.size() * 8), 0);
}

TEST_F(CheckpointTest, ResumingGivesTheSameTrajectoryAsRunningOn) {
  Simulation resumed(decode_checkpoint(bytes, "test.ckpt").scenario);
  resumed.restore(decode_checkpoint(bytes, "test.ckpt").state);
  sim.advance(50);
  resumed.advance(50);
  EXPECT_EQ(std::memcmp(sim.state().x.data(), resumed.state().x.data(), sim.state().x.size() * 8),
            0);
  EXPECT_EQ(sim.diagnostics().energy, resumed.diagnostics().energy);
}

TEST_F(CheckpointTest, TruncatedFileIsRefused) {
  for (std::size_t keep : {bytes.size() - 1, bytes.size() - 100, std::size_t(30), std::size_t(5)}) {
    const std::string msg = expect_refused(bytes.substr(0, keep));
    EXPECT_TRUE(msg.find("truncated") != std::string::npos ||
                msg.find("not a Sulci") != std::string::npos)
        << msg;
  }
  EXPECT_NE(expect_refused(bytes.substr(0, bytes.size() - 9)).find("truncated"), std::string::npos);
}

TEST_F(CheckpointTest, CorruptByteIsRefusedByTheChecksum) {
  for (std::size_t at : {std::size_t(40), bytes.size() / 2, bytes.size() - 20}) {
    std::string bad = bytes;
    bad[at] = char(bad[at] ^ 0x10);
    EXPECT_NE(expect_refused(bad).find("corrupt"), std::string::npos) << "byte " << at;
  }
}

TEST_F(CheckpointTest, OtherVersionAndOtherFormatAreRefused) {
  std::string other = bytes;
  other[8] = 7;
  EXPECT_NE(expect_refused(other).find("version 7"), std::string::npos);
  EXPECT_NE(expect_refused("hello world, this is not a checkpoint at all").find("not a Sulci"),
            std::string::npos);
  EXPECT_NE(expect_refused(bytes + "xx").find("trailing"), std::string::npos);
}

// A checkpoint is trusted by its contents: a valid checksum over numbers no
// run can produce (an edited file re-signed) is still refused.
TEST_F(CheckpointTest, NumbersNoRunCanProduceAreRefusedEvenWithAValidChecksum) {
  struct Edit {
    const char* what;
    void (*apply)(DynamicState&);
  };
  const Edit edits[] = {
      {"not finite", [](DynamicState& s) { s.x[7] = std::nan(""); }},
      {"not finite", [](DynamicState& s) { s.v[3] = INFINITY; }},
      {"stretch", [](DynamicState& s) { s.lambda_x = -0.5; }},
      {"stretch", [](DynamicState& s) { s.lambda_y = 9.0; }},
      {"step", [](DynamicState& s) { s.step = -3; }},
      {"step", [](DynamicState& s) { s.time = std::nan(""); }},
      {"FIRE", [](DynamicState& s) { s.fire_alpha = 2.0; }},
  };
  for (const Edit& e : edits) {
    DynamicState st = sim.state();
    e.apply(st);
    EXPECT_NE(expect_refused(encode_checkpoint(sim.scenario(), st)).find(e.what), std::string::npos)
        << e.what;
  }
  // The rollback target may not lie after the state.
  DynamicState later = sim.state();
  later.step += 10;
  EXPECT_NE(expect_refused(encode_checkpoint(sim.scenario(), sim.state(), later)).find("after"),
            std::string::npos);
}

TEST_F(CheckpointTest, TheRollbackTargetRoundTrips) {
  const Checkpoint c = decode_checkpoint(
      encode_checkpoint(sim.scenario(), sim.state(), sim.last_good()), "test.ckpt");
  EXPECT_EQ(c.last_good.step, sim.last_good().step);
  EXPECT_EQ(c.last_good.x, sim.last_good().x);
  EXPECT_TRUE(decode_checkpoint(bytes, "test.ckpt").last_good.x.empty());
}

// The fingerprints of the files beside a checkpoint come back as written,
// and a record named twice, or a name no writer makes, is refused.
TEST_F(CheckpointTest, RecordsOfTheFilesBesideItRoundTrip) {
  const std::vector<RecordDigest> records{{"energy.csv", 13, 0x1234567890abcdefull},
                                          {"frames", 7, 42}};
  const Checkpoint c =
      decode_checkpoint(encode_checkpoint(sim.scenario(), sim.state(), {}, records), "test.ckpt");
  EXPECT_TRUE(c.has_records);
  EXPECT_EQ(c.records, records);
  EXPECT_TRUE(decode_checkpoint(bytes, "test.ckpt").records.empty());
  const std::vector<RecordDigest> twice{{"energy.csv", 1, 2}, {"energy.csv", 3, 4}};
  EXPECT_NE(expect_refused(encode_checkpoint(sim.scenario(), sim.state(), {}, twice)).find("twice"),
            std::string::npos);
  EXPECT_THROW(encode_checkpoint(sim.scenario(), sim.state(), {}, {{"", 1, 2}}), CheckpointError);
  EXPECT_THROW(encode_checkpoint(sim.scenario(), sim.state(), {},
                                 std::vector<RecordDigest>(kMaxRecords + 1, {"a", 1, 2})),
               CheckpointError);
}

TEST_F(CheckpointTest, FileRoundTripAndMissingFile) {
  const std::string path = ::testing::TempDir() + "/sulci_ckpt_test.ckpt";
  save_checkpoint(path, sim);
  const Checkpoint c = load_checkpoint(path);
  EXPECT_EQ(c.state.x, sim.state().x);
  std::filesystem::remove(path);
  EXPECT_THROW(load_checkpoint(path), CheckpointError);
}

TEST(AtomicFile, UnwritableFolderIsReportedAndOldFileKept) {
  EXPECT_THROW(write_file_atomically("/nonexistent-folder/x.csv", "a"), OutputError);
  const std::string path = ::testing::TempDir() + "/sulci_atomic_test.txt";
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  std::ifstream in(path);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "second");
  std::filesystem::remove(path);
}

// Special files given as outputs are refused and left as they were.
TEST(AtomicFile, FifosFoldersAndLinksAreRefusedNotReplaced) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "sulci_special_outputs";
  fs::remove_all(dir);
  fs::create_directories(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  write_file_atomically((dir / "target").string(), "kept");
  fs::create_symlink(dir / "target", dir / "link");
  for (const char* name : {"fifo", "folder", "link"}) {
    try {
      write_file_atomically((dir / name).string(), "x");
      ADD_FAILURE() << name << " was written";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("regular files or new paths"), std::string::npos);
    }
  }
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  std::string text;
  ASSERT_TRUE(read_whole_file((dir / "target").string(), &text));
  EXPECT_EQ(text, "kept");
  if (fs::exists("/dev/full")) {
    EXPECT_THROW(write_file_atomically("/dev/full", "x"), OutputError);
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sulci
