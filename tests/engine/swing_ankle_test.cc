// muwu2004: the plant-side swing-foot levelling PD keeps the light swing foot
// flat while the leg swings (the analytic model has no foot to control).
#include <cmath>
#include <cstdio>

#include "engine_fixture.h"

namespace fivelink::testing {
namespace {

using model::Leg;
using model::Vec5;

class SwingAnkleTest : public EngineTest {};

TEST_F(SwingAnkleTest, SwingFootStaysLevelDuringFastSwing) {
  engine::Plant plant = engine::Plant::fromNamed("muwu2004", "rigid");
  plant.setContactsEnabled(false);
  const mjModel* m = plant.model();
  const int qa = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "r_ankle")];
  const int qh = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "r_hip")];
  const int qk = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "r_knee")];
  const int qp = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root_pitch")];
  model::FloatingState s;
  s.theta = Vec5(0.2, 0.2, 0.0, M_PI - 0.3, M_PI - 0.3);
  s.dtheta = Vec5(0.0, 0.0, 0.0, 3.0, 4.0);  // swing leg moving forward fast
  plant.setState(s);
  double worst = 0.0;
  const int n = static_cast<int>(0.2 / plant.timestep());  // one swing
  for (int k = 0; k < n; ++k) {
    // Swing hip/knee torques of 5 / -2.5 N·m on top of 3-4 rad/s initial rates.
    plant.setJointTorques(Leg::kLeft, Vec5(0.0, 0.0, 0.0, 5.0, -2.5));
    plant.step();
    const mjtNum* q = plant.data()->qpos;
    worst = std::max(worst, std::abs(q[qp] + q[qh] + q[qk] + q[qa]));
  }
  std::printf("[ measure  ] max swing-foot pitch %.4f rad\n", worst);
  // Observed 0.0038 rad (foot inertia ~3e-4 kg·m² against kp = 20 N·m/rad);
  // 0.04 rad is 10x that and keeps the toe within 4 mm of the foot plane.
  EXPECT_LT(worst, 0.04);
  expectNoWarnings(plant);
}

}  // namespace
}  // namespace fivelink::testing
