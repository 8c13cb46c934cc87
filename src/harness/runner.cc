#include "harness/runner.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "harness/output_files.h"
#include "harness/render_outputs.h"
#include "harness/session.h"
#include "render/plot_script.h"

namespace fivelink::harness {
namespace fs = std::filesystem;

nlohmann::json RunResult::summary() const {
  nlohmann::json j;
  j["scenario"] = name;
  j["fell"] = fell;
  if (!fall_reason.empty()) j["fall_reason"] = fall_reason;
  if (!error.empty()) j["error"] = error;
  j["duration_s"] = duration_s;
  j["steps"] = steps;
  j["engine_steps"] = engine_steps;
  j["wall_time_s"] = wall_s;
  j["real_time_factor"] = real_time_factor;
  j["metrics"] = metrics;
  // Issue 6 top-level keys of a walking run (copied from the metrics).
  for (const char* k : {"zeta0", "zeta0_predicted", "zeta0_converged", "zeta0_offset", "steps_to_converge",
                        "zeta0_engine_vs_analytic_max_rel", "zeta0_analytic", "per_step",
                        "max_friction_ratio", "min_normal_force", "zeta0_settled",
                        "steps_to_reconverge", "stair_touchdown"}) {
    if (metrics.contains(k) && (metrics.contains("zeta0"))) j[k] = metrics[k];
  }
  if (metrics.contains("mu")) j["mu"] = metrics["mu"];  // the plots' friction-cone line
  return j;
}

namespace {

std::string traceCsv(const Session& session) {
  const auto& cols = session.traceColumns();
  const auto& data = session.trace();
  std::string out;
  out.reserve(data.size() * 12 + 256);
  for (size_t c = 0; c < cols.size(); ++c) out += (c ? "," : "") + cols[c];
  out += "\n";
  char buf[32];
  for (size_t i = 0; i < data.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", data[i]);
    out += buf;
    out += ((i + 1) % cols.size() == 0) ? "\n" : ",";
  }
  return out;
}

}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  const bool write = !options.out_dir.empty();
  Session session(scenario, write, write && options.render);
  const auto t0 = std::chrono::steady_clock::now();
  while (session.step()) {
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunResult result = session.result(wall);
  if (!write) return result;

  ensureDirectory(options.out_dir);
  const fs::path dir(options.out_dir);
  writeFileAtomic((dir / "trace.csv").string(), traceCsv(session));
  std::ostringstream toml;
  toml << "# Fully resolved scenario, from " << scenario.source << "\n" << scenario.resolved << "\n";
  writeFileAtomic((dir / "scenario.resolved.toml").string(), toml.str());
  nlohmann::json summary = result.summary();
  if (options.render) {
    const RenderStats rs = writeRenders(session, scenario, options.out_dir);
    summary["renders"] = {{"frames", rs.frames}, {"stick", rs.stick_path}};
  }
  // summary.json goes first so plots can read it; only a plot failure
  // rewrites it (to record the error). Each write is atomic.
  writeJsonAtomic((dir / "summary.json").string(), summary);
  if (options.plots) {
    const int rc = render::runPlotScript(options.out_dir, options.quiet);
    if (rc != 0) {
      summary["plots_error"] = fmt::format("scripts/plots.py exited with {}", rc);
      writeJsonAtomic((dir / "summary.json").string(), summary);
    }
  }
  return result;
}

}  // namespace fivelink::harness
