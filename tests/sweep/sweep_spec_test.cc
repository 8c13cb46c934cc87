// Sweep files: expansion counts and order, deterministic per-index seeds and
// parameters (independent of sharding), Monte Carlo sampling, bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sweep/temp_path.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "harness/sweep/decimal_grid.h"
#include "harness/sweep/sweep_spec.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

const std::string kBase = std::string(FIVELINK_TEST_SOURCE_DIR) + "/scenarios/baseline_muwu_stand.toml";

/// Writes `body` (after a base/name/seed header) into a temp sweep file.
std::string writeSweep(const std::string& file, const std::string& body,
                       const std::string& header = "") {
  const fs::path dir = fivelink::testing::tempPath("spec_test");
  fs::create_directories(dir);
  const fs::path path = dir / file;
  std::ofstream out(path);
  out << (header.empty() ? "base = \"" + kBase + "\"\nname = \"t\"\nseed = 7\n" : header) << body;
  return path.string();
}

double asDouble(const SweepValue& v) { return std::get<double>(v); }

TEST(SweepSpec, ListTimesGridIsRowMajorWithExactEndpoints) {
  const SweepSpec spec = loadSweep(writeSweep("grid.toml", R"(
[[axis]]
key = "plant.scale.torso_mass"
values = [0.9, 1.0, 1.1]
[[axis]]
key = "plant.friction"
grid = { from = 0.3, to = 1.0, count = 8 }
)"));
  ASSERT_EQ(spec.gridSize(), 24);
  ASSERT_EQ(spec.runCount(), 24);
  EXPECT_EQ(spec.paramKeys(), (std::vector<std::string>{"plant.scale.torso_mass", "plant.friction"}));
  // Last axis fastest.
  EXPECT_EQ(asDouble(expandRun(spec, 0).values[0]), 0.9);
  EXPECT_EQ(asDouble(expandRun(spec, 0).values[1]), 0.3);
  EXPECT_EQ(asDouble(expandRun(spec, 7).values[1]), 1.0);  // endpoint exact, not 0.3 + 7·0.1
  EXPECT_EQ(asDouble(expandRun(spec, 8).values[0]), 1.0);
  EXPECT_EQ(asDouble(expandRun(spec, 8).values[1]), 0.3);
  EXPECT_EQ(asDouble(expandRun(spec, 23).values[0]), 1.1);
  // Interior points are the decimals: 0.3 + 3·0.1 is 0.6, not 0.6000000000000001.
  EXPECT_EQ(asDouble(expandRun(spec, 3).values[1]), 0.6);
  EXPECT_THROW(expandRun(spec, 24), std::out_of_range);
  EXPECT_THROW(expandRun(spec, -1), std::out_of_range);
}

TEST(SweepSpec, ListsKeepTheirTomlTypes) {
  const SweepSpec spec = loadSweep(writeSweep("types.toml", R"(
[[axis]]
key = "plant.contact"
values = ["rigid", "soft"]
[[axis]]
key = "stop.non_foot_contact"
values = [true, false]
[[axis]]
key = "record.trace_every"
values = [5, 10]
)"));
  EXPECT_EQ(spec.runCount(), 8);
  const SweepRun r = expandRun(spec, 5);  // (1, 0, 1)
  EXPECT_EQ(std::get<std::string>(r.values[0]), "soft");
  EXPECT_EQ(std::get<bool>(r.values[1]), true);
  EXPECT_EQ(std::get<int64_t>(r.values[2]), 10);
  EXPECT_EQ(formatValue(r.values[1]), "true");
  EXPECT_EQ(formatValue(r.values[2]), "10");
  EXPECT_NO_THROW(validateSweepValues(spec));
  const Scenario s = runScenarioOf(spec, r);
  EXPECT_EQ(s.plant.contact, "soft");
  EXPECT_EQ(s.record.trace_every, 10);
}

TEST(SweepSpec, MonteCarloCountTimesGridWithSeedsFromTheIndexOnly) {
  const SweepSpec spec = loadSweep(writeSweep("mc.toml", R"(
[[axis]]
key = "plant.friction"
values = [0.5, 1.0]
[montecarlo]
count = 50
[[montecarlo.param]]
key = "controller.mismatch.torso_inertia"
dist = "uniform"
low = 0.6
high = 1.4
[[montecarlo.param]]
key = "plant.scale.torso_mass"
dist = "normal"
mean = 1.0
stddev = 0.3
low = 0.8
high = 1.2
)"));
  ASSERT_EQ(spec.runCount(), 100);
  std::set<uint64_t> seeds;
  for (int64_t i = 0; i < spec.runCount(); ++i) {
    const SweepRun r = expandRun(spec, i);
    EXPECT_EQ(r.seed, runSeed(7, i));
    seeds.insert(r.seed);
    EXPECT_EQ(asDouble(r.values[0]), i < 50 ? 0.5 : 1.0);  // sample index fastest
    EXPECT_GE(asDouble(r.values[1]), 0.6);
    EXPECT_LT(asDouble(r.values[1]), 1.4);
    EXPECT_GE(asDouble(r.values[2]), 0.8);  // clipped normal
    EXPECT_LE(asDouble(r.values[2]), 1.2);
  }
  EXPECT_EQ(seeds.size(), 100u);  // splitmix64 is a bijection: distinct seeds
  // The clip is active: σ = 0.3 puts ~50 % of the mass outside ±0.2.
  int clipped = 0;
  for (int64_t i = 0; i < 100; ++i) {
    const double v = asDouble(expandRun(spec, i).values[2]);
    clipped += v == 0.8 || v == 1.2;
  }
  EXPECT_GT(clipped, 20);

  // Same parameters for an index whether expanded alone, in order, or per shard.
  for (const ShardSpec shard : {ShardSpec{1, 3}, ShardSpec{2, 3}, ShardSpec{3, 3}}) {
    for (int64_t i : shardIndices(spec, shard)) {
      EXPECT_TRUE(shard.contains(i));
      const SweepRun a = expandRun(spec, i), b = expandRun(spec, i);
      EXPECT_EQ(a.values, b.values);
      EXPECT_EQ(a.seed, b.seed);
    }
  }
  // Shards partition the indices.
  std::vector<int> hits(100, 0);
  for (int k = 1; k <= 3; ++k)
    for (int64_t i : shardIndices(spec, ShardSpec{k, 3})) ++hits[static_cast<size_t>(i)];
  for (int h : hits) EXPECT_EQ(h, 1);

  // Another sweep seed changes the samples, not the grid.
  SweepSpec other = spec;
  other.seed = 8;
  EXPECT_NE(asDouble(expandRun(other, 3).values[1]), asDouble(expandRun(spec, 3).values[1]));
  EXPECT_EQ(asDouble(expandRun(other, 3).values[0]), asDouble(expandRun(spec, 3).values[0]));
}

TEST(SweepSpec, MonteCarloMomentsMatchTheDistributions) {
  const SweepSpec spec = loadSweep(writeSweep("moments.toml", R"(
[montecarlo]
count = 4000
[[montecarlo.param]]
key = "plant.friction"
dist = "uniform"
low = 0.2
high = 1.0
[[montecarlo.param]]
key = "plant.scale.torso_mass"
dist = "normal"
mean = 1.0
stddev = 0.1
)"));
  ASSERT_EQ(spec.runCount(), 4000);
  double su = 0, sn = 0, sn2 = 0;
  for (int64_t i = 0; i < 4000; ++i) {
    const SweepRun r = expandRun(spec, i);
    su += asDouble(r.values[0]);
    sn += asDouble(r.values[1]);
    sn2 += std::pow(asDouble(r.values[1]) - 1.0, 2);
  }
  // 5 standard errors: uniform mean 0.6 ± 5·0.231/√4000 = 0.018; normal mean
  // 1 ± 5·0.1/√4000 = 0.008; its stddev 0.1 ± 5·0.1/√8000 = 0.0056.
  EXPECT_NEAR(su / 4000, 0.6, 0.018);
  EXPECT_NEAR(sn / 4000, 1.0, 0.008);
  EXPECT_NEAR(std::sqrt(sn2 / 4000), 0.1, 0.0056);
}

TEST(SweepSpec, SeedsAreAFixedFunction) {
  // Pinned values: a change here breaks reproducibility of every past sweep.
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(runSeed(12345, 0), splitmix64(12345ULL ^ splitmix64(1)));
  EXPECT_NE(runSeed(12345, 0), runSeed(12345, 1));
  EXPECT_NE(runSeed(12345, 0), runSeed(12346, 0));
}

TEST(SweepSpec, SetOverridesTheBaseAndChangesTheHash) {
  const SweepSpec a = loadSweep(writeSweep("set_a.toml", R"(
[set]
stop.duration = 0.2
[[axis]]
key = "plant.friction"
values = [0.5]
)"));
  const SweepSpec b = loadSweep(writeSweep("set_b.toml", R"(
[set]
stop.duration = 0.3
[[axis]]
key = "plant.friction"
values = [0.5]
)"));
  EXPECT_EQ(a.set_keys, std::vector<std::string>{"stop.duration"});
  EXPECT_EQ(runScenarioOf(a, expandRun(a, 0)).stop.duration, 0.2);
  EXPECT_EQ(runScenarioOf(a, expandRun(a, 0)).plant.friction.value(), 0.5);
  EXPECT_NE(a.hash, b.hash);
  EXPECT_EQ(a.hash, loadSweep(writeSweep("set_a2.toml", R"(
# same content, other comments
[set]
stop.duration = 0.2
[[axis]]
key = "plant.friction"
values = [0.5]
)")).hash);
}

TEST(SweepSpec, ExampleSweepFilesLoad) {
  int files = 0;
  for (const char* dir : {"/scenarios/sweeps", "/scenarios/suite_sweeps"}) {
    const fs::path root = std::string(FIVELINK_TEST_SOURCE_DIR) + dir;
    if (!fs::is_directory(root)) continue;
    for (const auto& entry : fs::directory_iterator(root)) {
      if (entry.path().extension() != ".toml") continue;
      SCOPED_TRACE(entry.path().string());
      ++files;
      const SweepSpec spec = loadSweep(entry.path().string());
      EXPECT_GT(spec.runCount(), 0);
      EXPECT_NO_THROW(validateSweepValues(spec));
    }
  }
  EXPECT_GE(files, 2);  // at least scenarios/sweeps/baseline_small.toml and muwu_mismatch_mc.toml
}

/// The error message of loading (and validating) a sweep body.
std::string errorOf(const std::string& body, const std::string& header = "") {
  try {
    const SweepSpec spec = loadSweep(writeSweep("bad.toml", body, header));
    validateSweepValues(spec);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepSpec, BadFilesNameTheFileTheKeyAndTheValue) {
  using ::testing::HasSubstr;
  // Unknown key of the sweep file itself.
  EXPECT_THAT(errorOf("sede = 3\n"), HasSubstr("bad.toml:4: unknown key 'sede'"));
  EXPECT_THAT(errorOf("[[axis]]\nkey = \"plant.friction\"\nvalues = [1.0]\nstep = 2\n"),
              HasSubstr("unknown key 'axis[0].step'"));
  // Unknown scenario key: named at the line of the axis key in the sweep file.
  EXPECT_THAT(errorOf("[[axis]]\nkey = \"plant.frobnicate\"\nvalues = [1.0]\n"),
              HasSubstr("bad.toml:5: unknown scenario key 'plant.frobnicate'"));
  EXPECT_THAT(errorOf("[montecarlo]\ncount = 3\n[[montecarlo.param]]\nkey = \"plant.frikshun\"\n"
                      "dist = \"uniform\"\nlow = 0.1\nhigh = 1.0\n"),
              HasSubstr("bad.toml:7: unknown scenario key 'plant.frikshun'"));
  // Out-of-range value (friction is [0, 5]).
  const std::string range = errorOf("[[axis]]\nkey = \"plant.friction\"\nvalues = [0.5, 7.5]\n");
  EXPECT_THAT(range, HasSubstr("axis 'plant.friction' value 7.5 is invalid"));
  EXPECT_THAT(range, HasSubstr("plant.friction"));
  // Bad distribution.
  EXPECT_THAT(errorOf("[montecarlo]\ncount = 3\n[[montecarlo.param]]\nkey = \"plant.friction\"\n"
                      "dist = \"cauchy\"\nlow = 0.1\nhigh = 1.0\n"),
              HasSubstr("bad.toml:8: key 'montecarlo.param[0].dist' = \"cauchy\" is not one of: uniform, normal"));
  EXPECT_THAT(errorOf("[montecarlo]\ncount = 3\n[[montecarlo.param]]\nkey = \"plant.friction\"\n"
                      "dist = \"uniform\"\nlow = 1.0\nhigh = 0.5\n"),
              HasSubstr("high' must be >= low"));
  EXPECT_THAT(errorOf("[montecarlo]\ncount = 3\n[[montecarlo.param]]\nkey = \"plant.friction\"\n"
                      "dist = \"normal\"\nmean = 1.0\nstddev = 0.1\nlow = 0.5\n"),
              HasSubstr("needs both 'low' and 'high'"));
  EXPECT_THAT(errorOf("[montecarlo]\ncount = 0\n[[montecarlo.param]]\nkey = \"plant.friction\"\n"
                      "dist = \"uniform\"\nlow = 0.1\nhigh = 1.0\n"),
              HasSubstr("'montecarlo.count' = 0 is outside [1, "));
  // Grid mistakes.
  EXPECT_THAT(errorOf("[[axis]]\nkey = \"plant.friction\"\ngrid = {from = 0.1, to = 1.0, count = 0}\n"),
              HasSubstr("'axis[0].grid.count' = 0 is outside [1, 100000]"));
  EXPECT_THAT(errorOf("[[axis]]\nkey = \"plant.friction\"\nvalues = [1.0]\ngrid = {from = 0.1, to = 1.0, count = 2}\n"),
              HasSubstr("exactly one of 'values'"));
  EXPECT_THAT(errorOf("[[axis]]\nkey = \"plant.friction\"\nvalues = []\n"), HasSubstr("list of 1 to"));
  EXPECT_THAT(errorOf("[[axis]]\nkey = \"plant..friction\"\nvalues = [1.0]\n"),
              HasSubstr("not a dotted scenario key"));
  // The same key twice.
  EXPECT_THAT(errorOf("[[axis]]\nkey = \"plant.friction\"\nvalues = [1.0]\n"
                      "[[axis]]\nkey = \"plant.friction\"\nvalues = [0.5]\n"),
              HasSubstr("key 'plant.friction' is swept twice"));
  // Header mistakes: missing seed, bad name, missing base file, TOML syntax.
  // seed is needed only where something is random: with [montecarlo].
  EXPECT_THAT(errorOf("[montecarlo]\ncount = 2\n[[montecarlo.param]]\nkey = \"plant.friction\"\ndist = \"uniform\"\n"
                      "low = 0.5\nhigh = 1.0\n",
                      "base = \"" + kBase + "\"\nname = \"t\"\n"),
              HasSubstr("missing key 'seed'"));
  EXPECT_EQ(errorOf("[[axis]]\nkey = \"plant.friction\"\nvalues = [0.5, 1.0]\n", "base = \"" + kBase + "\"\nname = \"t\"\n"),
            "(no error)");
  EXPECT_THAT(errorOf("", "base = \"" + kBase + "\"\nname = \"a b\"\nseed = 1\n"),
              HasSubstr("must match [A-Za-z0-9_-]+"));
  EXPECT_THAT(errorOf("", "base = \"nowhere.toml\"\nseed = 1\n"), HasSubstr("no such scenario file"));
  EXPECT_THAT(errorOf("[[axis]\n"), HasSubstr("bad.toml:4:"));
}

TEST(SweepSpec, GridValuesAreTheWrittenDecimals) {
  const SweepSpec spec = loadSweep(writeSweep("decimals.toml", R"(
[[axis]]
key = "plant.step.height"
grid = { from = -0.04, to = 0.04, count = 5 }
[[axis]]
key = "plant.friction"
grid = { from = 0.1, to = 0.9, count = 9 }
)"));
  std::vector<std::string> heights, frictions;
  for (const auto& v : spec.axes[0].values) heights.push_back(formatValue(v));
  for (const auto& v : spec.axes[1].values) frictions.push_back(formatValue(v));
  EXPECT_EQ(heights, (std::vector<std::string>{"-0.04", "-0.02", "0", "0.02", "0.04"}));
  EXPECT_EQ(frictions, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9"}));
  EXPECT_EQ(asDouble(spec.axes[0].values[1]), -0.02);  // the value used, not only its text
  EXPECT_EQ(asDouble(spec.axes[0].values[3]), 0.02);
}

TEST(SweepSpec, DecimalGridRule) {
  // The step 0.0125 needs 4 decimals (2 more than from/to).
  EXPECT_EQ(decimalGrid(0.0, 0.05, 5), (std::vector<double>{0.0, 0.0125, 0.025, 0.0375, 0.05}));
  // Integers stay integers.
  EXPECT_EQ(decimalGrid(1, 9, 5), (std::vector<double>{1, 3, 5, 7, 9}));
  // A step that is no short decimal (1/3) keeps the linspace, endpoints exact.
  const std::vector<double> thirds = decimalGrid(0.0, 1.0, 4);
  ASSERT_EQ(thirds.size(), 4u);
  EXPECT_EQ(thirds.front(), 0.0);
  EXPECT_EQ(thirds.back(), 1.0);
  EXPECT_DOUBLE_EQ(thirds[1], 1.0 / 3.0);
  EXPECT_EQ(decimalGrid(0.25, 7.0, 1), std::vector<double>{0.25});
  EXPECT_EQ(decimalsOf(-0.04), 2);
  EXPECT_EQ(decimalsOf(3.0), 0);
}

TEST(SweepSpec, SetKeyErrorsNameTheSweepFileAndLine) {
  using ::testing::HasSubstr;
  using ::testing::Not;
  const std::string typo = errorOf("[set]\nstop.duration = 0.5\nplant.frction = 0.5\n");
  EXPECT_THAT(typo, HasSubstr("bad.toml:6: unknown scenario key 'plant.frction'"));
  EXPECT_THAT(typo, Not(HasSubstr("baseline_muwu_stand")));  // not blamed on the base file
  EXPECT_THAT(errorOf("[set]\nplant.step.height = 0.5\n"),
              HasSubstr("bad.toml:5: key 'plant.step.height' = 0.5 is outside [-0.1, 0.1] m"));
  EXPECT_THAT(errorOf("[set]\nstop.duration = \"long\"\n"),
              HasSubstr("bad.toml:5: key 'stop.duration' must be a number (s)"));
  EXPECT_THAT(errorOf("[set.plant]\nstep = 3\n"), HasSubstr("bad.toml:5: unknown scenario key 'plant.step'"));
  // Keys inside controller.options are the controller factory's: accepted here.
  EXPECT_EQ(errorOf("[set]\ncontroller.options.kind = \"equivalent\"\n"), "(no error)");
}

TEST(SweepSpec, FilesWithoutKeysAreErrors) {
  using ::testing::HasSubstr;
  const fs::path dir = fivelink::testing::tempPath("spec_test");
  fs::create_directories(dir);
  for (const char* text : {"", "  \n\t\n", "# only a comment\n\n# another\n"}) {
    const fs::path path = dir / "empty_sweep.toml";
    std::ofstream(path) << text;
    try {
      loadSweep(path.string());
      ADD_FAILURE() << "no error for '" << text << "'";
    } catch (const SweepError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path.string() + ": no keys"));
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
  // An empty base scenario is named too.
  const fs::path base = dir / "empty_base.toml";
  std::ofstream(base) << "# nothing\n";
  EXPECT_THAT(errorOf("", "base = \"" + base.string() + "\"\nseed = 1\n"),
              HasSubstr(base.string() + ": no keys"));
}

TEST(SweepSpec, BaseFollowsThePathRuleAndListsEveryPlaceTried) {
  using ::testing::HasSubstr;
  const std::string msg = errorOf("", "base = \"scenarios/nowhere.toml\"\nseed = 1\n");
  const fs::path dir = fivelink::testing::tempPath("spec_test");
  EXPECT_THAT(msg, HasSubstr("bad.toml:1: key 'base'"));
  EXPECT_THAT(msg, HasSubstr((dir / "scenarios/nowhere.toml").string()));  // beside the sweep file
  EXPECT_THAT(msg, HasSubstr(std::string(FIVELINK_TEST_SOURCE_DIR) + "/scenarios/nowhere.toml"));  // data root
  // Found through the data root (the build tree's source folder) from a sweep file elsewhere.
  const SweepSpec spec = loadSweep(writeSweep("data_root_base.toml", "", "base = \"scenarios/baseline_muwu_stand.toml\"\nseed = 1\n"));
  EXPECT_EQ(spec.base_path, kBase);
}

TEST(SweepSpec, ShardSpecs) {
  const ShardSpec s = ShardSpec::parse("2/3");
  EXPECT_EQ(s.k, 2);
  EXPECT_EQ(s.n, 3);
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(4));
  EXPECT_FALSE(s.contains(2));
  EXPECT_EQ(s.str(), "2/3");
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "1/2x", "", "2", "-1/2", "1/200000"}) {
    SCOPED_TRACE(bad);
    try {
      ShardSpec::parse(bad);
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("expected K/N with 1 <= K <= N"));
    }
  }
}

}  // namespace
}  // namespace fivelink::harness
