// MuJoCo 2.2 fact behind the soft plants' contact damping (the dehghani soft plant (models/robots/dehghani.toml)):
// a friction row has no separate solref, its reference acceleration is
// aref = -B v_t with the normal row's B = b / d, so a foot sliding inside the
// friction cone loses its tangential velocity like exp(-B t) and slides about
// v_t / B before it sticks. A 15 kg point foot on the soft plant's contact options shows it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <unistd.h>

#include "engine_fixture.h"

namespace fivelink::testing {
namespace {

constexpr double kDt = 0.0005;       // s, the soft plants' timestep
constexpr double kImpedance = 0.9;  // solimp d of the soft plants

std::string pointFootMjcf(double b) {
  // Same option/contact settings as the dehghani soft plant (models/robots/dehghani.toml), only the body differs.
  return "<mujoco><option timestep=\"0.0005\" gravity=\"0 0 -9.81\" integrator=\"Euler\" "
         "solver=\"Newton\" iterations=\"50\" tolerance=\"1e-10\" cone=\"elliptic\" impratio=\"100\"/>"
         "<default><geom condim=\"3\" friction=\"1 0.005 0.0001\" solref=\"-1456 -" +
         std::to_string(b) +
         "\" solimp=\"0.9 0.9 0.001 0.5 2\"/></default>"
         "<worldbody><geom type=\"plane\" size=\"5 5 0.1\"/>"
         "<body pos=\"0 0 0.005\"><joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>"
         "<joint name=\"z\" type=\"slide\" axis=\"0 0 1\"/>"
         "<inertial pos=\"0 0 0\" mass=\"15\" diaginertia=\"0.01 0.01 0.01\"/>"
         "<geom type=\"sphere\" size=\"0.005\"/></body></worldbody></mujoco>";
}

/// Slide distance (m) of the resting point foot after a tangential kick v0 (m/s).
double slideAfterKick(double b, double v0) {
  // Per process: ctest runs of several build trees may share /tmp.
  const auto path = std::filesystem::temp_directory_path() /
                    ("fivelink_point_foot_" + std::to_string(::getpid()) + "_" + std::to_string(b) + ".xml");
  std::ofstream(path) << pointFootMjcf(b);
  char err[1000] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_loadXML(path.string().c_str(), nullptr, err, sizeof err),
                                                 mj_deleteModel);
  std::filesystem::remove(path);
  EXPECT_TRUE(m) << err;
  if (!m) return 0.0;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());  // 1 s: settle on the spring
  const double x0 = d->qpos[0];
  d->qvel[0] = v0;
  for (int i = 0; i < 1000; ++i) mj_step(m.get(), d.get());  // 0.5 s >> 1/b
  EXPECT_LT(std::abs(d->qvel[0]), 1e-6 * v0 + 1e-9) << "still sliding";
  return d->qpos[0] - x0;
}

class FrictionDecayTest : public EngineTest, public ::testing::WithParamInterface<double> {};

TEST_P(FrictionDecayTest, SlidesVOverBBeforeSticking) {
  const double b = GetParam();
  // v0 * b = 4 m/s^2 at most: below mu g = 9.81, so the cone never limits it.
  const double v0 = 0.02;
  const double slide = slideAfterKick(b, v0);
  // MuJoCo divides a direct solref's b by the impedance: B = b / d (d = 0.9).
  // Semi-implicit Euler of v' = -B v: v_n = v0 (1 - B dt)^n and x uses v_{n+1},
  // so x = v0 (1 - B dt) / B. The friction regulariser R = R_n / impratio
  // scales the decay rate by A / (A + R) = 1 - 0.0011 here; 1 % covers it.
  // (Observed within 0.1 %; without the 1/d the slide is 10 % off.)
  const double rate = b / kImpedance;
  const double expected = v0 * (1.0 - rate * kDt) / rate;
  std::printf("b = %.0f 1/s: slide %.4f mm, v0 (1 - B dt) / B = %.4f mm\n", b, 1e3 * slide, 1e3 * expected);
  EXPECT_NEAR(slide, expected, 0.01 * expected);
}

// 38: the old soft-plant value (damping ratio 0.5); 200: the dehghani soft plant (models/robots/dehghani.toml).
INSTANTIATE_TEST_SUITE_P(Dampings, FrictionDecayTest, ::testing::Values(38.0, 200.0));

}  // namespace
}  // namespace fivelink::testing
