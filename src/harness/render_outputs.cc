#include "harness/render_outputs.h"

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "harness/output_files.h"
#include "harness/session.h"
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
  const render::SnapshotRenderStats r =
      render::renderSnapshots(session.plant(), session.frameSnapshots(), session.stickSnapshots(),
                              frames_dir, out_dir, options);
  // frames/times.csv: the simulated time of every frame (scripts/video.py
  // draws it and paces the video in real time).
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
