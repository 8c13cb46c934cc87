#pragma once
/// The main job (`fivelink suite`): every scenario of a folder with
/// `suite = true`, each run's folder (with renders) under the output folder,
/// the ground-force comparisons (record.compare_with), the long sweeps
/// (suite_sweeps/*.toml), the robustness maps (suite_maps/*.toml) and the
/// Poincaré domain, the gait front, the engine-timestep frontier and the
/// leaderboard of robustness cards (OUT/cards, docs/card.md); one
/// results table (suite.txt, printed), suite.json, and the report
/// index.html (scripts/report.py).
#include <string>

namespace fivelink::harness {

struct SuiteOptions {
  std::string out = "renders";
  std::string scenarios;  ///< default: <data root>/scenarios
  bool no_render = false, quiet = false, no_sweeps = false, no_front = false, no_maps = false;
  bool no_cards = false;  ///< skip the leaderboard (OUT/cards)
  int jobs = 2;  ///< worker threads for the sweeps, maps and studies
};

/// Runs the main job; returns the exit code: 1 when the report fails. Falls
/// and divergences are results (the table says which); bad input throws
/// (ScenarioError naming the file and key).
int runSuite(SuiteOptions options);

}  // namespace fivelink::harness
