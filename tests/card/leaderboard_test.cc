// The leaderboard from cards (card/leaderboard.h): the best of each column
// is the largest threshold, or the smallest for a "smallest survived"
// family, ties all marked, a card without a family leaves its cell out,
// and the Markdown table links each row to its card.
#include <gtest/gtest.h>

#include "card/leaderboard.h"

namespace fivelink::card {
namespace {

nlohmann::json fam(const std::string& name, const std::string& harder, nlohmann::json threshold) {
  return {{"name", name}, {"unit", harder == "larger" ? "N s" : "N m"}, {"harder", harder},
          {"threshold_is", "x"}, {"threshold", threshold}, {"monotone", true},
          {"whole_range_survived", false}, {"note", ""}};
}

nlohmann::json card(const std::string& controller, std::vector<nlohmann::json> families) {
  return {{"controller", controller}, {"robot", "dehghani"}, {"scenario", "s.toml"}, {"wall_s", 1.0},
          {"families", families}};
}

TEST(Leaderboard, BestOfEachColumnInItsOwnDirection) {
  const std::vector<nlohmann::json> cards = {
      card("a", {fam("push_forward", "larger", 10.0), fam("torque_limit", "smaller", 20.0)}),
      card("b", {fam("push_forward", "larger", 12.5), fam("torque_limit", "smaller", 20.0)}),
      card("c", {fam("torque_limit", "smaller", nullptr)}),
      card("d", {fam("push_forward", "larger", 3.0), fam("torque_limit", "smaller", 35.0)})};
  const nlohmann::json lb =
      leaderboardOf(cards, {"a/card.json", "b/card.json", "c/card.json", "d/card.json"}, {"w", "w", "w", "w"});
  ASSERT_EQ(lb["rows"].size(), 4u);
  ASSERT_EQ(lb["columns"].size(), 2u);
  EXPECT_EQ(lb["columns"][0]["family"], "push_forward");  // the card order of families
  EXPECT_EQ(lb["best"]["push_forward"], nlohmann::json::array({1}));
  EXPECT_EQ(lb["best"]["torque_limit"], nlohmann::json::array({0, 1}));  // a tie: both
  EXPECT_TRUE(lb["rows"][1]["cells"]["push_forward"]["best"].get<bool>());
  EXPECT_FALSE(lb["rows"][3]["cells"]["torque_limit"]["best"].get<bool>());
  EXPECT_FALSE(lb["rows"][2]["cells"].contains("push_forward"));
  EXPECT_EQ(lb["rows"][2]["cells"]["torque_limit"]["card"], "c/card.json");
  EXPECT_EQ(lb["reference"]["controller"], "a");
  const std::string md = leaderboardMarkdown(lb);
  EXPECT_NE(md.find("| [b](b/card.json) | dehghani | **12.5** | **20** | w |"), std::string::npos) << md;
  EXPECT_NE(md.find("| [c](c/card.json) | dehghani | | – | w |"), std::string::npos) << md;
}

TEST(Leaderboard, BestIsMarkedWithinEachGroup) {
  const std::vector<nlohmann::json> cards = {card("walker", {fam("torque_limit", "smaller", 20.0)}),
                                             card("stander", {fam("torque_limit", "smaller", 0.5)}),
                                             card("walker2", {fam("torque_limit", "smaller", 30.0)})};
  const nlohmann::json lb = leaderboardOf(cards, {"a", "b", "c"}, {"walking", "double_support", "walking"});
  EXPECT_EQ(lb["best"]["torque_limit"], nlohmann::json::array({0, 1}));
  EXPECT_FALSE(lb["rows"][2]["cells"]["torque_limit"]["best"].get<bool>());
}

TEST(Leaderboard, DefaultEntriesAreAList) {
  // A new controller is one more entry; the first is the reference.
  const std::vector<LeaderboardEntry> e = defaultLeaderboardEntries();
  ASSERT_GE(e.size(), 4u);
  EXPECT_EQ(e[0].controller, "law40");
  EXPECT_EQ(e[0].robot, "dehghani");
}

}  // namespace
}  // namespace fivelink::card
