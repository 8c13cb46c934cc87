// The registry of [[disturbance]] kinds and the docs tables generated from
// their key rows.
#include "harness/config/disturbance_kind.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/config/scenario_error.h"

namespace fivelink::harness {
namespace {

std::vector<DisturbanceKind>& registry() {
  static std::vector<DisturbanceKind> kinds;
  return kinds;
}

/// Docs rank of a family: the four the harness ships, then any other.
int familyRank(const std::string& family) {
  static const std::vector<std::string> kOrder{"push", "terrain", "sensing", "actuation"};
  const auto it = std::find(kOrder.begin(), kOrder.end(), family);
  return static_cast<int>(it - kOrder.begin());
}

bool docsBefore(const DisturbanceKind& a, const DisturbanceKind& b) {
  const int ra = familyRank(a.family), rb = familyRank(b.family);
  if (ra != rb) return ra < rb;
  return a.source_file < b.source_file;
}

/// The rules of registerDisturbanceKind for the declared applied leaves.
void checkAppliedLeaves(const DisturbanceKind& kind) {
  auto refuse = [&](const DisturbanceLeaf& leaf, const std::string& why) {
    throw std::logic_error(
        fmt::format("{}: disturbance kind '{}', applied leaf '{}': {}", kind.source_file, kind.kind, leaf.key, why));
  };
  for (size_t i = 0; i < kind.applied.size(); ++i) {
    const DisturbanceLeaf& leaf = kind.applied[i];
    if (leaf.key.empty() || leaf.key.find_first_of(".[]") != std::string::npos)
      refuse(leaf, "a leaf needs a name without '.', '[' or ']'");
    if (leaf.meaning.empty()) refuse(leaf, "a leaf needs a meaning (schema.json)");
    for (size_t j = 0; j < i; ++j)
      if (kind.applied[j].key == leaf.key) refuse(leaf, "declared twice");
    for (const DisturbanceKind& other : registry())
      for (const DisturbanceLeaf& o : other.applied)
        if (o.key == leaf.key && o.unit != leaf.unit)
          refuse(leaf, fmt::format("unit '{}', but kind '{}' ({}) declares it in '{}' (one unit per leaf name)",
                                   leaf.unit, other.kind, other.source_file, o.unit));
  }
}

}  // namespace

void registerDisturbanceKind(DisturbanceKind kind) {
  std::vector<DisturbanceKind>& kinds = registry();
  if (findDisturbanceKind(kind.kind))
    throw std::logic_error(fmt::format("disturbance kind '{}' registered twice", kind.kind));
  checkAppliedLeaves(kind);
  // After every kind that sorts before or with it: a file's kinds keep their order.
  const auto at = std::upper_bound(kinds.begin(), kinds.end(), kind, docsBefore);
  kinds.insert(at, std::move(kind));
}

const std::vector<DisturbanceKind>& disturbanceKinds() { return registry(); }

const DisturbanceKind* findDisturbanceKind(const std::string& kind) {
  for (const DisturbanceKind& k : registry())
    if (k.kind == kind) return &k;
  return nullptr;
}

std::vector<std::string> disturbanceKindNames() {
  std::vector<std::string> out;
  for (const DisturbanceKind& k : registry()) out.push_back(k.kind);
  return out;
}

std::vector<std::string> builtinDisturbanceKinds() {
  std::vector<std::string> out;
  for (const DisturbanceKind& k : registry())
    if (k.builtin) out.push_back(k.kind);
  return out;
}

std::vector<const DisturbanceKind*> disturbanceKindsBuiltinsFirst() {
  std::vector<const DisturbanceKind*> out;
  for (const bool builtin : {true, false})
    for (const DisturbanceKind& k : registry())
      if (k.builtin == builtin) out.push_back(&k);
  return out;
}

void requireRule(bool ok, const std::string& message) {
  if (!ok) throw ScenarioError(message);
}

std::string disturbanceKeysMarkdown() {
  std::ostringstream md;
  for (const DisturbanceKind& kind : disturbanceKinds()) {
    if (!kind.builtin) continue;
    md << fmt::format("\n### `kind = \"{}\"` ({})\n\n{}.\n\n", kind.kind, kind.family, kind.meaning);
    md << "| key | default | range / values | meaning |\n| --- | --- | --- | --- |\n";
    for (const DisturbanceKey& k : kind.keys)
      md << fmt::format("| `{}` | {} | {} | {} |\n", k.key, config::keyDefaultText(k), config::keyRangeText(k),
                        k.meaning);
    if (!kind.applied.empty()) {
      md << "\nsummary.json `applied`:";
      for (size_t i = 0; i < kind.applied.size(); ++i) {
        const DisturbanceLeaf& leaf = kind.applied[i];
        md << (i ? "; `" : " `") << leaf.key << '`';
        if (!leaf.unit.empty()) md << " (" << leaf.unit << ')';
        md << ": " << leaf.meaning;
      }
      md << ".\n";
    }
  }
  return md.str();
}

}  // namespace fivelink::harness
