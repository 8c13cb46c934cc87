// `fivelink list KIND [--json]` against the places the harness itself reads:
// the robot files under the data root, the controller registry, the
// disturbance key table, scenarios/*.toml, scenarios/suite_maps/*.toml and
// the observer registry, each loaded here in-process and compared with what
// the program prints.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli_run.h"
#include "common/data_paths.h"
#include "controllers/controller_registry.h"
#include "harness/config/disturbance_spec.h"
#include "harness/config/scenario.h"
#include "harness/metrics/observer_registry.h"
#include "model/robot_file.h"
#include "studies/robustness_map.h"

namespace {

namespace fs = std::filesystem;
using fivelink::testing::cliScratch;
using fivelink::testing::fivelinkIn;
using ::testing::HasSubstr;
using ::testing::StartsWith;

/// `list KIND --json`, which must succeed, parsed.
nlohmann::json listJson(const std::string& kind) {
  const auto r = fivelinkIn(cliScratch("list_" + kind), "list " + kind + " --json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return nlohmann::json::parse(r.out);
}

/// The entry named `name`, or null.
nlohmann::json entryNamed(const nlohmann::json& list, const std::string& name) {
  for (const auto& e : list)
    if (e.at("name") == name) return e;
  return nullptr;
}

std::vector<fs::path> tomlFilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ListCommand, RobotsAreTheRobotFilesWithTheirDescriptions) {
  const nlohmann::json list = listJson("robots");
  const std::vector<std::string> names = fivelink::model::robotNames();
  ASSERT_EQ(list.size(), names.size()) << list.dump(1);
  for (const std::string& name : {"dehghani", "muwu2004", "rabbit"})
    EXPECT_FALSE(entryNamed(list, name).is_null()) << name;
  for (size_t i = 0; i < names.size(); ++i) {
    const auto& e = list[i];
    EXPECT_EQ(e.at("name"), names[i]);
    const std::string path = e.at("source");
    EXPECT_TRUE(fs::is_regular_file(path)) << path;
    EXPECT_EQ(fs::path(path).filename(), names[i] + ".toml");
    const auto robot = fivelink::model::loadRobotFile(path);
    EXPECT_EQ(e.at("summary"), robot.description);
    EXPECT_FALSE(robot.description.empty()) << path << " has no description";
  }
}

TEST(ListCommand, ControllersAreTheRegistryWithTheBuiltInsMarked) {
  const nlohmann::json list = listJson("controllers");
  const auto& registry = fivelink::controllers::controllerRegistry();
  ASSERT_EQ(list.size(), registry.size());
  for (const std::string& name : {"dsp", "hzd", "law40", "passive", "pd_walk", "posture_ct"}) {
    const nlohmann::json e = entryNamed(list, name);
    ASSERT_FALSE(e.is_null()) << name;
    EXPECT_TRUE(e.at("builtin").get<bool>()) << name;
    EXPECT_EQ(e.at("summary"), registry.at(name).summary);
    EXPECT_THAT(e.at("source").get<std::string>(), StartsWith("built-in ("));
  }
  EXPECT_THAT(entryNamed(list, "pd_walk").at("source").get<std::string>(), HasSubstr("pd_walker.cc"));
}

TEST(ListCommand, ObserversAreTheObserverRegistryWithTheBuiltInsMarked) {
  const nlohmann::json list = listJson("observers");
  const auto& registry = fivelink::harness::observerRegistry();
  ASSERT_EQ(list.size(), registry.size());
  const nlohmann::json e = entryNamed(list, "force_engine_vs_analytic");
  ASSERT_FALSE(e.is_null());
  EXPECT_TRUE(e.at("builtin").get<bool>());
  EXPECT_EQ(e.at("summary"), registry.at("force_engine_vs_analytic").summary);
  EXPECT_EQ(e.at("source"), "built-in (dsp_force_check.cc)");
}

TEST(ListCommand, DisturbancesAreEveryKindOfTheKeyTable) {
  const nlohmann::json list = listJson("disturbances");
  std::set<std::string> kinds;
  for (const auto& k : fivelink::harness::disturbanceKinds()) {
    kinds.insert(k.kind);
    const nlohmann::json e = entryNamed(list, k.kind);
    ASSERT_FALSE(e.is_null()) << k.kind;
    EXPECT_THAT(e.at("summary").get<std::string>(), StartsWith(k.family + ": ")) << k.kind;
    EXPECT_GT(e.at("summary").get<std::string>().size(), k.family.size() + 10) << k.kind;
  }
  EXPECT_EQ(list.size(), kinds.size());
  for (const char* kind : {"push", "stairs", "slope", "rough", "sensor_noise", "motor_lag"})
    EXPECT_EQ(kinds.count(kind), 1u) << kind;
}

TEST(ListCommand, ScenariosAreTheScenarioFilesWithNameDescriptionAndSuiteFlag) {
  const nlohmann::json list = listJson("scenarios");
  const auto files = tomlFilesIn(fivelink::common::dataPath("scenarios"));
  ASSERT_EQ(list.size(), files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    const auto s = fivelink::harness::loadScenario(files[i].string());
    EXPECT_EQ(list[i].at("name"), s.name);
    EXPECT_EQ(list[i].at("source"), files[i].string());
    EXPECT_EQ(list[i].at("summary"), s.description);
    EXPECT_EQ(list[i].at("suite"), s.suite);
  }
  const nlohmann::json nominal = entryNamed(list, "dehghani_nominal");
  ASSERT_FALSE(nominal.is_null());
  EXPECT_TRUE(nominal.at("suite").get<bool>());
}

TEST(ListCommand, MapsAreTheSuiteMapsPlusThePoincareDomain) {
  const nlohmann::json list = listJson("maps");
  const auto files = tomlFilesIn(fivelink::common::dataPath("scenarios/suite_maps"));
  ASSERT_EQ(list.size(), files.size() + 1);
  for (size_t i = 0; i < files.size(); ++i) {
    const auto m = fivelink::harness::loadMap(files[i].string());
    EXPECT_EQ(list[i].at("name"), m.sweep.name);
    EXPECT_EQ(list[i].at("source"), files[i].string());
    EXPECT_EQ(list[i].at("summary"), m.title);
  }
  EXPECT_EQ(list.back().at("name"), "poincare_domain");
  EXPECT_THAT(list.back().at("source").get<std::string>(), HasSubstr("map --domain"));
}

TEST(ListCommand, TextIsOneLinePerEntryWithNameSourceAndSummary) {
  for (const std::string kind : {"robots", "controllers", "disturbances", "scenarios", "maps", "observers"}) {
    const nlohmann::json list = listJson(kind);
    const auto r = fivelinkIn(cliScratch("list_text_" + kind), "list " + kind);
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    size_t i = 0;
    for (; std::getline(lines, line); ++i) {
      ASSERT_LT(i, list.size()) << r.out;
      EXPECT_THAT(line, StartsWith(list[i].at("name").get<std::string>() + " ")) << kind;
      EXPECT_THAT(line, HasSubstr(list[i].at("source").get<std::string>())) << kind;
      EXPECT_THAT(line, HasSubstr(list[i].at("summary").get<std::string>())) << kind;
    }
    EXPECT_EQ(i, list.size()) << kind;
  }
}

TEST(ListCommand, AScenarioThatDoesNotLoadIsListedWithItsErrorAndExitsOne) {
  // A data root of its own: the robot files, one good scenario and one with a bad value.
  const fs::path root = cliScratch("list_bad_root");
  fs::create_directories(root / "models");
  fs::copy(fivelink::common::dataPath("models/robots"), root / "models" / "robots");
  fs::create_directories(root / "scenarios");
  std::ofstream(root / "scenarios" / "a_good.toml") << "name = \"good\"\ndescription = \"stands\"\n"
                                                       "[plant]\nrobot = \"dehghani\"\n";
  std::ofstream(root / "scenarios" / "b_bad.toml") << "name = \"bad\"\n[stop]\nduration = -1.0\n";  // line 3
  const auto r = fivelinkIn(root, "list scenarios --json", root.string());
  EXPECT_EQ(r.code, 1) << r.err;
  const nlohmann::json list = nlohmann::json::parse(r.out);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].at("name"), "good");
  EXPECT_EQ(list[0].at("summary"), "stands");
  EXPECT_FALSE(list[0].contains("problem"));
  EXPECT_EQ(list[1].at("name"), "b_bad");
  EXPECT_THAT(list[1].at("problem").get<std::string>(), HasSubstr("b_bad.toml:3"));
  EXPECT_THAT(r.err, StartsWith("fivelink: error: "));
  EXPECT_THAT(r.err, HasSubstr("stop.duration"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
