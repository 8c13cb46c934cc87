// `fivelink gait optimize --method hzd` reproduces the committed HZD gaits
// bit for bit, `gait analyze` accepts them, and bad HZD options exit 1 with
// one line naming the option.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  static const fs::path p = [] {
    const fs::path d = fs::temp_directory_path() / ("fivelink_hzd_cli_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return p;
}

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Result fivelink(const std::string& args) {
  static int calls = 0;
  ++calls;
  const fs::path out = scratch() / ("call" + std::to_string(calls) + ".out");
  const fs::path err = scratch() / ("call" + std::to_string(calls) + ".err");
  const std::string cmd = std::string("'") + FIVELINK_BINARY + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "'";
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// The gait file with robot.file resolved against `folder` (it is written relative to the file's folder).
nlohmann::json normalised(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(slurp(file));
  const fs::path robot = file.parent_path() / j["robot"]["file"].get<std::string>();
  j["robot"]["file"] = fs::weakly_canonical(robot).string();
  return j;
}

class HzdDesign : public ::testing::TestWithParam<const char*> {};

TEST_P(HzdDesign, ReproducesTheCommittedGaitBitForBit) {
  const std::string robot = GetParam();
  const fs::path out = scratch() / (robot + "_hzd.json");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = fivelink("gait optimize --method hzd --robot " + robot + " --out '" + out.string() + "'");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: gait optimize --method hzd took %.1f s (the design's budget is 60 s on one core)\n",
              robot.c_str(), seconds);
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path committed = fs::path(FIVELINK_TEST_SOURCE_DIR) / "models/gaits" / (robot + "_hzd.json");
  // Every number is written with round-trip precision, so equal JSON is equal doubles.
  EXPECT_EQ(normalised(out), normalised(committed));
  const Result a = fivelink("gait analyze '" + committed.string() + "' --json");
  ASSERT_EQ(a.code, 0) << a.err << a.out;
  const nlohmann::json j = nlohmann::json::parse(a.out);
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(j["method"], "hzd");
  // The hybrid simulation from 0.8 and 1.2 σ⁺* agrees with the map (observed 1e-10 .. 5e-10).
  EXPECT_LT(j["hybrid_sim"]["from_0.8_sigma_plus_star"]["max_rel_difference"].get<double>(), 1e-4);
  EXPECT_LT(j["hybrid_sim"]["from_1.2_sigma_plus_star"]["max_rel_difference"].get<double>(), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Robots, HzdDesign, ::testing::Values("rabbit", "dehghani"));

TEST(HzdDesignOptions, StepAndSpeedTargetsReachTheGait) {
  // --step moves the pre-impact posture to the new step length; --speed fixes
  // L / T instead. The design holds them on its 40-panel grid; the analysis at
  // 200 panels agrees to 1e-6 m on the step (geometry only) and 1e-3 m/s on
  // the speed (the step time's quadrature differs between the grids).
  const fs::path out = scratch() / "target.json";
  Result r = fivelink("gait optimize --method hzd --robot rabbit --step 0.33 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json p = nlohmann::json::parse(slurp(out))["predicted"];
  EXPECT_NEAR(p["step_length"].get<double>(), 0.33, 1e-6);
  r = fivelink("gait optimize --method hzd --robot rabbit --speed 0.55 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  p = nlohmann::json::parse(slurp(out))["predicted"];
  EXPECT_NEAR(p["speed"].get<double>(), 0.55, 1e-3);
}

TEST(HzdDesignOptions, BadValuesExitOneNamingTheOption) {
  struct Case {
    const char* args;
    const char* expect;
  } cases[] = {
      {"--degree 3", "--degree = 3 is outside [4, 12]"},
      {"--step 0.3 --speed 0.5", "give --step or --speed, not both"},
      {"--speed 9", "--speed = 9 is outside (0, 5] m/s"},
      {"--start /nonexistent.json", "gait file /nonexistent.json: cannot open"},
  };
  for (const Case& c : cases) {
    const Result r = fivelink(std::string("gait optimize --method hzd --robot rabbit ") + c.args + " --out '" +
                              (scratch() / "bad.json").string() + "'");
    EXPECT_EQ(r.code, 1) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(scratch() / "bad.json"));
  }
  const Result r = fivelink("gait optimize --degree 5 --robot rabbit --out '" + (scratch() / "bad.json").string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--degree, --speed and --start need --method hzd"), std::string::npos) << r.err;
}

}  // namespace

namespace {

/// A RABBIT whose torso weighs 20 kg instead of 12 (the other public set of
/// its table): the committed HZD gait is not hybrid invariant on it.
fs::path heavyTorsoRabbit() {
  std::string text = slurp(fs::path(FIVELINK_TEST_SOURCE_DIR) / "models/robots/rabbit.toml");
  const std::string mass = "mass = 12.0 ";
  text.replace(text.find(mass), mass.size(), "mass = 20.0 ");
  const std::string name = "name = \"rabbit\"";
  text.replace(text.find(name), name.size(), "name = \"rabbit_heavy_torso\"");
  const fs::path p = scratch() / "rabbit_heavy_torso.toml";
  std::ofstream(p) << text;
  return p;
}

const std::string kRabbitGait = (fs::path(FIVELINK_TEST_SOURCE_DIR) / "models/gaits/rabbit_hzd.json").string();

}  // namespace

// `gait analyze --simulate` walks with the controller's gains: the declared
// hzd / law40 option rows at their defaults, a scenario's, or --option; and
// "ok" means the simulation stays within the documented band (0.01 relative)
// of the map.
TEST(GaitAnalyzeSimulate, UsesTheControllersGainsAndJudgesAgainstTheBand) {
  Result r = fivelink("gait analyze '" + kRabbitGait + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json h = nlohmann::json::parse(r.out)["hybrid_sim"];
  EXPECT_EQ(h["gains"]["from"], "hzd defaults");
  EXPECT_EQ(h["gains"]["kp"], 1.0);
  EXPECT_EQ(h["gains"]["kd"], 2.0);
  EXPECT_EQ(h["gains"]["epsilon"], 0.05);
  for (const char* start : {"from_0.8_sigma_plus_star", "from_1.2_sigma_plus_star"}) {
    EXPECT_EQ(h[start]["band"], 0.01) << start;
    EXPECT_TRUE(h[start]["ok"].get<bool>()) << start;
  }
  const std::string scenario = (fs::path(FIVELINK_TEST_SOURCE_DIR) / "scenarios/rabbit_hzd.toml").string();
  r = fivelink("gait analyze '" + kRabbitGait + "' --json --scenario '" + scenario + "' --option kd=3");
  ASSERT_EQ(r.code, 0) << r.err;
  h = nlohmann::json::parse(r.out)["hybrid_sim"];
  EXPECT_EQ(h["gains"]["from"], "scenario " + scenario + " + --option");
  EXPECT_EQ(h["gains"]["kd"], 3.0);

  // On the heavy-torso robot the gait is not invariant; with soft gains
  // (epsilon 0.2 s) the walk leaves the map by 1.1 % and 1.6 %: NOT ok.
  const std::string heavy = " --robot '" + heavyTorsoRabbit().string() + "' --option epsilon=0.2";
  r = fivelink("gait analyze '" + kRabbitGait + "' --json" + heavy);
  EXPECT_EQ(r.code, 3) << r.err;  // not hybrid invariant
  h = nlohmann::json::parse(r.out)["hybrid_sim"];
  for (const char* start : {"from_0.8_sigma_plus_star", "from_1.2_sigma_plus_star"}) {
    EXPECT_FALSE(h[start]["ok"].get<bool>()) << start;
    EXPECT_GT(h[start]["max_rel_difference"].get<double>(), 0.01) << start;
    EXPECT_EQ(h[start]["failure"], "beyond the band 0.01") << start;
  }
  r = fivelink("gait analyze '" + kRabbitGait + "'" + heavy);
  EXPECT_NE(r.out.find("(NOT ok: beyond the band 0.01)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gains epsilon 0.2 kd 2 kp 1, hzd defaults + --option"), std::string::npos) << r.out;

  // law (40)'s rows for a time-scale gait
  const std::string ts = (fs::path(FIVELINK_TEST_SOURCE_DIR) / "models/gaits/dehghani_step035.json").string();
  r = fivelink("gait analyze '" + ts + "' --json --option kv=30");
  ASSERT_EQ(r.code, 0) << r.err;
  h = nlohmann::json::parse(r.out)["hybrid_sim"];
  EXPECT_EQ(h["gains"]["kv"], 30.0);
  EXPECT_EQ(h["gains"]["kp"], 350.0);
  EXPECT_TRUE(h["from_0.5_eta_star"]["ok"].get<bool>());
}

TEST(GaitAnalyzeSimulate, BadGainsAreOneLineErrorsNamingTheKey) {
  Result r = fivelink("gait analyze '" + kRabbitGait + "' --option epsilon=2");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("key 'controller.options.epsilon' = 2 is outside (0, 1] s"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  r = fivelink("gait analyze '" + kRabbitGait + "' --option kv=2");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown key 'controller.options.kv'"), std::string::npos) << r.err;
  const std::string law40 = (fs::path(FIVELINK_TEST_SOURCE_DIR) / "scenarios/dehghani_nominal.toml").string();
  r = fivelink("gait analyze '" + kRabbitGait + "' --scenario '" + law40 + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("controller.type = \"law40\", but this gait is walked by \"hzd\""), std::string::npos) << r.err;
}
