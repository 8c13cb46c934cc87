// `fivelink score` as a user meets it: listed in --help, the exit-code
// table of docs/cli.md (2 for the command line, 1 for a bad family or
// value with one line naming it), and a small card that prints its time
// and leaves card.json, card.png and families/ with no temporary file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_run.h"

namespace {

namespace fs = std::filesystem;
using fivelink::testing::cliScratch;
using fivelink::testing::fivelinkIn;

const std::string kStand = std::string(FIVELINK_TEST_SOURCE_DIR) + "/bench/scenarios/dehghani_stand.toml";

TEST(ScoreCli, ListedWithItsOwnHelp) {
  const fs::path cwd = cliScratch("score_help");
  const auto top = fivelinkIn(cwd, "--help");
  EXPECT_NE(top.out.find("\n  score "), std::string::npos) << top.out;
  const auto help = fivelinkIn(cwd, "score --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--families"), std::string::npos);
}

TEST(ScoreCli, CommandLineErrorsAreTwoBadInputIsOne) {
  const fs::path cwd = cliScratch("score_errors");
  for (const std::string& args : std::vector<std::string>{"score --out o", "score missing.toml --out o", "score " + kStand + " --out o --jobs 0",
                                 "score " + kStand + " --set nokey --out o", "score " + kStand + " --leaderboard --out o",
                                 "score " + kStand})
    EXPECT_EQ(fivelinkIn(cwd, args).code, 2) << args;
  const auto family = fivelinkIn(cwd, "score " + kStand + " --families nope --out o");
  EXPECT_EQ(family.code, 1);
  EXPECT_EQ(family.err.rfind("fivelink: error: --families: unknown family 'nope'", 0), 0u) << family.err;
  const auto range =
      fivelinkIn(cwd, "score " + kStand + " --families push_forward --set disturbance.push.phase=1.5 --out o");
  EXPECT_EQ(range.code, 1);
  EXPECT_NE(range.err.find("dehghani_stand.toml"), std::string::npos) << range.err;
  EXPECT_NE(range.err.find("phase"), std::string::npos) << range.err;
  EXPECT_EQ(std::count(range.err.begin(), range.err.end(), '\n'), 1) << range.err;
  EXPECT_FALSE(fs::exists(cwd / "o" / "card.json"));
}

TEST(ScoreCli, SmallCardPrintsItsTimeAndWritesItsFiles) {
  const fs::path cwd = cliScratch("score_ok");
  const auto r = fivelinkIn(cwd, "score " + kStand +
                                     " --families torque_limit --set stop.duration=0.3 --set stop.max_steps=0 --out o");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("card posture_ct on dehghani: 1 families in "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" s wall on 1 jobs -> o"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(cwd / "o" / "card.json"));
  EXPECT_TRUE(fs::exists(cwd / "o" / "card.png"));
  EXPECT_TRUE(fs::exists(cwd / "o" / "families" / "torque_limit.toml"));
  for (const auto& e : fs::recursive_directory_iterator(cwd / "o"))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
