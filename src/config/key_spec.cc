// Reading, writing and documenting one typed key row (config/key_spec.h).
#include "config/key_spec.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::config {
namespace {

KeySpec rowOf(std::string key, KeyType type, KeyValue fallback, std::string meaning) {
  KeySpec k;
  k.key = std::move(key);
  k.type = type;
  k.fallback = std::move(fallback);
  k.meaning = std::move(meaning);
  return k;
}

/// 1 to 100 numbers, each finite and in [lo, hi] (a count-0 kNumberList row).
std::vector<double> readVariableList(const KeySpec& k, TomlReader& r, const std::string& leaf) {
  const Node* n = r.node(leaf);
  const Array* a = n ? n->as_array() : nullptr;
  if (!a || a->empty() || a->size() > 100)
    throw ConfigError(fmt::format("{} must be a list of 1 to 100 numbers", r.where(leaf)));
  std::vector<double> out;
  for (const auto& e : *a) {
    const auto v = e.value<double>();
    if (!v || !(e.is_floating_point() || e.is_integer()))
      throw ConfigError(fmt::format("{} must hold numbers only", r.where(leaf)));
    if (!(std::isfinite(*v) && *v >= k.lo && *v <= k.hi))
      throw ConfigError(fmt::format("{} holds {}, outside [{}, {}] {}", r.where(leaf), *v, k.lo, k.hi, k.unit));
    out.push_back(*v);
  }
  return out;
}

}  // namespace

KeySpec numberKey(std::string key, double lo, double hi, std::string unit, std::string meaning,
                  std::optional<double> fallback, bool lo_open, std::string default_doc) {
  KeySpec k = rowOf(std::move(key), KeyType::kNumber, fallback ? KeyValue{*fallback} : KeyValue{},
                    std::move(meaning));
  k.lo = lo;
  k.hi = hi;
  k.lo_open = lo_open;
  k.unit = std::move(unit);
  k.default_doc = std::move(default_doc);
  return k;
}

KeySpec integerKey(std::string key, int64_t lo, int64_t hi, std::string meaning, std::optional<int64_t> fallback,
                   std::string default_doc) {
  KeySpec k = rowOf(std::move(key), KeyType::kInteger, fallback ? KeyValue{*fallback} : KeyValue{},
                    std::move(meaning));
  k.lo = static_cast<double>(lo);
  k.hi = static_cast<double>(hi);
  k.default_doc = std::move(default_doc);
  return k;
}

KeySpec boolKey(std::string key, bool fallback, std::string meaning) {
  return rowOf(std::move(key), KeyType::kBool, fallback, std::move(meaning));
}

KeySpec stringKey(std::string key, std::vector<std::string> allowed, std::string fallback, std::string meaning) {
  KeySpec k = rowOf(std::move(key), KeyType::kString, std::move(fallback), std::move(meaning));
  k.allowed = std::move(allowed);
  return k;
}

KeySpec numberListKey(std::string key, double lo, double hi, std::string unit, std::string meaning) {
  KeySpec k = rowOf(std::move(key), KeyType::kNumberList, {}, std::move(meaning));
  k.lo = lo;
  k.hi = hi;
  k.unit = std::move(unit);
  k.default_doc = "none";
  return k;
}

KeySpec fixedNumberListKey(std::string key, std::vector<double> fallback, size_t count, double lo, double hi,
                           std::string unit, std::string meaning, std::string default_doc) {
  KeySpec k = rowOf(std::move(key), KeyType::kNumberList,
                    fallback.empty() ? KeyValue{} : KeyValue{std::move(fallback)}, std::move(meaning));
  k.lo = lo;
  k.hi = hi;
  k.count = count;
  k.unit = std::move(unit);
  k.default_doc = std::move(default_doc);
  return k;
}

KeyValue readKeyValue(const KeySpec& k, TomlReader& r, const std::string& leaf) {
  if (!r.has(leaf)) {
    r.take(leaf);
    return k.fallback;
  }
  switch (k.type) {
    case KeyType::kNumber:
      return r.number(leaf, 0.0, k.lo, k.hi, k.unit, k.lo_open);
    case KeyType::kInteger:
      return r.integer64(leaf, 0, static_cast<int64_t>(k.lo), static_cast<int64_t>(k.hi));
    case KeyType::kBool:
      return r.boolean(leaf, false);
    case KeyType::kString:
    case KeyType::kPath:
      return r.string(leaf, "", k.allowed);
    case KeyType::kNumberList:
      if (k.count == 0) return readVariableList(k, r, leaf);
      return r.numbers(leaf, {}, k.count, k.lo, k.hi, k.unit);
    case KeyType::kTable:
      break;
  }
  throw std::logic_error(fmt::format("{}: a free-form table is read by the owner of its row", r.where(leaf)));
}

KeyValue readKeyValue(const KeySpec& spec, TomlReader& reader) { return readKeyValue(spec, reader, spec.key); }

void insertKeyValue(Table& table, const std::string& leaf, const KeyValue& value) {
  std::visit(
      [&](const auto& v) {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::monostate>) {
          return;
        } else if constexpr (std::is_same_v<V, std::vector<double>>) {
          Array a;
          for (double x : v) a.push_back(x);
          table.insert_or_assign(leaf, std::move(a));
        } else {
          table.insert_or_assign(leaf, v);
        }
      },
      value);
}

std::string keyRangeText(const KeySpec& k) {
  const std::string unit = k.unit.empty() ? "" : " " + k.unit;
  switch (k.type) {
    case KeyType::kNumber:
      return fmt::format("{}{}, {}]{}", k.lo_open ? "(" : "[", k.lo, k.hi, unit);
    case KeyType::kInteger:
      return fmt::format("[{}, {}]", static_cast<int64_t>(k.lo), static_cast<int64_t>(k.hi));
    case KeyType::kBool:
      return "true, false";
    case KeyType::kString:
      return k.allowed.empty() ? "text" : fmt::format("{}", fmt::join(k.allowed, ", "));
    case KeyType::kNumberList:
      if (k.count == 0) return fmt::format("1 to 100 numbers in [{}, {}]{}", k.lo, k.hi, unit);
      return fmt::format("{} numbers in [{}, {}]{}", k.count, k.lo, k.hi, unit);
    case KeyType::kPath:
      return "a file (path rule)";
    case KeyType::kTable:
      return "table";
  }
  return "";
}

std::string keyDefaultText(const KeySpec& k) {
  if (!k.default_doc.empty()) return k.default_doc;
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::string>) return v.empty() ? "\"\"" : v;
        else if constexpr (std::is_same_v<V, bool>) return v ? "true" : "false";
        else if constexpr (std::is_same_v<V, double> || std::is_same_v<V, int64_t>) return fmt::format("{}", v);
        else if constexpr (std::is_same_v<V, std::vector<double>>) return fmt::format("[{}]", fmt::join(v, ", "));
        else return "";
      },
      k.fallback);
}

}  // namespace fivelink::config
