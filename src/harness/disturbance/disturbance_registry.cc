// The factories of the registered disturbance kinds (their keys are
// registered with the scenario reader, harness/config/disturbance_kind.h).
#include "harness/disturbance/disturbance_registry.h"

#include <map>
#include <string>

namespace fivelink::harness {
namespace {

std::map<std::string, DisturbanceFactory>& factories() {
  static std::map<std::string, DisturbanceFactory> f;
  return f;
}

}  // namespace

bool registerDisturbance(DisturbanceKind kind, DisturbanceFactory make, bool builtin, const char* source_file) {
  kind.builtin = builtin;
  kind.source_file = source_file;
  const std::string name = kind.kind;
  registerDisturbanceKind(std::move(kind));  // throws on a duplicate name
  factories()[name] = make;
  return true;
}

DisturbanceFactory findDisturbanceFactory(const std::string& kind) {
  const auto it = factories().find(kind);
  return it == factories().end() ? nullptr : it->second;
}

}  // namespace fivelink::harness
