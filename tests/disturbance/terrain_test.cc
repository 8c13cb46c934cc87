// Terrain disturbances are real MuJoCo geometry where the keys put it: a
// robot standing on a stair tread, on a slope and on a rough block rests
// there (its foot in contact, the foot sphere's centre one radius above the
// surface along the normal).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "disturbance_fixture.h"
#include "harness/disturbance/disturbance.h"
#include "harness/run/run_setup.h"

namespace fivelink::harness::test {
namespace {

/// Stands the upright robot (posture_ct holds it; both feet at base_x) for 40 ms and
/// returns the stance foot's height above `surface` minus the sphere's
/// reach r / cos(angle); the foot must be in contact.
double restingGap(const std::string& entries, double base_x, double surface, double angle = 0.0,
                  const std::string& contact = "rigid") {
  const std::string text = "name = \"stand\"\n" + entries +
                           "\n[plant]\nrobot = \"dehghani\"\ncontact = \"" + contact +
                           "\"\n[controller]\ntype = \"posture_ct\"\n[initial]\nbase_x = " +
                           std::to_string(base_x) + "\n[stop]\nduration = 0.04\n";
  static int counter = 0;
  const Scenario s = loadScenario(writeScenarioFile("stand_" + std::to_string(++counter) + ".toml", text));
  Session session(s, false, false);
  while (session.step()) {
  }
  EXPECT_EQ(session.summary().status, RunStatus::kCompleted) << session.summary().fall_detail;
  EXPECT_TRUE(session.contacts()[0].inContact());
  const double r = session.plant().footRadius();
  return session.plant().footPosition(model::Leg::kLeft).y() - surface - r / std::cos(angle);
}

// Rigid contact settles within 1 mm (solref of models/*.xml: ~0.1-0.5 mm under
// the robot's weight); a foot on the wrong tread would be off by 10 mm or more.
constexpr double kRest = 1e-3;

TEST(TerrainTest, StairsUpPutTheTreadsAtTheirHeights) {
  const std::string stairs = "[[disturbance]]\nkind = \"stairs\"\nx_start = 0.2\nheight = 0.02\ntread = 0.2\ncount = 3\n";
  EXPECT_NEAR(restingGap(stairs, 0.3, 0.02), 0.0, kRest);
  EXPECT_NEAR(restingGap(stairs, 0.5, 0.04), 0.0, kRest);
  EXPECT_NEAR(restingGap(stairs, 1.5, 0.06), 0.0, kRest);  // the last tread runs on
}

TEST(TerrainTest, StairsDownAndListedStepsToo) {
  const std::string down = "[[disturbance]]\nkind = \"stairs\"\nx_start = 0.2\nheight = -0.02\ntread = 0.2\ncount = 2\n";
  EXPECT_NEAR(restingGap(down, 0.0, 0.0), 0.0, kRest);     // the platform before the flight
  EXPECT_NEAR(restingGap(down, 0.3, -0.02), 0.0, kRest);
  EXPECT_NEAR(restingGap(down, 0.7, -0.04), 0.0, kRest);   // the lowered ground plane
  const std::string listed = "[[disturbance]]\nkind = \"stairs\"\npositions = [0.1, 0.5, 0.9]\nheights = [0.03, 0.01, 0.05]\n";
  EXPECT_NEAR(restingGap(listed, 0.7, 0.01), 0.0, kRest);
  EXPECT_NEAR(restingGap(listed, 0.95, 0.05), 0.0, kRest);
  // The same on the Hunt-Crossley ground (its own surface model sees the boxes).
  // Hunt-Crossley: a penetration in (0, 2] mm (measured 0.7-0.8 mm with both feet sharing the
  // weight after 40 ms); a wrong surface would be off by 10 mm or more.
  EXPECT_NEAR(restingGap(listed, 0.3, 0.03, 0.0, "hunt_crossley"), -0.001, 0.001);
}

TEST(TerrainTest, SlopeTiltsTheGroundPlane) {
  const double a = 5.0 * M_PI / 180.0;
  const std::string slope = "[[disturbance]]\nkind = \"slope\"\nangle_deg = 5.0\nx_start = 0.1\n";
  EXPECT_NEAR(restingGap(slope, 0.6, 0.5 * std::tan(a), a), 0.0, kRest);
  EXPECT_NEAR(restingGap(slope, -0.3, 0.0), 0.0, kRest);  // the flat run-in before it
  // Downhill: a pitched box after the run-in, on both grounds.
  const std::string down = "[[disturbance]]\nkind = \"slope\"\nangle_deg = -4.0\n";
  const double b = -4.0 * M_PI / 180.0;
  EXPECT_NEAR(restingGap(down, 0.4, 0.4 * std::tan(b), b), 0.0, kRest);
  EXPECT_NEAR(restingGap(down, -0.3, 0.0), 0.0, kRest);
  // Hunt-Crossley: a penetration in (0, 2] mm (measured 0.7-0.8 mm with both feet sharing the
  // weight after 40 ms); a wrong surface would be off by 10 mm or more.
  EXPECT_NEAR(restingGap(down, 0.4, 0.4 * std::tan(b), b, "hunt_crossley"), -0.001, 0.001);
  EXPECT_NEAR(restingGap(slope, 0.6, 0.5 * std::tan(a), a, "hunt_crossley"), -0.001, 0.001);
}

TEST(TerrainTest, TerrainThatBeginsFarAheadLeavesTheStartOnFlatGround) {
  // 30 m ahead: beyond the 20 m a run-in platform needs for the walk, so
  // the platform must still reach back to the start (x = 0).
  const std::string up = "[[disturbance]]\nkind = \"slope\"\nangle_deg = 2.0\nx_start = 30.0\n";
  EXPECT_NEAR(restingGap(up, 0.0, 0.0), 0.0, kRest);  // not on the plane, 1 m below at x = 0
  const std::string down = "[[disturbance]]\nkind = \"slope\"\nangle_deg = -2.0\nx_start = 30.0\n";
  EXPECT_NEAR(restingGap(down, 0.0, 0.0), 0.0, kRest);
  const std::string flight = "[[disturbance]]\nkind = \"stairs\"\nx_start = 30.0\nheight = -0.02\ncount = 2\n";
  EXPECT_NEAR(restingGap(flight, 0.0, 0.0), 0.0, kRest);
  // A start far behind the slope (initial.base_x = -30): the run-in reaches back past it too.
  const std::string near = "[[disturbance]]\nkind = \"slope\"\nangle_deg = 2.0\nx_start = 0.0\n";
  EXPECT_NEAR(restingGap(near, -30.0, 0.0), 0.0, kRest);
}

// [plant.step] is the terrain entry kind = "step" written under [plant]: the
// parse puts that entry first, so the terrain, the plant's boxes and the
// start are those of the [[disturbance]] entry with the same keys; the
// resolved scenario keeps the [plant.step] keys and reads back to the same.
TEST(TerrainTest, PlantStepIsTheStepEntryFirstInTheTerrain) {
  const std::string keys = "height = -0.03\nx_start = 0.4\n";
  const Scenario a = nominalWith("", "plant.step.height = -0.03\nplant.step.x_start = 0.4\n");
  const Scenario b = nominalWith("[[disturbance]]\nkind = \"step\"\n" + keys);
  ASSERT_EQ(a.disturbances.size(), 1u);
  EXPECT_EQ(a.disturbances[0].name, kPlantStepEntry);
  EXPECT_EQ(a.disturbances[0].kind, "step");
  const RunSetup sa = resolveRunSetup(a), sb = resolveRunSetup(b);
  ASSERT_EQ(sa.terrain.boxes.size(), 1u);
  ASSERT_EQ(sb.terrain.boxes.size(), 1u);
  // A down-step: a 20 m platform 30 mm high ending at the edge, the plane left at 0.
  const TerrainBox& box = sa.terrain.boxes[0];
  EXPECT_EQ(box.x_start, 0.4 - 20.0);
  EXPECT_EQ(box.length, 20.0);
  EXPECT_EQ(box.z_bottom, 0.0);
  EXPECT_EQ(box.z_top, 0.03);
  EXPECT_EQ(sa.terrain.ground_z, 0.0);
  EXPECT_EQ(sa.terrain.first_riser, std::optional<double>(0.4));
  EXPECT_EQ(sb.terrain.boxes[0].x_start, box.x_start);
  EXPECT_EQ(sb.terrain.boxes[0].z_top, box.z_top);
  EXPECT_EQ(sb.terrain.first_riser, sa.terrain.first_riser);
  // The robot starts on the platform, the foot sphere one radius above it.
  EXPECT_EQ(sa.start.p_W_base, sb.start.p_W_base);
  EXPECT_NEAR(sa.start.p_W_base.y() - sa.plant.footRadius(), 0.03, 1e-15);
  // The resolved scenario writes the keys, not an entry, and parses back to the entry.
  EXPECT_EQ(a.resolved.get("disturbance"), nullptr);
  const Scenario again = parseScenario(a.resolved, a.source);
  ASSERT_EQ(again.disturbances.size(), 1u);
  EXPECT_EQ(again.disturbances[0].values, a.disturbances[0].values);
  // A robot standing on an up-step's tread (x in [0.5, 5.5)) rests on it.
  EXPECT_NEAR(restingGap("[[disturbance]]\nkind = \"step\"\nx_start = 0.5\nheight = 0.02\n", 0.6, 0.02), 0.0,
              kRest);
}

TEST(TerrainTest, RoughBlocksAreSeededAndInTheirOwnModel) {
  const std::string rough = "[[disturbance]]\nkind = \"rough\"\nseed = 3\nmax_height = 0.02\nblock_length = 0.1\n"
                            "x_start = 0.0\nlength = 1.0\n";
  const Scenario s = nominalWith(rough);
  const TerrainPlan plan = terrainPlan(s.disturbances, s.initial.base_x);
  ASSERT_GE(plan.boxes.size(), 8u);  // 10 blocks, a rare one below 1 µm is left out
  for (const TerrainBox& b : plan.boxes) {
    EXPECT_GE(b.z_top, 0.0);
    EXPECT_LE(b.z_top, 0.02);
    EXPECT_NEAR(b.length, 0.1, 1e-12);
  }
  // Own compiled model: more step boxes than the MJCF's four.
  EXPECT_GE(resolveRunSetup(s).plant.numSteps(), static_cast<int>(plan.boxes.size()));
  // Reproducible per seed, different across seeds.
  EXPECT_EQ(terrainPlan(nominalWith(rough).disturbances, 0.0).boxes[2].z_top, plan.boxes[2].z_top);
  const Scenario other = nominalWith("[[disturbance]]\nkind = \"rough\"\nseed = 4\nmax_height = 0.02\n"
                                     "block_length = 0.1\nx_start = 0.0\nlength = 1.0\n");
  EXPECT_NE(terrainPlan(other.disturbances, 0.0).boxes[2].z_top, plan.boxes[2].z_top);
  // A robot standing on block 3 (x in [0.3, 0.4)) rests on its top.
  EXPECT_NEAR(restingGap(rough, 0.35, plan.heightAt(0.35)), 0.0, kRest);
}

}  // namespace
}  // namespace fivelink::harness::test
