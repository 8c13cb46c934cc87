#include "harness/render_outputs.h"

#include <filesystem>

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
  RenderStats stats;
  stats.frames = r.frames;
  stats.stick_path = r.stick_path;
  return stats;
}

}  // namespace fivelink::harness
