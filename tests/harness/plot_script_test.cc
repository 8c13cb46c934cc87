// runPlotScript drives scripts/plots.py from C++ on a trace and schema
// written here (the schema.json contract of src/harness/output/output_schema.h).
#include "harness/output/plot_script.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "render/png_io.h"
#include "render/render_fixture.h"

namespace fivelink::harness::test {
namespace {

using render::readPng;
using render::test::testOutRoot;

struct Column {
  std::string name, unit, quantity, selector;  // selector: extra JSON fields
};

std::vector<Column> columns() {
  std::vector<Column> c{{"t", "s", "time", ""}};
  for (int i = 1; i <= 5; ++i) c.push_back({"theta" + std::to_string(i), "rad", "link_angle", "\"index\": " + std::to_string(i)});
  for (int i = 1; i <= 5; ++i) c.push_back({"dtheta" + std::to_string(i), "rad/s", "link_rate", "\"index\": " + std::to_string(i)});
  c.push_back({"tau_l_hip", "N·m", "joint_torque", "\"joint\": \"l_hip\""});
  for (const char* foot : {"left", "right"})
    for (const char* axis : {"x", "z"})
      c.push_back({std::string("f") + axis + "_" + foot[0], "N", "ground_force",
                   std::string("\"foot\": \"") + foot + "\", \"axis\": \"" + axis + "\""});
  for (const char* foot : {"left", "right"})
    c.push_back({std::string("fric_") + foot[0], "1", "friction_ratio", std::string("\"foot\": \"") + foot + "\""});
  return c;
}

void writeRun(const std::filesystem::path& dir) {
  const std::vector<Column> cols = columns();
  std::ofstream f(dir / "trace.csv");
  for (size_t k = 0; k < cols.size(); ++k) f << (k ? "," : "") << cols[k].name;
  f << "\n";
  for (int i = 0; i < 200; ++i) {
    const double t = 0.01 * i;
    for (size_t k = 0; k < cols.size(); ++k) f << (k ? "," : "") << (k == 0 ? t : std::sin(t + static_cast<double>(k)));
    f << "\n";
  }
  std::ofstream s(dir / "schema.json");
  s << "{\"schema_version\": 1, \"trace\": [";
  for (size_t k = 0; k < cols.size(); ++k) {
    s << (k ? ", " : "") << "{\"column\": \"" << cols[k].name << "\", \"unit\": \"" << cols[k].unit
      << "\", \"quantity\": \"" << cols[k].quantity << "\"" << (cols[k].selector.empty() ? "" : ", ")
      << cols[k].selector << "}";
  }
  s << "], \"summary\": [{\"key\": \"zeta0\", \"unit\": \"kg·m²/s\"}]}";
  std::ofstream(dir / "summary.json") << R"({"zeta0": [-7.0, -7.5, -7.8, -7.9]})";
}

TEST(PlotScript, WritesPlotsForATraceAndFailsOnAMissingDir) {
  const auto dir = testOutRoot() / "plot_run dir";  // a space: exercises the quoting
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  writeRun(dir);
  ASSERT_EQ(runPlotScript(dir), 0);
  for (const char* name : {"joint_angles", "torques", "ground_forces", "phase_torso", "zeta_return_map"}) {
    const auto png = dir / "plots" / (std::string(name) + ".png");
    ASSERT_TRUE(std::filesystem::exists(png)) << png;
    EXPECT_GT(readPng(png).width, 300);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "tracking_errors.png"));  // no tracking_error columns
  EXPECT_NE(runPlotScript(testOutRoot() / "no_such_run"), 0);
  EXPECT_THROW(runPlotScript(dir, true, testOutRoot() / "missing.py"), std::invalid_argument);
  // Without schema.json plots.py refuses to guess the columns.
  std::filesystem::remove(dir / "schema.json");
  EXPECT_NE(runPlotScript(dir, true), 0);
}

}  // namespace
}  // namespace fivelink::harness::test
