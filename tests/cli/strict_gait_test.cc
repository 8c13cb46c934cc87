// `fivelink run` on a gait that fails its analysis on the plant's model
// (gait/timescale/gait_analysis.h gaitFailures, as `gait analyze` prints them): one
// warning line and the run goes ahead; with --strict the run is refused as
// bad input (exit code 1, docs/cli.md) before any output is written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/cli_run.h"

namespace {

namespace fs = std::filesystem;
using fivelink::testing::cliScratch;
using fivelink::testing::fivelinkIn;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kStrictGaitSource = FIVELINK_TEST_SOURCE_DIR;

/// The committed law (40) gait with μ_s = 0.05 written into it: the orbit
/// needs more (max |F_t|/F_n about 0.3), so its analysis fails (eq. 30),
/// while the plant's own ground (plant.friction) is unchanged.
fs::path writeLowFrictionGait(const fs::path& dir) {
  std::ifstream in(kStrictGaitSource + "/models/gaits/dehghani_step035.json");
  nlohmann::json g = nlohmann::json::parse(in);
  g["mu"] = 0.05;
  g["robot"]["file"] = kStrictGaitSource + "/models/robots/dehghani.toml";
  const fs::path path = dir / "low_mu.json";
  std::ofstream(path) << g.dump(1);
  return path;
}

fs::path writeScenario(const fs::path& dir, const fs::path& gait) {
  std::ifstream in(kStrictGaitSource + "/scenarios/dehghani_nominal.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "gait = \"models/gaits/dehghani_step035.json\"";
  text.replace(text.find(from), from.size(), "gait = \"" + gait.string() + "\"");
  text += "\n";
  const fs::path path = dir / "low_mu.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(StrictGait, AFailingGaitRunsWithOneWarningLineAndStrictRefusesIt) {
  const fs::path cwd = cliScratch("strict_gait");
  const fs::path s = writeScenario(cwd, writeLowFrictionGait(cwd));
  const std::string keys = " --no-plots --quiet";
  const auto warned = fivelinkIn(cwd, "run '" + s.string() + "' --out warned" + keys);
  EXPECT_EQ(warned.code, 0) << warned.err;
  EXPECT_THAT(warned.err, HasSubstr("fivelink: warning: "));
  EXPECT_THAT(warned.err, HasSubstr("the gait fails its analysis on the plant's model: "));
  EXPECT_THAT(warned.err, HasSubstr("slip: max |Ft|/Fn"));
  // One line for the failures.
  size_t lines = 0;
  for (size_t at = warned.err.find("fails its analysis"); at != std::string::npos;
       at = warned.err.find("fails its analysis", at + 1))
    ++lines;
  EXPECT_EQ(lines, 1u) << warned.err;
  EXPECT_TRUE(fs::exists(cwd / "warned" / "summary.json"));

  const auto refused = fivelinkIn(cwd, "run '" + s.string() + "' --out refused --strict" + keys);
  EXPECT_EQ(refused.code, 1) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("fivelink: error: "));
  EXPECT_THAT(refused.err, HasSubstr("refused by --strict"));
  EXPECT_FALSE(fs::exists(cwd / "refused"));

  // The committed gait passes its analysis: --strict runs it, without a failure warning.
  const auto ok = fivelinkIn(cwd, "run '" + kStrictGaitSource + "/scenarios/dehghani_nominal.toml' --out ok --strict" + keys +
                                      " 2>&1");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_THAT(ok.err, Not(HasSubstr("fails its analysis")));
}

}  // namespace
