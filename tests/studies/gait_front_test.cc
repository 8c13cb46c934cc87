// The gait front end to end on 2 Table 2 points (the unconstrained optimum
// and Δζ² ≤ 0.79): optimisation warm-started along the chain, gait files,
// MuJoCo runs of law (40) from 0.8 ζ0*, the one counting rule on both, and
// front.json / front.png.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "harness/harness_fixture.h"
#include "studies/gait_front.h"

namespace fivelink::harness::test {
namespace {

TEST(GaitFront, TwoTable2PointsWalkedOnMuJoCo) {
  ::setenv("FIVELINK_DATA_DIR", FIVELINK_TEST_SOURCE_DIR, 0);  // scripts/plot_front.py
  const fs::path dir = scratchDir("front");
  FrontOptions o;
  o.out_dir = dir.string();
  o.postures_file = sourcePath("models/gaits/table2_postures.toml");
  o.scenario = sourcePath("scenarios/dehghani_perturbed.toml");
  o.modes = {"table2"};
  o.c_values = {0.95, 0.79};
  o.quiet = true;
  const FrontOutcome r = runGaitFront(o);
  ASSERT_TRUE(fs::exists(dir / "front.json"));
  EXPECT_GT(fs::file_size(dir / "front.png"), 10000u);
  std::ifstream in(dir / "front.json");
  const nlohmann::json f = nlohmann::json::parse(in);
  EXPECT_EQ(f, r.front);
  const auto& pts = f["points"];
  ASSERT_EQ(pts.size(), 2u);
  // The unconstrained optimum is the committed gait (Δζ² 0.811); the second
  // point is held at the bound and costs more work.
  EXPECT_NEAR(pts[0]["delta_zeta_sq"].get<double>(), 0.8107, 5e-4);
  EXPECT_LE(pts[1]["delta_zeta_sq"].get<double>(), 0.79 + 1e-6);
  EXPECT_GT(pts[1]["work"].get<double>(), pts[0]["work"].get<double>());
  for (const auto& p : pts) {
    EXPECT_EQ(p["postures"], "table2");
    EXPECT_TRUE(fs::exists(dir / p["gait_file"].get<std::string>()));
    EXPECT_EQ(p["engine"]["status"], "completed") << p.dump();
    ASSERT_TRUE(p["steps_predicted"].is_number()) << p.dump();
    ASSERT_TRUE(p["steps_engine"].is_number()) << p.dump();
    // Predicted from the map at 2 %: 11 (0.811) and 10 (0.79); measured 10
    // and 9. The engine's fixed point sits ~1.7 % below ζ0*
    // (docs/results/dehghani.md), so it starts a little closer to its own:
    // within ±2 touchdowns.
    EXPECT_NEAR(p["steps_engine"].get<int>(), p["steps_predicted"].get<int>(), 2) << p.dump();
    for (const char* tol : {"0.01", "0.02", "0.05"}) {
      EXPECT_TRUE(p["steps_predicted_by_tol"][tol].is_number()) << tol;
      EXPECT_TRUE(p["steps_engine_by_tol"][tol].is_number()) << tol;
    }
    // A looser tolerance never needs more touchdowns.
    EXPECT_LE(p["steps_engine_by_tol"]["0.05"].get<int>(), p["steps_engine_by_tol"]["0.01"].get<int>());
  }
  EXPECT_EQ(pts[0]["steps_predicted"].get<int>(), 11);  // closed form: ln(0.0396/0.36)/ln(0.8107) = 10.5
  EXPECT_FALSE(f["answer"]["exists"].get<bool>());  // 9-10 touchdowns: not "about 4"
  EXPECT_EQ(f["modes"]["table2"]["feasible_points"].get<int>(), 2);
}

}  // namespace
}  // namespace fivelink::harness::test
