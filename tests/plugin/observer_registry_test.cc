// The observer registry: the built-in observers register themselves (also
// when linked statically), each with its schema entries in schema.json; a
// user's own observer may join them (the extra-type build of
// tests/plugin/CMakeLists.txt adds one) and is not counted as built-in; bad
// registrations (a name the harness writes in metrics among them) and blocks
// are refused with the file and the observer named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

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

// The names the harness writes in metrics are reserved before main(): an
// observer taking one is refused when it registers (registerObserver called
// directly here: through the macro the binary would stop before its tests).
// The reserved names are the schema's own metrics keys, so every one of them
// is tried, not only a few.
TEST(ObserverRegistry, ANameTheHarnessWritesInMetricsIsRefusedWhenTheObserverRegisters) {
  auto make = [](const ObserverInputs&) -> std::unique_ptr<RegisteredObserver> { return nullptr; };
  std::set<std::string> observers;
  for (const ObserverType* type : observerTypesInOrder()) observers.insert(type->name);
  std::set<std::string> written;  // the first segment of every metrics.* key of the schema, observers' left out
  for (const SummaryKey& k : summaryKeys()) {
    if (k.key.rfind("metrics.", 0) != 0) continue;
    const std::string name = k.key.substr(8, k.key.find_first_of(".[", 8) - 8);
    if (!observers.count(name)) written.insert(name);
  }
  EXPECT_THAT(harnessMetricsNames(), ::testing::ElementsAreArray(written));
  for (const char* name : {"zeta0", "per_step", "controller", "max_abs_torque", "analytic_failure"})
    EXPECT_TRUE(written.count(name)) << name;
  for (const std::string& name : written) {
    try {
      registerObserver({name, "", kStepSamples, {{"", "", "x"}}, make, false, "mine.cc"});
      ADD_FAILURE() << "observer '" << name << "' registered";
    } catch (const std::logic_error& e) {
      EXPECT_EQ(std::string(e.what()), "mine.cc: observer '" + name +
                                           "' has the name of a key the harness writes in metrics (metrics." +
                                           name + "); choose another name");
    }
    EXPECT_EQ(observerRegistry().count(name), 0u) << name;
  }
}

// The other order: an observer registered before the harness reserves its
// names (static initialisers run in no fixed order across files) is refused
// by the reservation, naming the observer's file.
TEST(ObserverRegistry, AReservationOfARegisteredObserversNameIsRefusedNamingItsFile) {
  try {
    reserveMetricsNames({"a_name_no_one_uses", "force_engine_vs_analytic"});
    ADD_FAILURE() << "reserved the name of a registered observer";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "dsp_force_check.cc: observer 'force_engine_vs_analytic' has the name of a key the harness "
              "writes in metrics (metrics.force_engine_vs_analytic); choose another name");
  }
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
