// The files of `fivelink run --out DIR --render`: summary.json,
// trace.csv, scenario.resolved.toml, frames/NNNNN.png and stick.png, all
// written atomically (no *.tmp left), and the pictures show the robot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/harness_fixture.h"
#include "render/png_io.h"

namespace fivelink::harness::test {
namespace {

using ::testing::Contains;

/// The most frequent colour of an image (its background).
std::array<int, 3> majorityColour(const render::Image& img) {
  std::map<std::uint32_t, int> count;
  for (size_t i = 0; i + 2 < img.rgb.size(); i += 3)
    ++count[(img.rgb[i] << 16) | (img.rgb[i + 1] << 8) | img.rgb[i + 2]];
  std::uint32_t best = 0;
  int n = -1;
  for (const auto& [c, k] : count)
    if (k > n) best = c, n = k;
  return {int(best >> 16), int((best >> 8) & 255), int(best & 255)};
}

/// Fraction of pixels that differ from `bg` by more than 24 levels in some
/// channel (24: above PNG-free render noise and anti-aliasing fringes).
double foregroundFraction(const render::Image& img, std::array<int, 3> bg) {
  long n = 0;
  for (size_t i = 0; i + 2 < img.rgb.size(); i += 3) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs = differs || std::abs(img.rgb[i + c] - bg[c]) > 24;
    n += differs;
  }
  return double(n) / (double(img.width) * img.height);
}

/// Left-leg links are blue-dominant (models: l_thigh 0.15 0.45 0.85, l_shank
/// 0.35 0.65 1; stick diagram rgba_left 0.10 0.30 0.85), right-leg links
/// red-dominant (r_thigh 0.85 0.30 0.15, r_shank 1 0.55 0.30; rgba_right
/// 0.85 0.15 0.10). The margins (60/20 levels) survive diffuse shading; the
/// grey floor and the dark torso satisfy neither.
bool blueish(const std::uint8_t* p) { return p[2] > p[0] + 60 && p[2] > p[1] + 20; }
bool redish(const std::uint8_t* p) { return p[0] > p[1] + 60 && p[0] > p[2] + 60; }

long countPixels(const render::Image& img, bool (*pred)(const std::uint8_t*)) {
  long n = 0;
  for (size_t i = 0; i + 2 < img.rgb.size(); i += 3) n += pred(&img.rgb[i]);
  return n;
}

void expectShowsTheRobot(const fs::path& png, long min_leg_px) {
  SCOPED_TRACE(png.string());
  const render::Image img = render::readPng(png);
  ASSERT_FALSE(img.empty());
  const auto bg = majorityColour(img);
  const double fg = foregroundFraction(img, bg);
  const long blue = countPixels(img, blueish), red = countPixels(img, redish);
  std::printf("%s: %dx%d, background (%d,%d,%d), foreground %.2f %%, blue %ld px, red %ld px\n",
              png.filename().c_str(), img.width, img.height, bg[0], bg[1], bg[2], 100 * fg, blue, red);
  // A blank or background-only render has ~0 %; the robot covers a few %.
  EXPECT_GT(fg, 0.005);
  // Both legs drawn in their colours (observed: ~450 px per leg in a
  // 480x270 frame, ~1000 px in the stick diagram; the bound is ~10x lower).
  EXPECT_GT(blue, min_leg_px);
  EXPECT_GT(red, min_leg_px);
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

TEST(RunOutputs, RenderRunWritesEveryFileAtomically) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/baseline_muwu_stand.toml"),
                                       "stop.duration = 0.2\nrecord.frame_fps = 10.0\n"
                                       "record.width = 480\nrecord.height = 270\n"
                                       "record.stick_dt = 0.05\n");
  const fs::path dir = scratchDir("render_run");
  RunOptions o;
  o.out_dir = dir.string();
  o.render = true;
  o.plots = true;  // scripts/plots.py once (~2 s of the ~3 s this test takes)
  o.quiet = true;
  const RunResult r = runScenario(s, o);
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;

