#include "harness/run/runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "config/toml_writer.h"
#include "controllers/time_scale_replay.h"
#include "harness/output/output_files.h"
#include "harness/output/output_schema.h"
#include "harness/output/plot_script.h"
#include "harness/output/summary_json.h"
#include "harness/run/render_outputs.h"
#include "harness/run/session.h"

namespace fivelink::harness {
namespace {

/// The resolved table with the options the controller's builder derived
/// (pd_walk's sdot from the gait) written into [controller.options].
toml::table withDerivedOptions(const toml::table& resolved, const std::map<std::string, double>& derived) {
  toml::table out = resolved;
  for (const auto& [key, value] : derived) setKey(out, "controller.options." + key, toml::value<double>(value));
  return out;
}

}  // namespace
namespace fs = std::filesystem;

nlohmann::json RunResult::summary() const { return summaryJson(*this); }

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  const bool write = !options.out_dir.empty();
  auto t0 = Clock::now();
  Session session(scenario, write || options.record_trace, write && options.render, options.controller);
  while (session.step()) {
  }
  if (options.on_finished) options.on_finished(session);
  return finishRun(session, options, since(t0));
}

RunResult finishRun(const Session& session, const RunOptions& options, double stepping_s) {
  const Scenario& scenario = session.scenario();
  const bool write = !options.out_dir.empty();
  if (write && !session.trace())
    throw std::invalid_argument("the run's outputs need its trace: build the session with record_trace");
  RunResult result;
  static_cast<RunSummary&>(result) = session.summary();
  result.wall.stepping = stepping_s;
  auto t0 = Clock::now();

  const auto* replay = session.evaluationFacts().find<controllers::TimeScaleReplay>();
  if (replay && result.walk) {
    result.replay = replayAnalytic(*replay, session.truth(), result.walk->zeta0);
    result.wall.replay = since(t0);
  }
  result.metrics = metricsJson(result);
  if (!write) return result;

  t0 = Clock::now();
  ensureDirectory(options.out_dir);
  const fs::path dir(options.out_dir);
  writeFileAtomic((dir / "trace.csv").string(), session.trace()->csv());
  writeJsonAtomic((dir / "schema.json").string(), schemaJson(session.trace()->columns()));
  std::ostringstream toml;
  toml << "# Fully resolved scenario, from " << scenario.source << "\n"
       << config::tomlText(withDerivedOptions(scenario.resolved, session.derivedOptions()));
  writeFileAtomic((dir / "scenario.resolved.toml").string(), toml.str());
  if (result.status == RunStatus::kError) {
    const std::string& detail = session.errorDetail();
    writeFileAtomic((dir / "error.log").string(), (detail.empty() ? result.error : detail) + "\n");
  }
  result.wall.outputs = since(t0);
  nlohmann::json renders;
  if (options.render) {
    t0 = Clock::now();
    const RenderStats rs = writeRenders(session, scenario, options.out_dir);
    renders = {{"frames", rs.frames}, {"stick", rs.stick_path}};
    result.wall.renders = since(t0);
  }
  // summary.json goes first so plots can read it; it is rewritten once the
  // plots are done, with their time (and their error if they failed). Each
  // write is atomic.
  auto writeSummary = [&](const std::string& plots_error) {
    nlohmann::json summary = result.summary();
    if (!renders.is_null()) summary["renders"] = renders;
    if (!plots_error.empty()) summary["plots_error"] = plots_error;
    writeJsonAtomic((dir / "summary.json").string(), summary);
  };
  writeSummary("");
  if (options.plots) {
    t0 = Clock::now();
    const int rc = runPlotScript(options.out_dir, options.quiet);
    result.wall.plots = since(t0);
    writeSummary(rc != 0 ? fmt::format("scripts/plots.py exited with {}", rc) : "");
  }
  // The video of the frames (walk.mp4, or walk.gif without ffmpeg); a failure
  // is reported on stderr by the script and leaves the run's results alone.
  if (options.render && options.video) {
    t0 = Clock::now();
    runPlotScript(options.out_dir, options.quiet, common::dataPath("scripts/video.py"));
    result.wall.renders += since(t0);
  }
  return result;
}


}  // namespace fivelink::harness
