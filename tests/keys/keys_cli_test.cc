// The `fivelink` program on its own: files without keys, the path rule's
// error, rerunning scenario.resolved.toml from another folder, and an
// installed copy (cmake --install) run from a folder outside the source tree.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_io.h"
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kSource = FIVELINK_TEST_SOURCE_DIR;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fivelink-keys-tests-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

using fivelink::testing::slurp;

struct Result {
  int code = -1;
  std::string err;
};

/// Runs `BINARY ARGS` in folder `cwd` without FIVELINK_DATA_DIR; stderr captured.
Result run(const std::string& binary, const std::string& args, const fs::path& cwd) {
  static int calls = 0;
  const fs::path err = cwd / ("stderr_" + std::to_string(++calls) + ".txt");
  const std::string cmd = "cd '" + cwd.string() + "' && env -u FIVELINK_DATA_DIR '" + binary + "' " + args +
                          " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

Result fivelink(const std::string& args, const fs::path& cwd) { return run(FIVELINK_BINARY, args, cwd); }

/// Every number of a summary.json except the wall-clock ones, by JSON pointer.
std::map<std::string, double> numbers(const nlohmann::json& j, const std::string& at = "") {
  std::map<std::string, double> out;
  if (j.is_object() || j.is_array()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string key = j.is_object() ? it.key() : std::to_string(std::distance(j.begin(), it));
      if (key.rfind("wall_time", 0) == 0 || key.rfind("real_time_factor", 0) == 0) continue;  // clocks, not results
      for (const auto& [k, v] : numbers(*it, at + "/" + key)) out[k] = v;
    }
  } else if (j.is_number()) {
    out[at] = j.get<double>();
  } else if (j.is_boolean()) {
    out[at] = j.get<bool>();
  }
  return out;
}

nlohmann::json summaryOf(const fs::path& run_dir) {
  return nlohmann::json::parse(slurp(run_dir / "summary.json"));
}

TEST(KeysCli, FilesWithoutKeysStopWithOneLineNamingTheFile) {
  const fs::path dir = scratch("empty");
  int k = 0;
  for (const char* text : {"", "   \n\t\n", "# only a comment\n# and another\n"}) {
    const fs::path scenario = dir / ("empty_" + std::to_string(++k) + ".toml");
    std::ofstream(scenario) << text;
    const Result r = fivelink("run '" + scenario.string() + "' --out out --quiet --no-plots", dir);
    EXPECT_NE(r.code, 0) << text;
    EXPECT_THAT(r.err, HasSubstr("fivelink: error: " + scenario.string() + ": no keys"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));

    const fs::path sweep = dir / ("empty_sweep_" + std::to_string(k) + ".toml");
    std::ofstream(sweep) << text;
    const Result s = fivelink("sweep '" + sweep.string() + "' --out sweep_out", dir);
    EXPECT_NE(s.code, 0);
    EXPECT_THAT(s.err, HasSubstr(sweep.string() + ": no keys"));
    EXPECT_EQ(std::count(s.err.begin(), s.err.end(), '\n'), 1) << s.err;
  }
}

TEST(KeysCli, PathErrorNamesEveryPlaceTried) {
  const fs::path dir = scratch("paths");
  const fs::path scenario = dir / "missing_gait.toml";
  std::ofstream(scenario) << "[controller]\ntype = \"law40\"\n[initial]\ngait = \"gaits/none.json\"\n";
  const Result r = fivelink("run '" + scenario.string() + "' --out out --quiet --no-plots", dir);
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.err, HasSubstr(scenario.string() + ":4: key 'initial.gait'"));
  EXPECT_THAT(r.err, HasSubstr((dir / "gaits/none.json").string()));     // beside the file
  EXPECT_THAT(r.err, HasSubstr((kSource / "gaits/none.json").string()));  // the data root
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  // The same relative path is found through the data root from any folder.
  const fs::path ok = dir / "data_root_gait.toml";
  std::ofstream(ok) << "[plant]\nparams = \"dehghani\"\n[controller]\ntype = \"law40\"\n"
                       "[initial]\ngait = \"models/gaits/dehghani_step035.json\"\n[stop]\nduration = 0.05\n";
  const Result good = fivelink("run '" + ok.string() + "' --out out_ok --quiet --no-plots", dir);
  EXPECT_EQ(good.code, 0) << good.err;
}

