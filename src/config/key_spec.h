#pragma once
/// The one typed key row of every key table: a scenario key
/// (harness/config/scenario_keys.h), a controller type's declared
/// [controller.options] key (controllers/controller_registry.h) and a
/// disturbance kind's key (harness/config/disturbance_kind.h) are each a
/// KeySpec (name, type, unit, range, default, meaning). One function reads a
/// row's value with the strict reader, one writes it back into a table, and
/// one pair of functions gives the docs columns, so that the three tables
/// read, check, resolve and document their keys the same way.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "config/toml_reader.h"

namespace fivelink::config {

enum class KeyType {
  kNumber,      ///< double (an integer literal is accepted), range [lo, hi] or (lo, hi]
  kInteger,     ///< int64 in [lo, hi]
  kBool,
  kString,      ///< free text, or one of `allowed`
  kNumberList,  ///< `count` numbers (count 0: 1 to 100 numbers), each in [lo, hi]
  kPath,        ///< a file name, read as text (the reading layer resolves it)
  kTable,       ///< a free-form sub-table checked elsewhere (read by the owner of the row)
};

/// A key's value; monostate = none (no fixed default, or not given).
using KeyValue = std::variant<std::monostate, double, int64_t, bool, std::string, std::vector<double>>;

struct KeySpec {
  std::string key{};  ///< the name in its table: dotted for a scenario key ("plant.step.height"), else the leaf
  KeyType type = KeyType::kNumber;
  std::string unit{};  ///< printed after ranges, e.g. "m", "(factor 1+E)"
  double lo = 0.0, hi = 0.0;
  bool lo_open = false;              ///< kNumber: (lo, hi]
  size_t count = 0;                  ///< kNumberList: number of elements; 0 = 1 to 100
  std::vector<std::string> allowed{};  ///< kString: the allowed values (empty = any)
  KeyValue fallback{};               ///< the default; monostate = derived or none (default_doc says which)
  std::string default_doc{};         ///< docs text of a derived default
  std::string meaning{};             ///< one line for the docs

  bool hasDefault() const { return !std::holds_alternative<std::monostate>(fallback); }
};

/// A number in [lo, hi] (or (lo, hi] with `lo_open`); without `fallback` the
/// key has no value unless given (`default_doc` says what the reader does then).
KeySpec numberKey(std::string key, double lo, double hi, std::string unit, std::string meaning,
                  std::optional<double> fallback = std::nullopt, bool lo_open = false, std::string default_doc = "");
KeySpec integerKey(std::string key, int64_t lo, int64_t hi, std::string meaning,
                   std::optional<int64_t> fallback = std::nullopt, std::string default_doc = "");
KeySpec boolKey(std::string key, bool fallback, std::string meaning);
/// `allowed` empty = any text.
KeySpec stringKey(std::string key, std::vector<std::string> allowed, std::string fallback, std::string meaning);
/// 1 to 100 numbers, each in [lo, hi]; no default.
KeySpec numberListKey(std::string key, double lo, double hi, std::string unit, std::string meaning);
/// Exactly `count` numbers, each in [lo, hi]; `fallback` empty = no default
/// (`default_doc` says what the reader derives).
KeySpec fixedNumberListKey(std::string key, std::vector<double> fallback, size_t count, double lo, double hi,
                           std::string unit, std::string meaning, std::string default_doc = "");

/// Reads row `spec` as key `leaf` of `reader`'s table (marks it read): its
/// type, range and allowed values are checked, with the reader's
/// "FILE:LINE: key 'a.b' ..." messages (ConfigError). An absent key gives the
/// row's default (monostate when it has none). Not for kTable rows.
KeyValue readKeyValue(const KeySpec& spec, TomlReader& reader, const std::string& leaf);
/// The same with leaf = spec.key.
KeyValue readKeyValue(const KeySpec& spec, TomlReader& reader);

/// Sets `table[leaf]` to `value` (a list as an array of numbers); monostate
/// writes nothing. Replaces a value already there.
void insertKeyValue(Table& table, const std::string& leaf, const KeyValue& value);

/// Docs column "range / values" of a row, e.g. "(0, 600] s", "left, right".
std::string keyRangeText(const KeySpec& spec);
/// Docs column "default": default_doc when given, else the default's text
/// ("\"\"" for empty text, "[a, b]" for a list, "" for none).
std::string keyDefaultText(const KeySpec& spec);

}  // namespace fivelink::config
