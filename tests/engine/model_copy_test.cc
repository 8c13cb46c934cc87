// engine::copyModel and the model caches' copies: a plant's model holds every
// array of the compiled model byte for byte, except that its texture pixels
// are those of the model kept until exit (not copied per plant); copies of a
// plant share them too and outlive the plant they came from; a model
// compiled for one plant alone is copied whole; and a plant whose model
// shares the pixels simulates bit for bit like the model MuJoCo compiled.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include <mujoco/mjxmacro.h>
#include <mujoco/mujoco.h>

#include "engine/mjcf_generator.h"
#include "engine/mjcf_text_model.h"
#include "engine/mujoco_runtime.h"
#include "engine/plant.h"
#include "engine_fixture.h"
#include "model/robot_file.h"

namespace fivelink::testing {
namespace {

using engine::ModelPtr;
using engine::Plant;

bool pixelsInOwnBuffer(const mjModel* m) {
  const auto* begin = static_cast<const mjtByte*>(m->buffer);
  return m->tex_rgb >= begin && m->tex_rgb < begin + m->nbuffer;
}

/// Every array and every size of `a` equal to `b`'s, byte for byte (the
/// buffers' total sizes aside); `what` names the pair in failures.
void expectSameModel(const mjModel* a, const mjModel* b, const std::string& what) {
#define X(name) \
  if (std::strcmp(#name, "nbuffer") != 0) EXPECT_EQ(a->name, b->name) << what << ": " #name;
  MJMODEL_INTS
#undef X
  EXPECT_EQ(std::memcmp(&a->opt, &b->opt, sizeof(mjOption)), 0) << what << ": opt";
  EXPECT_EQ(std::memcmp(&a->vis, &b->vis, sizeof(mjVisual)), 0) << what << ": vis";
  EXPECT_EQ(std::memcmp(&a->stat, &b->stat, sizeof(mjStatistic)), 0) << what << ": stat";
  MJMODEL_POINTERS_PREAMBLE(a)
#define X(type, name, nr, nc)                                                                            \
  EXPECT_EQ(std::memcmp(a->name, b->name, sizeof(type) * static_cast<size_t>(a->nr) * (nc)), 0) << what \
                                                                                                   << ": " #name;
  MJMODEL_POINTERS
#undef X
}

/// The generated dehghani rigid plant as MuJoCo compiles it, no cache.
ModelPtr freshDehghani() {
  return engine::compileModelFromText(engine::generateMjcf(model::loadRobot("dehghani"), "rigid"), "fresh");
}

class ModelCopyTest : public EngineTest {};

TEST_F(ModelCopyTest, PlantModelSharesOnlyThePixels) {
  const ModelPtr fresh = freshDehghani();
  ASSERT_GT(fresh->ntexdata, 0) << "the generated plants carry the ground's checker texture";
  EXPECT_TRUE(pixelsInOwnBuffer(fresh.get()));
  const Plant plant = Plant::fromNamed("dehghani", "rigid");
  const mjModel* m = plant.model();
  EXPECT_FALSE(pixelsInOwnBuffer(m));
  EXPECT_LE(m->nbuffer + m->ntexdata, fresh->nbuffer + 8);  // the pixels are not in the plant's buffer
  expectSameModel(m, fresh.get(), "plant vs fresh compile");
  const Plant other = Plant::fromNamed("dehghani", "rigid");
  EXPECT_EQ(other.model()->tex_rgb, m->tex_rgb);  // one copy of the pixels per process
  EXPECT_NE(other.model()->buffer, m->buffer);    // everything else per plant
}

TEST_F(ModelCopyTest, CopiesOfAPlantShareThePixelsAndOutliveIt) {
  const ModelPtr fresh = freshDehghani();
  auto first = std::make_unique<Plant>(Plant::fromNamed("dehghani", "rigid"));
  first->setFriction(0.4);  // an edit made before the copy is carried over
  const Plant copy(*first);
  const mjtByte* pixels = first->model()->tex_rgb;
  first.reset();
  EXPECT_EQ(copy.model()->tex_rgb, pixels);
  EXPECT_EQ(std::memcmp(copy.model()->tex_rgb, fresh->tex_rgb, fresh->ntexdata), 0);
  EXPECT_DOUBLE_EQ(copy.friction(), 0.4);
  // a whole model copied by copyModel keeps its own pixels
  const ModelPtr whole = engine::copyModel(fresh.get());
  EXPECT_TRUE(pixelsInOwnBuffer(whole.get()));
  expectSameModel(whole.get(), fresh.get(), "copyModel of a compiled model");
  const ModelPtr shared = engine::copyModel(copy.model());
  EXPECT_EQ(shared->tex_rgb, pixels);
}

TEST_F(ModelCopyTest, ModelWithoutTexturesIsCopiedWhole) {
  std::string xml = engine::generateMjcf(model::loadRobot("dehghani"), "rigid");
  const size_t tex = xml.find("<texture ");
  ASSERT_NE(tex, std::string::npos);
  xml.erase(tex, xml.find('\n', tex) - tex);
  const size_t attr = xml.find(" texture=\"grid\"");
  ASSERT_NE(attr, std::string::npos);
  xml.erase(attr, std::strlen(" texture=\"grid\""));
  const ModelPtr fresh = engine::compileModelFromText(xml, "no texture");
  ASSERT_EQ(fresh->ntexdata, 0);
  const ModelPtr copy = engine::compileModelCopyFromText(xml, "no texture");
  expectSameModel(copy.get(), fresh.get(), "cached copy without textures");
  const ModelPtr again = engine::copyModel(copy.get());
  expectSameModel(again.get(), fresh.get(), "copy of that copy");
  const Plant plant(engine::compileModelCopyFromText(xml, "no texture"), "no texture", "");
  const Plant plant_copy(plant);
  expectSameModel(plant_copy.model(), fresh.get(), "plant copy");
}

TEST_F(ModelCopyTest, SharedPixelsSimulateLikeTheCompiledModel) {
  Plant plant = Plant::fromNamed("dehghani", "rigid");
  plant.setState(onOneLeg(model::Leg::kLeft, plant.footRadius()));
  const ModelPtr fresh = freshDehghani();
  engine::DataPtr d(mj_makeData(fresh.get()));
  mj_copyData(d.get(), fresh.get(), plant.data());
  for (int i = 0; i < 400; ++i) {
    plant.step();
    mj_step(fresh.get(), d.get());
  }
  EXPECT_GT(d->ncon, 0);  // through contact
  EXPECT_EQ(std::memcmp(plant.data()->qpos, d->qpos, sizeof(mjtNum) * fresh->nq), 0);
  EXPECT_EQ(std::memcmp(plant.data()->qvel, d->qvel, sizeof(mjtNum) * fresh->nv), 0);
  expectNoWarnings(plant);
}

}  // namespace
}  // namespace fivelink::testing
