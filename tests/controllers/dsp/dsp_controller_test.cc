// Properties of the DSP control laws (seed 000 (14)–(18), (21)) and of the
// null-space load sharing, one step at a time.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "controllers/dsp/dsp_factory.h"
#include "model/dsp_fixtures.h"
#include "gait/dsp/dsp_reference.h"

// Counts heap allocations in this test binary (checked around control steps).
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fivelink {
namespace {

using controllers::DspControllerState;
using controllers::DspMeasurement;
using model::Vec3;
using model::Vec5;
namespace ft = fivelink::testing;

// A measurement off the reference: the true robot at p_d + δp, ṗ_d + δṗ.
DspMeasurement offReference(const model::DspModel& truth, const model::DspReferencePoint& r,
                            const Vec3& dp_err, const Vec3& dv_err) {
  DspMeasurement m;
  m.p = r.p + dp_err;
  m.dp = r.dp + dv_err;
  m.theta = truth.inverseKinematics(m.p);
  m.dtheta = truth.dthetaFromDp(m.theta, m.dp);
  return m;
}

struct DspControlLaw : ::testing::Test {
  model::DspModel truth = ft::muwuDsp();
  model::DspModel est = ft::muwuDsp(ft::uniformMismatch(0.4, 0.1));
  gait::DspStepReference ref;
  model::DspReferencePoint r = ref.at(0.05);
};

// On the sliding surface (s = 0, tanh(0) = sgn(0) = 0) the SMC output is the
// equivalent control (16).
TEST_F(DspControlLaw, SmcEqualsEquivalentControlOnTheSurface) {
  const DspMeasurement m = offReference(truth, r, Vec3::Zero(), Vec3::Zero());
  controllers::DspSmcGains g;
  const controllers::DspEquivalentController eq(est, g.bandwidth);
  for (auto sw : {controllers::DspSwitching::kTanh, controllers::DspSwitching::kSgn}) {
    g.switching = sw;
    const controllers::DspSlidingModeController smc(est, g);
    DspControllerState s1, s2;
    const auto a = smc.compute(m, r, 1e-4, s1);
    const auto b = eq.compute(m, r, 1e-4, s2);
    EXPECT_LT(a.s.norm(), 1e-12);
    // Same arithmetic path; observed difference 0.
    EXPECT_LT((a.T - b.T).norm(), 1e-9);
  }
}

// Ĉ Ĉ⁻ = I, so the switching term acts on p̈ as −K ∘ tanh(α ∘ s) (18),
// K = abs(Ĉ)η + σ, opposing s.
TEST_F(DspControlLaw, SwitchingTermOpposesSlidingVariable) {
  const DspMeasurement m = offReference(truth, r, Vec3(1e-3, -2e-3, 5e-3), Vec3(0.01, 0.02, -0.03));
  controllers::DspSmcGains g;
  const controllers::DspSlidingModeController smc(est, g);
  const controllers::DspEquivalentController eq(est, g.bandwidth);
  DspControllerState s1, s2;
  s1.integral_e = Vec3(1e-4, 2e-4, -1e-4);
  const auto a = smc.compute(m, r, 1e-4, s1);
  // Equivalent control uses the same u of (15) (the ∫e enters only s).
  const auto b = eq.compute(m, r, 1e-4, s2);
  const model::DspTerms t = est.terms(m.theta, m.dtheta);
  const Vec3 K = t.C.cwiseAbs() * g.eta + g.sigma;
  const Vec3 alpha = g.alpha();
  Vec3 expected;
  for (int i = 0; i < 3; ++i) expected(i) = -K(i) * std::tanh(alpha(i) * a.s(i));
  // Ĉ maps ~100 N·m to ~1e2 m/s²; observed residual ~1e-13.
  EXPECT_LT((t.C * (a.T - b.T) - expected).norm(), 1e-9);
  // s = ė + 2Λe + Λ²∫e (14).
  const Vec3 L = g.bandwidth;
  const Vec3 s_expected = (m.dp - r.dp) + 2 * L.cwiseProduct(m.p - r.p) +
                          L.cwiseProduct(L).cwiseProduct(Vec3(1e-4, 2e-4, -1e-4));
  EXPECT_LT((a.s - s_expected).norm(), 1e-12);
  // The integral advanced by e·dt.
  EXPECT_LT((s1.integral_e - Vec3(1e-4, 2e-4, -1e-4) - (m.p - r.p) * 1e-4).norm(), 1e-15);
  // (21): tanh(α ε) = v.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::tanh(alpha(i) * g.epsilon(i)), g.v(i), 1e-12);
}

TEST_F(DspControlLaw, ReachingFreeStartZeroesTheSurface) {
  const DspMeasurement m = offReference(truth, r, Vec3(2e-3, 1e-3, -4e-3), Vec3(0.05, 0, 0.1));
  controllers::DspSmcGains g;
  g.reaching_free_start = true;
  const controllers::DspSlidingModeController smc(est, g);
  DspControllerState st;
  smc.reset(m, r, st);
  EXPECT_LT(smc.compute(m, r, 1e-4, st).s.norm(), 1e-12);
}

// Null-space load sharing changes λ̂ (12b) to β F̂_tot and leaves p̈ of (13)
// unchanged on the controller's own model.
TEST_F(DspControlLaw, LoadSharingKeepsAccelerationAndSetsLambda) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 50; ++n) {
    const DspMeasurement m =
        offReference(est, r, 1e-2 * Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)));
    const model::DspTerms t = est.terms(m.theta, m.dtheta);
    Vec5 T;
    for (int i = 0; i < 5; ++i) T(i) = 50 * u(rng);
    const Vec3 ddp_cmd(u(rng), u(rng), u(rng));
    controllers::DspLoadSharing ls;
    ls.enabled = true;
    model::Vec2 lambda_d;
    const Vec5 T2 = controllers::shareLoad(est, t, m.theta, m.dtheta, T, ddp_cmd, ls, &lambda_d);
    // Observed residuals ~1e-13 (p̈ ~ 10 m/s², λ ~ 100 N).
    EXPECT_LT((model::DspModel::ddp(t, T2) - model::DspModel::ddp(t, T)).norm(), 1e-9);
    EXPECT_LT((model::DspModel::lambda(t, T2) - lambda_d).norm(), 1e-8);
    EXPECT_GT(lambda_d(1), 0.0);
    // Zero-ankle variant: no leading-ankle torque, λ̂ ∥ F̂_tot (λ_d is ∥ F̂_tot).
    ls.zero_lead_ankle = true;
    const Vec5 T3 = controllers::shareLoad(est, t, m.theta, m.dtheta, T, ddp_cmd, ls, &lambda_d);
    EXPECT_LT((model::DspModel::ddp(t, T3) - model::DspModel::ddp(t, T)).norm(), 1e-9);
    EXPECT_LT(std::abs(controllers::jointTorquesFromGeneralised(T3)(0)), 1e-9);
    const model::Vec2 lam3 = model::DspModel::lambda(t, T3);
    // Cross product λ × λ_d relative to |λ||λ_d| ~ 1e4 N²: observed ~1e-12.
    EXPECT_LT(std::abs(lam3(0) * lambda_d(1) - lam3(1) * lambda_d(0)), 1e-6);
  }
  controllers::DspLoadSharing off;
  const model::DspTerms t = est.terms(truth.inverseKinematics(r.p), Vec5::Zero());
  EXPECT_EQ(controllers::shareLoad(est, t, Vec5::Zero(), Vec5::Zero(), Vec5::Ones(), Vec3::Zero(),
                                   off),
            Vec5::Ones());
}

