// Gait file parsing and validation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gait/gait_file.h"
#include "gait_fixture.h"

namespace fivelink::gait {
namespace {

std::string errorOf(const nlohmann::json& doc) {
  try {
    parseGait(doc, "test.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

nlohmann::json valid() {
  return gaitToJson(testing::committed().file);
}

TEST(GaitFile, RoundTripPreservesCoefficientsExactly) {
  const GaitFile& g = testing::committed().file;
  const std::string path =
      (std::filesystem::temp_directory_path() / "fivelink_gait_roundtrip.json").string();
  saveGaitFile(path, g);
  const GaitFile back = loadGaitFile(path);
  EXPECT_EQ(back.trajectory.coeffs(), g.trajectory.coeffs());
  EXPECT_EQ(back.params, g.params);
  EXPECT_EQ(back.mu, g.mu);
  std::filesystem::remove(path);
}

TEST(GaitFile, MalformedFilesGiveClearErrors) {
  {
    auto d = valid();
    d["coefficients"][2].erase(5);
    const std::string e = errorOf(d);
    EXPECT_NE(e.find("test.json"), std::string::npos) << e;
    EXPECT_NE(e.find("coefficients[2]"), std::string::npos) << e;
    EXPECT_NE(e.find("6 numbers"), std::string::npos) << e;
  }
  {
    auto d = valid();
    d["coefficients"][0][1] = "x";
    EXPECT_NE(errorOf(d).find("coefficients[0][1]"), std::string::npos);
  }
  {
    auto d = valid();
    d["mu"] = -1.0;
    const std::string e = errorOf(d);
    EXPECT_NE(e.find("'mu'"), std::string::npos) << e;
    EXPECT_NE(e.find("(0, 10]"), std::string::npos) << e;
  }
  {
    auto d = valid();
    d["params"] = "nosuchrobot";
    EXPECT_NE(errorOf(d).find("unknown parameter set"), std::string::npos);
  }
  {
    auto d = valid();
    d.erase("format");
    EXPECT_NE(errorOf(d).find("'format'"), std::string::npos);
  }
  {
    auto d = valid();
    d.erase("coefficients");
    EXPECT_NE(errorOf(d).find("'coefficients'"), std::string::npos);
  }
}

TEST(GaitFile, UnreadableOrInvalidJsonNamesTheFile) {
  EXPECT_THROW(loadGaitFile("/nonexistent/gait.json"), std::runtime_error);
  const std::string path =
      (std::filesystem::temp_directory_path() / "fivelink_gait_bad.json").string();
  { std::ofstream(path) << "{ \"format\": "; }
  try {
    loadGaitFile(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fivelink::gait
