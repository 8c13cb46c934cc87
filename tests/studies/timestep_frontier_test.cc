// plant.timestep and the timestep frontier: the key sets the engine step
// (and nothing else: the solref stays in physical units), and the frontier
// compares each point with the finest timestep's run of the same case.
#include <gtest/gtest.h>

#include "harness/harness_fixture.h"
#include "harness/run/session.h"
#include "studies/timestep_frontier.h"

namespace fivelink::harness::test {
namespace {

TEST(TimestepKey, SetsTheEngineStepOnly) {
  const Scenario base = loadWithOverrides(sourcePath("scenarios/muwu_dsp_nominal.toml"), "");
  const Scenario fine = loadWithOverrides(sourcePath("scenarios/muwu_dsp_nominal.toml"), "plant.timestep = 1e-4");
  const Session a(base, false, false), b(fine, false, false);
  EXPECT_DOUBLE_EQ(a.plant().timestep(), 2.5e-4);  // the MJCF's
  EXPECT_DOUBLE_EQ(b.plant().timestep(), 1e-4);
  EXPECT_EQ(a.plant().contactSoftness().solref, b.plant().contactSoftness().solref);
}

TEST(TimestepFrontier, ComparesWithTheFinestRun) {
  const FrontierReport r = runTimestepFrontier(
      {{"DSP sliding mode, rigid", "scenarios/muwu_dsp_nominal.toml", "accuracy"}}, {1e-4, 5e-4}, 2, 0);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_DOUBLE_EQ(r.points[0].dt_ms, 0.1);
  EXPECT_DOUBLE_EQ(r.points[1].dt_ms, 0.5);
  for (const auto& p : r.points) {
    EXPECT_EQ(p.status, "completed") << p.note;
    EXPECT_GT(p.cpu_ms_per_sim_s, 0.0);
    EXPECT_GT(p.max_tracking_error, 0.0);
  }
  EXPECT_EQ(r.points[0].tracking_vs_finest, 0.0);  // the reference itself
  // √k·dt of the rigid solref (k = 2e5 1/s², models/robots/muwu2004.toml) at 0.5 ms.
  EXPECT_NEAR(r.points[1].sqrt_k_dt, std::sqrt(2e5) * 5e-4, 1e-12);
  EXPECT_NEAR(r.points[1].b_dt, 900 * 5e-4, 1e-12);
  EXPECT_TRUE(r.toJson()["points"].is_array());
}

}  // namespace
}  // namespace fivelink::harness::test
