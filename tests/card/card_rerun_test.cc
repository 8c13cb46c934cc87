// A reduced card of law (40) on dehghani (every family, 10-step runs): for
// each family the recorded probe just below the threshold (the last pass)
// survives when rerun by hand from the written files, DIR/families/NAME.toml
// with the probe's recorded keys set, and the one just above (the first
// fail) does not. The rerun goes through the files a user would take, so a
// key the card applied but did not record would show here.
#include <gtest/gtest.h>

#include <cmath>

#include "card/card_fixture.h"
#include "harness/output/output_files.h"
#include "harness/config/scenario.h"
#include "harness/sweep/sweep_spec.h"

namespace fivelink::card::test {
namespace {

KeyValues keysOf(const nlohmann::json& keys) {
  KeyValues out;
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    const nlohmann::json& v = it.value();
    if (v.is_boolean()) out.emplace_back(it.key(), v.get<bool>());
    else if (v.is_number_integer()) out.emplace_back(it.key(), v.get<int64_t>());
    else if (v.is_number()) out.emplace_back(it.key(), v.get<double>());
    else out.emplace_back(it.key(), v.get<std::string>());
  }
  return out;
}

const nlohmann::json& probeAt(const nlohmann::json& fam, double value) {
  for (const nlohmann::json& p : fam["probes"])
    if (p["value"].get<double>() == value) return p;
  throw std::runtime_error(fam["name"].get<std::string>() + ": no probe at the bracket value");
}

void checkFamilies(const std::vector<std::string>& families, const std::string& dir_name) {
  const fs::path dir = scratchDir(dir_name);
  // Short runs: 10 touchdowns (a push after touchdown 3 must be absorbed by then).
  const CardOptions o = lawCard(families, {{"stop.max_steps", "10"}, {"stop.duration", "8.0"}}, dir.string());
  scoreCard(o);
  // What a user reads: card.json from disk.
  const nlohmann::json card = nlohmann::json::parse(harness::readText((dir / "card.json").string()));
  ASSERT_EQ(card["families"].size(), families.size());
  for (const nlohmann::json& fam : card["families"]) {
    const std::string name = fam["name"];
    SCOPED_TRACE(name);
    const Family* f = findFamily(name);
    ASSERT_NE(f, nullptr);
    EXPECT_TRUE(fam["undisturbed"]["outcome"]["survived"].get<bool>());
    ASSERT_TRUE(fam["bracket"]["last_pass"].is_number()) << fam["note"];
    ASSERT_TRUE(fam["bracket"]["first_fail"].is_number()) << fam["note"];
    const double pass = fam["bracket"]["last_pass"], fail = fam["bracket"]["first_fail"];
    EXPECT_EQ(fam["threshold"].get<double>(), pass);
    EXPECT_TRUE(harderThan(f->search.harder, fail, pass));
    // The bracket is as narrow as the family's resolution (or one delay period).
    if (name != "sensor_delay")
      EXPECT_LE(std::abs(fail - pass), std::max(0.05 * std::abs(pass), f->search.abs_resolution) + 1e-9);
    else
      EXPECT_NEAR(std::abs(fail - pass), 1.0, 1e-9);  // 1 ms at 1 kHz
    // Rerun from the written family file and the recorded keys.
    const std::string file = (dir / "families" / (name + ".toml")).string();
    const toml::table t = harness::readToml(file);
    const Undisturbed u = runUndisturbed(t, *f, file, {});
    ASSERT_TRUE(u.outcome.survived) << u.outcome.reason;
    const ProbeOutcome below = runProbe(t, keysOf(probeAt(fam, pass)["keys"]), file, *f, &u, {});
    const ProbeOutcome above = runProbe(t, keysOf(probeAt(fam, fail)["keys"]), file, *f, &u, {});
    EXPECT_TRUE(below.survived) << "last pass " << pass << ": " << below.reason;
    EXPECT_FALSE(above.survived) << "first fail " << fail;
    EXPECT_EQ(above.status, probeAt(fam, fail)["status"].get<std::string>());
  }
}

TEST(CardRerun, PushStairSlope) {
  checkFamilies({"push_forward", "push_backward", "step_up", "step_down", "slope_up", "slope_down"}, "pss");
}

TEST(CardRerun, SensingActuation) {
  checkFamilies({"sensor_delay", "sensor_noise", "torque_limit", "motor_lag"}, "sa");
}

TEST(CardRerun, ModelAndGround) {
  checkFamilies({"mass_error_plus", "mass_error_minus", "low_friction", "soft_ground"}, "mg");
}

}  // namespace
}  // namespace fivelink::card::test
