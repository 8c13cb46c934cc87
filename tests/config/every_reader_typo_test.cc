// A typo fed to every reader of input files: each error names the file, the
// line of the misspelt key and the nearest known key. Then the start-up
// check of a sweep: a bad controller option in an axis's third value is
// refused before any run, naming the sweep line, and leaves no file behind;
// and a signal with a misspelt quantity is refused when the controller is
// built.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <type_traits>

#include "controllers/signal_quantities.h"
#include "gait/posture_spec.h"
#include "config/key_spec.h"
#include "harness/config/controller_options.h"
#include "harness/config/disturbance_kind.h"
#include "harness/config/scenario_keys.h"
#include "harness/config/scenario.h"
#include "harness/sweep/sweep.h"
#include "model/robot_file.h"
#include "studies/robustness_map.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kSource = FIVELINK_TEST_SOURCE_DIR;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fivelink_typo_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The message of the std::exception `f` throws ("" and a failure if none).
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

TEST(EveryReaderTypo, ScenarioKey) {
  const std::string path = write(scratch("scenario") / "s.toml",
                                 "name = \"t\"\n"        // 1
                                 "[stop]\n"              // 2
                                 "duration = 1.0\n"      // 3
                                 "max_step = 3\n");      // 4
  EXPECT_EQ(errorOf([&] { loadScenario(path); }),
            path + ":4: unknown key 'stop.max_step'; did you mean 'stop.max_steps'?");
}

TEST(EveryReaderTypo, ControllerOption) {
  const std::string path = write(scratch("options") / "o.toml",
                                 "name = \"t\"\n"                                          // 1
                                 "[controller]\n"                                          // 2
                                 "type = \"pd_walk\"\n"                                    // 3
                                 "[controller.options]\n"                                  // 4
                                 "kp = 400.0\n"                                            // 5
                                 "gravity_compensaton = true\n"                            // 6
                                 "[initial]\n"                                             // 7
                                 "gait = \"models/gaits/dehghani_step035.json\"\n");       // 8
  const std::string e = errorOf([&] { resolveControllerOptions(loadScenario(path)); });
  EXPECT_THAT(e, HasSubstr(path + ":6: unknown key 'controller.options.gravity_compensaton' (allowed: "));
  EXPECT_THAT(e, HasSubstr("; did you mean 'controller.options.gravity_compensation'?"));
}

TEST(EveryReaderTypo, DisturbanceKey) {
  const std::string path = write(scratch("disturbance") / "d.toml",
                                 "name = \"t\"\n"          // 1
                                 "[[disturbance]]\n"       // 2
                                 "kind = \"push\"\n"       // 3
                                 "magnitud = 20.0\n");     // 4
  const std::string e = errorOf([&] { loadScenario(path); });
  EXPECT_THAT(e, HasSubstr(path + ":4: unknown key 'disturbance[0].magnitud' (allowed: "));
  EXPECT_THAT(e, HasSubstr("; did you mean 'disturbance[0].magnitude'?"));
}

// Scenario keys, controller options and disturbance keys are rows of the one
// key type (config/key_spec.h), read by one function: a value outside its
// range gets the same one-line message from each table.
static_assert(std::is_base_of_v<config::KeySpec, ScenarioKey>);
static_assert(std::is_same_v<controllers::OptionKey, config::KeySpec>);
static_assert(std::is_same_v<DisturbanceKey, config::KeySpec>);

TEST(OneKeyRow, AValueOutOfRangeReadsTheSameInEveryKeyTable) {
  // A pd_walk scenario with kd = -1 on line 5; `tail` starts on line 8.
  const auto scenario = [](const std::string& file, const std::string& tail) {
    return write(scratch("one_row") / file,
                 "name = \"t\"\n"                                    // 1
                 "[controller]\n"                                    // 2
                 "type = \"pd_walk\"\n"                              // 3
                 "[controller.options]\n"                            // 4
                 "kd = -1.0\n"                                       // 5
                 "[initial]\n"                                       // 6
                 "gait = \"models/gaits/dehghani_step035.json\"\n" +  // 7
                     tail);
  };
  const std::string path = scenario("r.toml", "[stop]\nduration = -1.0\n");  // 8, 9
  EXPECT_EQ(errorOf([&] { loadScenario(path); }), path + ":9: key 'stop.duration' = -1 is outside (0, 600] s");
  const std::string fixed = scenario("r2.toml", "[[disturbance]]\nkind = \"push\"\nmagnitude = -1.0\n");  // 8-10
  EXPECT_EQ(errorOf([&] { loadScenario(fixed); }),
            fixed + ":10: key 'disturbance[0].magnitude' = -1 is outside [0, 10000] N");
  const std::string options = scenario("r3.toml", "");
  EXPECT_EQ(errorOf([&] { resolveControllerOptions(loadScenario(options)); }),
            options + ":5: key 'controller.options.kd' = -1 is outside [0, 10000] N·m·s/rad");
}

