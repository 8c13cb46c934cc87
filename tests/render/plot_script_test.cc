// runPlotScript drives scripts/plots.py from C++ on a trace written here.
#include "render/plot_script.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "render/png_io.h"
#include "render/render_fixture.h"

namespace fivelink::render::test {
namespace {

TEST(PlotScript, WritesPlotsForATraceAndFailsOnAMissingDir) {
  const auto dir = testOutRoot() / "plot_run dir";  // a space: exercises the quoting
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "trace.csv");
    f << "t,theta1,theta2,theta3,theta4,theta5,dtheta3,tau_l_hip,fz_l,fx_l\n";
    for (int i = 0; i < 200; ++i) {
      const double t = 0.01 * i;
      f << t << ',' << 0.1 * std::sin(t) << ',' << 0.2 * std::sin(t) << ',' << 0.05 * std::sin(3 * t) << ','
        << 3.0 << ',' << 3.1 << ',' << 0.15 * std::cos(3 * t) << ',' << std::sin(5 * t) << ',' << 140 + 10 * std::sin(t)
        << ',' << 5 * std::cos(t) << '\n';
    }
    std::ofstream(dir / "summary.json") << R"({"zeta0": [-7.0, -7.5, -7.8, -7.9]})";
  }
  ASSERT_EQ(runPlotScript(dir), 0);
  for (const char* name : {"joint_angles", "torques", "ground_forces", "phase_torso", "zeta_return_map"}) {
    const auto png = dir / "plots" / (std::string(name) + ".png");
    ASSERT_TRUE(std::filesystem::exists(png)) << png;
    EXPECT_GT(readPng(png).width, 300);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "tracking_errors.png"));  // no err_* columns
  EXPECT_NE(runPlotScript(testOutRoot() / "no_such_run"), 0);
  EXPECT_THROW(runPlotScript(dir, true, testOutRoot() / "missing.py"), std::invalid_argument);
}

}  // namespace
}  // namespace fivelink::render::test
