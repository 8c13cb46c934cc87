// Rendered frames of real runs show no near-black patches outside the robot.
// Each of the rigid, soft and Hunt-Crossley scenarios of seed 002 is stepped
// to mid-walk (legs apart, one foot in the air), and the frame is rendered
// exactly as `fivelink run --render` writes it (free side camera tracking
// the torso, 960x540, caption included). A segmentation render of the same
// scene, in which only the robot's geoms are drawn, tells the robot's
// pixels from the rest. Outside the robot (its silhouette grown by 2 px, the
// width of the anti-aliased edge), at most 200 pixels may have every channel
// below 45. With MuJoCo's shadow map sized by stat.extent (107 m for these
// plants: the parked step boxes at x = 100 m) such frames had 1,600-2,800
// of them: shadow texels 10 cm wide, and the floor's far edge blended with
// the black clear colour (docs/rendering.md).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "harness/config/scenario.h"
#include "harness/run/session.h"
#include "render/frame_caption.h"
#include "render/offscreen_renderer.h"
#include "render/png_io.h"
#include "render_fixture.h"

namespace fivelink::render::test {
namespace {

constexpr int kWidth = 960, kHeight = 540;  // the plants' offwidth x offheight, the frames' size
constexpr int kNearBlack = 45;              // every channel below this counts as near-black
constexpr int kMaxNearBlack = 200;          // allowed outside the robot (the brief's bound)

/// Whether the scene geom belongs to the robot: a model geom on a body that
/// is not welded to the world.
bool isRobotGeom(const mjModel* m, const mjvGeom& g) {
  return g.objtype == mjOBJ_GEOM && g.objid >= 0 && m->body_weldid[m->geom_bodyid[g.objid]] != 0;
}

/// Robot pixels (segmentation: only robot geoms drawn, with segid 0 = colour
/// (1, 0, 0)), grown by `grow` pixels.
std::vector<bool> robotMask(OffscreenRenderer& r, const mjModel* m, const mjData* d, const CameraSpec& cam,
                            int grow) {
  std::array<std::optional<bool>, mjNRNDFLAG> flags{};
  flags[mjRND_SEGMENT] = true;
  flags[mjRND_IDCOLOR] = true;
  flags[mjRND_SHADOW] = false;
  flags[mjRND_REFLECTION] = false;
  auto hook = [m](mjvScene& scn) {
    for (int i = 0; i < scn.ngeom; ++i) scn.geoms[i].segid = isRobotGeom(m, scn.geoms[i]) ? 0 : -1;
  };
  const Image seg = r.render(d, cam, mjCAT_ALL, hook, std::nullopt, flags);
  std::vector<bool> robot(static_cast<size_t>(seg.width) * seg.height, false);
  for (int y = 0; y < seg.height; ++y)
    for (int x = 0; x < seg.width; ++x) {
      const auto* p = seg.pixel(x, y);
      if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
      for (int dy = -grow; dy <= grow; ++dy)
        for (int dx = -grow; dx <= grow; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u >= 0 && u < seg.width && v >= 0 && v < seg.height) robot[static_cast<size_t>(v) * seg.width + u] = true;
        }
    }
  return robot;
}

class FrameDarkness : public ::testing::TestWithParam<std::string> {};

TEST_P(FrameDarkness, NoNearBlackPatchesOutsideTheRobot) {
  harness::Scenario s = harness::loadScenario((sourceDir() / "scenarios" / (GetParam() + ".toml")).string());
  harness::Session session(s, false, false);
  // Mid-walk: 0.55 s is in the second step (touchdowns every ~0.37 s).
  while (session.plant().data()->time < 0.55 && session.step()) {
  }
  ASSERT_FALSE(session.finished()) << "the walk must still be going at 0.55 s";
  const mjModel* m = session.plant().model();
  const mjData* d = session.plant().data();

  OffscreenRenderer r(m, kWidth, kHeight);
  CameraSpec cam;
  cam.model_camera = "";  // the frames' camera (render/snapshot_renders.cc)
  const Image frame = r.renderFrame(d, cam, frameCaption(d->time, session.touchdowns()));
  const std::vector<bool> robot = robotMask(r, m, d, cam, 2);

  int robot_pixels = 0, dark = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      if (robot[static_cast<size_t>(y) * frame.width + x]) {
        ++robot_pixels;
        continue;
      }
      const auto* p = frame.pixel(x, y);
      dark += p[0] < kNearBlack && p[1] < kNearBlack && p[2] < kNearBlack;
    }
  // Not vacuous: the robot covers a few percent of the frame, not all of it.
  EXPECT_GT(robot_pixels, 5000);
  EXPECT_LT(robot_pixels, kWidth * kHeight / 4);
  EXPECT_LE(dark, kMaxNearBlack) << "near-black pixels outside the robot; frame kept in " << testOutRoot();
  if (dark > kMaxNearBlack) writePng(testOutRoot() / (GetParam() + "_dark.png"), frame);
}

INSTANTIATE_TEST_SUITE_P(Plants, FrameDarkness,
                         ::testing::Values("dehghani_nominal", "dehghani_soft_native", "dehghani_hunt_crossley"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace fivelink::render::test
