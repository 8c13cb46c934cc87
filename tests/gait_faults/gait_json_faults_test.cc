// A gait JSON with NaN (as Python's json.dump writes a non-finite float), or
// with the wrong number of coefficients, is refused by every command that
// reads it: exit code 1, exactly one "fivelink: error: gait file FILE: key
// ..." line on stderr, and no output folder.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "fivelink_stderr.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSource = FIVELINK_TEST_SOURCE_DIR;

nlohmann::json committedGait() {
  std::ifstream in(kSource + "/models/gaits/dehghani_step035.json");
  return nlohmann::json::parse(in);
}

using fivelink::testing::fivelinkStderr;
using fivelink::testing::scratchText;

/// A scenario that walks the committed nominal scenario on `gait`.
fs::path scenarioOn(const fs::path& gait, const std::string& tag) {
  std::ifstream in(kSource + "/scenarios/dehghani_nominal.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "gait = \"models/gaits/dehghani_step035.json\"";
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "dehghani_nominal.toml no longer names its gait";
  if (at != std::string::npos) text.replace(at, from.size(), "gait = \"" + gait.string() + "\"");
  return scratchText("gait_faults_" + tag + ".toml", text);
}

/// Exit 1, one line "fivelink: error: gait file FILE: ..." containing `what`;
/// `fivelink run` on it writes no output folder.
void expectRefused(const fs::path& gait, const std::string& what, const std::string& tag) {
  const auto analyze = fivelinkStderr("gait analyze '" + gait.string() + "'", tag + "_analyze");
  EXPECT_EQ(analyze.code, 1) << analyze.err;
  EXPECT_THAT(analyze.err, StartsWith("fivelink: error: gait file " + gait.string() + ": "));
  EXPECT_THAT(analyze.err, HasSubstr(what));
  EXPECT_EQ(std::count(analyze.err.begin(), analyze.err.end(), '\n'), 1) << analyze.err;

  const fs::path out = fivelink::testing::tempPath("gait_faults_" + tag + "_out");
  fs::remove_all(out);
  const auto run = fivelinkStderr("run '" + scenarioOn(gait, tag).string() + "' --out '" + out.string() + "' --quiet", tag + "_run");
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_THAT(run.err, StartsWith("fivelink: error: gait file " + gait.string() + ": "));
  EXPECT_THAT(run.err, HasSubstr(what));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(out)) << "a refused gait left an output folder " << out;
}

TEST(GaitJsonFaults, NanCoefficientIsRefused) {
  std::string text = committedGait().dump(2);
  // The first coefficient a_00 written as Python writes float('nan').
  const auto rows = text.find("\"coefficients\"");
  ASSERT_NE(rows, std::string::npos);
  const auto first = text.find_first_of("-0123456789", text.find('[', text.find('[', rows) + 1));
  const auto end = text.find_first_of(",\n]", first);
  text.replace(first, end - first, "NaN");
  expectRefused(scratchText("gait_faults_nan.json", text), "NaN and Infinity are not JSON numbers", "nan");
}

TEST(GaitJsonFaults, NanSdot0IsRefused) {
  nlohmann::json g = committedGait();
  std::string text = g.dump(2);
  const std::string from = "\"sdot0\": " + g["sdot0"].dump();
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"sdot0\": NaN");
  expectRefused(scratchText("gait_faults_nan_sdot0.json", text), "NaN and Infinity are not JSON numbers", "nan_sdot0");
}

TEST(GaitJsonFaults, OverflowingNumberIsRefused) {
  nlohmann::json g = committedGait();
  std::string text = g.dump(2);
  const std::string from = "\"mu\": " + g["mu"].dump();
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"mu\": 1e999");
  expectRefused(scratchText("gait_faults_overflow.json", text), "number overflow", "overflow");
}

TEST(GaitJsonFaults, FourCoefficientRowsAreRefused) {
  nlohmann::json g = committedGait();
  g["coefficients"].erase(4);
  expectRefused(scratchText("gait_faults_rows.json", g.dump(2)),
                "key 'coefficients': has 4 rows, must be an array of 5 arrays", "rows");
}

TEST(GaitJsonFaults, SevenCoefficientsInARowAreRefused) {
  nlohmann::json g = committedGait();
  g["coefficients"][2].push_back(0.0);
  expectRefused(scratchText("gait_faults_cols.json", g.dump(2)),
                "key 'coefficients[2]': has 7 numbers, must be an array of 6 numbers", "cols");
}

TEST(GaitJsonFaults, NonNumericSdot0IsRefused) {
  nlohmann::json g = committedGait();
  g["sdot0"] = "fast";
  expectRefused(scratchText("gait_faults_sdot0.json", g.dump(2)), "key 'sdot0': must be a number", "sdot0");
}

}  // namespace
