// Output faults of `fivelink sweep`, `merge` and `run`: an --out that is a
// file, lies under a file, or is read-only, and a disk that fills up during a
// sweep or a run. Each gives one "fivelink: error:" line, exit code 1, and
// leaves no half-written file and nothing that looks like finished results;
// after the disk has room again, --resume completes the sweep byte-identically.
// The read-only and full-disk cases mount a small tmpfs, so they need root
// (CAP_SYS_ADMIN); without it they are skipped, saying so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sweep/cli_process.h"

namespace {

namespace fs = std::filesystem;
using fivelink::testing::CliResult;
using fivelink::testing::runCli;
using fivelink::testing::slurp;
using ::testing::HasSubstr;

const std::string kFaultsSource = FIVELINK_TEST_SOURCE_DIR;
const std::string kSweep = kFaultsSource + "/scenarios/sweeps/baseline_small.toml";  // 6 runs
const std::string kScenario = kFaultsSource + "/scenarios/baseline_muwu_stand.toml";

void expectOneLineError(const CliResult& r, const std::string& text) {
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fivelink: error: ", 0), 0u) << r.err;
  EXPECT_THAT(r.err, HasSubstr(text));
}

/// Files left in `dir` (names), recursively.
std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) names.push_back(fs::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

/// A tmpfs of `bytes` at a fresh folder, unmounted at the end of the test.
class TmpfsMount {
 public:
  TmpfsMount(const std::string& name, size_t bytes, bool read_only = false)
      : dir_(fivelink::testing::tempPath(name)) {
    fs::create_directories(dir_);
    const std::string opts = "size=" + std::to_string(bytes) + ",mode=0755";
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, opts.c_str()) == 0;
    if (!mounted_) reason_ = std::string("cannot mount a tmpfs: ") + std::strerror(errno) + " (needs root)";
  }
  ~TmpfsMount() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& reason() const { return reason_; }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string reason_;
};

TEST(OutputFaults, OutIsAFileOrUnderAFile) {
  const fs::path file = fivelink::testing::tempPath("faults_file");
  std::ofstream(file) << "keep me\n";
  expectOneLineError(runCli({"sweep", kSweep, "--out", file.string()}), "--out names a file, not a folder");
  expectOneLineError(runCli({"run", kScenario, "--out", file.string(), "--quiet"}), "--out names a file");
  const fs::path shard = fivelink::testing::tempPath("faults_shard");
  ASSERT_EQ(runCli({"sweep", kSweep, "--out", shard.string(), "--shard", "1/1"}).code, 0);
  expectOneLineError(runCli({"merge", shard.string(), "--out", file.string()}), "--out names a file");
  EXPECT_EQ(slurp(file), "keep me\n");

  const fs::path under = file / "sub";
  expectOneLineError(runCli({"sweep", kSweep, "--out", under.string()}),
                     under.string() + ": cannot create the output folder: Not a directory");
  expectOneLineError(runCli({"run", kScenario, "--out", under.string(), "--quiet"}),
                     "cannot create the output folder");
}

TEST(OutputFaults, ReadOnlyOut) {
  TmpfsMount ro("faults_ro", 1 << 20, /*read_only=*/true);
  if (!ro.mounted()) GTEST_SKIP() << ro.reason();
  expectOneLineError(runCli({"sweep", kSweep, "--out", ro.dir().string()}),
                     ro.dir().string() + ": the output folder is not writable: Read-only file system");
  expectOneLineError(runCli({"sweep", kSweep, "--out", (ro.dir() / "new").string()}),
                     "cannot create the output folder: Read-only file system");
  expectOneLineError(runCli({"run", kScenario, "--out", ro.dir().string(), "--quiet"}),
                     "not writable: Read-only file system");
  EXPECT_TRUE(filesIn(ro.dir()).empty());
}