TEST(EveryReaderTypo, SweepKeyAndSweptScenarioKey) {
  const fs::path dir = scratch("sweep");
  const std::string base = (kSource / "scenarios/baseline_muwu_stand.toml").string();
  const std::string top = write(dir / "top.toml", "base = \"" + base + "\"\n"  // 1
                                                  "seed = 1\n"                 // 2
                                                  "nmae = \"x\"\n");           // 3
  EXPECT_EQ(errorOf([&] { loadSweep(top); }), top + ":3: unknown key 'nmae' (allowed: base, name, seed, set, axis, "
                                                    "montecarlo); did you mean 'name'?");
  const std::string axis = write(dir / "axis.toml", "base = \"" + base + "\"\n"  // 1
                                                    "seed = 1\n"                 // 2
                                                    "[[axis]]\n"                 // 3
                                                    "key = \"stop.max_step\"\n"  // 4
                                                    "values = [1, 2]\n");        // 5
  EXPECT_EQ(errorOf([&] { loadSweep(axis); }),
            axis + ":4: unknown scenario key 'stop.max_step'; did you mean 'stop.max_steps'?");
}

TEST(EveryReaderTypo, MapKey) {
  const std::string path = write(scratch("map") / "m.toml",
                                 "base = \"" + (kSource / "scenarios/baseline_muwu_stand.toml").string() + "\"\n"  // 1
                                 "seed = 1\n"                                                                     // 2
                                 "[map]\n"                                                                        // 3
                                 "metric = \"survival\"\n"                                                        // 4
                                 "titel = \"x\"\n");                                                              // 5
  EXPECT_EQ(errorOf([&] { loadMap(path); }),
            path + ":5: unknown key 'map.titel' (allowed: metric, title, undisturbed, limits); did you mean "
                   "'map.title'?");
}

/// The robot file `name` with `from` replaced by `to` (each once), written to the scratch folder.
std::string editedRobot(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = slurp(kSource / ("models/robots/" + name + ".toml"));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return write(scratch("robot_" + name) / (name + ".toml"), text);
}

int lineOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return 0;
}

TEST(EveryReaderTypo, RobotFileKey) {
  // The misspelt key is named, at its own line, not "missing key" at line 1.
  const std::string path = editedRobot("dehghani", "capsule_radius", "capsule_raduis");
  const int line = lineOf(path, "capsule_raduis");
  ASSERT_GT(line, 1);
  const std::string e = errorOf([&] { model::loadRobotFile(path); });
  EXPECT_THAT(e, HasSubstr(path + ":" + std::to_string(line) + ": unknown key 'torso.capsule_raduis' (allowed: "));
  EXPECT_THAT(e, HasSubstr("; did you mean 'torso.capsule_radius'?"));

  const std::string nested = editedRobot("dehghani", "solimp", "solimpp");
  EXPECT_THAT(errorOf([&] { model::loadRobotFile(nested); }),
              HasSubstr(nested + ":" + std::to_string(lineOf(nested, "solimpp")) +
                        ": unknown key 'contact.rigid.solimpp' (allowed: solref, solimp, timestep); did you mean "
                        "'contact.rigid.solimp'?"));
}

TEST(EveryReaderTypo, PostureFileKey) {
  std::string text = slurp(kSource / "models/gaits/table2_postures.toml");
  const std::string from = "swing_heel =";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "swing_hele =");
  const std::string path = write(scratch("posture") / "p.toml", text);
  EXPECT_THAT(errorOf([&] { gait::loadPostureSpec(path); }),
              HasSubstr(path + ":" + std::to_string(lineOf(path, "swing_hele")) +
                        ": unknown key 'mid.swing_hele' (allowed: hip, swing_heel, torso); did you mean "
                        "'mid.swing_heel'?"));
}

// ---- a sweep checks every run before the first starts ----------------------

