#include "harness/render_outputs.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/mujoco_runtime.h"
#include "harness/output_files.h"
#include "harness/session.h"
#include "render/offscreen_renderer.h"
#include "render/png_io.h"
#include "render/stick_diagram.h"

namespace fivelink::harness {
namespace fs = std::filesystem;

namespace {
// Replays snapshot k of `buf` (time, qpos...) into d and runs mj_forward.
void replay(const mjModel* m, mjData* d, const std::vector<double>& buf, size_t k) {
  const size_t stride = static_cast<size_t>(m->nq) + 1;
  d->time = buf[k * stride];
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = buf[k * stride + 1 + i];
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
}
}  // namespace

RenderStats writeRenders(const Session& session, const Scenario& scenario, const std::string& out_dir) {
  const mjModel* m = session.plant().model();
  engine::DataPtr d(mj_makeData(m));
  if (!d) throw std::runtime_error("render: mj_makeData failed");
  const size_t stride = static_cast<size_t>(m->nq) + 1;
  RenderStats stats;

  const fs::path frames_dir = fs::path(out_dir) / "frames";
  ensureDirectory(frames_dir.string());
  render::OffscreenRenderer renderer(m, scenario.record.width, scenario.record.height);
  render::CameraSpec camera;
  camera.model_camera = "";  // free side camera tracking the torso
  const auto& frames = session.frameSnapshots();
  for (size_t k = 0; k < frames.size() / stride; ++k) {
    replay(m, d.get(), frames, k);
    const render::Image img = renderer.renderFrame(d.get(), camera);
    render::writePng(frames_dir / fmt::format("{:05d}.png", k), img);
    ++stats.frames;
  }

  render::StickOptions opts;
  opts.interval_s = scenario.record.stick_dt;
  render::StickDiagram stick(m, opts);
  const auto& sticks = session.stickSnapshots();
  for (size_t k = 0; k < sticks.size() / stride; ++k) {
    replay(m, d.get(), sticks, k);
    stick.capture(d.get());
  }
  if (stick.snapshotCount() > 0) {
    stats.stick_path = (fs::path(out_dir) / "stick.png").string();
    stick.writePng(stats.stick_path, d.get());
  }
  return stats;
}

}  // namespace fivelink::harness
