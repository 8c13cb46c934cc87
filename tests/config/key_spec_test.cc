// The one typed key row (config/key_spec.h): every type read with its range
// and FILE:LINE message, an absent key's default, the written-back value
// and the docs columns.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config/key_spec.h"

namespace fivelink::config {
namespace {

using ::testing::HasSubstr;

/// Reads `spec` from the one-table file `text` (prefix "t.") and returns the
/// value; the reader must then have no unread key.
KeyValue readFrom(const std::string& text, const KeySpec& spec) {
  const Table t = parseTomlText(text, "k.toml");
  TomlReader r(*t["t"].as_table(), "k.toml", "t.");
  KeyValue v = readKeyValue(spec, r);
  r.finish();
  return v;
}

std::string readError(const std::string& text, const KeySpec& spec) {
  try {
    readFrom(text, spec);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(KeySpec, EachTypeIsReadAsItsValue) {
  EXPECT_EQ(std::get<double>(readFrom("[t]\nx = 0.5\n", numberKey("x", 0.0, 1.0, "m", ""))), 0.5);
  // An integer literal is a number too.
  EXPECT_EQ(std::get<double>(readFrom("[t]\nx = 1\n", numberKey("x", 0.0, 1.0, "m", ""))), 1.0);
  EXPECT_EQ(std::get<int64_t>(readFrom("[t]\nn = 7\n", integerKey("n", 0, 10, ""))), 7);
  EXPECT_EQ(std::get<bool>(readFrom("[t]\nb = false\n", boolKey("b", true, ""))), false);
  EXPECT_EQ(std::get<std::string>(readFrom("[t]\ns = \"b\"\n", stringKey("s", {"a", "b"}, "a", ""))), "b");
  EXPECT_EQ(std::get<std::vector<double>>(readFrom("[t]\nv = [1, 2.5]\n", numberListKey("v", 0, 3, "m", ""))),
            (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(std::get<std::vector<double>>(
                readFrom("[t]\nv = [1, 2, 3]\n", fixedNumberListKey("v", {}, 3, 0, 3, "rad", ""))),
            (std::vector<double>{1.0, 2.0, 3.0}));
}

TEST(KeySpec, AnAbsentKeyGivesItsDefaultOrNone) {
  EXPECT_EQ(std::get<double>(readFrom("[t]\n", numberKey("x", 0.0, 1.0, "m", "", 0.25))), 0.25);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(readFrom("[t]\n", numberKey("x", 0.0, 1.0, "m", ""))));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(readFrom("[t]\n", numberListKey("v", 0, 1, "m", ""))));
  EXPECT_EQ(std::get<std::string>(readFrom("[t]\n", stringKey("s", {}, "free", ""))), "free");
}

TEST(KeySpec, AValueOutsideItsRowNamesTheLineTheKeyAndTheRange) {
  EXPECT_EQ(readError("[t]\n\nx = 2.0\n", numberKey("x", 0.0, 1.0, "m", "", std::nullopt, true)),
            "k.toml:3: key 't.x' = 2 is outside (0, 1] m");
  EXPECT_EQ(readError("[t]\nn = 11\n", integerKey("n", 0, 10, "")), "k.toml:2: key 't.n' = 11 is outside [0, 10]");
  EXPECT_THAT(readError("[t]\ns = \"c\"\n", stringKey("s", {"a", "b"}, "a", "")),
              HasSubstr("k.toml:2: key 't.s' = \"c\" is not one of: a, b"));
  EXPECT_EQ(readError("[t]\nv = [1, 9]\n", numberListKey("v", 0, 3, "m", "")),
            "k.toml:2: key 't.v' holds 9, outside [0, 3] m");
  EXPECT_EQ(readError("[t]\nv = []\n", numberListKey("v", 0, 3, "m", "")),
            "k.toml:2: key 't.v' must be a list of 1 to 100 numbers");
  EXPECT_THAT(readError("[t]\nv = [1, 2]\n", fixedNumberListKey("v", {}, 3, 0, 3, "rad", "")),
              HasSubstr("must be an array of 3 numbers"));
  EXPECT_THAT(readError("[t]\nb = 1\n", boolKey("b", true, "")), HasSubstr("must be true or false"));
}

TEST(KeySpec, AWrittenBackValueReadsAsTheSameValue) {
  const std::vector<KeySpec> rows{numberKey("x", 0.0, 1.0, "m", ""), integerKey("n", 0, 10, ""),
                                  boolKey("b", true, ""), stringKey("s", {}, "", ""),
                                  numberListKey("v", 0, 3, "m", "")};
  const std::vector<KeyValue> values{0.1, int64_t{3}, false, std::string("text"), std::vector<double>{0.5, 2.0}};
  Table written;
  for (size_t i = 0; i < rows.size(); ++i) insertKeyValue(written, rows[i].key, values[i]);
  insertKeyValue(written, "none", KeyValue{});  // monostate writes nothing
  EXPECT_FALSE(written.contains("none"));
  TomlReader r(written, "written");
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(readKeyValue(rows[i], r), values[i]) << rows[i].key;
  r.finish();
}

TEST(KeySpec, DocsColumnsSayTheRangeAndTheDefault) {
  EXPECT_EQ(keyRangeText(numberKey("x", 0.0, 600.0, "s", "", 2.0, true)), "(0, 600] s");
  EXPECT_EQ(keyDefaultText(numberKey("x", 0.0, 600.0, "s", "", 2.0, true)), "2");
  EXPECT_EQ(keyRangeText(integerKey("n", 0, 10, "")), "[0, 10]");
  EXPECT_EQ(keyRangeText(boolKey("b", true, "")), "true, false");
  EXPECT_EQ(keyDefaultText(boolKey("b", true, "")), "true");
  EXPECT_EQ(keyRangeText(stringKey("s", {}, "", "")), "text");
  EXPECT_EQ(keyDefaultText(stringKey("s", {}, "", "")), "\"\"");
  EXPECT_EQ(keyRangeText(stringKey("s", {"a", "b"}, "a", "")), "a, b");
  EXPECT_EQ(keyRangeText(numberListKey("v", 0, 3, "m", "")), "1 to 100 numbers in [0, 3] m");
  EXPECT_EQ(keyDefaultText(numberListKey("v", 0, 3, "m", "")), "none");
  EXPECT_EQ(keyRangeText(fixedNumberListKey("v", {1, 2}, 2, 0, 3, "rad", "")), "2 numbers in [0, 3] rad");
  EXPECT_EQ(keyDefaultText(fixedNumberListKey("v", {1, 2}, 2, 0, 3, "rad", "")), "[1, 2]");
  EXPECT_EQ(keyDefaultText(numberKey("x", 0, 1, "", "", std::nullopt, false, "the gait's sdot0")),
            "the gait's sdot0");
}

}  // namespace
}  // namespace fivelink::config