TEST(SweepStartUpCheck, BadControllerOptionInTheThirdValueFailsBeforeAnyRunAndLeavesNothing) {
  const fs::path dir = scratch("sweep_option");
  const std::string sweep = write(dir / "kp.toml",
                                  "base = \"" + (kSource / "scenarios/dehghani_pd_walk.toml").string() + "\"\n"  // 1
                                  "seed = 1\n"                                                                  // 2
                                  "[[axis]]\n"                                                                  // 3
                                  "key = \"controller.options.kp\"\n"                                           // 4
                                  "values = [300.0, 400.0, -5.0, 500.0]\n");                                    // 5
  const SweepSpec spec = loadSweep(sweep);  // the key exists: the file itself is fine
  std::atomic<int> runs{0};
  SweepOptions o;
  o.out_dir = (dir / "out").string();
  o.jobs = 1;
  o.progress = false;
  o.run = [&](const Scenario&, const RunOptions&) {
    ++runs;
    return RunResult{};
  };
  const std::string e = errorOf([&] { runSweep(spec, o); });
  EXPECT_THAT(e, HasSubstr(sweep + ":5: axis 'controller.options.kp' value -5 is invalid: "));
  EXPECT_THAT(e, HasSubstr("key 'controller.options.kp' = -5 is outside (0, 100000]"));
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(runs.load(), 0);
  EXPECT_FALSE(fs::exists(dir / "out")) << "a refused sweep made its output folder";
}

TEST(SweepStartUpCheck, EveryRunsWholeScenarioIsCheckedWithTheLinesOfItsValues) {
  // Each value alone is valid; no run is refused by them. The check of every
  // run reads each run's whole scenario: all four runs pass, none is run.
  const fs::path dir = scratch("sweep_runs");
  const std::string sweep = write(dir / "ok.toml",
                                  "base = \"" + (kSource / "scenarios/dehghani_pd_walk.toml").string() + "\"\n"
                                  "seed = 1\n"
                                  "[[axis]]\n"
                                  "key = \"controller.options.kp\"\n"
                                  "values = [300.0, 400.0]\n"
                                  "[[axis]]\n"
                                  "key = \"controller.options.phase\"\n"
                                  "values = [\"time\", \"stance_shank\"]\n");
  const SweepSpec spec = loadSweep(sweep);
  EXPECT_NO_THROW(validateSweepRuns(spec, shardIndices(spec, ShardSpec{})));
  // A run whose scenario is bad names the sweep file, the run and the line of every value.
  SweepSpec bad = spec;
  bad.axes[1].values[1] = std::string("stance_shnak");
  const std::string e = errorOf([&] { validateSweepRuns(bad, {1}); });
  EXPECT_THAT(e, HasSubstr(sweep + ": run 1 (controller.options.kp = 300 (line 3), controller.options.phase = "
                                   "stance_shnak (line 6)): "));
  EXPECT_THAT(e, HasSubstr("is not one of: time, stance_shank"));
}

// ---- signal quantities -----------------------------------------------------

TEST(SignalQuantities, AMisspeltQuantityIsRefusedWithTheNearestKnownOne) {
  using controllers::SignalInfo;
  const std::vector<SignalInfo> good{{"e1", "rad", "tracking_error", "", 1, "", "", ""},
                                     {"s", "1", "phase", "", 0, "", "", ""}};
  EXPECT_NO_THROW(controllers::checkSignalQuantities("c", good));
  const std::vector<SignalInfo> typo{{"e1", "rad", "tracking_eror", "", 1, "", "", ""}};
  const std::string e = errorOf([&] { controllers::checkSignalQuantities("mine", typo); });
  EXPECT_THAT(e, HasSubstr("controller 'mine': signal 'e1' has quantity 'tracking_eror', which is not one of: "
                           "tracking_error, phase,"));
  EXPECT_THAT(e, HasSubstr("; did you mean 'tracking_error'?"));
}

TEST(SignalQuantities, EveryBuiltInControllerDeclaresKnownQuantities) {
  // The three families build and pass the check in a real session set-up.
  for (const char* file : {"scenarios/dehghani_pd_walk.toml", "scenarios/muwu_dsp_nominal.toml",
                           "scenarios/baseline_muwu_stand.toml", "scenarios/dehghani_nominal.toml"}) {
    SCOPED_TRACE(file);
    Scenario s = loadScenario((kSource / file).string());
    s.stop.duration = 0.002;
    RunOptions o;
    o.quiet = true;
    o.plots = false;
    EXPECT_NO_THROW(runScenario(s, o));
  }
}

}  // namespace
}  // namespace fivelink::harness
