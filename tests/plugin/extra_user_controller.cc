// A throwaway controller type in one file of its own, as a user writes one
// (no FIVELINK_BUILTIN_CONTROLLER): linked into the extra-type test build
// only. With it registered, the registry, scenario-error and docs tests must
// pass unchanged, and these checks say it is there and kept apart.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "controllers/baseline/baseline_controllers.h"
#include "controllers/controller_registry.h"
#include "harness/config/scenario_keys.h"
#include "studies/catalog.h"

namespace fivelink::controllers {
namespace {

// Sorts between the built-ins "dsp" and "law40", so that a test comparing a
// joined list of every type would see it.
constexpr const char* kUserType = "extra_user_type";
constexpr const char* kUserSummary = "a throwaway user controller of the extra-type test build";

ControllerBuild buildExtra(const BuildInputs& in) {
  ControllerBuild b;
  b.controller = std::make_unique<PassiveController>(in.initial.stance);
  b.initial = in.initial;
  return b;
}

FIVELINK_REGISTER_CONTROLLER(kUserType, kUserSummary, {numberOption("gain", 1.0, 0.0, 10.0, "", "unused")},
                             buildExtra);

TEST(ExtraUserController, IsRegisteredAsAUserTypeFromItsOwnFile) {
  const ControllerType* t = findControllerType(kUserType);
  ASSERT_NE(t, nullptr);
  EXPECT_FALSE(t->builtin);
  EXPECT_EQ(t->source_file, "extra_user_controller.cc");
  EXPECT_THAT(builtinControllerTypes(), ::testing::Not(::testing::Contains(kUserType)));
}

TEST(ExtraUserController, IsListedAsUserButLeftOutOfEveryGeneratedPage) {
  bool listed = false;
  for (const auto& e : harness::catalogEntries(harness::CatalogKind::kControllers)) {
    if (e.name != kUserType) continue;
    listed = true;
    EXPECT_FALSE(e.builtin);
    EXPECT_EQ(e.source, "user (extra_user_controller.cc)");
  }
  EXPECT_TRUE(listed);
  EXPECT_THAT(harness::scenarioKeysMarkdown(), ::testing::Not(::testing::HasSubstr(kUserType)));
  EXPECT_THAT(harness::catalogMarkdown(harness::CatalogKind::kControllers),
              ::testing::Not(::testing::HasSubstr(kUserType)));
}

}  // namespace
}  // namespace fivelink::controllers
