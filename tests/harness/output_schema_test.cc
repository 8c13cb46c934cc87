// schema.json describes every key a real summary.json holds and every
// column of a real trace.csv, for a walking, a double-support and a posture
// run (the three controller families), so the names that plots and sweeps
// read are checked against what the harness writes.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "harness/output/output_schema.h"
#include "harness_fixture.h"

namespace fivelink::harness::test {
namespace {

/// Every path of `j` that no schema entry covers: an entry covers its key
/// and the subtree below it; array elements are "[]".
void uncovered(const nlohmann::json& j, const std::string& path, const std::set<std::string>& described,
               std::vector<std::string>& out) {
  if (!path.empty() && described.count(path)) return;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      uncovered(it.value(), path.empty() ? it.key() : path + "." + it.key(), described, out);
  } else if (j.is_array() && !j.empty() && (j.front().is_object() || j.front().is_array())) {
    for (const auto& e : j) uncovered(e, path + "[]", described, out);
  } else if (j.is_array() && j.empty()) {
    // An empty list of records is described by its elements' entries.
    const auto it = described.lower_bound(path + "[]");
    if (it == described.end() || it->rfind(path + "[]", 0) != 0) out.push_back(path);
  } else {
    out.push_back(path);
  }
}

std::set<std::string> describedKeys() {
  std::set<std::string> keys;
  for (const SummaryKey& k : summaryKeys()) keys.insert(k.key);
  return keys;
}

std::string firstLine(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  return line;
}

class SchemaCoversOutputs : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(SchemaCoversOutputs, EverySummaryKeyAndTraceColumnIsDescribed) {
  const auto [file, overrides] = GetParam();
  const Scenario s = loadWithOverrides(sourcePath(file), overrides);
  const fs::path dir = scratchDir(std::string("schema_") + s.name);
  RunOptions o;
  o.out_dir = dir.string();
  o.plots = false;
  o.quiet = true;
  runScenario(s, o);
  nlohmann::json summary, schema;
  std::ifstream(dir / "summary.json") >> summary;
  std::ifstream(dir / "schema.json") >> schema;
  std::vector<std::string> missing;
  uncovered(summary, "", describedKeys(), missing);
  EXPECT_TRUE(missing.empty()) << s.name << ": summary.json keys without a schema entry: "
                               << ::testing::PrintToString(missing);
  // The schema's trace list is exactly trace.csv's header, in order, each
  // with a unit and a quantity.
  std::string header;
  for (const auto& c : schema["trace"]) {
    header += (header.empty() ? "" : ",") + c["column"].get<std::string>();
    EXPECT_TRUE(c.contains("unit") && c.contains("quantity") && !c["quantity"].get<std::string>().empty())
        << c.dump();
  }
  EXPECT_EQ(header, firstLine(dir / "trace.csv"));
}

INSTANTIATE_TEST_SUITE_P(
    Controllers, SchemaCoversOutputs,
    ::testing::Values(std::make_pair("scenarios/dehghani_stair20.toml",
                                     "stop.max_steps = 4\ncontroller.options.analytic_steps = 4\n"),
                      std::make_pair("scenarios/muwu_dsp_nominal.toml", "stop.duration = 0.02\n"),
                      std::make_pair("scenarios/baseline_muwu_stand.toml", "stop.duration = 0.02\n")));

TEST(OutputSchema, EveryDescribedKeyHasAMeaning) {
  for (const SummaryKey& k : summaryKeys()) EXPECT_FALSE(k.meaning.empty()) << k.key;
}

}  // namespace
}  // namespace fivelink::harness::test
