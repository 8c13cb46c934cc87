// The observer registry: the built-in observers register themselves (also
// when linked statically), each with its schema entries in schema.json; a
// user's own observer may join them (the extra-type build of
// tests/plugin/CMakeLists.txt adds one) and is not counted as built-in; bad
// registrations and blocks are refused with the file and the observer named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/metrics/observer_registry.h"
#include "harness/output/output_schema.h"
#include "harness/output/summary_json.h"

namespace fivelink::harness {
namespace {

using ::testing::HasSubstr;

TEST(ObserverRegistry, EveryBuiltInObserverRegistersItself) {
  EXPECT_THAT(builtinObserverNames(), ::testing::ElementsAre("force_engine_vs_analytic"));
  const ObserverType& f = observerRegistry().at("force_engine_vs_analytic");
  EXPECT_TRUE(f.builtin);
  EXPECT_EQ(f.source_file, "dsp_force_check.cc");
  EXPECT_EQ(f.samples, static_cast<unsigned>(kControlSamples));
  // The built-ins come first in the registry's order.
  const std::vector<const ObserverType*> order = observerTypesInOrder();
  ASSERT_GE(order.size(), 1u);
  EXPECT_EQ(order.front()->name, "force_engine_vs_analytic");
}

TEST(ObserverRegistry, EveryRegisteredEntryIsInTheSchemaWithItsUnit) {
  std::map<std::string, std::string> unit;
  for (const SummaryKey& k : summaryKeys()) unit[k.key] = k.unit;
  for (const ObserverType* type : observerTypesInOrder())
    for (const ObserverKey& k : type->keys) {
      const std::string key = observerSummaryKey(*type, k);
      ASSERT_TRUE(unit.count(key)) << key;
      EXPECT_EQ(unit[key], k.unit) << key;
      EXPECT_FALSE(k.meaning.empty()) << key;
    }
  EXPECT_EQ(unit.at("metrics.force_engine_vs_analytic"), "N");
}

TEST(ObserverRegistry, BadRegistrationsAreRefused) {
  auto make = [](const ObserverInputs&) -> std::unique_ptr<RegisteredObserver> { return nullptr; };
  auto refused = [](ObserverType t) {
    try {
      registerObserver(std::move(t));
    } catch (const std::logic_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused({"force_engine_vs_analytic", "", kStepSamples, {{"", "", "x"}}, make, false, "mine.cc"}),
            "mine.cc: observer 'force_engine_vs_analytic' registered twice");
  EXPECT_THAT(refused({"a.b", "", kStepSamples, {{"", "", "x"}}, make, false, "mine.cc"}),
              HasSubstr("mine.cc: observer name 'a.b' must be"));
  EXPECT_EQ(refused({"quiet", "", 0, {{"", "", "x"}}, make, false, "mine.cc"}),
            "mine.cc: observer 'quiet' subscribes to no samples");
  EXPECT_EQ(refused({"undocumented", "", kStepSamples, {}, make, false, "mine.cc"}),
            "mine.cc: observer 'undocumented' declares no schema entry");
  EXPECT_EQ(observerRegistry().count("quiet") + observerRegistry().count("undocumented"), 0u);
}

TEST(ObserverRegistry, ABlockOfNoRegisteredObserverIsRefusedAndADeclaredOneIsWritten) {
  RunSummary r;
  r.observed.push_back(ObserverBlock{"not_registered", {}});
  EXPECT_THROW(metricsJson(r), std::logic_error);
  // A block whose leaves the whole-block entry covers is written under metrics.
  r.observed = {ObserverBlock{"force_engine_vs_analytic", {}}};
  r.observed[0].add("rms_N", 1.5).add("steps_compared", int64_t{3});
  const nlohmann::json m = metricsJson(r);
  EXPECT_EQ(m["force_engine_vs_analytic"]["rms_N"].get<double>(), 1.5);
  EXPECT_TRUE(m["force_engine_vs_analytic"]["steps_compared"].is_number_integer());
}

}  // namespace
}  // namespace fivelink::harness
