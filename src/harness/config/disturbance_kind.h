#pragma once
/// The registry of `[[disturbance]]` kinds, as configuration: each kind's key
/// table (type, unit, range, default, meaning), its rules between keys, its
/// family and its docs text. The parser, the sweep checks of
/// `disturbance.<name>.<key>`, the resolved scenario, docs/scenarios.md and
/// `fivelink list disturbances` read it.
///
/// A kind is registered, with its run-time class, from one file of
/// harness/disturbance (FIVELINK_REGISTER_DISTURBANCE,
/// harness/disturbance/disturbance_registry.h). A kind registered from a file
/// compiled with FIVELINK_BUILTIN_DISTURBANCE is a built-in; any other (a
/// user's own) runs the same but stays out of the generated docs and the
/// tests' lists of known kinds.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "config/key_spec.h"

namespace fivelink::harness {

struct DisturbanceSpec;

/// A disturbance kind's key is a row of the one key type of every key table
/// (config/key_spec.h): its name in the entry, type, unit, range, default
/// and meaning. Kinds build their rows with the config constructors below.
using DisturbanceKey = config::KeySpec;
/// A value of one disturbance key.
using DisturbanceValue = config::KeyValue;
using config::integerKey;
using config::numberKey;
using config::numberListKey;
using config::stringKey;

/// Rules between the keys of one entry, after every key is read: throws
/// ScenarioError (requireRule) or completes defaults that depend on other keys.
using DisturbanceRules = std::function<void(DisturbanceSpec&)>;

/// One leaf of an entry's "applied" object in summary.json (what the run
/// did, as the kind's record() measures it): its name, unit and meaning.
/// schema.json lists it as `disturbances[].applied.<key>`.
struct DisturbanceLeaf {
  std::string key{}, unit{}, meaning{};
};

struct DisturbanceKind {
  std::string kind{};
  std::string family{};   ///< push | terrain | sensing | actuation: where it acts (docs, lists)
  std::string summary{};  ///< one line: `fivelink list disturbances`, docs/extending.md
  std::string meaning{};  ///< one paragraph for docs/scenarios.md
  std::vector<DisturbanceKey> keys{};
  DisturbanceRules rules{};    ///< may be empty
  /// Every leaf record() writes in "applied", in its order (none: an empty
  /// object). summary.json refuses a leaf the kind does not declare.
  std::vector<DisturbanceLeaf> applied{};
  int max_entries = 0;         ///< at most this many entries of the kind in a file; 0 = any
  bool builtin = false;        ///< set by the registration (FIVELINK_BUILTIN_DISTURBANCE)
  std::string source_file{};   ///< the registering file, without its folder
};

/// Registers a kind. Throws std::logic_error, one line naming the kind's
/// file, on a duplicate name, an applied leaf without a name or a meaning,
/// one declared twice, or a leaf name another kind declares in another unit
/// (schema.json has one entry, one unit, per leaf name). Kinds are
/// kept in docs order: by family (push, terrain, sensing, actuation, then any
/// other), then by registering file, then in the file's order.
void registerDisturbanceKind(DisturbanceKind kind);
/// Every registered kind, in docs order (complete once static
/// initialisation is over).
const std::vector<DisturbanceKind>& disturbanceKinds();
const DisturbanceKind* findDisturbanceKind(const std::string& kind);
/// The names of every registered kind, in docs order.
std::vector<std::string> disturbanceKindNames();
/// The names of the built-in kinds, in docs order.
std::vector<std::string> builtinDisturbanceKinds();
/// Every registered kind in the order schema.json lists them: the built-ins
/// in docs order, then the others (a user's own) in docs order.
std::vector<const DisturbanceKind*> disturbanceKindsBuiltinsFirst();

/// Throws ScenarioError(message) unless `ok` (for DisturbanceKind::rules).
void requireRule(bool ok, const std::string& message);

/// The `[[disturbance]]` part of docs/scenarios.md: one table per built-in kind.
std::string disturbanceKeysMarkdown();

}  // namespace fivelink::harness
