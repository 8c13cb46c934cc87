// HuntCrossleyGround on the dehghani MuJoCo plant: static penetration of the
// 15 kg robot on one foot (seed: about 3 mm), stick/slide against a push with
// the friction sign, step boxes as ground height, native contact kept for the
// non-foot geoms (fall detection), and the xfrc_applied-at-xipos semantics.
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "engine/hunt_crossley_ground.h"
#include "engine_fixture.h"

namespace fivelink::testing {
namespace {

using engine::HuntCrossleyGround;
using engine::HuntCrossleyParams;
using engine::Plant;
using model::Leg;
using model::Vec2;
using model::Vec5;

constexpr double kGravity = 9.81;



/// Heavily damped Hunt-Crossley (δ_v = 1.2e7 N·s/m^2.5: 2000 N·s/m at 3 mm,
/// damping ratio ~0.5 for 15 kg): the static penetration does not depend on δ_v.
HuntCrossleyParams damped() {
  HuntCrossleyParams p;
  p.delta_v = 1.2e7;
  return p;
}

class HuntCrossleyGroundTest : public EngineTest {};

TEST_F(HuntCrossleyGroundTest, DisablesOnlyFootContact) {
  Plant plant = Plant::fromNamed("dehghani", "rigid");
  const mjModel* m = plant.model();
  const int shank = mj_name2id(m, mjOBJ_GEOM, "l_shank");
  const int shank_contype = m->geom_contype[shank];
  HuntCrossleyGround ground(plant);
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const int g = plant.footGeoms(leg)[0];
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
  }
  EXPECT_EQ(m->geom_contype[shank], shank_contype);
  // Standing keyframe: no native foot contact, HC contacts on both feet.
  plant.forward();
  for (const auto& c : plant.footContacts()) EXPECT_FALSE(c.inContact());
  // Sink the robot 12 mm: the shank capsule (its bottom 10 mm above the foot
  // sphere's) touches the ground natively, so falls are still detected.
  model::FloatingState s = onOneLeg(Leg::kLeft, plant.footRadius() - 0.012);
  plant.setState(s);
  int geom = -1;
  EXPECT_TRUE(plant.nonFootGroundContact(&geom));
  EXPECT_EQ(geom, shank);
  const auto fc = ground.apply(plant, plant.timestep());
  EXPECT_EQ(fc[0].num_contacts, 1);
  EXPECT_NEAR(ground.penetration(Leg::kLeft), 0.012, 1e-9);  // geometry, exact
  EXPECT_EQ(fc[1].num_contacts, 0);
  // Another plant is refused.
  Plant other = Plant::fromNamed("dehghani", "rigid");
  EXPECT_THROW(ground.apply(other, 5e-4), std::invalid_argument);
}

TEST_F(HuntCrossleyGroundTest, StaticPenetrationOnOneFoot) {
  Plant plant = Plant::fromNamed("dehghani", "soft");
  lockAllButRoot(plant, false);
  const double weight = plant.totalMass() * kGravity;
  ASSERT_NEAR(weight, 147.15, 1e-6);
  const double y_expected = engine::huntCrossleyStaticPenetration(HuntCrossleyParams{}, weight);
  EXPECT_NEAR(y_expected, 3.012e-3, 1e-6);
  for (Leg stance : {Leg::kLeft, Leg::kRight}) {
    // Damped: settles to the static value.
    {
      plant.reset();
      HuntCrossleyGround ground(plant, damped());
      plant.setState(onOneLeg(stance, plant.footRadius()));  // touching, at rest
      ASSERT_GT(plant.footPosition(model::other(stance)).y(), 0.05);
      const auto fc = ground.step(plant, 2000);  // 1 s, ~15 damping time constants
      // Observed residual < 1e-7 m (e^-15 decay); 1 µm.
      std::printf("HC damped: penetration %.4f mm (expected %.4f), F_n %.3f N\n",
                  1e3 * ground.penetration(stance), 1e3 * y_expected,
                  fc[static_cast<int>(stance)].force_W.y());
      EXPECT_NEAR(ground.penetration(stance), y_expected, 1e-6);
      EXPECT_NEAR(fc[static_cast<int>(stance)].force_W.y(), weight, 0.05);  // 0.03%
      // The armature lock leaks a little pitch under the folded leg's gravity
      // torque; observed |F_x| 5e-4 N.
      EXPECT_NEAR(fc[static_cast<int>(stance)].force_W.x(), 0.0, 5e-3);
      EXPECT_EQ(fc[1 - static_cast<int>(stance)].num_contacts, 0);
      expectNoWarnings(plant);
    }
    // Table 3 as is (δ_v|y|^1.5 = 0.76 N·s/m, damping ratio ~4e-4): dropped from
    // touch it oscillates between 0 and (2.5 m g / k_v)^(2/3) = 5.55 mm; the
    // time mean lies inside the brief's 2-4 mm band.
    {
      plant.reset();
      HuntCrossleyGround ground(plant);
      plant.setState(onOneLeg(stance, plant.footRadius()));
      double sum = 0.0, deepest = 0.0;
      const int n = 2000;
      for (int i = 0; i < n; ++i) {
        ground.step(plant);
        sum += ground.penetration(stance);
        deepest = std::max(deepest, ground.penetration(stance));
      }
      const double mean = sum / n;
      std::printf("HC Table 3: mean penetration %.4f mm, deepest %.4f mm\n", 1e3 * mean,
                  1e3 * deepest);
      EXPECT_GT(mean, 2e-3);
      EXPECT_LT(mean, 4e-3);
      // Energy bound 5.55 mm; Euler's small energy error: 0.1 mm.
      EXPECT_LT(deepest, 5.65e-3);
      EXPECT_GT(deepest, 5.3e-3);
      expectNoWarnings(plant);
    }
  }
}

TEST_F(HuntCrossleyGroundTest, Muwu2004FlatFootSharesTheLoadOnHeelAndToe) {
  // Locked robot (pitch and ankles held by the armature): heel and toe sink
  // equally, each carries m g / 2 and penetrates (m g / 2 k_v)^(2/3).
  Plant plant = Plant::fromNamed("muwu2004", "soft");
  lockAllButRoot(plant, false);
  HuntCrossleyGround ground(plant, damped());
  plant.setState(onOneLeg(Leg::kLeft, plant.footRadius()));
  ASSERT_GT(plant.footPosition(Leg::kRight).y(), 0.03);
  const auto fc = ground.step(plant, 2000);
  const double weight = plant.totalMass() * kGravity;
  const double y = engine::huntCrossleyStaticPenetration(HuntCrossleyParams{}, 0.5 * weight);
  std::printf("HC muwu2004: heel %.4f toe %.4f mm (expected %.4f), F_n %.2f of %.2f N\n",
              -1e3 * ground.point(Leg::kLeft, 0).gap, -1e3 * ground.point(Leg::kLeft, 1).gap,
              1e3 * y, fc[0].force_W.y(), weight);
  EXPECT_EQ(fc[0].num_contacts, 2);
  for (int k = 0; k < 2; ++k) {
    // Same settling as the dehghani case; the lock leaks a little pitch: 5 µm.
    EXPECT_NEAR(-ground.point(Leg::kLeft, k).gap, y, 5e-6) << k;
    EXPECT_EQ(ground.point(Leg::kLeft, k).body, ground.point(Leg::kLeft, 0).body);
  }
  EXPECT_NEAR(fc[0].force_W.y(), weight, 0.1);  // 0.03%
  EXPECT_EQ(fc[1].num_contacts, 0);
  expectNoWarnings(plant);
}

TEST_F(HuntCrossleyGroundTest, FreeRobotDroppedOnBothFeetStaysBounded) {
  // Unlocked robot, joints held by a PD (kp 400 N·m/rad, kd 20 N·m·s/rad),
  // dropped 20 mm onto both feet with Table 3 (light damping): the explicit
  // force with the light shank masses must stay stable. Energy bound for a
  // rigid drop: 2 k_v y^2.5 / 2.5 = m g (h + y) -> y ≈ 7.6 mm per foot.
  Plant plant = Plant::fromNamed("dehghani", "soft");
  HuntCrossleyGround ground(plant);
  model::FloatingState s;
  s.stance = Leg::kLeft;
  s.theta = Vec5(0.0, 0.0, 0.0, M_PI, M_PI);
  s.p_W_base = Vec2(0.0, plant.footRadius() + 0.02);
  plant.setState(s);
  double deepest = 0.0;
  const mjModel* m = plant.model();
  mjData* d = plant.mutableData();
  for (int i = 0; i < 1000; ++i) {  // 0.5 s
    for (int a = 0; a < m->nu; ++a) {  // PD on each motor's joint angle (0 = straight)
      const int j = m->actuator_trnid[2 * a];
      d->ctrl[a] = -400.0 * d->qpos[m->jnt_qposadr[j]] - 20.0 * d->qvel[m->jnt_dofadr[j]];
    }
    ground.step(plant);
    deepest = std::max({deepest, ground.penetration(Leg::kLeft), ground.penetration(Leg::kRight)});
  }
  std::printf("HC free drop 20 mm: deepest %.3f mm, hip z %.4f m\n", 1e3 * deepest,
              plant.hipPosition().y());
  EXPECT_LT(deepest, 0.0095);  // 7.6 mm rigid-body bound + joint-PD sag
  EXPECT_GT(deepest, 0.003);
  // Table 3's damping (~4e-4 of critical) barely dissipates: the robot rebounds
  // close to its drop height (observed hip 0.924 m at 0.5 s, dropped from 0.925).
  EXPECT_GT(plant.hipPosition().y(), 0.85);
  EXPECT_FALSE(plant.nonFootGroundContact());
  expectNoWarnings(plant);
}

TEST_F(HuntCrossleyGroundTest, PushedRobotSticksThenSlidesAgainstTheSlip) {
  Plant plant = Plant::fromNamed("dehghani", "soft");
  lockAllButRoot(plant, /*free_x=*/true);
  const double mg = plant.totalMass() * kGravity;
  const int torso = plant.bodyId(engine::Link::kTorso);
  const HuntCrossleyParams p = damped();
  // Stick: push 0.2 m g (< β m g). The step load presses the bristles
  // dynamically (partly sliding: LuGre's |ẋ|ρ term), then they hold the load at
  // ρ = 0.2 / α1 = 0.769 mm with no creep; bristle damping α2 F_n = 88 N·s/m,
  // ~0.34 s decay.
  {
    plant.reset();
    HuntCrossleyGround ground(plant, p);
    plant.setState(onOneLeg(Leg::kLeft, plant.footRadius() - 0.003));
    const double x0 = plant.footPosition(Leg::kLeft).x();
    plant.mutableData()->xfrc_applied[6 * torso + 0] = 0.2 * mg;
    auto fc = ground.step(plant, 8000);  // 4 s: e^-12 of the oscillation
    const double x4 = plant.footPosition(Leg::kLeft).x();
    std::printf("HC push 0.2 mg: pre-slide %.4f mm, rho %.4f mm\n", 1e3 * (x4 - x0),
                1e3 * ground.point(Leg::kLeft, 0).lugre.rho);
    EXPECT_GT(x4 - x0, 0.0);
    EXPECT_LT(x4 - x0, 0.01);  // observed 3.3 mm of pre-sliding
    EXPECT_NEAR(ground.point(Leg::kLeft, 0).lugre.rho, 0.2 / p.alpha1, 1e-6);  // 0.1%
    EXPECT_NEAR(fc[0].force_W.x(), -0.2 * mg, 0.01 * mg);  // friction opposes the push
    fc = ground.step(plant, 4000);  // 2 s more: no creep
    EXPECT_LT(std::abs(plant.footPosition(Leg::kLeft).x() - x4), 1e-6);
    EXPECT_LT(std::abs(plant.footVelocity(Leg::kLeft).x()), 1e-5);
    expectNoWarnings(plant);
  }
  // Slide: push 0.8 m g. Friction on the foot −(β + α3 v) F_n, so the robot
  // accelerates at (0.8 − β − α3 v) g ≈ 2.9 m/s^2 toward +x.
  {
    plant.reset();
    HuntCrossleyGround ground(plant, p);
    plant.setState(onOneLeg(Leg::kLeft, plant.footRadius() - 0.003));
    plant.mutableData()->xfrc_applied[6 * torso + 0] = 0.8 * mg;
    ground.step(plant, 600);  // 0.3 s: slip builds up, ρ saturates
    const double v0 = plant.footVelocity(Leg::kLeft).x();
    ASSERT_GT(v0, 0.1);
    const auto fc = ground.step(plant, 400);  // 0.2 s more
    const double v1 = plant.footVelocity(Leg::kLeft).x();
    const double a = (v1 - v0) / 0.2;
    const double v_mid = 0.5 * (v0 + v1);
    EXPECT_NEAR(a, (0.8 - p.beta - p.alpha3 * v_mid) * kGravity, 0.03);  // 1%: α3 v variation
    const double ratio = fc[0].force_W.x() / fc[0].force_W.y();
    std::printf("HC push 0.8 mg: a %.4f m/s^2 (expected %.4f), F_x/F_z %.5f at v %.3f m/s\n", a,
                (0.8 - p.beta - p.alpha3 * v_mid) * kGravity, ratio, v1);
    EXPECT_NEAR(ratio, -(p.beta + p.alpha3 * v1), 2e-3);  // normal oscillation, F_n ripple
    EXPECT_LT(ratio, 0.0);
    expectNoWarnings(plant);
  }
}

TEST_F(HuntCrossleyGroundTest, StandsOnAStepBox) {
  Plant plant = Plant::fromNamed("dehghani", "soft");
  lockAllButRoot(plant, false);
  HuntCrossleyGround ground(plant, damped());
  const double h = 0.02;
  plant.setStep(0, -0.1, 0.2, h);
  plant.setState(onOneLeg(Leg::kRight, h + plant.footRadius()));
  const auto fc = ground.step(plant, 2000);
  const double y = engine::huntCrossleyStaticPenetration(HuntCrossleyParams{}, plant.totalMass() * kGravity);
  // Same settling as on the ground: 1 µm.
  EXPECT_NEAR(plant.footPosition(Leg::kRight).y(), h + plant.footRadius() - y, 1e-6);
  EXPECT_NEAR(fc[1].force_W.y(), plant.totalMass() * kGravity, 0.05);
  EXPECT_FALSE(plant.nonFootGroundContact());
  // Off the step (x = 0.3) the ground is the plane again.
  plant.setState(onOneLeg(Leg::kRight, plant.footRadius() - 0.001));
  model::FloatingState s = plant.state(Leg::kRight);
  s.p_W_base.x() = 0.3;
  plant.setState(s);
  ground.apply(plant, plant.timestep());
  EXPECT_NEAR(ground.penetration(Leg::kRight), 0.001, 1e-9);  // geometry, exact
  // Next to the riser (centre 2 mm left of the box, 5 mm above the ground):
  // the normal is horizontal (−x) and the gap is 2 mm − r = −3 mm.
  s.p_W_base = Vec2(0.3 - 0.002, 0.005);
  plant.setStep(0, 0.3, 0.2, h);
  plant.setState(s);
  ground.apply(plant, plant.timestep());
  const auto& pt = ground.point(Leg::kRight, 0);
  EXPECT_NEAR(pt.gap, 0.002 - plant.footRadius(), 1e-9);
  EXPECT_NEAR(pt.normal_W.x(), -1.0, 1e-12);
  EXPECT_LT(ground.contacts()[1].force_W.x(), 0.0);  // pushed back, off the riser
}

TEST_F(HuntCrossleyGroundTest, MeasureChangesNothing) {
  Plant plant = Plant::fromNamed("dehghani", "rigid");
  HuntCrossleyGround ground(plant);
  model::FloatingState s = onOneLeg(Leg::kLeft, plant.footRadius() - 0.002);
  s.v_W_base = Vec2(0.01, 0.0);  // sliding: ρ moves on apply()
  plant.setState(s);
  const auto m1 = ground.measure(plant);
  EXPECT_EQ(ground.point(Leg::kLeft, 0).lugre.rho, 0.0);
  EXPECT_EQ(ground.contacts()[0].num_contacts, 0);
  for (int i = 0; i < 6 * plant.model()->nbody; ++i) EXPECT_EQ(plant.data()->xfrc_applied[i], 0.0);
  const auto a1 = ground.apply(plant, plant.timestep());
  EXPECT_GT(ground.point(Leg::kLeft, 0).lugre.rho, 0.0);
  EXPECT_EQ(m1[0].num_contacts, a1[0].num_contacts);
  EXPECT_EQ(m1[0].force_W.y(), a1[0].force_W.y());  // same normal law and state
  // Friction: measure() has ρ̄ = ρ = 0 and ρ̇ = ẋ, apply() the step means
  // ρ̄ = ẋ dt / 2 and ρ̇ = ẋ (1 − c dt / 2) (from rest, to first order in c dt):
  // they differ by (α1 − α2 c) ẋ dt / 2 · F_n (5% here); second order 1e-3 of it.
  const HuntCrossleyParams p;
  const double c = p.alpha1 / p.beta * 0.01;
  const double diff = -(p.alpha1 - p.alpha2 * c) * 0.01 * plant.timestep() / 2 * a1[0].force_W.y();
  EXPECT_NEAR(a1[0].force_W.x() - m1[0].force_W.x(), diff, 0.01 * std::abs(diff));
}

TEST_F(HuntCrossleyGroundTest, XfrcIsAppliedAtTheBodyComAsAssumed) {
  // The same accelerations as applying the force at the contact point through
  // mj_applyFT into qfrc_applied: confirms MuJoCo 2.2 applies xfrc_applied at
  // xipos and the r × F moment.
  Plant plant = Plant::fromNamed("dehghani", "soft");
  HuntCrossleyGround ground(plant);
  model::FloatingState s = onOneLeg(Leg::kLeft, plant.footRadius() - 0.002);
  s.dtheta = Vec5(0.7, -0.3, 0.2, 0.5, -0.4);
  s.v_W_base = Vec2(0.05, -0.02);
  plant.setState(s);
  ground.apply(plant, plant.timestep());
  const auto& pt = ground.point(Leg::kLeft, 0);
  ASSERT_GT(pt.force.normal, 10.0);
  ASSERT_GT(std::abs(pt.force.tangential), 0.1);
  Plant ref(plant);
  mjData* d = plant.mutableData();
  mjData* dr = ref.mutableData();
  mj_forward(plant.model(), d);
  mju_zero(dr->xfrc_applied, 6 * ref.model()->nbody);
  const Vec2 f = pt.force.normal * pt.normal_W +
                 pt.force.tangential * Vec2(pt.normal_W.y(), -pt.normal_W.x());
  mjtNum force[3] = {f.x(), 0.0, f.y()}, torque[3] = {0, 0, 0};
  mjtNum point[3] = {pt.point_W.x(), 0.0, pt.point_W.y()};
  mj_applyFT(ref.model(), dr, force, torque, point, pt.body, dr->qfrc_applied);
  mj_forward(ref.model(), dr);
  for (int i = 0; i < plant.model()->nv; ++i) {
    // Same arithmetic in another order: 1e-9 relative on qacc ~1e2.
    EXPECT_NEAR(d->qacc[i], dr->qacc[i], 1e-7 * (1.0 + std::abs(dr->qacc[i]))) << i;
  }
}

}  // namespace
}  // namespace fivelink::testing

