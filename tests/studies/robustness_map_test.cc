// Robustness maps (studies/robustness_map.h) and the Poincaré domain against
// the engine (studies/poincare_domain.h): map files are checked, every cell
// carries the steps_to_recover of its own run against the undisturbed
// one, and the domain's boundaries bracket a change of survival.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gait/steps_to_converge.h"
#include "harness/harness_fixture.h"
#include "studies/poincare_domain.h"
#include "studies/robustness_map.h"

namespace fivelink::harness::test {
namespace {

std::string mapFile(const std::string& file, const std::string& map_table, const std::string& axes) {
  return writeScenarioFile(file, "base = \"" + sourcePath("scenarios/dehghani_stair20.toml") +
                                     "\"\nname = \"m\"\nseed = 3\n" + map_table +
                                     "\n[set]\nsuite = false\nstop.max_steps = 8\n"
                                     "controller.options.analytic_steps = 0\n" + axes);
}

const char* kAxes =
    "[[axis]]\nkey = \"plant.step.height\"\nvalues = [0.0, 0.03]\n"
    "[[axis]]\nkey = \"plant.step.x_start\"\nvalues = [0.55]\n";
const char* kMap =
    "[map]\nmetric = \"steps_to_recover\"\ntitle = \"t\"\n[map.undisturbed]\n\"plant.step.enabled\" = false\n";

std::string loadError(const std::string& path) {
  try {
    loadMap(path);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

TEST(RobustnessMap, BadMapFilesNameTheFileAndTheProblem) {
  const std::string no_map = mapFile("no_map.toml", "", kAxes);
  EXPECT_NE(loadError(no_map).find(no_map + ": a map file needs a [map] table"), std::string::npos);
  const std::string bad_metric = mapFile("bad_metric.toml", "[map]\nmetric = \"speed\"\n", kAxes);
  EXPECT_NE(loadError(bad_metric).find("map.metric = \"speed\" must be \"survival\" or \"steps_to_recover\""),
            std::string::npos);
  const std::string one_axis =
      mapFile("one_axis.toml", kMap, "[[axis]]\nkey = \"plant.step.height\"\nvalues = [0.0, 0.03]\n");
  EXPECT_NE(loadError(one_axis).find("exactly two [[axis]] entries"), std::string::npos);
  const std::string good = mapFile("good.toml", kMap, kAxes);
  EXPECT_EQ(loadError(good), "");
  const MapSpec ok = loadMap(good);
  EXPECT_EQ(ok.metric, MapMetric::kStepsToReconverge);
  ASSERT_EQ(ok.undisturbed.size(), 1u);
  EXPECT_EQ(ok.undisturbed[0].first, "plant.step.enabled");
}

TEST(RobustnessMap, EachCellIsItsRunAgainstTheUndisturbedRun) {
  const MapSpec spec = loadMap(mapFile("stair_map.toml", kMap, kAxes));
  const fs::path dir = scratchDir("map_out");
  MapOptions o;
  o.out_dir = dir.string();
  o.plot = false;  // the PNG is scripts/plot_map.py's (drawn by the main job)
  const MapOutcome m = runMap(spec, o);
  const nlohmann::json& doc = m.map;
  ASSERT_EQ(doc["cells"].size(), 1u);     // y: one x_start
  ASSERT_EQ(doc["cells"][0].size(), 2u);  // x: two heights
  ASSERT_EQ(doc["points"].size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "m.json"));
  EXPECT_TRUE(fs::exists(dir / "m" / "results.csv"));
  // The undisturbed run: the flat plant, its fixed point.
  RunOptions quiet;
  quiet.quiet = true;
  const std::string base = sourcePath("scenarios/dehghani_stair20.toml");
  const RunResult flat = runScenario(
      loadWithOverrides(base, "suite = false\nstop.max_steps = 8\ncontroller.options.analytic_steps = 0\n"
                              "plant.step.enabled = false"),
      quiet);
  ASSERT_TRUE(flat.walk && flat.walk->zeta0_converged);
  EXPECT_DOUBLE_EQ(doc["undisturbed"]["zeta0_fixed"].get<double>(), *flat.walk->zeta0_converged);
  // The 30 mm cell: the count of its own run, recomputed here.
  const RunResult up = runScenario(
      loadWithOverrides(base, "suite = false\nstop.max_steps = 8\ncontroller.options.analytic_steps = 0\n"
                              "plant.step.height = 0.03\nplant.step.x_start = 0.55"),
      quiet);
  ASSERT_EQ(up.status, RunStatus::kCompleted);
  const int k = gait::stepsToReconverge(up.walk->zeta0, flat.walk->zeta0, *flat.walk->zeta0_converged,
                                        kReconvergeTolerance);
  const nlohmann::json& cell = doc["cells"][0][1];
  EXPECT_EQ(cell["status"], "completed");
  if (k >= 0) {
    EXPECT_EQ(cell["steps_to_recover"].get<int>(), k);
    EXPECT_GT(k, 0);  // a 30 mm stair moves ζ0 by more than 2 %
  } else {
    EXPECT_TRUE(cell["steps_to_recover"].is_null());
  }
  EXPECT_EQ(cell["value"], cell["steps_to_recover"]);
  EXPECT_DOUBLE_EQ(doc["points"][1]["x"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(doc["points"][1]["y"].get<double>(), 0.55);
  // A zero-height stair barely changes ζ0: back within 2 % at once.
  EXPECT_EQ(doc["cells"][0][0]["steps_to_recover"], 0);
}

TEST(RobustnessMap, BadLimitsNameTheFileTheLineAndTheKey) {
  const std::string not_number =
      mapFile("limit_text.toml", std::string(kMap) + "[map.limits]\n\"max_abs_torque.r_hip\" = \"big\"\n", kAxes);
  EXPECT_NE(loadError(not_number).find(not_number + ":10: map.limits.\"max_abs_torque.r_hip\" must be a finite number"),
            std::string::npos)
      << loadError(not_number);
  const std::string not_path =
      mapFile("limit_path.toml", std::string(kMap) + "[map.limits]\n\"max_abs_torque..r_hip\" = 1.0\n", kAxes);
  EXPECT_NE(loadError(not_path).find("must be a dotted path below the summary's metrics"), std::string::npos)
      << loadError(not_path);
  const std::string not_table = mapFile("limit_scalar.toml", "[map]\nmetric = \"survival\"\nlimits = 3\n", kAxes);
  EXPECT_NE(loadError(not_table).find("map.limits must be a table"), std::string::npos) << loadError(not_table);
  // A path the run summary does not have is found on the undisturbed run, before the sweep.
  const std::string unknown =
      mapFile("limit_unknown.toml", std::string(kMap) + "[map.limits]\n\"max_abs_torque.r_elbow\" = 1.0\n", kAxes);
  const MapSpec spec = loadMap(unknown);
  ASSERT_EQ(spec.limits.size(), 1u);
  MapOptions o;
  o.plot = false;
  try {
    runMap(spec, o);
    ADD_FAILURE() << "a limit on a metric the summary lacks was accepted";
  } catch (const SweepError& e) {
    EXPECT_NE(std::string(e.what()).find(unknown + ":10: map.limits.\"max_abs_torque.r_elbow\": the undisturbed "
                                          "run's summary has no number metrics.max_abs_torque.r_elbow"),
              std::string::npos)
        << e.what();
  }
  // A misspelt [map] table would drop the criterion silently: an unknown key is an error.
  const std::string typo = mapFile("limit_typo.toml", std::string(kMap) + "[map.limit]\n\"min_hip_height\" = 1.0\n", kAxes);
  EXPECT_NE(loadError(typo).find(typo + ":9: unknown key 'map.limit' (allowed: metric, title, undisturbed, limits)"),
            std::string::npos)
      << loadError(typo);
}

TEST(RobustnessMap, UnquotedDottedLimitKeysReadAsTheQuotedOnes) {
  // TOML reads foot_lift_mm.left = 2 as a nested table; the limit is the same.
  const std::string f = mapFile("limit_dotted.toml",
                                std::string(kMap) + "[map.limits]\nmax_abs_torque.r_hip = 90.0\n\"min_hip_height\" = 2\n"
                                                    "max_abs_torque.l_knee = 80.0\n",
                                kAxes);
  const MapSpec spec = loadMap(f);
  ASSERT_EQ(spec.limits.size(), 3u);
  // In file order, not TOML's key order.
  EXPECT_EQ(spec.limits[0].key, "max_abs_torque.r_hip");
  EXPECT_EQ(spec.limits[1].key, "min_hip_height");
  EXPECT_EQ(spec.limits[2].key, "max_abs_torque.l_knee");
  EXPECT_EQ(spec.limits[2].line, 12);
}

TEST(RobustnessMap, ACompletedRunOverALimitDoesNotSurvive) {
  // Two bounds on the stair map: a loose one every run keeps, then one on the
  // stance hip torque that no walk of law (40) keeps (it peaks near 70 N m).
  const std::string limits = "[map.limits]\n\"min_hip_height\" = 1e9\n\"max_abs_torque.r_hip\" = 1.0\n";
  const MapSpec spec = loadMap(mapFile("limit_map.toml", std::string(kMap) + limits, kAxes));
  ASSERT_EQ(spec.limits.size(), 2u);
  EXPECT_EQ(spec.limits[1].key, "max_abs_torque.r_hip");
  EXPECT_EQ(spec.limits[1].max, 1.0);
  MapOptions o;
  o.out_dir = scratchDir("limit_map_out").string();
  o.plot = false;
  const MapOutcome m = runMap(spec, o);
  const nlohmann::json& doc = m.map;
  ASSERT_EQ(doc["limits"].size(), 2u);
  EXPECT_EQ(doc["survived"], 0);
  for (const auto& c : doc["cells"][0]) {
    EXPECT_EQ(c["status"], "completed");  // the walk itself completes ...
    EXPECT_FALSE(c["survived"].get<bool>());  // ... but over the hip torque bound
    EXPECT_FALSE(c["within_limits"].get<bool>());
    EXPECT_EQ(c["limit_exceeded"], "max_abs_torque.r_hip");
    EXPECT_TRUE(c["value"].is_null());  // steps_to_recover map: no count for a run that does not survive
  }
}

TEST(PoincareDomain, BoundariesBracketAChangeOfSurvival) {
  DomainOptions o;
  o.grounds = {{"rigid", "scenarios/dehghani_nominal.toml"}};
  o.lo = 0.6;
  o.hi = 0.8;
  o.coarse = 0.1;
  o.resolution = 0.05;
  o.max_steps = 3;
  const DomainReport r = runPoincareDomain(o);
  const nlohmann::json& g = r.doc["grounds"][0];
  // 0.6, 0.7, 0.8 then one bisection of the 0.6-0.7 change (0.65): 4 runs.
  EXPECT_EQ(r.runs, 4);
  ASSERT_EQ(g["boundaries"].size(), 1u);
  const nlohmann::json& b = g["boundaries"][0];
  EXPECT_EQ(b["kind"], "lower");
  const double a = b["bracket"][0].get<double>(), c = b["bracket"][1].get<double>();
  EXPECT_LE(c - a, o.resolution + 1e-9);
  EXPECT_NEAR(b["zeta_scale"].get<double>(), 0.5 * (a + c), 1e-6);
  // The runs at the bracket ends differ: a fell, c completed.
  for (const auto& run : g["runs"]) {
    if (std::abs(run["zeta_scale"].get<double>() - a) < 1e-9) {
      EXPECT_NE(run["status"], "completed");
    }
    if (std::abs(run["zeta_scale"].get<double>() - c) < 1e-9) {
      EXPECT_EQ(run["status"], "completed");
    }
  }
  // The prediction: ζ0/ζ0* = √(η/η*) at the ends of D_p (gait analyze: 65.3 and 271.7, η* = 146.9).
  const nlohmann::json& p = r.doc["predicted"];
  EXPECT_NEAR(p["zeta_scale_lo"].get<double>(), std::sqrt(p["eta_lo"].get<double>() / p["eta_star"].get<double>()),
              1e-12);
  EXPECT_NEAR(p["eta_star"].get<double>(), 146.9, 0.05);
}

}  // namespace
}  // namespace fivelink::harness::test
