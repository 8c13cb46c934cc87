// Analytic floating model vs MuJoCo: mass matrix, bias, forward accelerations
// at 100 random states per model, and the check's power to fail.
#include <random>

#include "engine/dynamics_crosscheck.h"
#include "engine_fixture.h"
#include "model/params.h"

namespace fivelink::testing {
namespace {

using engine::DynamicsCrossCheck;
using engine::Plant;
using model::Leg;

// Bound 1e-9. Observed maxima over 200 samples: M 2.5e-15,
// h 8.4e-16, q̈ 2.6e-14 (double round-off through two different algorithms),
// so 1e-9 leaves five orders of margin and still catches a 1e-7 parameter error.
constexpr double kCrossTol = 1e-9;

class CrossCheckTest : public EngineTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(CrossCheckTest, HundredRandomStatesAgree) {
  const std::string name = GetParam();
  const auto r = engine::runDynamicsCrossCheck(name, 100, 2024);
  EXPECT_EQ(r.samples, 100);
  EXPECT_LT(r.max.mass_matrix, kCrossTol) << name;
  EXPECT_LT(r.max.bias, kCrossTol) << name;
  EXPECT_LT(r.max.acceleration, kCrossTol) << name;
}

TEST_P(CrossCheckTest, PerStateBothStanceLegs) {
  const std::string name = GetParam();
  DynamicsCrossCheck check(Plant::fromNamed(name, "rigid"), model::namedParams(name));
  std::mt19937_64 rng(7);
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    for (int k = 0; k < 10; ++k) {
      const auto s = engine::randomCheckState(rng, leg);
      const auto tau = engine::randomCheckTorques(rng, check.plant().hasAnkles());
      const auto e = check.compare(s, tau);
      EXPECT_LT(e.max(), kCrossTol) << name << " stance " << static_cast<int>(leg);
    }
  }
}

// The cross-check must be able to fail: a 0.1 % error in one parameter of the
// analytic side (thigh mass, shank COM, torso inertia) is far above 1e-9.
TEST_P(CrossCheckTest, PerturbedParameterIsDetected) {
  const std::string name = GetParam();
  const model::PhysicalParams nominal = model::namedParams(name);
  for (int which = 0; which < 3; ++which) {
    model::Mismatch mm;
    if (which == 0) mm.thigh[0].mass = 1.001;
    if (which == 1) mm.shank[1].com = 1.001;
    if (which == 2) mm.torso.inertia = 1.001;
    const model::PhysicalParams wrong = model::applyMismatch(nominal, mm);
    const auto r = engine::runDynamicsCrossCheck(name, 20, 5, &wrong);
    EXPECT_GT(r.max.max(), 1e-6) << name << " perturbation " << which;
  }
}

// Engine-side edits (Plant::scaleLink) and the analytic mismatch constructor
// describe the same robot.
TEST_P(CrossCheckTest, ScaledPlantMatchesMismatchedModel) {
  const std::string name = GetParam();
  Plant plant = Plant::fromNamed(name, "rigid");
  plant.scaleLink(engine::Link::kTorso, 1.2, 0.8, 1.1);
  plant.scaleLink(engine::Link::kLeftThigh, 0.9, 1.3, 0.7);
  plant.scaleLink(engine::Link::kRightShank, 1.1, 1.05, 1.2);
  model::Mismatch mm;
  mm.torso = {1.2, 1.0, 0.8, 1.1};
  mm.thigh[0] = {0.9, 1.0, 1.3, 0.7};
  mm.shank[1] = {1.1, 1.0, 1.05, 1.2};
  const auto params = model::applyMismatch(model::namedParams(name), mm);
  DynamicsCrossCheck check(plant, params);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20; ++k) {
    const auto s = engine::randomCheckState(rng, k % 2 ? Leg::kRight : Leg::kLeft);
    const auto tau = engine::randomCheckTorques(rng, plant.hasAnkles());
    EXPECT_LT(check.compare(s, tau).max(), kCrossTol);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CrossCheckTest, ::testing::Values("dehghani", "muwu2004", "rabbit"));

}  // namespace
}  // namespace fivelink::testing