namespace fivelink::testing {
namespace {

// The ground replaces only its own wrench in xfrc_applied: a force set on the
// same shank (Plant::setExternalForce, a push) is still there after apply(),
// step after step, and goes when it is set back to zero.
TEST_F(HuntCrossleyGroundTest, AddsItsWrenchToOtherForcesOnTheFootBody) {
  Plant plant = Plant::fromNamed("dehghani", "rigid");
  HuntCrossleyGround ground(plant);
  plant.setState(onOneLeg(Leg::kLeft, plant.footRadius() - 0.002));
  const int shank = plant.bodyId(engine::Link::kLeftShank);
  const double* x = plant.data()->xfrc_applied + 6 * shank;
  plant.setExternalForce(engine::Link::kLeftShank, Vec2(25.0, -5.0));
  for (int k = 0; k < 3; ++k) {
    const auto c = ground.apply(plant, plant.timestep());
    ASSERT_GT(c[0].force_W.y(), 10.0);  // loaded: the ground's force is not zero
    EXPECT_NEAR(x[0], 25.0 + c[0].force_W.x(), 1e-9) << "apply " << k;
    EXPECT_NEAR(x[2], -5.0 + c[0].force_W.y(), 1e-9) << "apply " << k;
  }
  plant.setExternalForce(engine::Link::kLeftShank, Vec2::Zero());
  const auto c = ground.apply(plant, plant.timestep());
  EXPECT_NEAR(x[0], c[0].force_W.x(), 1e-9);
  EXPECT_NEAR(x[2], c[0].force_W.y(), 1e-9);
}

}  // namespace
}  // namespace fivelink::testing
