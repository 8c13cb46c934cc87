#pragma once
// Shared helpers for the engine tests: every test fails on any MuJoCo warning
// (mju_warning text or a mjData::warning counter), as MuJoCo's own fixture does.
#include <gtest/gtest.h>

#include <string>

#include <mujoco/mujoco.h>

#include "engine/plant.h"
#include "model/types.h"

namespace fivelink::testing {

class EngineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    engine::ensureMujocoRuntime();
    warnings_at_start_ = engine::mujocoWarningCount();
  }
  void TearDown() override {
    EXPECT_EQ(engine::mujocoWarningCount(), warnings_at_start_)
        << "MuJoCo warning: " << engine::lastMujocoWarning();
  }
  /// Fails the test if the plant's warning counters are set.
  static void expectNoWarnings(const engine::Plant& p) {
    const engine::WarningReport w = p.warnings();
    EXPECT_FALSE(w.any()) << p.name() << ": " << w.describe();
  }
  long warnings_at_start_ = 0;
};

/// "Locked robot": armature 1e8 kg·m² (or kg) on every DOF except root_z (and
/// root_x if `free_x`), so the robot moves as one rigid body vertically; every
/// contact then sees the effective mass of the whole robot and the static
/// penetration is the per-unit-mass formula of the MJCF comment.
inline void lockAllButRoot(engine::Plant& plant, bool free_x) {
  mjModel* m = plant.mutableModel();
  const int dz = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "root_z")];
  const int dx = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "root_x")];
  for (int i = 0; i < m->nv; ++i) {
    if (i == dz || (free_x && i == dx)) continue;
    m->dof_armature[i] = 1e8;
  }
}

/// Stance leg straight and vertical under an upright torso, swing leg folded
/// (foot ~7 cm up), stance foot tip at (0, base_height).
inline model::FloatingState onOneLeg(model::Leg stance, double base_height) {
  constexpr double kPi = 3.14159265358979323846;
  model::FloatingState s;
  s.stance = stance;
  s.theta = model::Vec5(0.0, 0.0, 0.0, kPi + 0.5, kPi - 0.3);
  s.p_W_base = model::Vec2(0.0, base_height);
  return s;
}

/// The four MJCF plants.
inline const char* const kPlants[4][2] = {
    {"dehghani", "rigid"}, {"dehghani", "soft"}, {"muwu2004", "rigid"}, {"muwu2004", "soft"}};

}  // namespace fivelink::testing
