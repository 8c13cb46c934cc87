// Reading, checking and writing [[disturbance]] entries through the key
// tables of their registered kinds.
#include "harness/config/disturbance_spec.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "config/key_spec.h"
#include "config/key_suggestion.h"
#include "harness/config/file_paths.h"
#include "harness/config/scenario.h"
#include "harness/config/toml_reader.h"

namespace fivelink::harness {
namespace {

const DisturbanceKey* findKey(const DisturbanceKind& kind, const std::string& key) {
  for (const DisturbanceKey& k : kind.keys)
    if (k.key == key) return &k;
  return nullptr;
}

std::vector<std::string> allowedKeys(const DisturbanceKind& kind) {
  std::vector<std::string> out{"kind", "name"};
  for (const DisturbanceKey& k : kind.keys) out.push_back(k.key);
  return out;
}

/// Reads one key of an entry into `d` (its default when absent, if it has one).
void readOne(TomlReader& r, const DisturbanceKey& k, DisturbanceSpec& d) {
  d.key_where[k.key] = r.where(k.key);
  if (r.has(k.key)) d.given.insert(k.key);
  DisturbanceValue v = config::readKeyValue(k, r);
  if (!std::holds_alternative<std::monostate>(v)) d.values[k.key] = std::move(v);
}

bool isName(const std::string& s) {
  static const std::regex kName("[A-Za-z0-9_-]+");
  return std::regex_match(s, kName);
}

/// The entry of `table`'s [[disturbance]] array named `name` (name defaults to kind).
toml::table* entryNamed(toml::table& table, const std::string& name) {
  toml::array* arr = table["disturbance"].as_array();
  if (!arr) return nullptr;
  for (auto& e : *arr) {
    toml::table* t = e.as_table();
    if (!t) continue;
    const auto n = (*t)["name"].value<std::string>();
    const auto k = (*t)["kind"].value<std::string>();
    if ((n && *n == name) || (!n && k && *k == name)) return t;
  }
  return nullptr;
}

/// disturbance.<name>.<key> → (name, key); throws when it has another shape.
std::pair<std::string, std::string> splitKey(const std::string& dotted, const std::string& at) {
  const size_t a = dotted.find('.'), b = dotted.find('.', a + 1);
  if (a == std::string::npos || b == std::string::npos || dotted.find('.', b + 1) != std::string::npos)
    throw ScenarioError(fmt::format("{}: key '{}' must be disturbance.<name>.<key>", at, dotted));
  return {dotted.substr(a + 1, b - a - 1), dotted.substr(b + 1)};
}

}  // namespace

double DisturbanceSpec::number(const std::string& key) const {
  const DisturbanceValue& v = values.at(key);
  if (const int64_t* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
int64_t DisturbanceSpec::integer(const std::string& key) const { return std::get<int64_t>(values.at(key)); }
const std::string& DisturbanceSpec::text(const std::string& key) const {
  return std::get<std::string>(values.at(key));
}
const std::vector<double>& DisturbanceSpec::list(const std::string& key) const {
  return std::get<std::vector<double>>(values.at(key));
}
std::string DisturbanceSpec::whereOf(const std::string& key) const {
  const auto it = key_where.find(key);
  return it == key_where.end() ? where : it->second;
}

std::vector<DisturbanceSpec> readDisturbances(TomlReader& root) {
  std::vector<DisturbanceSpec> out;
  for (TomlReader& r : root.tableArray("disturbance")) {
    DisturbanceSpec d;
    r.require("kind");
    d.kind = r.string("kind", "", disturbanceKindNames());
    const DisturbanceKind& kind = *findDisturbanceKind(d.kind);
    r.only(allowedKeys(kind));
    d.name = r.string("name", d.kind);
    if (!isName(d.name))
      throw ScenarioError(fmt::format("{} = \"{}\" must match [A-Za-z0-9_-]+", r.where("name"), d.name));
    for (const DisturbanceSpec& other : out)
      if (other.name == d.name)
        throw ScenarioError(fmt::format("{} = \"{}\": another [[disturbance]] has this name (give each a "
                                        "unique 'name')",
                                        r.where("name"), d.name));
    d.where = fmt::format("{}: disturbance '{}'", r.lineOf() > 0 ? fmt::format("{}:{}", r.source(), r.lineOf())
                                                                  : r.source(), d.name);
    for (const DisturbanceKey& k : kind.keys) readOne(r, k, d);
    r.finish();
    if (kind.rules) kind.rules(d);
    out.push_back(std::move(d));
  }
  std::map<std::string, int> count;
  for (const DisturbanceSpec& d : out) {
    const int most = findDisturbanceKind(d.kind)->max_entries;
    if (most > 0 && ++count[d.kind] > most)
      throw ScenarioError(most == 1 ? fmt::format("{}: only one {} entry is allowed", d.where, d.kind)
                                    : fmt::format("{}: at most {} {} entries are allowed", d.where, most, d.kind));
  }
  return out;
}

toml::array resolvedDisturbances(const std::vector<DisturbanceSpec>& specs) {
  toml::array arr;
  for (const DisturbanceSpec& d : specs) {
    toml::table t;
    t.insert("kind", d.kind);
    t.insert("name", d.name);
    for (const DisturbanceKey& k : findDisturbanceKind(d.kind)->keys) {
      const auto it = d.values.find(k.key);
      if (it != d.values.end()) config::insertKeyValue(t, k.key, it->second);
    }
    arr.push_back(t);
  }
  return arr;
}

bool isDisturbanceKey(const std::string& dotted) { return dotted.rfind("disturbance.", 0) == 0; }

void checkDisturbanceKey(const toml::table& base, const std::string& dotted, const toml::node* value,
                         const std::string& at) {
  const auto [name, key] = splitKey(dotted, at);
  toml::table copy = base;
  const toml::table* entry = entryNamed(copy, name);
  if (!entry) throw ScenarioError(fmt::format("{}: key '{}': the base scenario has no [[disturbance]] named '{}'",
                                              at, dotted, name));
  const auto kind_name = (*entry)["kind"].value<std::string>();
  const DisturbanceKind* kind = kind_name ? findDisturbanceKind(*kind_name) : nullptr;
  if (!kind) throw ScenarioError(fmt::format("{}: key '{}': entry '{}' has no valid kind", at, dotted, name));
  const DisturbanceKey* k = findKey(*kind, key);
  if (!k)
    throw ScenarioError(fmt::format("{}: key '{}': a {} disturbance has no key '{}' (allowed: {}){}", at, dotted,
                                    kind->kind, key, fmt::join(allowedKeys(*kind), ", "),
                                    config::didYouMean(key, allowedKeys(*kind), "disturbance." + name + ".")));
  if (!value) return;
  toml::table one;
  // An init-capture: clang 14 cannot capture a structured binding.
  value->visit([&one, entry_key = std::string(key)](const auto& v) { one.insert(entry_key, v); });
  TomlReader r(one, at, "disturbance." + name + ".");
  DisturbanceSpec scratch;
  readOne(r, *k, scratch);
}

void setDisturbanceKey(toml::table& table, const std::string& dotted, const toml::node& value) {
  const auto [name, key] = splitKey(dotted, "sweep");
  toml::table* entry = entryNamed(table, name);
  if (!entry) throw ScenarioError(fmt::format("key '{}': no [[disturbance]] named '{}'", dotted, name));
  value.visit([entry, entry_key = std::string(key)](const auto& v) { entry->insert_or_assign(entry_key, v); });
}

}  // namespace fivelink::harness
