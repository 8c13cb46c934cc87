#pragma once
/// What a swept key means, in words and unit, for axis labels: from the
/// scenario key table (harness/scenario_keys.h), the declared options of the
/// base scenario's controller type (controllers/controller_registry.h) or
/// the keys of the base scenario's disturbance kind (disturbance_spec.h).
#include <string>

#include "config/toml_reader.h"

namespace fivelink::harness {

struct KeyDescription {
  std::string meaning;  ///< one line, "SECTION: MEANING" (e.g. "push: force magnitude"); the key itself when unknown
  std::string unit;     ///< e.g. "m"; "" when the key has none
};

/// `dotted` as set on `base` (a sweep's base scenario table with its [set]
/// applied): a disturbance key `disturbance.<name>.<key>` is described by the
/// kind of the entry named <name> ("push: force magnitude", "N"); a
/// `controller.options.<key>` by the base's controller type.
KeyDescription describeKey(const config::Table& base, const std::string& dotted);

}  // namespace fivelink::harness