  // ---- summary.json ----
  std::ifstream sj(dir / "summary.json");
  ASSERT_TRUE(sj) << "summary.json missing";
  const nlohmann::json summary = nlohmann::json::parse(sj);
  for (const char* key : {"scenario", "status", "duration_s", "steps", "metrics", "wall_time_s",
                          "wall_time_per_phase_s", "real_time_factor_stepping"})
    EXPECT_TRUE(summary.contains(key)) << "summary.json lacks '" << key << "'";
  EXPECT_EQ(summary["scenario"], s.name);
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_TRUE(summary["fall_category"].is_null());
  EXPECT_NEAR(summary["duration_s"].get<double>(), 0.2, 1e-3);  // one engine step of slack
  EXPECT_GT(summary["real_time_factor_stepping"].get<double>(), 0.0);
  EXPECT_TRUE(summary["metrics"].contains("max_abs_error"));  // the controller's metrics

  // ---- trace.csv ----
  std::ifstream tc(dir / "trace.csv");
  ASSERT_TRUE(tc) << "trace.csv missing";
  std::string line;
  ASSERT_TRUE(std::getline(tc, line));
  const std::vector<std::string> header = splitCsvLine(line);
  for (const char* col : {"t", "fx_l", "fz_l", "fx_r", "fz_r", "fric_l", "fric_r"})
    EXPECT_THAT(header, Contains(std::string(col)));
  for (int i = 1; i <= 5; ++i) {
    EXPECT_THAT(header, Contains("theta" + std::to_string(i)));
    EXPECT_THAT(header, Contains("dtheta" + std::to_string(i)));
  }
  int n_tau = 0;
  for (const auto& c : header) n_tau += c.rfind("tau_", 0) == 0;
  EXPECT_GE(n_tau, 4);  // at least the four hip/knee motors (muwu2004 also has ankles)
  int rows = 0;
  double t_prev = -1.0, t_last = 0.0;
  while (std::getline(tc, line)) {
    const auto cells = splitCsvLine(line);
    ASSERT_EQ(cells.size(), header.size()) << "row " << rows;
    for (const auto& c : cells) ASSERT_TRUE(std::isfinite(std::strtod(c.c_str(), nullptr))) << c;
    const double t = std::strtod(cells[0].c_str(), nullptr);
    EXPECT_GT(t, t_prev);
    t_prev = t_last = t;
    ++rows;
  }
  EXPECT_GE(rows, 10);  // every record.trace_every engine steps over 0.2 s
  EXPECT_NEAR(t_last, 0.2, 0.02);  // up to one trace interval short of the end

  // ---- resolved scenario, renders, no temporaries ----
  EXPECT_TRUE(fs::exists(dir / "scenario.resolved.toml"));
  ASSERT_TRUE(fs::exists(dir / "frames" / "00000.png"));
  ASSERT_TRUE(fs::exists(dir / "stick.png"));
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "frames")) frames += e.path().extension() == ".png";
  // 10 frames/s over 0.2 s: t = 0, 0.1, 0.2 (the last may round away).
  EXPECT_GE(frames, 2);
  EXPECT_LE(frames, 3);
  EXPECT_EQ(summary["renders"]["frames"].get<int>(), frames);
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << "left behind: " << e.path();

  // ---- plots (matplotlib over trace.csv and summary.json) ----
  EXPECT_FALSE(summary.contains("plots_error")) << summary["plots_error"];
  int plots = 0;
  if (fs::is_directory(dir / "plots"))
    for (const auto& e : fs::directory_iterator(dir / "plots")) plots += e.path().extension() == ".png";
  std::printf("plots: %d PNG files\n", plots);
  EXPECT_GE(plots, 2);  // at least tracking errors and ground forces for a DSP run

  expectShowsTheRobot(dir / "frames" / "00000.png", 45);
  expectShowsTheRobot(dir / "stick.png", 100);
}

}  // namespace
}  // namespace fivelink::harness::test
