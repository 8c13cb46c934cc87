// The sweep journal: rows read back with the same cells, byte for byte; a torn
// last line is dropped, a damaged earlier line is an error; a failed append
// leaves no partial line. And the folder rules of runSweep (fake runs): the
// main job's `replace` takes over another sweep's folder, a plain run does not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_io.h"

#include "sweep/temp_path.h"

#include <filesystem>
#include <fstream>

#include "harness/sweep/sweep.h"
#include "harness/sweep/sweep_journal.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

SweepManifest manifestOf(int total, ShardSpec shard = {}) {
  SweepManifest m;
  m.name = "journal";
  m.hash = 0x1234;
  m.total = total;
  m.shard = shard;
  m.runs = total;
  return m;
}

ResultRow rowOf(int64_t index, const std::string& error) {
  ResultRow r;
  r.index = index;
  r.cells = {{"index", std::to_string(index)}, {"error", error}, {"a.b", "1.2345678901234567"}, {"fall_detail", ""}};
  return r;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(SweepJournal, RowsRoundTripAndATornTailIsDropped) {
  const fs::path path = fivelink::testing::tempPath("journal_roundtrip.journal");
  SweepJournal::create(path.string(), manifestOf(5));
  const std::string nasty = "tab\there, newline\nthere, back\\slash \\n, \"quote\", crlf\r\n";
  {
    SweepJournal j(path.string(), readJournal(path.string()).valid_bytes);
    j.append(rowOf(3, nasty));
    j.append(rowOf(0, ""));
  }
  JournalContents c = readJournal(path.string());
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_FALSE(c.torn_tail);
  EXPECT_EQ(c.rows[0].cells, rowOf(3, nasty).cells);
  EXPECT_EQ(c.rows[0].index, 3);
  EXPECT_EQ(c.rows[1].cells, rowOf(0, "").cells);
  EXPECT_EQ(c.manifest.hash, 0x1234u);
  const uint64_t whole = c.valid_bytes;
  EXPECT_EQ(whole, fs::file_size(path));

  // A torn last line: cut the last row in the middle.
  fs::resize_file(path, whole - 7);
  c = readJournal(path.string());
  EXPECT_TRUE(c.torn_tail);
  ASSERT_EQ(c.rows.size(), 1u);
  {
    SweepJournal j(path.string(), c.valid_bytes);  // cuts the torn line
    j.append(rowOf(1, "again"));
  }
  c = readJournal(path.string());
  EXPECT_FALSE(c.torn_tail);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.rows[1].index, 1);

  // A whole line with a wrong checksum as the last line is torn too; one
  // before the last is damage that resuming must not paper over.
  std::string text = fivelink::testing::slurp(path);
  const size_t last = text.rfind("again");
  text[last] = 'A';
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  EXPECT_TRUE(readJournal(path.string()).torn_tail);
  std::ofstream(path, std::ios::binary | std::ios::app) << journalLine(encodeJournalRow(rowOf(2, "")));
  EXPECT_THAT(errorOf([&] { readJournal(path.string()); }), HasSubstr(":3: damaged journal line before the last"));
}

TEST(SweepJournal, RowsOutsideTheShardOrTwiceAreErrors) {
  const fs::path path = fivelink::testing::tempPath("journal_shard.journal");
  SweepJournal::create(path.string(), manifestOf(6, ShardSpec{2, 3}));
  {
    SweepJournal j(path.string(), readJournal(path.string()).valid_bytes);
    j.append(rowOf(1, ""));
    j.append(rowOf(4, ""));
  }
  EXPECT_EQ(readJournal(path.string()).rows.size(), 2u);
  std::ofstream(path, std::ios::binary | std::ios::app) << journalLine(encodeJournalRow(rowOf(4, "")));
  EXPECT_THAT(errorOf([&] { readJournal(path.string()); }), HasSubstr("run 4 is journalled twice"));
  SweepJournal::create(path.string(), manifestOf(6, ShardSpec{2, 3}));
  std::ofstream(path, std::ios::binary | std::ios::app) << journalLine(encodeJournalRow(rowOf(2, "")));
  EXPECT_THAT(errorOf([&] { readJournal(path.string()); }), HasSubstr("run 2 does not belong to shard 2/3"));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "not a journal\n";
  EXPECT_THAT(errorOf([&] { readJournal(path.string()); }), HasSubstr(":1: not a sweep journal"));
}

TEST(SweepJournal, AFailedAppendLeavesNoPartialLine) {
  // /dev/full refuses every write with ENOSPC.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  SweepJournal j("/dev/full", 0);
  EXPECT_THAT(errorOf([&] { j.append(rowOf(0, "")); }), HasSubstr("cannot journal run 0: No space left on device"));
  EXPECT_THAT(errorOf([&] { j.append(rowOf(1, "")); }), HasSubstr("an earlier write failed"));
}

RunResult journalFakeRun(const Scenario& s, const RunOptions&) {
  RunResult r;
  r.duration_s = s.plant.friction.value();
  return r;
}

SweepSpec specOf(const std::string& name, int seed) {
  const fs::path path = fivelink::testing::tempPath(name + ".toml");
  std::ofstream(path) << "base = \"" << FIVELINK_TEST_SOURCE_DIR << "/scenarios/baseline_muwu_stand.toml\"\n"
                      << "name = \"" << name << "\"\nseed = " << seed
                      << "\n[[axis]]\nkey = \"plant.friction\"\nvalues = [0.5, 0.7, 0.9]\n";
  return loadSweep(path.string());
}

TEST(SweepJournal, ReplaceTakesOverAnotherSweepsFolder) {
  const fs::path dir = fivelink::testing::tempPath("journal_replace");
  fs::remove_all(dir);
  SweepOptions o;
  o.run = journalFakeRun;
  o.progress = false;
  o.jobs = 2;
  o.out_dir = dir.string();
  runSweep(specOf("first", 1), o);
  const SweepSpec second = specOf("second", 2);
  EXPECT_THAT(errorOf([&] { runSweep(second, o); }), HasSubstr("holds the results of another sweep, 'first'"));
  o.replace = true;
  const SweepOutcome out = runSweep(second, o);
  EXPECT_EQ(out.table.rows.size(), 3u);
  EXPECT_EQ(SweepManifest::read(dir.string()).name, "second");
  EXPECT_FALSE(fs::exists(dir / "sweep.journal"));
  EXPECT_FALSE(fs::exists(dir / "sweep.lock"));
}

}  // namespace
}  // namespace fivelink::harness