TEST(KeysCli, AWrongDataDirIsNamed) {
  const fs::path dir = scratch("data_dir");
  std::ofstream(dir / "plain.toml") << "[stop]\nduration = 0.05\n";  // default MJCF: from the data root
  const std::string cmd = "cd '" + dir.string() + "' && FIVELINK_DATA_DIR=/nonexistent/fivelink '" +
                          FIVELINK_BINARY + "' run plain.toml --out out --quiet --no-plots 2> err.txt";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  const std::string err = slurp(dir / "err.txt");
  EXPECT_THAT(err, HasSubstr("/nonexistent/fivelink (FIVELINK_DATA_DIR, not a folder)"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(KeysCli, ResolvedFileRerunsToTheSameResultFromAnotherFolder) {
  const fs::path first = scratch("resolved_first");
  const fs::path elsewhere = scratch("resolved_elsewhere");
  const fs::path scenario = kSource / "scenarios" / "dehghani_stair20.toml";  // gait path relative
  ASSERT_EQ(fivelink("run '" + scenario.string() + "' --out run1 --quiet --no-plots", first).code, 0);
  const fs::path resolved = first / "run1" / "scenario.resolved.toml";
  ASSERT_TRUE(fs::exists(resolved));
  EXPECT_THAT(slurp(resolved), HasSubstr("gait = '" + (kSource / "models/gaits/dehghani_step035.json").string()));
  const Result r = fivelink("run '" + resolved.string() + "' --out run2 --quiet --no-plots", elsewhere);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = numbers(summaryOf(first / "run1")), b = numbers(summaryOf(elsewhere / "run2"));
  EXPECT_GT(a.size(), 20u);
  EXPECT_EQ(a, b);
  // The same resolved keys (the first line, a comment, names the file read).
  auto body = [](const std::string& text) { return text.substr(text.find('\n')); };
  EXPECT_EQ(body(slurp(resolved)), body(slurp(elsewhere / "run2" / "scenario.resolved.toml")));
}

TEST(KeysCli, InstalledProgramRunsFromAnyFolderWithoutTheSourceTree) {
  const fs::path prefix = scratch("install_prefix");
  const std::string install = std::string("'") + FIVELINK_TEST_CMAKE + "' --install '" + FIVELINK_TEST_BUILD_DIR +
                              "' --prefix '" + prefix.string() + "' > '" + (prefix / "install.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(install.c_str()), 0) << slurp(prefix / "install.log");
  const fs::path bin = prefix / "bin" / "fivelink";
  const fs::path share = prefix / "share" / "fivelink";
  ASSERT_TRUE(fs::exists(bin));
  for (const char* rel : {"models/robots/dehghani.toml", "models/gaits/dehghani_step035.json",
                          "scenarios/baseline_muwu_stand.toml", "scenarios/suite_sweeps", "scenarios/sweeps",
                          "bench/scenarios/dehghani_stand.toml", "scripts/plots.py"})
    EXPECT_TRUE(fs::exists(share / rel)) << rel;

  // A scenario in a folder of its own, naming the gait relative to the data root.
  const fs::path cwd = scratch("install_cwd");
  std::ofstream(cwd / "short.toml") << "[plant]\nrobot = \"dehghani\"\n[controller]\ntype = \"law40\"\n"
                                       "[initial]\ngait = \"models/gaits/dehghani_step035.json\"\n"
                                       "[stop]\nduration = 0.1\n";
  const Result r = run(bin.string(), "run short.toml --out out --quiet --no-plots", cwd);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(cwd / "out" / "summary.json"));
  const nlohmann::json summary = summaryOf(cwd / "out");
  EXPECT_GT(summary.value("duration_s", 0.0), 0.09);
  EXPECT_THAT(slurp(cwd / "out" / "scenario.resolved.toml"), HasSubstr(share.string() + "/models/"));
  // A suite scenario of the installed data, by its installed path.
  const Result s = run(bin.string(), "run '" + (share / "scenarios/baseline_muwu_stand.toml").string() +
                                         "' --out out2 --quiet --no-plots", cwd);
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_TRUE(fs::exists(cwd / "out2" / "summary.json"));

  // The binary does not carry the source folder. A sanitizer build does, by
  // design: UBSan and ASan keep source file names for their reports, and the
  // suppression file's path is compiled in (tests/sanitizers/).
#ifdef FIVELINK_SANITIZED_BUILD
  return;
#endif
  const std::string strings = "strings '" + bin.string() + "' | grep -c -F '" + kSource.string() + "' > '" +
                              (cwd / "strings.txt").string() + "'";
  std::system(strings.c_str());
  EXPECT_EQ(std::stoi(slurp(cwd / "strings.txt")), 0) << "the installed binary names " << kSource;
}

}  // namespace
