// The user's own observer of peak_hip_observer.cc in a sweep: results.csv
// gets a column for each of its numeric leaves, named as every other metric
// column is (the dotted path below "metrics"), and each row's cells are the
// leaves of a single run of the same point. Sweeps write no per-run
// summary.json, so that run is made here with runScenario.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "harness/harness_fixture.h"
#include "harness/sweep/sweep.h"

namespace fivelink::harness::test {
namespace {

const std::string kBlock = "peak_hip_height";

std::string slurpText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The leaf of `metrics` at a results.csv column name ("a.b.c"), or null.
nlohmann::json leafAt(const nlohmann::json& metrics, const std::string& column) {
  const nlohmann::json* at = &metrics;
  std::stringstream path(column);
  for (std::string part; std::getline(path, part, '.');) {
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
  }
  return *at;
}

/// A leaf as results.csv prints it (sweep_results.h: %.17g, integers as
/// integers, booleans as 0/1).
std::string cellOf(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return v.dump();
  if (v.is_number_float()) return formatDouble(v.get<double>());
  return "<not a number: " + v.dump() + ">";
}

// Three short walks (two steps each) at three PD gains, so that the peaks
// differ from row to row. The engine is deterministic and a sweep's run is
// runScenario of the same scenario without outputs, and summary.json prints
// doubles so that they read back exactly: the cells must equal the single
// runs' leaves to the last digit, every metric column, not only the block's.
TEST(UserObserverSweep, ResultsCsvHasTheBlocksLeavesAsColumnsEqualToASingleRunOfEachPoint) {
  const fs::path dir = scratchDir("user_observer_sweep");
  const std::string file = writeScenarioFile("user_observer_sweep.toml",
                                             "base = \"" + sourcePath("scenarios/dehghani_pd_walk.toml") +
                                                 "\"\nname = \"user_observer_sweep\"\nseed = 7\n"
                                                 "[set]\nstop.max_steps = 2\n"
                                                 "[[axis]]\nkey = \"controller.options.kp\"\n"
                                                 "values = [300.0, 400.0, 500.0]\n");
  const SweepSpec spec = loadSweep(file);
  SweepOptions options;
  options.out_dir = (dir / "sweep").string();
  options.jobs = 2;
  options.progress = false;
  const SweepOutcome outcome = runSweep(spec, options);
  ASSERT_EQ(outcome.runs, 3);

  const std::vector<std::vector<std::string>> csv = parseCsv(slurpText(dir / "sweep" / "results.csv"), "results.csv");
  ASSERT_EQ(csv.size(), 4u);
  const std::vector<std::string>& header = csv[0];
  const std::vector<std::string> fixed = fixedColumns(spec.paramKeys());
  ASSERT_GT(header.size(), fixed.size());
  ASSERT_TRUE(std::equal(fixed.begin(), fixed.end(), header.begin()));
  std::vector<std::string> block_columns;
  for (const std::string& c : header)
    if (c.rfind(kBlock + ".", 0) == 0) block_columns.push_back(c);
  EXPECT_THAT(block_columns, ::testing::ElementsAre(kBlock + ".max_m", kBlock + ".steps_seen", kBlock + ".t_s",
                                                    kBlock + ".touchdowns"));

  std::set<std::string> peaks;
  for (size_t r = 1; r < csv.size(); ++r) {
    const std::vector<std::string>& row = csv[r];
    ASSERT_EQ(row.size(), header.size());
    std::map<std::string, std::string> cell;
    for (size_t c = 0; c < header.size(); ++c) cell[header[c]] = row[c];
    ASSERT_EQ(cell.at("status"), "completed") << cell.at("error");
    const int64_t index = std::stoll(cell.at("index"));
    const fs::path run_dir = dir / ("run_" + std::to_string(index));
    RunOptions o;
    o.out_dir = run_dir.string();
    o.plots = false;
    o.quiet = true;
    const RunResult single = runScenario(runScenarioOf(spec, expandRun(spec, index)), o);
    nlohmann::json summary;
    std::ifstream(run_dir / "summary.json") >> summary;
    const nlohmann::json& metrics = summary.at("metrics");
    ASSERT_TRUE(metrics.contains(kBlock)) << "index " << index;
    for (size_t c = fixed.size(); c < header.size(); ++c) {
      const std::string& column = header[c];
      const nlohmann::json leaf = leafAt(metrics, column);
      if (leaf.is_null()) {
        EXPECT_EQ(cell[column], "") << "index " << index << ": " << column << " has no leaf in summary.json";
        continue;
      }
      EXPECT_EQ(cell[column], cellOf(leaf)) << "index " << index << ": " << column;
    }
    // The block's own counts against the run's: touchdowns are the steps.
    EXPECT_EQ(cell.at(kBlock + ".touchdowns"), cell.at("steps"));
    EXPECT_EQ(cell.at(kBlock + ".steps_seen"), std::to_string(single.engine_steps));
    peaks.insert(cell.at(kBlock + ".max_m"));
  }
  EXPECT_EQ(peaks.size(), 3u) << "the gains should give three different peaks";
}

}  // namespace
}  // namespace fivelink::harness::test
