// Contact behaviour of the four plants: static penetration (rigid < 0.3 mm,
// soft ≈ 3 mm), contact-force sign and frame, steps, softness edits, fall
// detection and touchdown detection.
#include <cmath>
#include <cstdio>

#include "engine/touchdown.h"
#include "engine_fixture.h"

namespace fivelink::testing {
namespace {

using engine::Plant;
using model::Leg;
using model::Vec2;
using model::Vec5;




double settle(Plant& plant, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / plant.timestep()));
  plant.step(n);
  plant.forward();  // contacts of the final state
  return plant.time();
}

class ContactTest : public EngineTest, public ::testing::WithParamInterface<int> {};

TEST_P(ContactTest, StaticPenetrationAndWeightOnOneFoot) {
  const std::string set = kPlants[GetParam()][0], contact = kPlants[GetParam()][1];
  Plant plant = Plant::fromNamed(set, contact);
  lockAllButRoot(plant, false);
  for (Leg stance : {Leg::kLeft, Leg::kRight}) {
    plant.reset();
    plant.setState(onOneLeg(stance, plant.footRadius()));
    ASSERT_GT(plant.footPosition(model::other(stance)).y(), 0.05);
    settle(plant, 1.0);
    const double penetration = plant.footRadius() - plant.footPosition(stance).y();
    const auto feet = plant.footContacts();
    const double weight = plant.totalMass() * 9.81;
    std::printf("[ measure  ] %s/%s stance %d: penetration %.4f mm, F = (%.4f, %.4f) N, mg = %.4f N\n",
                set.c_str(), contact.c_str(), static_cast<int>(stance), penetration * 1e3,
                feet[static_cast<int>(stance)].force_W.x(), feet[static_cast<int>(stance)].force_W.y(),
                weight);
    EXPECT_GT(feet[static_cast<int>(stance)].num_contacts, 0);
    EXPECT_EQ(feet[static_cast<int>(model::other(stance))].num_contacts, 0);
    // Force ON the foot FROM the ground carries the weight: after 1 s the
    // residual motion is < 1e-6 of g (critically / 0.5-damped spring).
    EXPECT_NEAR(feet[static_cast<int>(stance)].force_W.y(), weight, 1e-3 * weight);
    EXPECT_NEAR(feet[static_cast<int>(stance)].force_W.x(), 0.0, 1e-3 * weight);
    EXPECT_FALSE(plant.nonFootGroundContact());
    if (contact == "rigid") {
      EXPECT_GT(penetration, 0.0);
      EXPECT_LT(penetration, 0.3e-3);  // rigid plants: < 0.3 mm (observed 0.005 mm)
    } else {
      // Design value (1 − d)·g/(n k) = 3.0 mm (MJCF comment); 5 % covers the
      // solimp transition width and the residual settling (observed < 0.5 %).
      EXPECT_NEAR(penetration, 3.0e-3, 0.15e-3);
    }
  }
  expectNoWarnings(plant);
}

TEST_P(ContactTest, StandingOnTwoFeetSumsToWeight) {
  const std::string set = kPlants[GetParam()][0], contact = kPlants[GetParam()][1];
  Plant plant = Plant::fromNamed(set, contact);
  lockAllButRoot(plant, false);
  plant.reset();  // keyframe "stand": both feet under the hip, touching
  settle(plant, 1.0);
  const auto feet = plant.footContacts();
  const double weight = plant.totalMass() * 9.81;
  EXPECT_GT(feet[0].normalForce(), 0.0);
  EXPECT_GT(feet[1].normalForce(), 0.0);
  // Same settling argument as above: 1e-3 of the weight.
  EXPECT_NEAR(feet[0].normalForce() + feet[1].normalForce(), weight, 1e-3 * weight);
  expectNoWarnings(plant);
}

// Tangential component and frame rotation: push the locked robot forward with
// F = 0.2 m g at the torso COM; friction (μ = 1) must push back on the foot.
TEST_P(ContactTest, FrictionForceOpposesPush) {
  const std::string set = kPlants[GetParam()][0], contact = kPlants[GetParam()][1];
  Plant plant = Plant::fromNamed(set, contact);
  lockAllButRoot(plant, true);
  plant.setState(onOneLeg(Leg::kLeft, plant.footRadius()));
  settle(plant, 0.5);
  const double push = 0.2 * plant.totalMass() * 9.81;
  plant.mutableData()->xfrc_applied[6 * plant.bodyId(engine::Link::kTorso) + 0] = push;
  const double x0 = plant.footPosition(Leg::kLeft).x();
  settle(plant, 0.5);
  const auto feet = plant.footContacts();
  const double creep = (plant.footPosition(Leg::kLeft).x() - x0) / 0.5;
  std::printf("[ measure  ] %s/%s push %.2f N: F_x = %.4f N, creep %.3g m/s\n", set.c_str(),
              contact.c_str(), push, feet[0].force_W.x(), creep);
  // Steady state: F_x = −push (a creeping soft contact is in force balance too);
  // 1 % covers the remaining acceleration of the creep transient.
  EXPECT_NEAR(feet[0].force_W.x(), -push, 0.01 * push);
  EXPECT_GT(feet[0].force_W.y(), 0.0);
  // Elliptic cone, impratio 100 (MJCF comment): observed creep 1e-5 m/s (rigid),
  // 2-4e-4 m/s (soft); the bounds are ~10x that.
  EXPECT_LT(std::abs(creep), contact == "rigid" ? 5e-4 : 5e-3);
  expectNoWarnings(plant);
}

