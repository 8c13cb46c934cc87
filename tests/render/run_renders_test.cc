// RunRenders: one simulated (passive, falling) run writes frames at the rate
// and a stick diagram that shows the robot.
#include "render/run_renders.h"

#include <gtest/gtest.h>

#include "render/image_checks.h"
#include "render/png_io.h"
#include "render/render_fixture.h"

namespace fivelink::render::test {
namespace {

using RunRendersTest = RenderTest;

TEST_P(RunRendersTest, PassiveRunWritesFramesAndStick) {
  const auto dir = outDir() / "run";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RunRenderOptions opt;
  opt.fps = 10.0;
  opt.width = 160;
  opt.height = 120;
  opt.samples = 0;
  opt.stick_options.interval_s = 0.05;
  RunRenders rr(model_.get(), dir, opt);
  if (model_->nkey > 0) mj_resetDataKeyframe(model_.get(), data_.get(), 0);
  data_->qvel[0] = 0.3;  // drift forward while collapsing
  data_->qvel[3] = 1.0;  // one hip swings
  // 0.3 s of passive dynamics (no control): the robot starts to fall.
  while (data_->time < 0.3 - 1e-9) {
    mj_step(model_.get(), data_.get());
    rr.observe(data_.get());
  }
  const auto stick = rr.finish(data_.get());
  ASSERT_TRUE(stick.has_value());
  // Frames at t ≈ 0, 0.1, 0.2, 0.3 (first observe is one time step in):
  // 3 or 4 depending on round-off of the last step.
  EXPECT_GE(rr.framesWritten(), 3);
  EXPECT_LE(rr.framesWritten(), 4);
  // Snapshots every 0.05 s over 0.3 s: 6 or 7, plus the final pose.
  EXPECT_GE(rr.stickSnapshots(), 6u);
  EXPECT_LE(rr.stickSnapshots(), 8u);
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "00000.png"));
  const Image img = readPng(*stick);
  EXPECT_GT(countIf(img, isBlue), 200);  // observed thousands of px per leg
  EXPECT_GT(countIf(img, isRed), 200);
  EXPECT_EQ(rr.finish(data_.get()), stick);  // idempotent
}

TEST(RunRenders, MissingRunDirThrows) {
  auto m = loadModel((sourceDir() / "tests/render/test_biped.xml").string());
  EXPECT_THROW(RunRenders(m.get(), testOutRoot() / "no_such_dir"), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Models, RunRendersTest, ::testing::ValuesIn(renderTestModels()), modelName);

}  // namespace
}  // namespace fivelink::render::test