TEST(OutputFaults, FullDiskDuringASweepThenResume) {
  // 64 KiB of tmpfs, filled but for 3 pages: the lock file takes one, the
  // journal the next two, and a later row finds no room.
  TmpfsMount disk("faults_full", 64 << 10);
  if (!disk.mounted()) GTEST_SKIP() << disk.reason();
  const fs::path filler = disk.dir() / "filler";
  std::ofstream(filler) << std::string((64 - 12) << 10, 'x');
  const fs::path out = disk.dir() / "sweep";
  const CliResult full = runCli({"sweep", kSweep, "--out", out.string(), "--jobs", "2"});
  expectOneLineError(full, "No space left on device");
  EXPECT_THAT(full.err, HasSubstr("sweep.journal: cannot journal run"));
  // Only the lock and the journal: no results, no temporary files.
  EXPECT_EQ(filesIn(out), (std::vector<std::string>{"sweep.journal", "sweep.lock"}));

  const fs::path whole = fivelink::testing::tempPath("faults_whole");
  fs::remove_all(whole);
  ASSERT_EQ(runCli({"sweep", kSweep, "--out", whole.string()}).code, 0);
  fs::remove(filler);
  const CliResult resumed = runCli({"sweep", kSweep, "--out", out.string(), "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("runs taken from the journal"));
  EXPECT_EQ(slurp(out / "results.csv"), slurp(whole / "results.csv"));
  EXPECT_EQ(slurp(out / "summary.json"), slurp(whole / "summary.json"));
  EXPECT_EQ(filesIn(out), (std::vector<std::string>{"results.csv", "summary.json", "sweep.json"}));
}

TEST(OutputFaults, FullDiskWhileWritingTheResults) {
  // Room for the journal of all 6 runs but not for results.csv as well.
  const fs::path whole = fivelink::testing::tempPath("faults_whole2");
  fs::remove_all(whole);
  ASSERT_EQ(runCli({"sweep", kSweep, "--out", whole.string()}).code, 0);
  const size_t csv = fs::file_size(whole / "results.csv");
  const size_t pages = 1 /*lock*/ + (csv + 4096) / 4096 + 1 /*journal*/ ;
  TmpfsMount disk("faults_full2", 64 << 10);
  if (!disk.mounted()) GTEST_SKIP() << disk.reason();
  const fs::path filler = disk.dir() / "filler";
  std::ofstream(filler) << std::string((64 << 10) - pages * 4096, 'x');
  const fs::path out = disk.dir() / "sweep";
  const CliResult full = runCli({"sweep", kSweep, "--out", out.string()});
  expectOneLineError(full, "No space left on device");
  const auto left = filesIn(out);
  EXPECT_THAT(left, ::testing::Not(::testing::Contains(HasSubstr(".tmp"))));
  EXPECT_THAT(left, ::testing::Not(::testing::Contains("sweep.json")));
  fs::remove(filler);
  ASSERT_EQ(runCli({"sweep", kSweep, "--out", out.string(), "--resume"}).code, 0);
  EXPECT_EQ(slurp(out / "results.csv"), slurp(whole / "results.csv"));
}

TEST(OutputFaults, FullDiskDuringARun) {
  TmpfsMount disk("faults_full_run", 64 << 10);
  if (!disk.mounted()) GTEST_SKIP() << disk.reason();
  const fs::path out = disk.dir() / "run";
  // A previous run's summary must not survive a run that fails to write.
  fs::create_directories(out);
  std::ofstream(out / "summary.json") << "{}\n";
  std::ofstream(disk.dir() / "filler") << std::string((64 - 8) << 10, 'x');
  const CliResult full = runCli({"run", kScenario, "--out", out.string(), "--quiet", "--no-plots"});
  expectOneLineError(full, "No space left on device");
  const auto left = filesIn(out);
  EXPECT_THAT(left, ::testing::Not(::testing::Contains(HasSubstr(".tmp"))));
  EXPECT_THAT(left, ::testing::Not(::testing::Contains("summary.json")));
}

}  // namespace
