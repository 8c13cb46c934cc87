// Passive motion, contacts off: the analytic floating model integrated with
// RK4 and MuJoCo's RK4 integrator, same timestep, agree over 0.5 s.
#include <cmath>
#include <cstdio>

#include "engine/dynamics_crosscheck.h"
#include "engine_fixture.h"
#include "model/five_link_model.h"

namespace fivelink::testing {
namespace {

using model::Leg;
using model::Vec5;
using model::Vec7;


// Classic RK4 on (q, v) of the floating model with Q = 0.
void rk4(const model::FloatingModel& fm, model::FloatingState& s, double dt) {
  auto f = [&](const Vec7& q, const Vec7& v, Vec7& dq, Vec7& dv) {
    model::FloatingState t = s;
    t.setQ(q);
    t.setV(v);
    dq = v;
    dv = fm.forwardDynamics(t, Vec7::Zero());
  };
  const Vec7 q = s.q(), v = s.v();
  Vec7 k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v;
  f(q, v, k1q, k1v);
  f(q + 0.5 * dt * k1q, v + 0.5 * dt * k1v, k2q, k2v);
  f(q + 0.5 * dt * k2q, v + 0.5 * dt * k2v, k3q, k3v);
  f(q + dt * k3q, v + dt * k3v, k4q, k4v);
  s.setQ(q + dt / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q));
  s.setV(v + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v));
}

class PassiveSwingTest : public EngineTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(PassiveSwingTest, AnalyticRk4AndMujocoRk4Agree) {
  const std::string name = GetParam();
  engine::Plant plant = engine::preparedForCrossCheck(engine::Plant::fromNamed(name, "rigid"));
  const double dt = 2e-4;
  plant.mutableModel()->opt.integrator = mjINT_RK4;
  plant.mutableModel()->opt.timestep = dt;
  const model::FiveLinkModel fl(model::namedParams(name));
  const model::FloatingModel& fm = fl.floating(Leg::kLeft);

  // A swing-like start: legs apart, swing leg moving forward, body in free fall.
  model::FloatingState s;
  s.stance = Leg::kLeft;
  s.theta = Vec5(0.25, 0.2, -0.05, M_PI - 0.3, M_PI - 0.45);
  s.dtheta = Vec5(-1.0, -1.2, 0.4, 2.5, 3.0);
  s.p_W_base = model::Vec2(0.1, 0.3);
  s.v_W_base = model::Vec2(0.5, 1.0);
  plant.setState(s);
  const double e0 = fm.kineticEnergy(s) + fm.potentialEnergyWorld(s);
  const int n = static_cast<int>(std::lround(0.5 / dt));
  for (int k = 0; k < n; ++k) {
    rk4(fm, s, dt);
    plant.step();
  }
  const model::FloatingState m = plant.state(Leg::kLeft);
  const double dq = (m.q() - s.q()).cwiseAbs().maxCoeff();
  const double dv = (m.v() - s.v()).cwiseAbs().maxCoeff();
  const double e1 = fm.kineticEnergy(s) + fm.potentialEnergyWorld(s);
  std::printf("[ measure  ] %s: after 0.5 s |dq|max = %.3g, |dv|max = %.3g, analytic dE = %.3g J\n",
              name.c_str(), dq, dv, e1 - e0);
  // Both sides are classic RK4 at the same dt, but in different coordinates
  // (MuJoCo integrates hip position + joint angles, the analytic side base
  // position + absolute angles), so their O(dt^4) truncation errors differ;
  // at dt = 0.2 ms they are below round-off. Observed after 0.5 s: |dq| 1e-14,
  // |dv| 3e-14; the bounds are ~10-30x that. A 0.1 % mass error gives > 1e-5.
  EXPECT_LT(dq, 3e-13);
  EXPECT_LT(dv, 1e-12);
  // Energy drift of the analytic RK4 run: observed 2e-13 J of ~150 J.
  EXPECT_LT(std::abs(e1 - e0), 2e-12);
  expectNoWarnings(plant);
}

INSTANTIATE_TEST_SUITE_P(Models, PassiveSwingTest, ::testing::Values("dehghani", "muwu2004"));

}  // namespace
}  // namespace fivelink::testing
