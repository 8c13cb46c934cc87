// Sweeps that lose nothing, end to end on the built `fivelink`: a real sweep
// killed with SIGKILL half-way and resumed writes the same results.csv and
// summary.json, byte for byte, as an uninterrupted run; a torn last journal
// line is dropped and its run repeated; a folder that holds another sweep, an
// unfinished run without --resume, or a running sweep (its lock) is refused
// with one line and exit code 1.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/file.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "sweep/cli_process.h"

namespace {

namespace fs = std::filesystem;
using fivelink::testing::CliProcess;
using fivelink::testing::CliResult;
using fivelink::testing::lineCount;
using fivelink::testing::runCli;
using fivelink::testing::slurp;
using ::testing::HasSubstr;

const std::string kSource = FIVELINK_TEST_SOURCE_DIR;
constexpr int kRuns = 24;

fs::path freshDir(const std::string& name) {
  const fs::path d = fivelink::testing::tempPath("resume") / name;
  fs::remove_all(d);
  return d;
}

/// A 24-run sweep of 0.2 s baseline runs (friction grid); `seed` changes its hash.
std::string writeSweep(const std::string& name, int seed) {
  const fs::path dir = fivelink::testing::tempPath("resume_specs");
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".toml");
  std::ofstream(path) << "base = \"" << kSource << "/scenarios/baseline_muwu_stand.toml\"\n"
                      << "name = \"" << name << "\"\nseed = " << seed << "\n"
                      << "[set]\nstop.duration = 0.2\n"
                      << "[[axis]]\nkey = \"plant.friction\"\n"
                      << "grid = { from = 0.5, to = 1.5, count = " << kRuns << " }\n";
  return path.string();
}

bool oneLine(const std::string& err) {
  return std::count(err.begin(), err.end(), '\n') == 1 && err.rfind("fivelink: error: ", 0) == 0;
}

TEST(SweepResume, KilledHalfWayThenResumedIsByteIdentical) {
  const std::string sweep = writeSweep("resume_kill", 7);
  const fs::path whole = freshDir("whole"), killed = freshDir("killed");
  ASSERT_EQ(runCli({"sweep", sweep, "--out", whole.string(), "--jobs", "2"}).code, 0);
  EXPECT_FALSE(fs::exists(whole / "sweep.journal"));  // removed once the outputs are written
  EXPECT_FALSE(fs::exists(whole / "sweep.lock"));

  // Stop the child once its journal holds a row, then SIGKILL it with rows
  // still missing (it is stopped, so the count cannot move in between).
  CliProcess child({"sweep", sweep, "--out", killed.string(), "--jobs", "2", "--no-progress"});
  const fs::path journal = killed / "sweep.journal";
  while (child.running() && lineCount(journal) < 2)  // header + 1 row
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(child.running()) << "the sweep ended before it could be killed";
  child.signal(SIGSTOP);
  const long rows = lineCount(journal) - 1;
  ASSERT_GE(rows, 1);
  ASSERT_LT(rows, kRuns) << "the sweep finished every run before it was stopped";
  child.signal(SIGKILL);
  EXPECT_EQ(child.wait().code, -1);
  EXPECT_FALSE(fs::exists(killed / "results.csv"));  // nothing that looks finished
  EXPECT_FALSE(fs::exists(killed / "sweep.json"));

  // A killed writer may leave half a line: it is dropped and the run redone.
  std::ofstream(journal, std::ios::app) << "812 0123456789abcdef index\t3\tseed\t12";

  // Without --resume the journalled runs would be lost: refused.
  const CliResult again = runCli({"sweep", sweep, "--out", killed.string()});
  EXPECT_EQ(again.code, 1);
  EXPECT_TRUE(oneLine(again.err)) << again.err;
  EXPECT_THAT(again.err, HasSubstr("holds an unfinished run of this sweep"));
  EXPECT_THAT(again.err, HasSubstr("add --resume"));
  // Another sweep (a different hash) is refused, with --resume too, and so is
  // another shard of the same sweep.
  const std::string other = writeSweep("resume_other", 8);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sweep", other, "--out", killed.string()},
        std::vector<std::string>{"sweep", other, "--out", killed.string(), "--resume"},
        std::vector<std::string>{"sweep", sweep, "--out", killed.string(), "--resume", "--shard", "1/2"}}) {
    const CliResult foreign = runCli(args);
    EXPECT_EQ(foreign.code, 1);
    EXPECT_TRUE(oneLine(foreign.err)) << foreign.err;
    EXPECT_THAT(foreign.err, HasSubstr("holds the journal of another sweep"));
  }

  const CliResult resumed = runCli({"sweep", sweep, "--out", killed.string(), "--jobs", "2", "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr(std::to_string(rows) + " runs taken from the journal, " +
                                     std::to_string(kRuns - rows) + " run now"));
  const std::string csv = slurp(whole / "results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), kRuns + 1);
  EXPECT_EQ(slurp(killed / "results.csv"), csv);
  EXPECT_EQ(slurp(killed / "summary.json"), slurp(whole / "summary.json"));
  EXPECT_EQ(slurp(killed / "sweep.json"), slurp(whole / "sweep.json"));
  EXPECT_FALSE(fs::exists(journal));

  // --resume of a finished folder reruns nothing and keeps the bytes; a
  // finished folder of another sweep is refused.
  const CliResult done = runCli({"sweep", sweep, "--out", killed.string(), "--resume"});
  ASSERT_EQ(done.code, 0) << done.err;
  EXPECT_THAT(done.out, HasSubstr(std::to_string(kRuns) + " runs taken from the journal, 0 run now"));
  EXPECT_EQ(slurp(killed / "results.csv"), csv);
  const CliResult foreign = runCli({"sweep", other, "--out", killed.string()});
  EXPECT_EQ(foreign.code, 1);
  EXPECT_THAT(foreign.err, HasSubstr("holds the results of another sweep"));
  EXPECT_EQ(slurp(killed / "results.csv"), csv);
}

TEST(SweepResume, ASecondSweepIntoALockedFolderIsRefused) {
  const std::string sweep = writeSweep("resume_lock", 9);
  const fs::path dir = freshDir("locked");
  fs::create_directories(dir);
  // This process plays the running sweep: it holds the folder's lock.
  const int fd = ::open((dir / "sweep.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  for (const char* flag : {"--no-progress", "--resume"}) {
    const CliResult r = runCli({"sweep", sweep, "--out", dir.string(), flag});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(oneLine(r.err)) << r.err;
    EXPECT_THAT(r.err, HasSubstr("another sweep is running in this folder (pid 4242)"));
  }
  EXPECT_FALSE(fs::exists(dir / "sweep.journal"));
  ::close(fd);  // the lock dies with its holder: the folder is free again
  const CliResult r = runCli({"sweep", sweep, "--out", dir.string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "sweep.json"));
}

}  // namespace
