// render::renderSnapshots: frames and the stick diagram replayed from
// (time, qpos...) snapshots of a Plant, without touching the Plant's state.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <vector>

#include "engine/plant.h"
#include "render/png_io.h"
#include "render/snapshot_renders.h"
#include "render_fixture.h"

namespace fivelink::render::test {
namespace {

namespace fs = std::filesystem;

TEST(SnapshotRenders, WritesOneFramePerSnapshotAndTheStickDiagram) {
  engine::Plant plant = engine::Plant::fromNamed("dehghani", "rigid");
  const int nq = plant.nq();
  ASSERT_EQ(nq, plant.model()->nq);
  std::vector<double> snaps;
  for (int k = 0; k < 3; ++k) {  // the standing pose, hip moved forward 0.1 m per snapshot
    snaps.push_back(0.1 * k);
    const size_t at = snaps.size();
    snaps.insert(snaps.end(), plant.data()->qpos, plant.data()->qpos + nq);
    snaps[at] += 0.1 * k;  // qpos[0] = root_x
  }
  const double t_before = plant.time();
  const fs::path dir = testOutRoot() / "snapshot_renders";
  fs::create_directories(dir / "frames");
  SnapshotRenderOptions o;
  o.width = 160;
  o.height = 120;
  const SnapshotRenderStats s = renderSnapshots(plant, snaps, snaps, dir / "frames", dir, o);
  EXPECT_EQ(s.frames, 3);
  for (int k = 0; k < 3; ++k) {
    const Image img = readPng(dir / "frames" / fmt::format("{:05d}.png", k));
    EXPECT_EQ(img.width, 160);
    EXPECT_EQ(img.height, 120);
  }
  EXPECT_EQ(s.stick_path, (dir / "stick.png").string());
  EXPECT_TRUE(fs::exists(dir / "stick.png"));
  EXPECT_EQ(plant.time(), t_before);  // replays use their own data

  const SnapshotRenderStats none = renderSnapshots(plant, {}, {}, dir / "frames", dir / "none", o);
  EXPECT_EQ(none.frames, 0);
  EXPECT_EQ(none.stick_path, "");
}

}  // namespace
}  // namespace fivelink::render::test