TEST_F(DspControlLaw, JointTorquesMapBackToGeneralisedForces) {
  const DspMeasurement m = offReference(truth, r, Vec3(1e-3, 0, 0), Vec3::Zero());
  for (const auto& kind : controllers::dspControllerKinds()) {
    const auto c = controllers::makeDspController(kind, est);
    DspControllerState st;
    const auto out = c->compute(m, r, 1e-4, st);
    EXPECT_LT((model::jointTorqueMap() * out.tau_joint - out.T).norm(), 1e-9) << kind;
    EXPECT_EQ(c->name(), kind);
  }
}

// House style: no heap allocation per control step.
TEST_F(DspControlLaw, ComputeDoesNotAllocate) {
  const DspMeasurement m = offReference(truth, r, Vec3(1e-3, 1e-3, 1e-3), Vec3::Zero());
  controllers::DspControllerConfig cfg;
  cfg.load_sharing.enabled = true;
  const long at_start = g_allocations.load();
  for (const auto& kind : controllers::dspControllerKinds()) {
    const auto c = controllers::makeDspController(kind, est, cfg);
    EXPECT_GT(g_allocations.load(), at_start);  // the counting hook is live
    DspControllerState st;
    c->compute(m, r, 1e-4, st);  // warm-up (function-local statics)
    const long before = g_allocations.load();
    for (int k = 0; k < 100; ++k) c->compute(m, r, 1e-4, st);
    EXPECT_EQ(g_allocations.load() - before, 0) << kind;
  }
}

TEST_F(DspControlLaw, RejectsBadGains) {
  auto bad = [&](auto edit) {
    controllers::DspSmcGains g;
    edit(g);
    EXPECT_THROW(controllers::DspSlidingModeController(est, g), std::invalid_argument);
  };
  bad([](auto& g) { g.v(0) = 1.0; });
  bad([](auto& g) { g.epsilon(1) = 0.0; });
  bad([](auto& g) { g.eta(4) = -1.0; });
  bad([](auto& g) { g.bandwidth(2) = std::nan(""); });
  bad([](auto& g) { g.load_sharing.min_share = 0.6; });
  bad([](auto& g) {
    g.integral_surface = false;
    g.reaching_free_start = true;
  });
  controllers::DspJointPdGains pd;
  pd.kp(0) = -1.0;
  EXPECT_THROW(controllers::DspJointPdController(est, pd), std::invalid_argument);
  EXPECT_THROW(controllers::makeDspController("pid", est), std::invalid_argument);
  EXPECT_THROW(controllers::DspEquivalentController(est, Vec3(1, 0, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace fivelink
