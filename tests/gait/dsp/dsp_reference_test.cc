// The DSP references (src/gait/dsp/dsp_reference.h): boundary states, C² smoothness, reach,
// knee direction, trunk posture.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "model/dsp_fixtures.h"
#include "gait/dsp/dsp_reference.h"

namespace fivelink {
namespace {

using model::Vec3;
namespace ft = fivelink::testing;

TEST(DspStepReference, BoundaryStatesAndSpeed) {
  const gait::DspStepReference ref;
  const auto& P = ref.params();
  const auto a = ref.at(0.0), b = ref.at(ref.duration());
  // Quintic coefficients solved from the boundary data: observed ~1e-15.
  EXPECT_LT((a.p - P.p0).norm(), 1e-12);
  EXPECT_LT((a.dp - P.dp0).norm(), 1e-10);
  EXPECT_LT((a.ddp - P.ddp0).norm(), 1e-8);
  EXPECT_LT((b.p - P.p1).norm(), 1e-12);
  EXPECT_LT((b.dp - P.dp1).norm(), 1e-10);
  EXPECT_LT((b.ddp - P.ddp1).norm(), 1e-8);
  // Seed §IV: step 0.68 m, DSP 0.1 s, ≈ 1 m/s at the DSP boundaries.
  EXPECT_DOUBLE_EQ(ref.footOffset(), -0.68);
  EXPECT_DOUBLE_EQ(ref.duration(), 0.1);
  EXPECT_NEAR(a.dp(0), 1.0, 0.1);
  EXPECT_NEAR(b.dp(0), 1.0, 0.1);
  EXPECT_NEAR((b.p(0) - a.p(0)) / ref.duration(), 1.0, 0.1);
  // The hip passes over the midpoint between the feet.
  EXPECT_LT(a.p(0), -0.34);
  EXPECT_GT(b.p(0), -0.34);
}

TEST(DspRegulationReference, StartsAtRestAndShiftsWeight) {
  const gait::DspRegulationReference ref;
  EXPECT_DOUBLE_EQ(ref.duration(), 3.0);
  const auto a = ref.at(0.0);
  EXPECT_LT((a.p - ref.params().centre).norm(), 1e-15);
  EXPECT_LT(a.dp.norm(), 1e-15);
  EXPECT_LT(a.ddp.norm(), 1e-12);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (double t = 0.0; t <= 3.0; t += 1e-3) {
    const Vec3 p = ref.at(t).p;
    xmin = std::min(xmin, p(0));
    xmax = std::max(xmax, p(0));
    ymin = std::min(ymin, p(1));
    ymax = std::max(ymax, p(1));
  }
  // Weight shift to within ~0.26 m of each foot (A_x = 0.08 m), with height variation.
  EXPECT_LT(xmin, -0.41);
  EXPECT_GT(xmax, -0.27);
  EXPECT_GT(ymax - ymin, 0.03);
}

// ṗ and p̈ are the derivatives of p, and p̈ is continuous (C²).
void expectC2(const gait::DspReference& ref) {
  const double h = 1e-6, dt = 1e-4;
  double worst_v = 0, worst_a = 0, worst_jump = 0;
  Vec3 prev_acc = ref.at(0.0).ddp;
  for (double t = h; t <= ref.duration() - h; t += dt) {
    const auto r = ref.at(t), rp = ref.at(t + h), rm = ref.at(t - h);
    worst_v = std::max(worst_v, ((rp.p - rm.p) / (2 * h) - r.dp).cwiseAbs().maxCoeff());
    worst_a = std::max(worst_a, ((rp.dp - rm.dp) / (2 * h) - r.ddp).cwiseAbs().maxCoeff());
    worst_jump = std::max(worst_jump, (r.ddp - prev_acc).cwiseAbs().maxCoeff());
    prev_acc = r.ddp;
  }
  // Central differences with h = 1e-6 s: observed ~1e-8.
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_LT(worst_a, 1e-5);
  // p̈ changes by at most jerk·dt between samples: |jerk| ≲ 300 m/s³ here.
  EXPECT_LT(worst_jump, 300.0 * dt);
}

TEST(DspReferences, AreC2) {
  expectC2(gait::DspStepReference());
  expectC2(gait::DspRegulationReference());
}

// Inside the reachable set of both legs, knees bent the physical
// way, trunk nearly upright.
TEST(DspReferences, ReachableWithKneesForwardAndTrunkUpright) {
  const model::DspModel m = ft::muwuDsp();
  for (const char* name : {"step", "regulation"}) {
    const auto ref = gait::makeDspReference(name);
    const gait::DspReachReport rep = gait::checkReach(*ref, m, 1e-3);
    fmt::print("reference '{}': max hip-foot distance lead {:.4f} m, rear {:.4f} m, "
               "min margin {:.4f} m (leg {:.3f} m)\n",
               name, rep.max_lead_distance, rep.max_rear_distance, rep.min_margin,
               m.leadLegLength());
    // Observed margins 0.0155 m (step) and 0.0164 m (regulation): ≥ 0.01 m
    // keeps every knee bent by ≥ ~20°, away from the [R; J] singularity.
    EXPECT_GT(rep.min_margin, 0.01) << name;
    double min_knee = 1e9, max_trunk = 0.0;
    for (double t = 0.0; t <= ref->duration(); t += 1e-3) {
      const Vec3 p = ref->at(t).p;
      EXPECT_LE(p(1), 0.535) << name;  // docs/conventions.md "Reference gait and stated figures"
      const model::Vec5 th = m.inverseKinematics(p);
      min_knee = std::min({min_knee, th(0) - th(1), th(4) - th(3)});
      max_trunk = std::max(max_trunk, std::abs(th(2)));
    }
    fmt::print("  min knee {:.3f} rad, max trunk {:.3f} rad\n", min_knee, max_trunk);
    EXPECT_GT(min_knee, 0.3) << name;    // engine knee angle, rad (observed ≥ 0.44)
    EXPECT_LT(max_trunk, 0.15) << name;  // "nearly upright", rad (observed ≤ 0.11)
  }
}

TEST(DspReferences, RejectBadParameters) {
  gait::DspStepParams s;
  s.duration = 0.0;
  EXPECT_THROW(gait::DspStepReference{s}, std::invalid_argument);
  gait::DspRegulationParams r;
  r.ramp = 5.0;
  EXPECT_THROW(gait::DspRegulationReference{r}, std::invalid_argument);
  EXPECT_THROW(gait::makeDspReference("walk"), std::invalid_argument);
  EXPECT_THROW(gait::Quintic(-1.0, 0, 0, 0, 1, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace fivelink
