// The registry of [[disturbance]] kinds, their key-row constructors and the
// docs tables generated from them.
#include "harness/config/disturbance_kind.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/config/scenario_error.h"

namespace fivelink::harness {
namespace {

using T = DisturbanceKeyType;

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

}  // namespace

DisturbanceKey numberKey(std::string key, double lo, double hi, std::string unit, std::string meaning,
                         std::optional<double> fallback, bool lo_open, std::string default_doc) {
  DisturbanceKey k{.key = std::move(key), .type = T::kNumber, .lo = lo, .hi = hi, .lo_open = lo_open,
                   .unit = std::move(unit), .default_doc = std::move(default_doc), .meaning = std::move(meaning)};
  if (fallback) {
    k.has_default = true;
    k.fallback = *fallback;
  }
  return k;
}

DisturbanceKey integerKey(std::string key, int64_t lo, int64_t hi, std::string meaning,
                          std::optional<int64_t> fallback, std::string default_doc) {
  DisturbanceKey k{.key = std::move(key), .type = T::kInteger, .lo = double(lo), .hi = double(hi),
                   .default_doc = std::move(default_doc), .meaning = std::move(meaning)};
  if (fallback) {
    k.has_default = true;
    k.fallback = *fallback;
  }
  return k;
}

DisturbanceKey stringKey(std::string key, std::vector<std::string> allowed, std::string fallback,
                         std::string meaning) {
  return DisturbanceKey{.key = std::move(key), .type = T::kString, .allowed = std::move(allowed),
                        .has_default = true, .fallback = std::move(fallback), .meaning = std::move(meaning)};
}

DisturbanceKey numberListKey(std::string key, double lo, double hi, std::string unit, std::string meaning) {
  return DisturbanceKey{.key = std::move(key), .type = T::kNumberList, .lo = lo, .hi = hi, .unit = std::move(unit),
                        .default_doc = "none", .meaning = std::move(meaning)};
}

void registerDisturbanceKind(DisturbanceKind kind) {
  std::vector<DisturbanceKind>& kinds = registry();
  if (findDisturbanceKind(kind.kind))
    throw std::logic_error(fmt::format("disturbance kind '{}' registered twice", kind.kind));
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

void requireRule(bool ok, const std::string& message) {
  if (!ok) throw ScenarioError(message);
}

std::string disturbanceKeysMarkdown() {
  std::ostringstream md;
  for (const DisturbanceKind& kind : disturbanceKinds()) {
    if (!kind.builtin) continue;
    md << fmt::format("\n### `kind = \"{}\"` ({})\n\n{}.\n\n", kind.kind, kind.family, kind.meaning);
    md << "| key | default | range / values | meaning |\n| --- | --- | --- | --- |\n";
    for (const DisturbanceKey& k : kind.keys) {
      std::string def = k.default_doc;
      if (def.empty() && k.has_default)
        def = std::visit(
            [](const auto& v) -> std::string {
              using V = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<V, std::vector<double>>) return "";
              else return fmt::format("{}", v);
            },
            k.fallback);
      const std::string unit = k.unit.empty() ? "" : " " + k.unit;
      std::string range;
      switch (k.type) {
        case T::kNumber: range = fmt::format("{}{}, {}]{}", k.lo_open ? "(" : "[", k.lo, k.hi, unit); break;
        case T::kInteger:
          range = fmt::format("[{}, {}]", static_cast<int64_t>(k.lo), static_cast<int64_t>(k.hi));
          break;
        case T::kString: range = fmt::format("{}", fmt::join(k.allowed, ", ")); break;
        case T::kNumberList: range = fmt::format("1 to 100 numbers in [{}, {}]{}", k.lo, k.hi, unit); break;
      }
      md << fmt::format("| `{}` | {} | {} | {} |\n", k.key, def, range, k.meaning);
    }
  }
  return md.str();
}

}  // namespace fivelink::harness
