// docs/scenarios.md is generated from the scenario key table: the checked-in
// page must be exactly what the code prints.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/scenario_keys.h"

namespace fivelink::harness {
namespace {

TEST(DocsScenariosMd, MatchesTheKeyTable) {
  const std::filesystem::path page = std::filesystem::path(FIVELINK_TEST_SOURCE_DIR) / "docs" / "scenarios.md";
  std::ifstream in(page);
  ASSERT_TRUE(in) << page << " is missing";
  std::ostringstream os;
  os << in.rdbuf();
  const std::string generated = scenarioKeysMarkdown();
  EXPECT_TRUE(os.str() == generated)
      << page.string() << " differs from what the key table generates. Regenerate it with\n"
      << "  build/fivelink keys --markdown > docs/scenarios.md\n"
      << "(from the source folder) and commit the result.";
}

}  // namespace
}  // namespace fivelink::harness
