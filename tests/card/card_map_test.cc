// A family's threshold of law (40) against the robustness map of its own
// axis, the card run with --set on the map's other keys: the push map
// (phase 0.4, after touchdown 3), the stair map (riser at 0.55 m), the
// sensing map (delay in 0.25 ms periods at 4 kHz) and the actuation map
// (torque limit at 4 kHz). Each map is reduced to the one row or column
// the card's family lies on and, like the card, to 20 touchdowns per run
// (the committed maps run 25-30): both sides run the same scenario, so the
// comparison holds at any run length. Every map cell is judged by the
// card's own survival rule on the map's own runs (results.csv): completed
// with every touchdown, and ζ0 back within 2 % of the undisturbed walk
// (push, stair: map.steps_to_recover) or settled on its own cycle (delay,
// torque limit: steps_to_converge). The card's threshold must lie within
// one cell of the map's boundary: between the cell before the map's last
// surviving cell and the cell after its first failing one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "card/card_fixture.h"
#include "harness/sweep/csv_reader.h"
#include "studies/robustness_map.h"
#include "harness/config/scenario.h"

namespace fivelink::card::test {
namespace {

constexpr int kSteps = 20;

/// Survival of every map cell along `axis_key` (the map's axis value → survived).
std::map<double, bool> mapSurvival(harness::MapSpec spec, size_t keep_axis, harness::SweepValue other,
                                   const std::vector<std::pair<std::string, harness::SweepValue>>& extra,
                                   bool to_undisturbed, const std::string& dir_name) {
  const size_t other_axis = 1 - keep_axis;
  spec.sweep.axes[other_axis].values = {other};
  spec.sweep.axes[other_axis].value_lines.resize(1);
  harness::setValue(spec.sweep.base, "stop.max_steps", int64_t{kSteps});
  for (const auto& [k, v] : extra) harness::setValue(spec.sweep.base, k, v);
  harness::MapOptions mo;
  mo.out_dir = scratchDir(dir_name).string();
  mo.plot = false;
  mo.jobs = 2;
  const harness::MapOutcome m = harness::runMap(spec, mo);
  std::ifstream in(fs::path(m.map["sweep_dir"].get<std::string>()) / "results.csv");
  harness::CsvRecordReader csv(in.rdbuf(), "results.csv");
  std::vector<std::string> header, row;
  csv.next(header);
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("results.csv has no column " + name);
    return static_cast<size_t>(it - header.begin());
  };
  const size_t key = col(spec.sweep.axes[keep_axis].key), status = col("status"), steps = col("steps");
  const size_t rec = col(to_undisturbed ? "map.steps_to_recover" : "steps_to_converge");
  std::map<double, bool> out;
  while (csv.next(row))
    out[std::stod(row[key])] = row[status] == "completed" && std::stoi(row[steps]) == kSteps && !row[rec].empty();
  return out;
}

/// The card's threshold (in map units) lies within one cell of the map's boundary.
void expectWithinOneCell(const std::map<double, bool>& cells, double threshold, bool larger_is_harder) {
  std::vector<double> xs;
  for (const auto& [x, ok] : cells) xs.push_back(x);
  if (!larger_is_harder) std::reverse(xs.begin(), xs.end());  // easiest first
  size_t first_fail = xs.size();
  for (size_t i = 0; i < xs.size(); ++i)
    if (!cells.at(xs[i])) {
      first_fail = i;
      break;
    }
  std::string row;
  for (double x : xs) row += fmt::format("{}:{} ", x, cells.at(x) ? "pass" : "fail");
  const std::string line = "map cells (easiest first): " + row + fmt::format(" card threshold {:.4g}", threshold);
  std::printf("%s\n", line.c_str());
  SCOPED_TRACE(line);
  ASSERT_GT(first_fail, 0u) << "the map's easiest cell fails";
  const double lo = xs[first_fail >= 2 ? first_fail - 2 : 0];
  if (first_fail == xs.size()) {  // the whole map row survives: the card's threshold is beyond its last cell but one
    EXPECT_TRUE(larger_is_harder ? threshold >= xs[xs.size() - 2] : threshold <= xs[xs.size() - 2]);
    return;
  }
  const double hi = xs[std::min(first_fail + 1, xs.size() - 1)];
  if (larger_is_harder) {
    EXPECT_GE(threshold, lo);
    EXPECT_LE(threshold, hi);
  } else {
    EXPECT_LE(threshold, lo);
    EXPECT_GE(threshold, hi);
  }
}

nlohmann::json family(const CardOptions& o) { return scoreCard(o)["families"][0]; }

TEST(CardAgainstMaps, PushMapForceAtPhase04) {
  const auto cells = mapSurvival(harness::loadMap(sourcePath("scenarios/suite_maps/map_law40_push.toml")), 0, 0.4, {},
                                 true, "push_map");
  const nlohmann::json f = family(lawCard({"push_forward"},
                                          {{"disturbance.push.phase", "0.4"},
                                           {"disturbance.push.after_touchdown", "3"},
                                           {"stop.max_steps", std::to_string(kSteps)}},
                                          ""));
  // N s of a 0.1 s push -> the map's force in N.
  expectWithinOneCell(cells, f["threshold"].get<double>() / 0.1, true);
}

TEST(CardAgainstMaps, StairMapHeightAtRiser055) {
  const auto cells = mapSurvival(harness::loadMap(sourcePath("scenarios/suite_maps/map_law40_stair.toml")), 0, 0.55,
                                 {}, true, "stair_map");
  std::map<double, bool> up, down;
  for (const auto& [h, ok] : cells) (h > 0 ? up : down)[std::abs(h) * 1000.0] = ok;  // mm
  CardOptions o = lawCard({"step_up", "step_down"}, {{"plant.step.x_start", "0.55"}, {"stop.max_steps", std::to_string(kSteps)}}, "");
  o.scenario = sourcePath("scenarios/dehghani_stair20.toml");  // the map's own base
  const nlohmann::json card = scoreCard(o);
  expectWithinOneCell(up, card["families"][0]["threshold"].get<double>(), true);
  expectWithinOneCell(down, card["families"][1]["threshold"].get<double>(), true);
}

TEST(CardAgainstMaps, SensingMapDelayAt4kHz) {
  // The map's noise-free column: angle_std = 0 and (here) velocity_std = 0,
  // as in the card's delay family.
  const auto cells = mapSurvival(harness::loadMap(sourcePath("scenarios/suite_maps/map_law40_sensing.toml")), 1, 0.0,
                                 {{"disturbance.noise.velocity_std", 0.0}}, false, "sensing_map");
  std::map<double, bool> ms;
  for (const auto& [periods, ok] : cells) ms[periods * 0.25] = ok;  // 0.25 ms engine periods
  const nlohmann::json f = family(
      lawCard({"sensor_delay"}, {{"disturbance.rate.rate_hz", "4000.0"}, {"stop.max_steps", std::to_string(kSteps)}}, ""));
  expectWithinOneCell(ms, f["threshold"].get<double>(), true);
}

TEST(CardAgainstMaps, ActuationMapTorqueLimitAt4kHz) {
  const auto cells = mapSurvival(harness::loadMap(sourcePath("scenarios/suite_maps/map_law40_actuation.toml")), 1,
                                 4000.0, {}, false, "actuation_map");
  const nlohmann::json f = family(lawCard({"torque_limit"}, {{"stop.max_steps", std::to_string(kSteps)}}, ""));
  expectWithinOneCell(cells, f["threshold"].get<double>(), false);
}

}  // namespace
}  // namespace fivelink::card::test
