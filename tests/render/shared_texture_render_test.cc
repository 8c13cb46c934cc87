// A plant's model points to the texture pixels of the model the process
// keeps compiled (engine::copyModel) instead of holding its own copy: its
// frames are the frames of the model MuJoCo compiled, pixel for pixel, the
// ground's checker included, for the plant, a copy of it and a plant edited
// after the copy.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "engine/mjcf_generator.h"
#include "engine/mjcf_text_model.h"
#include "engine/plant.h"
#include "model/robot_file.h"
#include "render/offscreen_renderer.h"

namespace fivelink::render::test {
namespace {

constexpr int kFrameW = 320, kFrameH = 240;

/// A frame of `m` at qpos of `plant` (the default tracking side camera).
Image frameOf(const mjModel* m, const engine::Plant& plant) {
  engine::DataPtr d(mj_makeData(m));
  mju_copy(d->qpos, plant.data()->qpos, m->nq);
  mj_forward(m, d.get());
  OffscreenRenderer r(m, kFrameW, kFrameH);
  return r.renderFrame(d.get());
}

TEST(SharedTextureRender, FramesEqualThoseOfTheCompiledModel) {
  for (const char* robot : {"dehghani", "muwu2004"}) {
    engine::Plant plant = engine::Plant::fromNamed(robot, "rigid");
    const engine::ModelPtr fresh =
        engine::compileModelFromText(engine::generateMjcf(model::loadRobot(robot), "rigid"), robot);
    ASSERT_GT(fresh->ntexdata, 0);
    ASSERT_NE(plant.model()->tex_rgb, fresh->tex_rgb);
    const Image want = frameOf(fresh.get(), plant);
    const Image got = frameOf(plant.model(), plant);
    EXPECT_EQ(got.rgb, want.rgb) << robot << ": plant";
    engine::Plant copy(plant);
    EXPECT_EQ(frameOf(copy.model(), copy).rgb, want.rgb) << robot << ": copy of the plant";
    copy.setStep(0, 0.3, 0.5, 0.05);  // an edit shows in the copy's frame only
    EXPECT_NE(frameOf(copy.model(), copy).rgb, want.rgb) << robot << ": edited copy";
    EXPECT_EQ(frameOf(plant.model(), plant).rgb, want.rgb) << robot << ": plant after its copy was edited";
  }
}

TEST(SharedTextureRender, TextureIsVisibleInTheFrame) {
  // Guards the comparison above: the same frame with the pixels of a
  // uniform texture differs, so the checker is drawn from the shared pixels.
  engine::Plant plant = engine::Plant::fromNamed("dehghani", "rigid");
  const engine::ModelPtr flat =
      engine::compileModelFromText(engine::generateMjcf(model::loadRobot("dehghani"), "rigid"), "flat");
  for (int i = 0; i < flat->ntexdata; ++i) flat->tex_rgb[i] = 200;
  EXPECT_NE(frameOf(flat.get(), plant).rgb, frameOf(plant.model(), plant).rgb);
}

}  // namespace
}  // namespace fivelink::render::test
