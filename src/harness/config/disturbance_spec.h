#pragma once
/// `[[disturbance]]` entries of a scenario: each has a `kind`, a `name`
/// (default: the kind; unique in the file) and the keys its kind declares,
/// all applied by the harness and unknown to the controller. Each kind's key
/// table and rules are registered with it (disturbance_kind.h); the entries
/// are read, checked and written back through them here.
#include <map>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "config/toml_reader.h"
#include "harness/config/disturbance_kind.h"

namespace fivelink::config {
class TomlReader;
}  // namespace fivelink::config

namespace fivelink::harness {

using config::TomlReader;

struct DisturbanceSpec {
  std::string kind, name;
  /// Every key of the kind that has a value (given, or its default).
  std::map<std::string, DisturbanceValue> values;
  std::set<std::string> given;                   ///< keys written in the file
  std::string where;                             ///< "FILE:LINE: disturbance 'name'"
  std::map<std::string, std::string> key_where;  ///< "FILE:LINE: key 'disturbance[i].k'"

  bool has(const std::string& key) const { return values.count(key) > 0; }
  double number(const std::string& key) const;
  int64_t integer(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  const std::vector<double>& list(const std::string& key) const;
  /// "FILE:LINE: key 'disturbance[i].k'" (or the entry's `where`).
  std::string whereOf(const std::string& key) const;
};

/// What one disturbance did in a run (summary.json "disturbances").
struct DisturbanceRecord {
  std::string kind, name;
  std::map<std::string, DisturbanceValue> values;        ///< the keys it ran with
  std::vector<std::pair<std::string, double>> applied;   ///< measured: e.g. push start and impulse
};

/// Reads the `[[disturbance]]` array of the scenario's root table (marks it
/// read). Throws ScenarioError "FILE:LINE: key 'disturbance[i].k' ..." for
/// an unknown kind (listing the registered kinds) or key, a wrong type, a
/// value out of range, a rule between keys or more entries of a kind than it
/// allows.
std::vector<DisturbanceSpec> readDisturbances(TomlReader& root);

/// The resolved `[[disturbance]]` array (every value the run used).
config::Array resolvedDisturbances(const std::vector<DisturbanceSpec>& specs);

/// `disturbance.<name>.<key>` (the sweep form of a disturbance key).
bool isDisturbanceKey(const std::string& dotted);
/// Checks a sweep key `disturbance.<name>.<key>` against the base scenario's
/// table: an entry with that name exists and its kind has that key. With a
/// value, its type and range are checked too. Throws ScenarioError "AT: ...".
void checkDisturbanceKey(const config::Table& base, const std::string& dotted, const config::Node* value,
                         const std::string& at);
/// Sets `disturbance.<name>.<key>` in a scenario table (the entry named
/// <name>); throws ScenarioError when there is none.
void setDisturbanceKey(config::Table& table, const std::string& dotted, const config::Node& value);

}  // namespace fivelink::harness
