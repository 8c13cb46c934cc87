// Law (40) in the analytic hybrid simulation vs the Poincaré prediction.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <new>

#include "hybrid/analytic_hybrid_sim.h"
#include "controllers/walking/hzd_output_law.h"
#include "controllers/walking/time_scale_tracker.h"
#include "gait/timescale/gait_dynamics.h"
#include "gait/gait_fixture.h"
#include "gait/hzd/hzd_fixture.h"

// Counts heap allocations while `g_counting` is set (allocation-free check).
static std::atomic<bool> g_counting{false};
static std::atomic<int> g_allocations{0};
void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fivelink::controllers {
namespace {

using gait::testing::committed;

/// Pinned-chain state exactly on the gait at ζ0 (zero tracking error).
model::ChainState onGait(const gait::TimeScaleTrajectory& t, double sdot) {
  const gait::TrajectoryPoint p = t.eval(0.0);
  return {p.q, p.dq * sdot};
}

TEST(TimeScaleTracker, OnTheGaitReproducesEq27AndEq33) {
  const auto& g = committed();
  const TimeScaleTracker tracker(g.model, g.file.trajectory);
  const gait::GaitDynamics dyn(g.model, g.file.trajectory);
  const model::Mat5 S = model::jointTorqueMap();
  for (size_t k = 0; k < g.analysis.samples.size(); k += 25) {
    const gait::GaitSample& smp = g.analysis.samples[k];
    const double sdot = std::sqrt(smp.dyn.sdot_sq);
    const model::ChainState x{smp.geo.traj.q, smp.geo.traj.dq * sdot};
    const TimeScaleCommand c = tracker.step(x, model::Leg::kLeft, {smp.geo.s, sdot});
    // Zero error: law (40) reduces to (27) and (33); round-off 4e-16 (relative)
    // and 4e-14 N·m observed.
    EXPECT_NEAR(c.sddot, smp.dyn.sddot, 1e-13 * (1.0 + std::abs(smp.dyn.sddot)));
    EXPECT_LT((S * c.tau_joint - smp.dyn.tau_gen).norm(), 1e-12);
    EXPECT_EQ(c.tau_joint(0), 0.0);
    EXPECT_LT(c.error.norm(), 1e-15);
  }
}

TEST(TimeScaleTracker, ClosedLoopErrorDynamicsAreThePdLaw) {
  // Off the gait, the plant's θ̈ under law (40) must give ë = −K_v ė − K_p e (eq. 37).
  const auto& g = committed();
  const TimeScaleTracker tracker(g.model, g.file.trajectory);
  const auto& chain = g.model.chain(model::Leg::kRight);
  const TimeScaleState cs{0.3, 2.5};
  const gait::TrajectoryPoint d = g.file.trajectory.eval(cs.s);
  model::ChainState x{d.q, d.dq * cs.sdot};
  x.theta += model::Vec5(0.02, -0.01, 0.03, 0.01, -0.02);
  x.dtheta += model::Vec5(-0.1, 0.2, 0.05, 0.0, 0.1);
  const TimeScaleCommand c = tracker.step(x, model::Leg::kRight, cs);
  const model::Vec5 thdd =
      chain.forwardDynamics(x.theta, x.dtheta, model::jointTorqueMap() * c.tau_joint);
  const model::Vec5 qdd_d = d.ddq * cs.sdot * cs.sdot + d.dq * c.sddot;
  const model::Vec5 e = d.q - x.theta, de = d.dq * cs.sdot - x.dtheta;
  // Exact algebra through D and D⁻¹; round-off 6e-14 rad/s² observed.
  EXPECT_LT(((qdd_d - thdd) - (-37.5 * de - 350.0 * e)).norm(), 1e-12);
}

TEST(TimeScaleTracker, StepDoesNotAllocate) {
  const auto& g = committed();
  const TimeScaleTracker tracker(g.model, g.file.trajectory);
  const model::ChainState x = onGait(g.file.trajectory, 2.0);
  g_allocations = 0;
  g_counting = true;
  double acc = 0.0;
  for (int i = 0; i < 100; ++i) acc += tracker.step(x, model::Leg::kLeft, {0.01 * i, 2.0}).sddot;
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(acc));
}

// The HZD law and the manifold look-up (the harness controller's control step) do not allocate either.
TEST(HzdOutputLaw, StepDoesNotAllocate) {
  const auto& f = gait::testing::fittedRabbit();
  const HzdOutputLaw law(f.model, f.gait, {}, 50.0);
  const gait::TrajectoryPoint p = f.gait.manifold(f.gait.thetaPlus());
  model::ChainState x{p.q, p.dq * 1.5};
  x.theta(2) += 0.01;
  g_allocations = 0;
  g_counting = true;
  double acc = 0.0;
  for (int i = 0; i < 100; ++i) {
    acc += law.step(x, model::Leg::kLeft).tau_joint.sum();
    acc += f.gait.manifold(f.gait.thetaPlus() + 0.001 * i).q.sum();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(acc));
}

TEST(HybridSim, TenStepsMatchThePoincarePrediction) {
  const auto& g = committed();
  const gait::GaitAnalysis& a = g.analysis;
  const TimeScaleTracker tracker(g.model, g.file.trajectory);
  for (double factor : {0.5, 1.5}) {
    const double zeta0 = std::sqrt(a.delta_zeta_sq * factor * a.eta_star);
    const gait::TrajectoryPoint p0 = g.file.trajectory.eval(0.0);
    const double sdot0 = zeta0 / (g.model.chain(model::Leg::kLeft).massMatrix(p0.q) * p0.dq).sum();
    HybridSimOptions opt;
    opt.steps = 10;
    const model::ChainState x0 = tracker.desiredState({0.0, sdot0});
    EXPECT_EQ(x0.theta, onGait(g.file.trajectory, sdot0).theta);
    EXPECT_EQ(x0.dtheta, onGait(g.file.trajectory, sdot0).dtheta);
    const HybridSimResult r = simulateHybrid(g.model, tracker, x0,
                                             model::Leg::kLeft, {0.0, sdot0}, opt);
    ASSERT_TRUE(r.ok) << r.failure;
    ASSERT_EQ(r.zeta_after.size(), 10u);
    double z = zeta0;
    for (int k = 0; k < 10; ++k) {
      z = std::sqrt(a.delta_zeta_sq * (z * z - a.phi2_1));  // eqs. (15), (18)
      // Bound 1e-4 in ζ0; observed ≤ 1e-7 (RK4 at 1 ms, impact located by bisection).
      EXPECT_NEAR(r.zeta_after[k], z, 1e-4) << "factor " << factor << " step " << k;
      // Legs alternate, and perfect tracking lands the impact at s = 1
      // (5e-10 observed) with tracking error ≤ 6e-9 rad observed.
      EXPECT_EQ(r.steps[k].stance, k % 2 ? model::Leg::kRight : model::Leg::kLeft);
      EXPECT_NEAR(r.steps[k].s_at_impact, 1.0, 1e-8);
      EXPECT_LT(r.steps[k].max_abs_error, 1e-7);
    }
    // Feet advance by one step length per step (1.2e-9 m observed after 9).
    EXPECT_NEAR(r.steps[9].foot_W.x(), 9 * 0.35, 1e-8);
  }
}

TEST(HybridSim, InitialTrackingErrorIsRejected) {
  // Start 0.03 rad off on the thigh, torso and swing shank: the robot still
  // walks, the error decays within the first step, and ζ0 then contracts
  // toward ζ0* by Δζ² per step (0.81⁹ ≈ 0.15 of the first error observed).
  const auto& g = committed();
  const gait::GaitAnalysis& a = g.analysis;
  const TimeScaleTracker tracker(g.model, g.file.trajectory);
  const gait::TrajectoryPoint p0 = g.file.trajectory.eval(0.0);
  const double sdot0 = a.sdot0;
  model::ChainState x{p0.q, p0.dq * sdot0};
  x.theta += model::Vec5(0.0, 0.03, -0.03, 0.0, 0.03);
  HybridSimOptions opt;
  opt.steps = 10;
  const HybridSimResult r = simulateHybrid(g.model, tracker, x, model::Leg::kLeft, {0.0, sdot0}, opt);
  ASSERT_TRUE(r.ok) << r.failure;
  const double first = std::abs(r.zeta_after.front() - a.zeta0_star);
  const double last = std::abs(r.zeta_after.back() - a.zeta0_star);
  EXPECT_LT(last, 0.3 * first);
  EXPECT_GT(r.steps.front().max_abs_error, 0.01);  // the perturbation was seen
  EXPECT_LT(r.steps.back().max_abs_error, 1e-7);   // 2.4e-9 rad observed
}

}  // namespace
}  // namespace fivelink::controllers
