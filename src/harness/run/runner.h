#pragma once
/// Running one scenario: the session's loop, then the post-run phases (the
/// analytic replay, the output files, plots and renders), each timed.
/// Outputs (summary.json, schema.json, trace.csv, scenario.resolved.toml,
/// frames/, stick.png, plots/) are written atomically.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/config/scenario.h"
#include "harness/output/run_summary.h"
#include "harness/run/session.h"

namespace fivelink::harness {

struct RunOptions {
  std::string out_dir;    ///< empty: no files (sweeps)
  bool render = false;    ///< frames/ and stick.png
  bool video = true;      ///< with render: walk.mp4 (or walk.gif) of the frames, scripts/video.py
  bool plots = true;      ///< run scripts/plots.py when out_dir is set
  bool quiet = false;     ///< no progress on stderr
  /// Refuse (ScenarioError, before the first step) a walking controller whose
  /// gait fails its analysis on the plant's model (controllers/walking/gait_prediction.h).
  bool strict = false;
  /// Builds the controller instead of the scenario's controller.type (the
  /// Python module's controllers); empty = the controller factory.
  ControllerSource controller;
  /// Record the trace in memory even without out_dir (read it in on_finished).
  bool record_trace = false;
  /// Called once the loop is over, before the post-run phases, with the
  /// finished session (its trace, plant and summary).
  std::function<void(const Session&)> on_finished;
};

/// A finished run: the typed summary, and its "metrics" object as written
/// to summary.json (sweeps flatten it into results.csv).
struct RunResult : RunSummary {
  nlohmann::json metrics = nlohmann::json::object();
  nlohmann::json summary() const;  ///< the summary.json object
};

/// Run the scenario. Never throws for a fall or divergence (recorded in the
/// status); throws ScenarioError / std::runtime_error for bad input or I/O.
/// A ControllerError during the run ends it with status "error"; with
/// out_dir, its detail (or the error text) is written to error.log.
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

/// The post-run phases of a finished session (the analytic replay, then with
/// options.out_dir the output files, plots and renders): what runScenario()
/// does after its loop, shared with sessions stepped from elsewhere (the
/// Python module's Session). `stepping_s` is the loop's wall time.
/// options.on_finished and options.controller are not used here.
RunResult finishRun(const Session& session, const RunOptions& options, double stepping_s);

}  // namespace fivelink::harness
