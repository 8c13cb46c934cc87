#include "harness/run/render_outputs.h"

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "harness/output/output_files.h"
#include "harness/output/run_summary.h"
#include "harness/run/session.h"
#include "render/snapshot_renders.h"

namespace fivelink::harness {
namespace fs = std::filesystem;

RenderStats writeRenders(const Session& session, const Scenario& scenario, const std::string& out_dir) {
  const fs::path frames_dir = fs::path(out_dir) / "frames";
  ensureDirectory(frames_dir.string());
  render::SnapshotRenderOptions options;
  options.width = scenario.record.width;
  options.height = scenario.record.height;
  options.stick_dt = scenario.record.stick_dt;
  // Each frame's caption counts the touchdowns up to its time.
  const RunSummary summary = session.summary();
  if (summary.walk) {
    for (const auto& step : summary.walk->steps) options.touchdown_times.push_back(step.t_touchdown);
  }
  const render::SnapshotRenderStats r =
      render::renderSnapshots(session.plant(), session.frameSnapshots(), session.stickSnapshots(),
                              frames_dir, out_dir, options);
  // frames/times.csv: the simulated time of every frame (scripts/video.py
  // paces the video in real time by it).
  const std::vector<double>& snaps = session.frameSnapshots();
  const size_t stride = static_cast<size_t>(session.plant().nq()) + 1;
  std::string times = "frame,t\n";
  for (size_t k = 0; k * stride < snaps.size() && static_cast<int>(k) < r.frames; ++k)
    times += fmt::format("{},{:.17g}\n", k, snaps[k * stride]);
  writeFileAtomic((frames_dir / "times.csv").string(), times);
  RenderStats stats;
  stats.frames = r.frames;
  stats.stick_path = r.stick_path;
  return stats;
}

}  // namespace fivelink::harness