TEST_P(ContactTest, StepBoxCanBeAddedMovedAndRemoved) {
  const std::string set = kPlants[GetParam()][0], contact = kPlants[GetParam()][1];
  Plant plant = Plant::fromNamed(set, contact);
  lockAllButRoot(plant, false);
  const double h = 0.02;  // seed 002's 20 mm up-step
  plant.setStep(0, -0.2, 0.5, h);
  plant.setState(onOneLeg(Leg::kRight, h + plant.footRadius()));
  settle(plant, 1.0);
  const double pen_rigid_bound = contact == "rigid" ? 0.3e-3 : 3.3e-3;  // as above
  const double tip = plant.footPosition(Leg::kRight).y();
  EXPECT_GT(tip, h + plant.footRadius() - pen_rigid_bound);
  EXPECT_LT(tip, h + plant.footRadius());
  EXPECT_GT(plant.footContacts()[1].num_contacts, 0);
  // Move the step away: the robot falls to the ground.
  plant.setStep(0, 1.0, 0.5, h);
  settle(plant, 1.0);
  EXPECT_LT(plant.footPosition(Leg::kRight).y(), plant.footRadius());
  plant.disableStep(0);
  EXPECT_THROW(plant.setStep(4, 0.0, 0.5, h), std::out_of_range);
  EXPECT_THROW(plant.setStep(0, 0.0, -0.5, h), std::invalid_argument);
  EXPECT_THROW(plant.setStep(0, 0.0, 0.5, NAN), std::invalid_argument);
  expectNoWarnings(plant);
}

TEST_P(ContactTest, FallIsDetected) {
  const std::string set = kPlants[GetParam()][0], contact = kPlants[GetParam()][1];
  Plant plant = Plant::fromNamed(set, contact);
  EXPECT_FALSE(plant.nonFootGroundContact());
  // Torso lying on the ground: pitch π/2, hip 2 cm up (capsule radius 3.5 cm).
  model::FloatingState s;
  s.stance = Leg::kLeft;
  s.theta = Vec5(M_PI / 2, M_PI / 2, M_PI / 2, 3 * M_PI / 2, 3 * M_PI / 2);
  s.p_W_base = Vec2(-0.9, 0.02);
  plant.setState(s);
  int geom = -1;
  EXPECT_TRUE(plant.nonFootGroundContact(&geom));
  EXPECT_GE(geom, 0);
  const std::string gname = mj_id2name(plant.model(), mjOBJ_GEOM, geom);
  EXPECT_EQ(gname.find("foot"), std::string::npos) << gname;
}

INSTANTIATE_TEST_SUITE_P(Plants, ContactTest, ::testing::Range(0, 4));

class SoftnessEditTest : public EngineTest {};

TEST_F(SoftnessEditTest, RigidPlantMadeSoftPenetratesThreeMillimetres) {
  Plant rigid = Plant::fromNamed("dehghani", "rigid");
  const Plant soft = Plant::fromNamed("dehghani", "soft");
  rigid.setContactSoftness(soft.contactSoftness());
  lockAllButRoot(rigid, false);
  rigid.setState(onOneLeg(Leg::kLeft, rigid.footRadius()));
  // Rigid timestep (0.25 ms) is finer than needed for the soft spring: fine.
  settle(rigid, 1.0);
  EXPECT_NEAR(rigid.footRadius() - rigid.footPosition(Leg::kLeft).y(), 3.0e-3, 0.15e-3);
  engine::ContactSoftness bad = soft.contactSoftness();
  bad.solimp[0] = 1.5;
  EXPECT_THROW(rigid.setContactSoftness(bad), std::invalid_argument);
  expectNoWarnings(rigid);
}

TEST(TouchdownDetector, IgnoresBouncesAndFiresOnce) {
  engine::TouchdownDetector td(10.0, 3);
  EXPECT_FALSE(td.update(50.0));
  EXPECT_FALSE(td.update(50.0));
  EXPECT_FALSE(td.update(0.0));  // bounce: counter restarts
  EXPECT_FALSE(td.update(50.0));
  EXPECT_FALSE(td.update(50.0));
  EXPECT_TRUE(td.update(50.0));
  EXPECT_FALSE(td.update(50.0));  // disarmed after firing
  td.arm();
  EXPECT_FALSE(td.update(5.0));  // below threshold
  EXPECT_THROW(engine::TouchdownDetector(0.0, 3), std::invalid_argument);
  EXPECT_THROW(engine::TouchdownDetector(1.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace fivelink::testing
