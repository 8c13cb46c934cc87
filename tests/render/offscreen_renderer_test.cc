// Off-screen frames show the robot, the right way up, from the side, and the
// tracking camera follows it. "Robot pixels" are found without knowing any
// colour: the same scene is rendered with and without the robot's geoms
// (mjCAT_ALL vs mjCAT_STATIC) and the pixels that differ are the robot.
#include "render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <thread>

#include "render/png_io.h"
#include "render/image_checks.h"
#include "render/render_fixture.h"

namespace fivelink::render::test {
namespace {

constexpr int kW = 320, kH = 240;

/// Free camera whose lookat is fixed at (0, 0, z): world body 0 as "tracked" body.
CameraSpec fixedCamera(double z) {
  CameraSpec c;
  c.model_camera.clear();
  c.track_body = "world";
  c.lookat_z_m = z;
  c.distance_m = 3.0;
  c.elevation_deg = 0.0;
  return c;
}

Image staticOnly(OffscreenRenderer& r, const mjData* d, const CameraSpec& cam) {
  return r.render(d, cam, mjCAT_STATIC, nullptr, std::array<std::uint8_t, 3>{200, 220, 240});
}

using OffscreenRendererTest = RenderTest;

TEST_P(OffscreenRendererTest, FrameShowsRobotNearCentre) {
  OffscreenRenderer r(model_.get(), kW, kH);
  pose(model_.get(), data_.get(), 0.0, 0.0, 0.6);
  const Image frame = r.renderFrame(data_.get());
  ASSERT_EQ(frame.width, kW);
  ASSERT_EQ(frame.height, kH);
  ASSERT_EQ(frame.rgb.size(), 3u * kW * kH);
  writePng(outDir() / "frame.png", frame);
  // Not a blank image: sky, floor and robot shading give many colours.
  EXPECT_GT(distinctColours(frame), 20);
  CameraSpec default_cam;
  const Centroid robot = diffCentroid(frame, staticOnly(r, data_.get(), default_cam));
  // The robot (0.9 m tall seen from 2.4-3.2 m) covers >= 1% of the frame; at
  // the observed 2-5% a 1% floor catches an empty or mostly clipped robot.
  EXPECT_GT(robot.count, kW * kH / 100);
  // The camera looks at the hip, so the robot's pixel centroid is within the
  // middle half horizontally (observed within 10 px of centre).
  EXPECT_NEAR(robot.x, kW / 2.0, kW / 4.0);
  EXPECT_NEAR(robot.y, kH / 2.0, kH / 3.0);
}

TEST_P(OffscreenRendererTest, ImageIsUprightAndXGoesRight) {
  OffscreenRenderer r(model_.get(), kW, kH);
  const CameraSpec cam = fixedCamera(0.5);
  auto centroidAt = [&](double x, double dz) {
    pose(model_.get(), data_.get(), x, dz, 0.3);
    const Image with = r.render(data_.get(), cam, mjCAT_ALL, nullptr, std::array<std::uint8_t, 3>{200, 220, 240});
    return diffCentroid(with, staticOnly(r, data_.get(), cam));
  };
  const Centroid mid = centroidAt(0.0, 0.0);
  const Centroid right = centroidAt(0.5, 0.0);
  const Centroid up = centroidAt(0.0, 0.2);
  ASSERT_GT(mid.count, 100);
  ASSERT_GT(right.count, 100);
  ASSERT_GT(up.count, 100);
  // +0.5 m in world x moves the robot right on screen: ~0.5/(2·3·tan 22.5°)·320
  // ≈ 64 px observed; 30 px rejects a mirrored or unmoved image.
  EXPECT_GT(right.x - mid.x, 30.0);
  // +0.2 m in world z moves it up, i.e. to smaller row indices (rows are
  // top-down): ≈ 27 px expected; 10 px rejects an upside-down image.
  EXPECT_LT(up.y - mid.y, -10.0);
  // Sky on top, floor below: the top row is background, the bottom row is not.
  const Image frame = r.render(data_.get(), cam, mjCAT_ALL, nullptr, std::array<std::uint8_t, 3>{200, 220, 240});
  int top_bg = 0, bottom_bg = 0;
  for (int x = 0; x < kW; ++x) {
    const auto* t = frame.pixel(x, 0);
    const auto* b = frame.pixel(x, kH - 1);
    top_bg += (t[0] == 200 && t[1] == 220 && t[2] == 240);
    bottom_bg += (b[0] == 200 && b[1] == 220 && b[2] == 240);
  }
  EXPECT_GT(top_bg, kW * 9 / 10);
  EXPECT_LT(bottom_bg, kW / 10);
}

TEST_P(OffscreenRendererTest, DefaultCameraTracksTheRobot) {
  OffscreenRenderer r(model_.get(), kW, kH);
  const CameraSpec cam;  // model camera "side" if present, else free tracking camera
  pose(model_.get(), data_.get(), 0.0, 0.0, 0.6);
  const Centroid at0 = diffCentroid(r.renderFrame(data_.get(), cam), staticOnly(r, data_.get(), cam));
  pose(model_.get(), data_.get(), 3.0, 0.0, 0.6);
  const Image far = r.renderFrame(data_.get(), cam);
  writePng(outDir() / "frame_x3.png", far);
  const Centroid at3 = diffCentroid(far, staticOnly(r, data_.get(), cam));
  // 3 m away a fixed camera would lose the robot entirely; the tracking camera
  // keeps the same picture (observed: identical counts, centroids within 1 px).
  ASSERT_GT(at3.count, at0.count / 2);
  EXPECT_NEAR(at3.x, at0.x, 5.0);
  EXPECT_NEAR(at3.y, at0.y, 5.0);
}

TEST_P(OffscreenRendererTest, DefaultSizeComesFromTheModel) {
  OffscreenRenderer r(model_.get());
  EXPECT_EQ(r.width(), model_->vis.global.offwidth);
  EXPECT_EQ(r.height(), model_->vis.global.offheight);
  pose(model_.get(), data_.get(), 0.0, 0.0, 0.0);
  const Image frame = r.renderFrame(data_.get());
  EXPECT_EQ(frame.width, model_->vis.global.offwidth);
  EXPECT_GT(distinctColours(frame), 20);
}

TEST_P(OffscreenRendererTest, RejectsBadInput) {
  EXPECT_THROW(OffscreenRenderer(model_.get(), -1, 10), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(model_.get(), 100, 9000), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(model_.get(), 100, 100, 0), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(nullptr, 100, 100), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(model_.get(), 100, 100, 100, 17), std::invalid_argument);
  OffscreenRenderer r(model_.get(), 64, 48);
  mj_forward(model_.get(), data_.get());
  CameraSpec missing;
  missing.model_camera = "no_such_camera";
  missing.require_model_camera = true;
  EXPECT_THROW(r.renderFrame(data_.get(), missing), std::invalid_argument);
  CameraSpec bad_body;
  bad_body.model_camera.clear();
  bad_body.track_body = "no_such_body";
  EXPECT_THROW(r.renderFrame(data_.get(), bad_body), std::invalid_argument);
  CameraSpec bad_dist;
  bad_dist.model_camera.clear();
  bad_dist.distance_m = 0.0;
  EXPECT_THROW(r.renderFrame(data_.get(), bad_dist), std::invalid_argument);
  EXPECT_THROW(r.renderFrame(nullptr), std::invalid_argument);
  // A missing camera that is not required falls back to the free camera.
  CameraSpec optional_cam;
  optional_cam.model_camera = "no_such_camera";
  EXPECT_NO_THROW(r.renderFrame(data_.get(), optional_cam));
}

TEST_P(OffscreenRendererTest, RefusesUseFromAnotherThread) {
  OffscreenRenderer r(model_.get(), 64, 48);
  mj_forward(model_.get(), data_.get());
  bool threw_logic_error = false;
  std::thread t([&] {
    try {
      r.renderFrame(data_.get());
    } catch (const std::logic_error&) {
      threw_logic_error = true;
    }
  });
  t.join();
  EXPECT_TRUE(threw_logic_error);
  // Still usable on its own thread afterwards.
  EXPECT_EQ(r.renderFrame(data_.get()).width, 64);
}

TEST_P(OffscreenRendererTest, TwoRenderersOnOneThreadStayIndependent) {
  OffscreenRenderer a(model_.get(), 160, 120, 2000, 0);  // no multisampling
  OffscreenRenderer b(model_.get(), 200, 100);
  pose(model_.get(), data_.get(), 0.0, 0.0, 0.6);
  const Image a1 = a.renderFrame(data_.get());
  const Image b1 = b.renderFrame(data_.get());
  const Image a2 = a.renderFrame(data_.get());
  EXPECT_EQ(b1.width, 200);
  EXPECT_EQ(b1.height, 100);
  // Re-rendering the same state on `a` after `b` is bit-identical: each call
  // makes its own context current.
  EXPECT_EQ(countDiffering(a1, a2, 0), 0);
}

INSTANTIATE_TEST_SUITE_P(Models, OffscreenRendererTest, ::testing::ValuesIn(renderTestModels()), modelName);

}  // namespace
}  // namespace fivelink::render::test
