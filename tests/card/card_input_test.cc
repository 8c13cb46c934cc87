// Bad card input stops before any run with one line naming what is wrong:
// an unknown family (listing the known ones), a --set that reaches no
// family, a --set of a family's swept key, a value outside a key's range
// (the scenario file, the key and its range).
#include <gtest/gtest.h>

#include "card/card_fixture.h"

namespace fivelink::card::test {
namespace {

std::string errorOf(const CardOptions& o) {
  try {
    scoreCard(o);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(CardInput, BadInputIsOneLineBeforeAnyRun) {
  const std::string dir = scratchDir("bad").string();
  const std::string unknown = errorOf(lawCard({"push_sideways"}, {}, dir));
  EXPECT_NE(unknown.find("--families: unknown family 'push_sideways' (one of push_forward, push_backward"),
            std::string::npos)
      << unknown;
  const std::string nowhere = errorOf(lawCard({"torque_limit"}, {{"disturbance.push.phase", "0.4"}}, dir));
  EXPECT_NE(nowhere.find("--set disturbance.push.phase: no selected family has a [[disturbance]] named 'push'"),
            std::string::npos)
      << nowhere;
  const std::string swept = errorOf(lawCard({"low_friction"}, {{"plant.friction", "0.3"}}, dir));
  EXPECT_NE(swept.find("--set plant.friction: the swept key of family low_friction"), std::string::npos) << swept;
  const std::string range = errorOf(lawCard({"push_forward"}, {{"disturbance.push.phase", "1.5"}}, dir));
  EXPECT_NE(range.find("family push_forward"), std::string::npos) << range;
  EXPECT_NE(range.find("dehghani_nominal.toml"), std::string::npos) << range;
  EXPECT_NE(range.find("phase"), std::string::npos) << range;
  EXPECT_NE(range.find("[0, 1]"), std::string::npos) << range;
  EXPECT_EQ(range.find('\n'), std::string::npos) << range;
  // Nothing was written.
  EXPECT_FALSE(fs::exists(fs::path(dir) / "card.json"));
}

}  // namespace
}  // namespace fivelink::card::test
