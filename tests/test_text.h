#pragma once
/// Text helpers shared by the tests: a committed file's text with one piece
/// replaced, and a text written to a scratch file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fivelink::testing {

/// `text` with the first `from` replaced by `to`; a failed expectation (and
/// `text` unchanged) when `from` is not in it.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the text";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// Writes `text` to `path` (replacing it) and returns `path`.
inline std::filesystem::path writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace fivelink::testing
