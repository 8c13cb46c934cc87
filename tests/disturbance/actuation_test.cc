// Actuation disturbances: the zero-order hold of a 1 kHz controller on the
// 4 kHz engine, the torque limit and the first-order motor lag.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "disturbance_fixture.h"
#include "harness/disturbance/disturbance.h"

namespace fivelink::harness::test {
namespace {

std::vector<std::vector<double>> ctrlTrace(const Scenario& s, int steps) {
  Session session(s, false, false);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < steps; ++i) {
    EXPECT_TRUE(session.step());
    std::vector<double> u(session.plant().numActuators());
    session.plant().copyCtrl(u.data());
    out.push_back(u);
  }
  return out;
}

TEST(ActuationTest, OneKilohertzControllerHoldsItsTorqueForFourEngineSteps) {
  const Scenario s = nominalWith("[[disturbance]]\nkind = \"control_rate\"\nrate_hz = 1000.0\n");
  ASSERT_DOUBLE_EQ(Session(s, false, false).plant().timestep(), 0.00025);
  EXPECT_EQ(Session(s, false, false).engineStepsPerControl(), 4);
  const auto u = ctrlTrace(s, 800);
  int changes_inside = 0, changes_at_updates = 0;
  for (size_t k = 1; k < u.size(); ++k) {
    if (u[k] == u[k - 1]) continue;
    if (k % 4 == 0) ++changes_at_updates;
    else ++changes_inside;
  }
  EXPECT_EQ(changes_inside, 0);
  EXPECT_GE(changes_at_updates, 190);  // of 199 updates: the torque does change at each
  // Without the hold the torque changes at every engine step.
  const auto free = ctrlTrace(nominalWith(""), 80);
  int changes = 0;
  for (size_t k = 1; k < free.size(); ++k) changes += free[k] != free[k - 1];
  EXPECT_GE(changes, 75);
}

TEST(ActuationTest, ControlRateMustDivideTheEngineRate) {
  const std::string e = scenarioErrorOf([] {
    Session(nominalWith("[[disturbance]]\nkind = \"control_rate\"\nrate_hz = 3000.0\n"), false, false);
  });
  EXPECT_NE(e.find("disturbance[0].rate_hz"), std::string::npos) << e;
  EXPECT_NE(e.find("4000 Hz"), std::string::npos) << e;
}

TEST(ActuationTest, TorqueNeverExceedsTheLimit) {
  const Scenario s = nominalWith("[[disturbance]]\nkind = \"torque_limit\"\nlimit = 15.0\nknee = 10.0\n",
                                 "stop.duration = 1.0");
  Session session(s, false, false);
  double max_knee = 0, max_hip = 0;
  std::vector<double> u(session.plant().numActuators());
  while (session.step()) {
    session.plant().copyCtrl(u.data());
    for (int a = 0; a < session.plant().numActuators(); ++a) {
      const bool knee = session.plant().actuatorName(a).find("knee") != std::string::npos;
      (knee ? max_knee : max_hip) = std::max(knee ? max_knee : max_hip, std::abs(u[a]));
    }
  }
  EXPECT_LE(max_knee, 10.0);
  EXPECT_LE(max_hip, 15.0);
  // The limits were reached (the unlimited controller asks for more).
  EXPECT_DOUBLE_EQ(max_knee, 10.0);
  EXPECT_DOUBLE_EQ(max_hip, 15.0);
}

TEST(ActuationTest, MotorLagStepResponseIsOneMinusExp) {
  const Scenario s = nominalWith("[[disturbance]]\nkind = \"motor_lag\"\ntime_constant = 0.01\n");
  auto lag = makeDisturbance(s.disturbances.at(0));
  const double dt = 0.00025;
  for (int n = 1; n <= 200; ++n) {
    model::Vec5 tau;
    tau << 0.0, 2.0, 2.0, -2.0, 2.0;
    lag->actuate(tau, model::Leg::kLeft, dt);
    const double expected = 1.0 - std::exp(-n * dt / 0.01);
    ASSERT_NEAR(tau(1), 2.0 * expected, 1e-12) << "step " << n;
    ASSERT_NEAR(tau(3), -2.0 * expected, 1e-12) << "step " << n;
    ASSERT_EQ(tau(0), 0.0);
  }
  // The state belongs to the physical joints: after a stance change the
  // same physical left knee (now chain index 4) continues from its value.
  model::Vec5 tau;
  tau << 0.0, 0.0, 0.0, 0.0, 2.0;
  lag->actuate(tau, model::Leg::kRight, dt);
  const double before = 2.0 * (1.0 - std::exp(-200 * dt / 0.01));
  EXPECT_NEAR(tau(4), 2.0 + (before - 2.0) * std::exp(-dt / 0.01), 1e-12);
}

}  // namespace
}  // namespace fivelink::harness::test
