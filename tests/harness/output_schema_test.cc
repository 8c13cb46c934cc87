// schema.json describes every key a real summary.json holds and every
// column of a real trace.csv, for a walking, a double-support and a posture
// run (the three controller families) and for walks with an entry of every
// built-in disturbance kind, so the names that plots and sweeps read are
// checked against what the harness writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "disturbance/disturbance_fixture.h"
#include "harness/config/disturbance_kind.h"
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

// Three short walks (0.1 s) hold an entry of every built-in kind between
// them: the terrain kinds apart (boxes and a tilted plane do not mix), far
// enough ahead not to change the start; the push and the tight torque limit
// act within the run, so their leaves carry measured values.
const char* const kDisturbedWalks[] = {
    "[[disturbance]]\nkind = \"push\"\nname = \"shove\"\nmagnitude = 40.0\nstart = 0.02\nduration = 0.02\n"
    "[[disturbance]]\nkind = \"sensor_noise\"\n[[disturbance]]\nkind = \"quantization\"\n"
    "[[disturbance]]\nkind = \"sensor_delay\"\n[[disturbance]]\nkind = \"motor_lag\"\n"
    "[[disturbance]]\nkind = \"torque_limit\"\nlimit = 5.0\n"
    "[[disturbance]]\nkind = \"control_rate\"\nrate_hz = 1000.0\n"
    "[[disturbance]]\nkind = \"stairs\"\nx_start = 2.0\n",
    "[[disturbance]]\nkind = \"step\"\nx_start = 2.0\n[[disturbance]]\nkind = \"rough\"\nx_start = 3.0\n",
    "[[disturbance]]\nkind = \"slope\"\nx_start = 2.0\n",
};

// Each entry's "applied" in a real run holds exactly the leaves its kind
// declares, in the declared order (summary.json refuses an undeclared one;
// this also fails on a declared leaf no longer written), and schema.json
// has each leaf with the declared unit and the kind's meaning. A built-in
// kind none of the walks uses fails the test, so a new kind must join them.
TEST(SchemaCoversDisturbances, EveryBuiltInKindWritesExactlyTheAppliedLeavesItDeclares) {
  std::set<std::string> used;
  int walk = 0;
  for (const char* entries : kDisturbedWalks) {
    const Scenario s = nominalWith(entries, "stop.duration = 0.1\n");
    const fs::path dir = scratchDir("schema_disturbed_" + std::to_string(++walk));
    RunOptions o;
    o.out_dir = dir.string();
    o.plots = false;
    o.quiet = true;
    const RunResult r = runScenario(s, o);
    nlohmann::json summary, schema;
    std::ifstream(dir / "summary.json") >> summary;
    std::ifstream(dir / "schema.json") >> schema;
    std::vector<std::string> missing;
    uncovered(summary, "", describedKeys(), missing);
    EXPECT_TRUE(missing.empty()) << "walk " << walk << ": summary.json keys without a schema entry: "
                                 << ::testing::PrintToString(missing);
    std::map<std::string, nlohmann::json> entry;  // schema.json's summary entries by key
    for (const auto& e : schema["summary"]) entry[e["key"].get<std::string>()] = e;
    ASSERT_EQ(r.disturbances.size(), summary["disturbances"].size());
    for (size_t i = 0; i < r.disturbances.size(); ++i) {
      const DisturbanceRecord& d = r.disturbances[i];
      const DisturbanceKind* kind = findDisturbanceKind(d.kind);
      ASSERT_NE(kind, nullptr) << d.kind;
      used.insert(d.kind);
      std::vector<std::string> written, declared;
      for (const auto& leaf : d.applied) written.push_back(leaf.first);
      for (const DisturbanceLeaf& leaf : kind->applied) declared.push_back(leaf.key);
      EXPECT_EQ(written, declared) << d.kind;
      EXPECT_EQ(summary["disturbances"][i]["applied"].size(), declared.size()) << d.kind;
      for (const DisturbanceLeaf& leaf : kind->applied) {
        const std::string key = "disturbances[].applied." + leaf.key;
        ASSERT_TRUE(entry.count(key)) << key;
        EXPECT_EQ(entry[key]["unit"], leaf.unit) << key;
        EXPECT_NE(entry[key]["meaning"].get<std::string>().find(d.kind + ": " + leaf.meaning), std::string::npos)
            << key << ": " << entry[key]["meaning"];
      }
    }
  }
  for (const std::string& k : builtinDisturbanceKinds())
    EXPECT_TRUE(used.count(k)) << "built-in kind '" << k << "' is in none of the disturbed walks";
}

// disturbances[].kind lists every registered kind once, the built-ins first
// in docs order; only leaf entries follow it under "disturbances[].applied".
TEST(SchemaCoversDisturbances, KindEntryListsTheRegisteredKindsBuiltInsFirst) {
  const std::string prefix = "one of the registered kinds: ";
  std::string listed;
  for (const SummaryKey& k : summaryKeys()) {
    if (k.key == "disturbances[].kind") listed = k.meaning;
    EXPECT_NE(k.key, "disturbances[].applied") << "a whole-object entry would cover undeclared leaves";
  }
  ASSERT_EQ(listed.rfind(prefix, 0), 0u) << listed;
  std::vector<std::string> names;
  std::stringstream rest(listed.substr(prefix.size()));
  for (std::string name; std::getline(rest, name, ',');) names.push_back(name.substr(name.front() == ' '));
  const std::vector<std::string> builtins = builtinDisturbanceKinds();
  ASSERT_GE(names.size(), builtins.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + builtins.size()), builtins);
  std::vector<std::string> all = disturbanceKindNames(), sorted = names;
  std::sort(all.begin(), all.end());
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, all);
  for (const char* k : {"push", "step", "torque_limit"}) EXPECT_NE(std::find(names.begin(), names.end(), k), names.end());
}

TEST(OutputSchema, EveryDescribedKeyHasAMeaning) {
  for (const SummaryKey& k : summaryKeys()) EXPECT_FALSE(k.meaning.empty()) << k.key;
}

}  // namespace
}  // namespace fivelink::harness::test
