// The exit-code table every command keeps (docs/cli.md): 0 success; 1 bad
// input or an error; 2 usage (the command-line parser's errors); 3 the
// command ran and its answer is no. Each command is fed a bad command line, a
// bad file and, where it has one, a "no" answer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_run.h"
#include "model/robot_file.h"

namespace {

namespace fs = std::filesystem;
using fivelink::testing::cliScratch;
using fivelink::testing::fivelinkIn;
using fivelink::testing::slurp;
using ::testing::HasSubstr;

const std::string kSource = FIVELINK_TEST_SOURCE_DIR;

/// Every subcommand of the program.
const std::vector<std::string> kCommands = {"bench", "check-dynamics", "check-model", "gait",  "inspect",
                                            "keys",  "list",           "map",         "merge", "robot",
                                            "run",   "suite",          "sweep"};

TEST(ExitCodes, HelpListsEverySubcommandAndEachHasItsOwnHelp) {
  const fs::path cwd = cliScratch("help");
  const auto top = fivelinkIn(cwd, "--help");
  ASSERT_EQ(top.code, 0) << top.err;
  ASSERT_NE(top.out.find("Subcommands:"), std::string::npos) << top.out;
  const std::string listed = top.out.substr(top.out.find("Subcommands:"));
  for (const std::string& c : kCommands) {
    EXPECT_THAT(listed, HasSubstr("\n  " + c + " ")) << c << " is not in fivelink --help:\n" << top.out;
    const auto sub = fivelinkIn(cwd, c + " --help");
    EXPECT_EQ(sub.code, 0) << c << ": " << sub.err;
    EXPECT_THAT(sub.out, HasSubstr("Usage")) << c;
  }
  EXPECT_THAT(top.out, HasSubstr("exit codes: 0 success, 1 bad input or an error, 2 usage, 3 the answer is no"));
}

TEST(ExitCodes, CommandLineErrorsAreUsageTwo) {
  const fs::path cwd = cliScratch("usage");
  std::ofstream(cwd / "ok.toml") << "[stop]\nduration = 0.01\n";
  for (const std::string args : {
           "",                                           // no subcommand
           "no-such-command",                            //
           "run",                                        // scenario missing
           "run ok.toml",                                // --out missing
           "run ok.toml --out o --no-such-flag",         //
           "run missing.toml --out o",                   // the named file does not exist
           "sweep",                                      //
           "sweep missing.toml --out o",                 //
           "merge",                                      //
           "map --out o",                                // neither a map file nor --domain
           "map --out o --jobs 0",                       // outside [1, 1024]
           "bench --no-such-flag",                       //
           "check-dynamics",                             // --robot missing
           "check-dynamics --robot no_such_robot",       //
           "check-dynamics --robot dehghani --samples 0",//
           "check-model dehghani",                       // the MJCF missing
           "check-model no_such_robot x.xml",            //
           "inspect --robot dehghani",                   // --theta missing
           "gait",                                       // a gait subcommand missing
           "gait analyze",                               //
           "gait optimize",                              // --out missing
           "keys --no-such-flag",                        //
           "list",                                       //
           "list robotz",                                //
           "robot",                                      //
           "robot mjcf dehghani --contact hunt_crossley --out x.xml",
           "suite --no-such-flag",
       }) {
    const auto r = fivelinkIn(cwd, args);
    EXPECT_EQ(r.code, 2) << "fivelink " << args << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << "fivelink " << args << " says nothing";
  }
  EXPECT_FALSE(fs::exists(cwd / "o")) << "a usage error made the output folder";
}

TEST(ExitCodes, BadInputIsOneWithOneErrorLine) {
  const fs::path cwd = cliScratch("bad_input");
  // A robot file with a misspelt key: read by the command, not the parser.
  std::string robot = slurp(fivelink::model::robotFilePath("dehghani"));
  const std::string key = "capsule_radius";
  ASSERT_NE(robot.find(key), std::string::npos);
  robot.replace(robot.find(key), key.size(), "capsule_raduis");
  std::ofstream(cwd / "typo.toml") << robot;
  std::ofstream(cwd / "bad_scenario.toml") << "[stop]\nduration = -1.0\n";
  std::ofstream(cwd / "bad_sweep.toml") << "base = \"bad_scenario.toml\"\nseed = 1\n[[axis]]\nkey = \"plant.nope\"\n"
                                           "values = [1.0]\n";
  std::ofstream(cwd / "bad_map.toml") << "[map]\nmetric = \"nope\"\n";
  std::ofstream(cwd / "bad_gait.json") << "{ not json";
  std::ofstream(cwd / "plant.xml") << "<mujoco><worldbody><body></mujoco>";
  fs::create_directories(cwd / "not_a_shard");
  const std::string theta = " --theta 0.1,0.2,0,3.0,3.1 --dtheta 0,0,0,0,0";
  for (const std::string& args : std::vector<std::string>{
           "run bad_scenario.toml --out o --quiet --no-plots",
           "sweep bad_sweep.toml --out o",
           "map bad_map.toml --out o",
           "merge not_a_shard --out m",
           "gait analyze bad_gait.json",
           "check-model typo.toml plant.xml",
           "check-model dehghani plant.xml",  // the MJCF does not load
           "check-dynamics --robot typo.toml --samples 2",
           "inspect --robot typo.toml" + theta,
           "robot mjcf typo.toml --out typo.xml",
       }) {
    const auto r = fivelinkIn(cwd, args);
    EXPECT_EQ(r.code, 1) << "fivelink " << args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("fivelink: error: ")) << "fivelink " << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "fivelink " << args << ": " << r.err;
  }
  // A file refused before any run leaves no output folder behind (run, sweep and map).
  EXPECT_FALSE(fs::exists(cwd / "o")) << "a bad run, sweep or map file made the output folder";
  // The misspelt robot key is named with its file.
  const auto typo = fivelinkIn(cwd, "check-model typo.toml plant.xml");
  EXPECT_THAT(typo.err, HasSubstr("typo.toml"));
  EXPECT_FALSE(fs::exists(cwd / "typo.xml"));
}

