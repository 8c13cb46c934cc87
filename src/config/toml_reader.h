#pragma once
/// The one strict TOML reader of every input file (scenarios, controller
/// options, disturbances, sweeps, maps, robot files, posture files):
/// readTomlFile parses a file (syntax errors and files without keys name the
/// file), and TomlReader reads one table of it: every key must be read
/// (unknown keys are errors), every value has a type, a unit and a range.
/// Errors are ConfigError "FILE:LINE: key 'a.b' ..." naming the file, the
/// line, the dotted key and the allowed range; an unknown key also names the
/// nearest known key when one is close (config/key_suggestion.h).
///
/// The one file that includes toml++: others see a parsed file through it, by
/// the aliases below (config::Table, ...) or, in older code, toml++'s names.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "config/config_error.h"

namespace fivelink::config {

/// A parsed TOML table, value, array and typed value, as every layer sees them.
using Table = toml::table;
using Node = toml::node;
using Array = toml::array;
template <class T>
using Value = toml::value<T>;

class TomlReader {
 public:
  /// `table` must outlive the reader (it is referenced, not copied: a toml++
  /// copy loses the source lines). `lines` optionally maps keys to lines for
  /// a table that was copied (e.g. controller options).
  TomlReader(const toml::table& table, std::string source, std::string prefix = "",
             std::map<std::string, uint32_t> lines = {});

  double number(const std::string& key, double fallback, double lo, double hi,
                const std::string& unit, bool lo_open = false);
  std::optional<double> optionalNumber(const std::string& key, double lo, double hi,
                                       const std::string& unit, bool lo_open = false);
  int integer(const std::string& key, int fallback, int lo, int hi);
  int64_t integer64(const std::string& key, int64_t fallback, int64_t lo, int64_t hi);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed = {});
  /// An array of exactly n numbers, each within [lo, hi].
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              size_t n, double lo, double hi, const std::string& unit);
  bool has(const std::string& key) const;
  /// Throws "FILE:LINE: missing key 'a.b'" when the key is absent. (A
  /// reader that requires keys checks the table with only() first, so that a
  /// misspelt key is reported as unknown, with its suggestion, rather than
  /// as the key it was meant to be missing.)
  void require(const std::string& key) const;
  /// Marks a key as read; returns whether it is present.
  bool take(const std::string& key);
  /// The raw value of a key (marked as read), nullptr if absent.
  const toml::node* node(const std::string& key);
  /// Readers of an array of tables ([[key]]), prefixed "key[i]."; empty if absent.
  std::vector<TomlReader> tableArray(const std::string& key);
  /// Source line of a key's value (0 if unknown), or of this table for "".
  int lineOf(const std::string& key = "") const;
  /// Sub-reader for a sub-table (empty table if absent).
  TomlReader sub(const std::string& key);
  /// Marks a key as consumed without reading (e.g. a free-form sub-table).
  const toml::table* rawTable(const std::string& key);
  /// Throws "FILE:LINE: unknown key 'a.b' (allowed: ...); did you mean
  /// 'a.c'?" for a key not in `allowed` (check a table's keys before reading
  /// them).
  void only(const std::vector<std::string>& allowed) const;
  /// Throws "FILE:LINE: unknown key 'a.b'; did you mean 'a.c'?" for the
  /// first key that was never read; the suggestion is the nearest of the
  /// keys this reader was asked for.
  void finish() const;

  /// "FILE:LINE: key 'a.b' ..." prefix for a key (line of the key's value).
  std::string where(const std::string& key) const;
  const std::string& source() const { return source_; }
  const std::string& prefix() const { return prefix_; }

 private:
  const toml::node* get(const std::string& key);
  std::string dotted(const std::string& key) const { return prefix_ + key; }
  [[noreturn]] void unknownKey(const std::string& key, const std::string& allowed_list,
                               const std::vector<std::string>& known) const;

  const toml::table* table_;
  std::map<std::string, uint32_t> lines_;
  std::string source_, prefix_;
  std::set<std::string> read_;
};

/// Parses a TOML file. Throws ConfigError "FILE: file does not exist",
/// "FILE:LINE: TOML syntax error: ..." or "FILE: no keys (empty file or only
/// comments)".
toml::table readTomlFile(const std::string& path);
/// The same for text already read; `source` names it in messages.
toml::table parseTomlText(std::string_view text, const std::string& source);

}  // namespace fivelink::config
