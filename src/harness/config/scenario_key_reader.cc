// Reading, checking and writing scenario keys through the key table.
#include <map>

#include <fmt/format.h>

#include "config/key_suggestion.h"
#include "harness/config/scenario_keys.h"
#include "harness/config/toml_reader.h"

namespace fivelink::harness {
namespace {

std::string parentOf(const std::string& dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string::npos ? "" : dotted.substr(0, dot);
}

std::string leafOf(const std::string& dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

/// One TomlReader per (sub-)table, created on first use from its parent's.
class ReaderTree {
 public:
  ReaderTree(const toml::table& root, const std::string& source) {
    readers_.emplace("", TomlReader(root, source));
  }
  TomlReader& at(const std::string& prefix) {
    auto it = readers_.find(prefix);
    if (it != readers_.end()) return it->second;
    TomlReader sub = at(parentOf(prefix)).sub(leafOf(prefix));
    return readers_.emplace(prefix, std::move(sub)).first->second;
  }
  /// Unknown keys: the deepest tables first, so a typo names its full key.
  void finish() const {
    for (auto it = readers_.rbegin(); it != readers_.rend(); ++it) it->second.finish();
  }

 private:
  std::map<std::string, TomlReader> readers_;
};

}  // namespace

KeyRead readKey(const ScenarioKey& k, TomlReader& r, const std::string& leaf) {
  KeyRead out;
  out.given = r.has(leaf);
  out.where = r.where(leaf);
  out.source = r.source();
  if (k.type == KeyType::kTable) {  // free-form: the row's owner checks the sub-keys
    if (const toml::table* t = r.rawTable(leaf)) {
      out.value = *t;
      for (const auto& [key, v] : *t) out.lines[std::string(key.str())] = v.source().begin.line;
    }
    return out;
  }
  std::visit([&out](auto&& v) { out.value = std::move(v); }, config::readKeyValue(k, r, leaf));
  return out;
}

std::map<std::string, std::string> readScenarioKeys(const toml::table& table, const std::string& source,
                                                    Scenario& s) {
  ReaderTree tree(table, source);
  std::map<std::string, std::string> given;
  for (const ScenarioKey& k : scenarioKeys()) {
    const KeyRead r = readKey(k, tree.at(parentOf(k.key)), leafOf(k.key));
    if (r.given) given.emplace(k.key, r.where);
    k.store(s, r);
  }
  s.disturbances = readDisturbances(tree.at(""));
  tree.finish();
  return given;
}

std::string scenarioKeySuggestion(const std::string& dotted) {
  std::vector<std::string> names;
  for (const ScenarioKey& k : scenarioKeys()) names.push_back(k.key);
  return config::didYouMean(dotted, names);
}

const ScenarioKey* findScenarioKey(const std::string& dotted) {
  for (const ScenarioKey& k : scenarioKeys()) {
    if (k.key == dotted) return &k;
    if (k.type == KeyType::kTable && dotted.rfind(k.key + ".", 0) == 0) return &k;
  }
  return nullptr;
}

const ScenarioKey& checkScenarioKey(const std::string& dotted, const toml::node& value,
                                    const std::string& source, int line) {
  const std::string at = line > 0 ? fmt::format("{}:{}", source, line) : source;
  const ScenarioKey* k = findScenarioKey(dotted);
  if (!k) throw ScenarioError(fmt::format("{}: unknown scenario key '{}'{}", at, dotted, scenarioKeySuggestion(dotted)));
  if (k->type == KeyType::kTable && k->key != dotted) return *k;  // inside a free-form table
  // A one-key copy read as the key's parent table, with the sweep file's line.
  toml::table one;
  value.visit([&](const auto& v) { one.insert(leafOf(dotted), v); });
  const std::string parent = parentOf(dotted);
  TomlReader r(one, source, parent.empty() ? "" : parent + ".",
               {{leafOf(dotted), static_cast<uint32_t>(std::max(line, 0))}});
  readKey(*k, r, leafOf(dotted));
  return *k;
}

toml::table resolvedScenarioTable(const Scenario& s) {
  toml::table out;
  for (const ScenarioKey& k : scenarioKeys()) {
    const ScenarioValue v = k.resolved(s);
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::monostate>) {
            return;
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            toml::array a;
            for (double d : x) a.push_back(d);
            setKey(out, k.key, a);
          } else if constexpr (std::is_same_v<T, toml::table>) {
            setKey(out, k.key, x);
          } else {
            setKey(out, k.key, toml::value<T>(x));
          }
        },
        v);
  }
  // The entry [plant.step] spells (first, if any) is written as those keys above.
  auto first = s.disturbances.begin();
  if (first != s.disturbances.end() && first->name == kPlantStepEntry) ++first;
  if (first != s.disturbances.end())
    out.insert("disturbance", resolvedDisturbances(std::vector<DisturbanceSpec>(first, s.disturbances.end())));
  return out;
}

}  // namespace fivelink::harness
