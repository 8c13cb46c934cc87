#pragma once
/// The one declarative table of scenario keys: dotted key, type, unit, range,
/// default and meaning, plus where each key's value goes in a Scenario and
/// what `scenario.resolved.toml` writes for it. The scenario parser, the
/// sweep parser's [set]/axis/Monte Carlo key checks, the resolved file and
/// docs/scenarios.md are all driven by it.
#include <functional>
#include <map>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "config/key_spec.h"
#include "config/toml_reader.h"
#include "harness/config/scenario.h"

namespace fivelink::config {
class TomlReader;
}  // namespace fivelink::config

namespace fivelink::harness {

using config::TomlReader;

using config::KeyType;

/// A scenario key's read or resolved value: a row's value (config::KeyValue)
/// or, for the kTable row controller.options, the free-form table.
using ScenarioValue =
    std::variant<std::monostate, double, int64_t, bool, std::string, std::vector<double>, config::Table>;

/// One key as read from a scenario table, handed to ScenarioKey::store.
struct KeyRead {
  ScenarioValue value;       ///< the file's value, else the key's default (may be monostate)
  bool given = false;        ///< the key is in the table
  std::string where;         ///< "FILE:LINE: key 'a.b'" for messages
  std::string source;        ///< the scenario file (relative paths start from it)
  std::map<std::string, uint32_t> lines;  ///< kTable: source line of each sub-key
};

/// A scenario key: the one key row (config/key_spec.h, with the dotted key as
/// its name) and where its value goes in a Scenario.
struct ScenarioKey : config::KeySpec {
  /// Docs row label relative to the section; "" = the key itself, "-" = not
  /// listed (a member of a family documented by its first key).
  std::string doc_key;
  /// Writes the read value into the scenario (may throw ScenarioError).
  std::function<void(Scenario&, const KeyRead&)> store;
  /// The value the run used, for scenario.resolved.toml; monostate = not written.
  std::function<ScenarioValue(const Scenario&)> resolved;
};

/// Every scenario key, in file order (sections top level, plant, controller,
/// initial, stop, record). Keys that depend on others come after them.
const std::vector<ScenarioKey>& scenarioKeys();

/// The key `dotted` or, for a key inside a kTable (controller.options.kp),
/// that table's key; nullptr when unknown.
const ScenarioKey* findScenarioKey(const std::string& dotted);
/// "; did you mean 'stop.max_steps'?" when a scenario key is close to the
/// unknown `dotted` (config/key_suggestion.h), else "".
std::string scenarioKeySuggestion(const std::string& dotted);

/// Reads every table key of `table` into `s` (store, in table order), then
/// throws for the first key of the file that is not in the table. Returns
/// the given keys, each with its "FILE:LINE: key 'a.b'".
std::map<std::string, std::string> readScenarioKeys(const config::Table& table, const std::string& source,
                                       Scenario& s);

/// Reads one key with `reader` (the reader of the key's parent table).
KeyRead readKey(const ScenarioKey& key, TomlReader& reader, const std::string& leaf);

/// Checks a value that a sweep file sets for `dotted` at `source`:`line`:
/// the key must exist and the value must have its type and range. Throws
/// ScenarioError "SOURCE:LINE: ...". Returns the key.
const ScenarioKey& checkScenarioKey(const std::string& dotted, const config::Node& value,
                                    const std::string& source, int line);

/// scenario.resolved.toml: every key's resolved value, from the table.
config::Table resolvedScenarioTable(const Scenario& s);

/// docs/scenarios.md, generated from the table plus the hand-written parts.
std::string scenarioKeysMarkdown();

}  // namespace fivelink::harness
