// docs/scenarios.md is generated from the scenario key table, and the lists
// of robots, controller types, disturbance kinds and observers in the docs from the
// robot files and the registries: the checked-in pages must be exactly what
// the code prints (regenerate with `build/fivelink keys --update-docs`).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/config/scenario_keys.h"
#include "studies/catalog.h"

namespace fivelink::harness {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kSource = FIVELINK_TEST_SOURCE_DIR;

std::string readPage(const std::filesystem::path& page) {
  std::ifstream in(page);
  EXPECT_TRUE(in) << page << " is missing";
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

TEST(DocsScenariosMd, MatchesTheKeyTable) {
  const std::filesystem::path page = kSource / "docs" / "scenarios.md";
  const std::string generated = scenarioKeysMarkdown();
  EXPECT_TRUE(readPage(page) == generated)
      << page.string() << " differs from what the key table generates. Regenerate it with\n"
      << "  build/fivelink keys --update-docs\n"
      << "and commit the result.";
}

TEST(DocsGeneratedLists, MatchTheRobotFilesAndTheRegistries) {
  for (const std::string& rel : filesWithGeneratedBlocks()) {
    const std::string text = readPage(kSource / rel);
    EXPECT_TRUE(withGeneratedBlocks(text, rel) == text)
        << rel << " has a generated list that differs from the code. Regenerate it with\n"
        << "  build/fivelink keys --update-docs\n"
        << "and commit the result.";
  }
  EXPECT_THAT(readPage(kSource / "docs/robots.md"), HasSubstr("<!-- generated: robots "));
  EXPECT_THAT(readPage(kSource / "python/README.md"), HasSubstr("<!-- generated: robots "));
  EXPECT_THAT(readPage(kSource / "docs/extending.md"), HasSubstr("<!-- generated: controllers "));
  EXPECT_THAT(readPage(kSource / "docs/extending.md"), HasSubstr("<!-- generated: disturbances "));
  EXPECT_THAT(readPage(kSource / "docs/extending.md"), HasSubstr("<!-- generated: observers "));
}

TEST(DocsGeneratedLists, EveryBuiltInIsListed) {
  const std::string robots = catalogMarkdown(CatalogKind::kRobots);
  for (const char* name : {"dehghani", "muwu2004", "rabbit"}) EXPECT_THAT(robots, HasSubstr("| `" + std::string(name) + "` |"));
  const std::string types = catalogMarkdown(CatalogKind::kControllers);
  for (const char* name : {"dsp", "hzd", "law40", "passive", "pd_walk", "posture_ct"})
    EXPECT_THAT(types, HasSubstr("| `" + std::string(name) + "` |"));
  const std::string kinds = catalogMarkdown(CatalogKind::kDisturbances);
  for (const char* name : {"push", "stairs", "slope", "rough", "sensor_noise", "quantization", "sensor_delay",
                           "torque_limit", "motor_lag", "control_rate"})
    EXPECT_THAT(kinds, HasSubstr("| `" + std::string(name) + "` |"));
  EXPECT_THAT(catalogMarkdown(CatalogKind::kObservers),
              HasSubstr("| `metrics.force_engine_vs_analytic` | `src/harness/metrics/dsp_force_check.cc` | control |"));
}

TEST(DocsGeneratedLists, AStaleBlockIsRewrittenAndABrokenOneNamesItsLine) {
  const std::string stale = "intro\n<!-- generated: robots (fivelink keys --update-docs) -->\nold\n"
                            "<!-- end generated: robots -->\nafter\n";
  EXPECT_EQ(withGeneratedBlocks(stale, "page.md"),
            "intro\n<!-- generated: robots (fivelink keys --update-docs) -->\n" + catalogMarkdown(CatalogKind::kRobots) +
                "<!-- end generated: robots -->\nafter\n");
  try {
    withGeneratedBlocks("a\nb\n<!-- generated: robots -->\nno end\n", "page.md");
    ADD_FAILURE() << "a block without its end was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("page.md:3: generated block 'robots' has no line"));
  }
  try {
    withGeneratedBlocks("<!-- generated: gaits -->\n<!-- end generated: gaits -->\n", "page.md");
    ADD_FAILURE() << "an unknown list was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("page.md:1: generated block 'gaits' is not one of"));
  }
}

/// The project headers (#include "...") of an example file; each must be named on the page.
int expectHeadersNamed(const std::string& page, const std::string& example_file) {
  std::istringstream example(readPage(kSource / example_file));
  int headers = 0;
  for (std::string line; std::getline(example, line);) {
    if (line.rfind("#include \"", 0) != 0) continue;  // <...>: the standard library, Eigen, fmt
    const std::string header = line.substr(10, line.find('"', 10) - 10);
    EXPECT_THAT(page, HasSubstr("`" + header + "`")) << "docs/extending.md does not name " << header
                                                       << " (included by " << example_file << ")";
    ++headers;
  }
  return headers;
}

TEST(DocsExtendingMd, NamesEveryProjectHeaderItsExampleIncludes) {
  const std::string page = readPage(kSource / "docs/extending.md");
  EXPECT_GE(expectHeadersNamed(page, "controllers/walking/pd_walker.cc"), 3);
}

TEST(DocsExtendingMd, NamesEveryProjectHeaderItsDisturbanceExampleIncludesAndHoldsItsRegistrationAndLeaves) {
  const std::string page = readPage(kSource / "docs/extending.md");
  EXPECT_GE(expectHeadersNamed(page, "tests/plugin/user_disturbance_kind.cc"), 2);
  // The page shows the example's registration line as the file has it.
  const std::string example = readPage(kSource / "tests/plugin/user_disturbance_kind.cc");
  const std::string line = "FIVELINK_REGISTER_DISTURBANCE(SteadyForce, steadyForceKind());";
  EXPECT_THAT(example, HasSubstr(line));
  EXPECT_THAT(page, HasSubstr(line));
  // Its rules and declared applied leaves as the file has them, byte for byte.
  const size_t from = example.find("      .rules = [](DisturbanceSpec& d) {");
  const size_t to = example.find("}}};\n", from);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  const std::string tail = example.substr(from, to + 5 - from);
  EXPECT_THAT(tail, HasSubstr(".applied = {{\"engine_steps_applied\""));
  EXPECT_THAT(page, HasSubstr(tail)) << "docs/extending.md does not hold the example's rules and applied leaves";
}

// The observer example of "Writing an observer" is the file the extra-type
// test build links (tests/plugin/peak_hip_observer.cc): the page holds its
// code from the first #include to the end unchanged, and names every
// project header it includes.
TEST(DocsExtendingMd, HoldsTheObserverExampleFileAndNamesItsHeaders) {
  const std::string page = readPage(kSource / "docs/extending.md");
  const std::string file = readPage(kSource / "tests/plugin/peak_hip_observer.cc");
  const size_t code = file.find("#include");
  ASSERT_NE(code, std::string::npos);
  EXPECT_THAT(page, HasSubstr("```cpp\n" + file.substr(code) + "```\n"))
      << "docs/extending.md does not hold tests/plugin/peak_hip_observer.cc from its first #include on";
  std::istringstream example(file);
  int headers = 0;
  for (std::string line; std::getline(example, line);) {
    if (line.rfind("#include \"", 0) != 0) continue;
    const std::string header = line.substr(10, line.find('"', 10) - 10);
    EXPECT_THAT(page, HasSubstr("`" + header + "`")) << "docs/extending.md does not name " << header;
    ++headers;
  }
  EXPECT_GE(headers, 1);
}

}  // namespace
}  // namespace fivelink::harness