TEST(ExitCodes, AnAnswerOfNoIsThree) {
  const fs::path cwd = cliScratch("answer_no");
  // A run that falls: the passive collapse (outputs written, exit 3).
  const auto fell = fivelinkIn(
      cwd, "run '" + kSource + "/scenarios/baseline_dehghani_collapse.toml' --out fell --quiet --no-plots");
  EXPECT_EQ(fell.code, 3) << fell.err;
  EXPECT_THAT(fell.err, HasSubstr("fell"));
  EXPECT_TRUE(fs::exists(cwd / "fell" / "summary.json"));
  // A gait that fails a condition: the committed gait with mu = 0.05, below its friction ratio.
  std::string gait = slurp(kSource + "/models/gaits/dehghani_step035.json");
  for (size_t at = gait.find("\"mu\": 0.5"); at != std::string::npos; at = gait.find("\"mu\": 0.5"))
    gait.replace(at, 9, "\"mu\": 0.05");
  std::ofstream(cwd / "slippery.json") << gait;
  const auto analyzed = fivelinkIn(cwd, "gait analyze slippery.json");
  EXPECT_EQ(analyzed.code, 3) << analyzed.out << analyzed.err;
  EXPECT_THAT(analyzed.out, HasSubstr("FAILED"));
  // The same gait as committed passes.
  const auto passed = fivelinkIn(cwd, "gait analyze '" + kSource + "/models/gaits/dehghani_step035.json'");
  EXPECT_EQ(passed.code, 0) << passed.out << passed.err;
  // check-model / check-dynamics on an MJCF of another robot: a difference.
  ASSERT_EQ(fivelinkIn(cwd, "robot mjcf rabbit --out rabbit.xml").code, 0);
  EXPECT_EQ(fivelinkIn(cwd, "check-model dehghani rabbit.xml").code, 3);
  EXPECT_EQ(fivelinkIn(cwd, "check-dynamics --robot dehghani --mjcf rabbit.xml --samples 5").code, 3);
}

}  // namespace
