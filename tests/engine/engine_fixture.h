#pragma once
// Shared helpers for the engine tests: every test fails on any MuJoCo warning
// (mju_warning text or a mjData::warning counter), as MuJoCo's own fixture does.
#include <gtest/gtest.h>

#include <string>

#include "engine/plant.h"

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

/// The four MJCF plants.
inline const char* const kPlants[4][2] = {
    {"dehghani", "rigid"}, {"dehghani", "soft"}, {"muwu2004", "rigid"}, {"muwu2004", "soft"}};

}  // namespace fivelink::testing
