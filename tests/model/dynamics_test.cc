// Cross-checks of the closed-form seed 000 Appendix dynamics against
// independent derivations: D from link-COM Jacobians, Cθ̇ and G from the
// Lagrangian by finite differences, physics invariants by integration.
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "model/five_link_model.h"
#include "model/test_states.h"

namespace fivelink::model {
namespace {

class ChainDynamics : public ::testing::TestWithParam<const char*> {
 protected:
  FiveLinkModel robot{namedParams(GetParam())};
  const ChainModel& chain = robot.chain(Leg::kLeft);
  std::mt19937 rng{20261214};
};

// Central-difference step: truncation O(h²) ≈ 1e-10 and round-off
// O(eps/h) ≈ 1e-11 at h = 1e-5, so FD checks hold to ~1e-8; we use 1e-7.
constexpr double kH = 1e-5;
constexpr double kFdTol = 1e-7;

Mat25 fdComJacobian(const ChainModel& chain, const Vec5& th, int link) {
  Mat25 J;
  for (int j = 0; j < 5; ++j) {
    Vec5 a = th, b = th;
    a(j) += kH;
    b(j) -= kH;
    J.col(j) = (chain.kinematics(a).com[link] - chain.kinematics(b).com[link]) / (2 * kH);
  }
  return J;
}

TEST_P(ChainDynamics, MassMatrixEqualsSumOfLinkJacobians) {
  for (int n = 0; n < 50; ++n) {
    const ChainState s = testing::randomChainState(rng);
    Mat5 D = Mat5::Zero();
    for (int i = 0; i < 5; ++i) {
      const Mat25 J = fdComJacobian(chain, s.theta, i);
      D += chain.params().m[i] * J.transpose() * J;
      D(i, i) += chain.params().I[i];
    }
    EXPECT_LT((D - chain.massMatrix(s.theta)).cwiseAbs().maxCoeff(), kFdTol);
  }
}

TEST_P(ChainDynamics, MassMatrixSymmetricPositiveDefinite) {
  for (int n = 0; n < 100; ++n) {
    const Mat5 D = chain.massMatrix(testing::randomChainState(rng).theta);
    EXPECT_EQ((D - D.transpose()).cwiseAbs().maxCoeff(), 0.0);
    Eigen::SelfAdjointEigenSolver<Mat5> eig(D);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-4);  // smallest link inertia is 0.02
  }
}

TEST_P(ChainDynamics, CoriolisAndGravityFromLagrangian) {
  // Cθ̇ = Ḋθ̇ − ½ ∂(θ̇ᵀDθ̇)/∂θ and G = ∂V/∂θ with V the potential energy.
  for (int n = 0; n < 50; ++n) {
    const ChainState s = testing::randomChainState(rng);
    const Mat5 Ddot = (chain.massMatrix(s.theta + kH * s.dtheta) -
                       chain.massMatrix(s.theta - kH * s.dtheta)) / (2 * kH);
    Vec5 dT, dV;
    for (int j = 0; j < 5; ++j) {
      Vec5 a = s.theta, b = s.theta;
      a(j) += kH;
      b(j) -= kH;
      dT(j) = 0.5 * (s.dtheta.dot(chain.massMatrix(a) * s.dtheta) -
                     s.dtheta.dot(chain.massMatrix(b) * s.dtheta)) / (2 * kH);
      dV(j) = (chain.potentialEnergy(a) - chain.potentialEnergy(b)) / (2 * kH);
    }
    const Vec5 c_expected = Ddot * s.dtheta - dT;
    EXPECT_LT((c_expected - chain.coriolis(s.theta, s.dtheta)).cwiseAbs().maxCoeff(), 1e-6)
        << "velocities up to 3 rad/s scale the FD error by ~10";
    EXPECT_LT((dV - chain.gravityVector(s.theta)).cwiseAbs().maxCoeff(), kFdTol);
    EXPECT_LT((chain.coriolisMatrix(s.theta, s.dtheta) * s.dtheta -
               chain.coriolis(s.theta, s.dtheta)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST_P(ChainDynamics, PotentialEnergyIsWeightTimesComHeight) {
  for (int n = 0; n < 20; ++n) {
    const Vec5 th = testing::randomChainState(rng).theta;
    const double expected =
        chain.totalMass() * chain.params().gravity * chain.kinematics(th).com_total.y();
    EXPECT_NEAR(chain.potentialEnergy(th), expected, 1e-12);
    EXPECT_LT((chain.com(th) - chain.kinematics(th).com_total).norm(), 1e-14);
  }
}

TEST_P(ChainDynamics, DdotMinusTwoCIsSkewSymmetric) {
  for (int n = 0; n < 50; ++n) {
    const ChainState s = testing::randomChainState(rng);
    const Mat5 Ddot = (chain.massMatrix(s.theta + kH * s.dtheta) -
                       chain.massMatrix(s.theta - kH * s.dtheta)) / (2 * kH);
    const Mat5 N = Ddot - 2 * chain.coriolisMatrix(s.theta, s.dtheta);
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST_P(ChainDynamics, KinematicJacobiansMatchFiniteDifferences) {
  for (int n = 0; n < 50; ++n) {
    const ChainState s = testing::randomChainState(rng);
    Mat25 Jfoot, Jcom;
    for (int j = 0; j < 5; ++j) {
      Vec5 a = s.theta, b = s.theta;
      a(j) += kH;
      b(j) -= kH;
      Jfoot.col(j) = (chain.swingFoot(a) - chain.swingFoot(b)) / (2 * kH);
      Jcom.col(j) = (chain.com(a) - chain.com(b)) / (2 * kH);
    }
    EXPECT_LT((Jfoot - chain.swingFootJacobian(s.theta)).cwiseAbs().maxCoeff(), kFdTol);
    EXPECT_LT((Jcom - chain.comJacobian(s.theta)).cwiseAbs().maxCoeff(), kFdTol);
    EXPECT_LT((chain.swingFoot(s.theta) - chain.kinematics(s.theta).foot_swing).norm(), 1e-14);
    // J̇θ̇ = d/dt(J) θ̇ along θ̇.
    const Mat25 Jdot_foot = (chain.swingFootJacobian(s.theta + kH * s.dtheta) -
                             chain.swingFootJacobian(s.theta - kH * s.dtheta)) / (2 * kH);
    const Mat25 Jdot_com = (chain.comJacobian(s.theta + kH * s.dtheta) -
                            chain.comJacobian(s.theta - kH * s.dtheta)) / (2 * kH);
    EXPECT_LT((Jdot_foot * s.dtheta - chain.swingFootJdotQdot(s.theta, s.dtheta)).norm(), 1e-6);
    EXPECT_LT((Jdot_com * s.dtheta - chain.comJdotQdot(s.theta, s.dtheta)).norm(), 1e-6);
  }
}

ChainState rk4Step(const ChainModel& chain, const ChainState& s, const Vec5& tau, double dt) {
  auto f = [&](const Vec5& th, const Vec5& w) { return chain.forwardDynamics(th, w, tau); };
  const Vec5 k1v = f(s.theta, s.dtheta), k1x = s.dtheta;
  const Vec5 k2v = f(s.theta + 0.5 * dt * k1x, s.dtheta + 0.5 * dt * k1v);
  const Vec5 k2x = s.dtheta + 0.5 * dt * k1v;
  const Vec5 k3v = f(s.theta + 0.5 * dt * k2x, s.dtheta + 0.5 * dt * k2v);
  const Vec5 k3x = s.dtheta + 0.5 * dt * k2v;
  const Vec5 k4v = f(s.theta + dt * k3x, s.dtheta + dt * k3v);
  const Vec5 k4x = s.dtheta + dt * k3v;
  ChainState out;
  out.theta = s.theta + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
  out.dtheta = s.dtheta + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  return out;
}

TEST_P(ChainDynamics, PassiveSwingConservesEnergy) {
  ChainState s = testing::randomChainState(rng);
  const auto energy = [&](const ChainState& x) {
    return chain.kineticEnergy(x.theta, x.dtheta) + chain.potentialEnergy(x.theta);
  };
  const double e0 = energy(s);
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {  // 0.5 s at dt = 0.1 ms
    s = rk4Step(chain, s, Vec5::Zero(), 1e-4);
    worst = std::max(worst, std::abs(energy(s) - e0));
  }
  // RK4 drift at dt = 0.1 ms is O(1e-10) J here; a sign error in C or G
  // would change the energy by joules.
  EXPECT_LT(worst, 1e-7 * std::max(1.0, std::abs(e0)));
}

TEST_P(ChainDynamics, ZetaRateIsMinusGravityTorqueUnderInternalTorques) {
  // Seed 002 eq. (7): ζ̇ = −B⊥G when only internal joint torques act.
  const Mat5 S = jointTorqueMap();
  std::uniform_real_distribution<double> torque(-20, 20);
  for (int n = 0; n < 20; ++n) {
    ChainState s = testing::randomChainState(rng);
    Vec5 tau_joint(0.0, torque(rng), torque(rng), torque(rng), torque(rng));  // no ankle
    const Vec5 tau = S * tau_joint;
    EXPECT_NEAR(tau.sum(), 0.0, 1e-12);
    const double dt = 1e-5;
    const ChainState a = rk4Step(chain, s, tau, dt), b = rk4Step(chain, s, tau, -dt);
    const double zdot = (chain.zeta(a.theta, a.dtheta) - chain.zeta(b.theta, b.dtheta)) / (2 * dt);
    EXPECT_NEAR(zdot, -chain.gravityVector(s.theta).sum(), 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(BothParameterSets, ChainDynamics,
                         ::testing::Values("muwu2004", "dehghani"));

}  // namespace
}  // namespace fivelink::model
