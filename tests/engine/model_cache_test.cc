// The per-process model cache (engine::loadModelCopy) and the split engine
// step: a plant built from the cache simulates bit for bit like a fresh
// mj_loadXML, plants own independent copies, an edited MJCF file is compiled
// again, and the Hunt-Crossley ground between mj_step1 and mj_step2 gives the
// same trajectory as apply() + mj_step.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/hunt_crossley_ground.h"
#include "engine_fixture.h"

namespace fivelink::testing {
namespace {

using engine::HuntCrossleyGround;
using engine::Plant;
using model::Leg;

class ModelCacheTest : public EngineTest {};

/// A hand-written MJCF plant file (tests/fixtures/mjcf).
std::string fixtureMjcf(const std::string& stem) {
  return std::string(FIVELINK_TEST_SOURCE_DIR) + "/tests/fixtures/mjcf/" + stem + ".xml";
}

/// qpos and qvel of `a` and `b` equal to the last bit.
void expectSameState(const Plant& a, const Plant& b) {
  const mjModel* m = a.model();
  EXPECT_EQ(std::memcmp(a.data()->qpos, b.data()->qpos, sizeof(mjtNum) * m->nq), 0);
  EXPECT_EQ(std::memcmp(a.data()->qvel, b.data()->qvel, sizeof(mjtNum) * m->nv), 0);
}

TEST_F(ModelCacheTest, CompilesOncePerFileAndCopiesPerPlant) {
  const std::string path = fixtureMjcf("dehghani_soft");
  Plant first(path);
  const long compiled = engine::compiledModelCount();
  Plant second(path);
  EXPECT_EQ(engine::compiledModelCount(), compiled);  // served from the cache
  EXPECT_NE(first.model(), second.model());           // each plant owns its copy
  first.setFriction(0.3);
  EXPECT_DOUBLE_EQ(second.friction(), 1.0);  // an edit stays in its copy
  Plant third(path);
  EXPECT_DOUBLE_EQ(third.friction(), 1.0);  // and never reaches the cache
}

TEST_F(ModelCacheTest, CopySimulatesLikeAFreshLoad) {
  const std::string path = fixtureMjcf("muwu2004_rigid");
  Plant cached(path);
  cached.setState(onOneLeg(Leg::kLeft, cached.footRadius()));
  const engine::ModelPtr fresh = engine::loadModel(path);  // mj_loadXML, no cache
  engine::DataPtr d(mj_makeData(fresh.get()));
  mj_copyData(d.get(), fresh.get(), cached.data());
  for (int i = 0; i < 400; ++i) {
    cached.step();
    mj_step(fresh.get(), d.get());
  }
  EXPECT_GT(d->ncon, 0);  // through contact
  EXPECT_EQ(std::memcmp(cached.data()->qpos, d->qpos, sizeof(mjtNum) * fresh->nq), 0);
  EXPECT_EQ(std::memcmp(cached.data()->qvel, d->qvel, sizeof(mjtNum) * fresh->nv), 0);
}

TEST_F(ModelCacheTest, EditedFileIsCompiledAgain) {
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() / "fivelink_model_cache_test.xml";
  std::ifstream in(fixtureMjcf("dehghani_rigid"));
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  {
    std::ofstream out(tmp);
    out << xml;
  }
  const double dt0 = Plant(tmp.string()).timestep();
  const size_t at = xml.find("timestep=\"0.00025\"");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, std::strlen("timestep=\"0.00025\""), "timestep=\"0.0005\"");
  {
    std::ofstream out(tmp);
    out << xml;
  }
  EXPECT_DOUBLE_EQ(dt0, 0.00025);
  EXPECT_DOUBLE_EQ(Plant(tmp.string()).timestep(), 0.0005);
  std::filesystem::remove(tmp);
}

TEST_F(ModelCacheTest, HuntCrossleySplitStepMatchesApplyThenStep) {
  Plant a = Plant::fromNamed("dehghani", "soft");
  Plant b = Plant::fromNamed("dehghani", "soft");
  HuntCrossleyGround ga(a), gb(b);
  for (Plant* p : {&a, &b}) {
    model::FloatingState s = onOneLeg(Leg::kLeft, p->footRadius() + 0.002);  // drops 2 mm
    s.dtheta(2) = 0.3;
    p->setState(s);
  }
  int steps_in_contact = 0;
  for (int i = 0; i < 2000; ++i) {
    ga.apply(a, a.timestep());
    a.step();
    gb.stepOnce(b);
    if (ga.penetration(Leg::kLeft) > 0.0) ++steps_in_contact;
    ASSERT_EQ(ga.penetration(Leg::kLeft), gb.penetration(Leg::kLeft)) << "step " << i;
  }
  expectSameState(a, b);
  EXPECT_GT(steps_in_contact, 100);  // the comparison went through contact
}

}  // namespace
}  // namespace fivelink::testing
