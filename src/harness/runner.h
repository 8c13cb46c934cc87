#pragma once
/// Running one scenario on the MuJoCo plant: state map, controller, stop
/// conditions, recording. Outputs (summary.json, trace.csv,
/// scenario.resolved.toml, frames/, stick.png, plots) are written atomically.
#include <string>

#include <nlohmann/json.hpp>

#include "harness/scenario.h"

namespace fivelink::harness {

struct RunOptions {
  std::string out_dir;    ///< empty: no files (sweeps)
  bool render = false;    ///< frames/ and stick.png
  bool plots = true;      ///< run scripts/plots.py when out_dir is set
  bool quiet = false;     ///< no progress on stderr
};

struct RunResult {
  std::string name;
  bool fell = false;
  std::string fall_reason;      ///< why the run was stopped as a fall
  std::string error;            ///< divergence / runtime error text (fell = true too)
  double duration_s = 0.0;      ///< simulated time
  int steps = 0;                ///< walking steps (touchdowns), 0 for DSP runs
  long engine_steps = 0;
  double wall_s = 0.0;
  double real_time_factor = 0.0;  ///< simulated / wall time
  nlohmann::json metrics = nlohmann::json::object();  ///< controller + harness metrics
  nlohmann::json summary() const;  ///< the summary.json object
};

/// Run the scenario. Never throws for a fall or divergence (recorded in the
/// result); throws ScenarioError / std::runtime_error for bad input or I/O.
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace fivelink::harness
