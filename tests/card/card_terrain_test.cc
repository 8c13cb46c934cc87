// One disturbance per family (docs/card.md): a terrain family's terrain
// covers its whole probe. An up-step's tread ends in a step down of the
// same height and a downhill slope in a drop; a probe that walked that far
// met a second disturbance and the family measured the smaller of the two.
// A reduced card (step_up, step_down, slope_down, the card's own 30-step
// runs) of HZD on rabbit and of law (40) on dehghani, the main job's
// leaderboard rows, is scored twice: with the terrain lengths the card
// derives from the undisturbed walk, and with each terrain's unswept
// length doubled by --set (the up-step's tread and the down-step's
// platform, plant.step.length; the downhill slope's length in x,
// disturbance.slope.length). Every family's threshold must be the same,
// and card.json must show the terrain ending beyond every probe.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "card/card_fixture.h"
#include "card/card_terrain.h"

namespace fivelink::card::test {
namespace {

const std::vector<std::string> kTerrainFamilies = {"step_up", "step_down", "slope_down"};

const nlohmann::json& familyNamed(const nlohmann::json& card, const std::string& name) {
  for (const nlohmann::json& f : card["families"])
    if (f["name"] == name) return f;
  throw std::runtime_error("the card has no family " + name);
}

/// The terrain length (m) a family of `card` ran with: its recorded terrain.
double lengthOf(const nlohmann::json& card, const std::string& family) {
  const nlohmann::json& t = familyNamed(card, family)["terrain"];
  if (!t.is_object() || !t["length"].is_number()) throw std::runtime_error(family + ": no terrain length recorded");
  return t["length"].get<double>();
}

void checkCovers(const nlohmann::json& card) {
  for (const std::string& name : kTerrainFamilies) {
    const nlohmann::json& f = familyNamed(card, name);
    SCOPED_TRACE(name);
    ASSERT_TRUE(f["terrain"].is_object());
    EXPECT_TRUE(f["terrain"]["covers_probe"].get<bool>()) << f["terrain"].dump();
    if (f["terrain"]["far_edge_x"].is_number()) {
      EXPECT_LT(f["terrain"]["farthest_touchdown_x"].get<double>(), f["terrain"]["far_edge_x"].get<double>());
    }
    EXPECT_EQ(f["keys"][f["terrain"]["length_key"].get<std::string>()], f["terrain"]["length"]);
  }
}

void expectUnsweptLengthIrrelevant(const std::string& scenario) {
  CardOptions o = lawCard(kTerrainFamilies, {}, "");
  o.scenario = sourcePath(scenario);
  const nlohmann::json card = scoreCard(o);
  checkCovers(card);
  CardOptions doubled = o;
  doubled.sets = {{"plant.step.length", fmt::format("{}", 2.0 * lengthOf(card, "step_up"))},
                  {"disturbance.slope.length", fmt::format("{}", 2.0 * lengthOf(card, "slope_down"))}};
  const nlohmann::json card2 = scoreCard(doubled);
  checkCovers(card2);
  EXPECT_EQ(lengthOf(card, "step_down"), lengthOf(card, "step_up"));  // one --set doubles both
  for (const std::string& name : kTerrainFamilies) {
    SCOPED_TRACE(name);
    const nlohmann::json &a = familyNamed(card, name), &b = familyNamed(card2, name);
    EXPECT_DOUBLE_EQ(lengthOf(card2, name), 2.0 * lengthOf(card, name));
    ASSERT_TRUE(a["threshold"].is_number()) << a["note"];
    ASSERT_TRUE(b["threshold"].is_number()) << b["note"];
    EXPECT_EQ(a["threshold"].get<double>(), b["threshold"].get<double>())
        << "length " << lengthOf(card, name) << " m vs " << lengthOf(card2, name) << " m";
    EXPECT_FALSE(a["whole_range_survived"].get<bool>()) << "a family that never fails shows nothing";
  }
}

TEST(CardTerrainCoversProbe, HzdOnRabbitThresholdsIgnoreUnsweptLength) {
  expectUnsweptLengthIrrelevant("scenarios/rabbit_hzd.toml");
}

TEST(CardTerrainCoversProbe, Law40OnDehghaniThresholdsIgnoreUnsweptLength) {
  expectUnsweptLengthIrrelevant("scenarios/dehghani_nominal.toml");
}

TEST(CardTerrainCoversProbe, CoveringLengthIsTwiceTheUndisturbedReach) {
  EXPECT_EQ(coveringLength(1.0, {0.3, 0.6, 10.2}), 19.0);  // 2 x 9.2 m, up to a whole metre
  EXPECT_EQ(coveringLength(2.0, {0.3, 0.6}), 1.0);         // the walk never reaches the terrain
  EXPECT_EQ(coveringLength(0.0, {}), 1.0);
}

}  // namespace
}  // namespace fivelink::card::test
