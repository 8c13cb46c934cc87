// Sweep files: strict parsing, deterministic expansion of run indices into
// parameters (grid/list axes × Monte Carlo), and per-run seeds.
#include "harness/sweep/sweep_spec.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/config/controller_options.h"
#include "harness/config/file_paths.h"
#include "harness/config/scenario_keys.h"
#include "harness/config/toml_reader.h"
#include "harness/sweep/decimal_grid.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kMaxRuns = 100'000'000;  // keeps index arithmetic far from overflow

std::string at(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

int lineOf(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

std::string describe(const toml::node& node) {
  std::ostringstream os;
  node.visit([&](const auto& v) { os << v; });
  return os.str();
}

std::optional<SweepValue> scalar(const toml::node& n) {
  if (n.is_floating_point()) return SweepValue(*n.value<double>());
  if (n.is_integer()) return SweepValue(*n.value<int64_t>());
  if (n.is_boolean()) return SweepValue(*n.value<bool>());
  if (n.is_string()) return SweepValue(*n.value<std::string>());
  return std::nullopt;
}

/// A dotted scenario key: non-empty segments of [A-Za-z0-9_-].
void checkDottedKey(const std::string& key, const std::string& where) {
  bool ok = !key.empty() && key.front() != '.' && key.back() != '.';
  for (size_t i = 0; ok && i < key.size(); ++i) {
    const char c = key[i];
    ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
         (c == '.' && key[i + 1] != '.');
  }
  if (!ok)
    throw SweepError(where + ": key '" + key +
                     "' is not a dotted scenario key (segments of [A-Za-z0-9_-])");
}

/// The swept key named by `reader`'s "key": a dotted key of the scenario key table.
std::string sweptKey(TomlReader& r, const toml::table& base) {
  r.require("key");
  const std::string key = r.string("key", "");
  const std::string where = at(r.source(), r.lineOf("key"));
  checkDottedKey(key, where);
  if (isDisturbanceKey(key)) {
    try {
      checkDisturbanceKey(base, key, nullptr, where);
    } catch (const ScenarioError& e) {
      throw SweepError(e.what());
    }
    return key;
  }
  if (!findScenarioKey(key))
    throw SweepError(where + ": unknown scenario key '" + key + "'" + scenarioKeySuggestion(key));
  return key;
}

/// Leaf values (scalars or arrays) of a (nested) table as dotted keys.
void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key + ".", out);
    else
      out.emplace_back(key, &v);
  }
}

std::string canonical(const toml::table& t) {
  std::ostringstream os;
  os << t;
  return os.str();
}

constexpr double kBig = std::numeric_limits<double>::max();

double requiredNumber(TomlReader& r, const std::string& key, double lo = -kBig) {
  r.require(key);
  return r.number(key, 0.0, lo, kBig, "");
}

SweepAxis parseAxis(TomlReader& a, const toml::table& base) {
  a.only({"key", "values", "grid"});
  SweepAxis axis;
  axis.line = a.lineOf();
  axis.key = sweptKey(a, base);
  const bool has_values = a.has("values"), has_grid = a.has("grid");
  if (has_values == has_grid)
    throw SweepError(at(a.source(), axis.line) + ": axis '" + axis.key +
                     "' needs exactly one of 'values' (a list) or 'grid' {from, to, count}");
  if (has_values) {
    const toml::node* values = a.node("values");
    const auto* arr = values->as_array();
    if (!arr || arr->empty() || arr->size() > 100000)
      throw SweepError(a.where("values") + " must be a list of 1 to 100000 scalars");
    for (const auto& v : *arr) {
      auto s = scalar(v);
      if (!s)
        throw SweepError(at(a.source(), lineOf(v)) + ": axis '" + axis.key + "' value " + describe(v) +
                         " must be a scalar (number, bool or string)");
      axis.values.push_back(*s);
      axis.value_lines.push_back(lineOf(v) > 0 ? lineOf(v) : axis.line);
    }
  } else {
    TomlReader g = a.sub("grid");
    g.only({"from", "to", "count"});
    const double from = requiredNumber(g, "from");
    const double to = requiredNumber(g, "to");
    g.require("count");
    const int64_t count = g.integer64("count", 1, 1, 100000);
    for (double v : decimalGrid(from, to, count)) axis.values.emplace_back(v);
    axis.value_lines.assign(axis.values.size(), a.lineOf("grid") > 0 ? a.lineOf("grid") : axis.line);
  }
  a.finish();
  return axis;
}

MonteCarloParam parseParam(TomlReader& t, const toml::table& base) {
  MonteCarloParam p;
  p.line = t.lineOf();
  t.require("dist");
  const std::string dist = t.string("dist", "", {"uniform", "normal"});
  if (dist == "uniform") {
    t.only({"key", "dist", "low", "high"});
    p.key = sweptKey(t, base);
    p.dist = Distribution::kUniform;
    p.low = requiredNumber(t, "low");
    p.high = requiredNumber(t, "high");
    if (!(p.high >= p.low))
      throw SweepError(t.where("high") + " must be >= low (" + formatValue(p.low) + ")");
  } else {
    t.only({"key", "dist", "mean", "stddev", "low", "high"});
    p.key = sweptKey(t, base);
    p.dist = Distribution::kNormal;
    p.mean = requiredNumber(t, "mean");
    p.stddev = requiredNumber(t, "stddev", 0.0);
    if (t.has("low") != t.has("high"))
      throw SweepError(at(t.source(), p.line) + ": '" + t.prefix() +
                       "': a normal clip needs both 'low' and 'high'");
    if (t.has("low")) {
      p.clip = true;
      p.low = requiredNumber(t, "low");
      p.high = requiredNumber(t, "high");
      if (!(p.high >= p.low))
        throw SweepError(t.where("high") + " must be >= low (" + formatValue(p.low) + ")");
    }
  }
  t.finish();
  return p;
}

/// [set]: each leaf is checked against the scenario key table at the sweep
/// file's line; a relative path is looked up from the sweep file's folder.
void applySet(SweepSpec& spec, const toml::table& set) {
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  flatten(set, "", leaves);
  for (const auto& [key, node] : leaves) {
    const int line = lineOf(*node);
    checkDottedKey(key, at(spec.source, line));
    if (isDisturbanceKey(key)) {
      checkDisturbanceKey(spec.base, key, node, at(spec.source, line));
      setKey(spec.base, key, *node);
      spec.set_keys.push_back(key);
      continue;
    }
    const ScenarioKey& k = checkScenarioKey(key, *node, spec.source, line);
    const auto written = node->value<std::string>();
    if (k.type == KeyType::kPath && written && !written->empty()) {
      const FileLookup f = findFile(*written, spec.source);
      if (!f.found())
        throw SweepError(at(spec.source, line) + ": key 'set." + key + "' = \"" + *written +
                         "\": no such file (tried " + f.triedList() + ")");
      setKey(spec.base, key, toml::value<std::string>(f.path));
    } else {
      setKey(spec.base, key, *node);
    }
    spec.set_keys.push_back(key);
  }
}

SweepSpec parseSweepTable(const toml::table& table, const std::string& source) {
  TomlReader r(table, source);
  r.only({"base", "name", "seed", "set", "axis", "montecarlo"});
  SweepSpec spec;
  spec.source = source;

  spec.name = r.string("name", fs::path(source).stem().string());
  bool name_ok = !spec.name.empty();
  for (char c : spec.name)
    name_ok = name_ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  if (!name_ok) throw SweepError(r.where("name") + " = \"" + spec.name + "\" must match [A-Za-z0-9_-]+");
  // Only the Monte Carlo samples are random: seed is required with
  // [montecarlo] and optional (0) otherwise.
  if (r.has("montecarlo")) r.require("seed");
  spec.seed = static_cast<uint64_t>(r.integer64("seed", 0, 0, std::numeric_limits<int64_t>::max()));

  r.require("base");
  const std::string base = r.string("base", "");
  const FileLookup found = findFile(base, source);
  if (!found.found())
    throw SweepError(r.where("base") + " = \"" + base + "\": no such scenario file (tried " +
                     found.triedList() + ")");
  spec.base_path = found.path;
  try {
    spec.base = readTomlFile(spec.base_path);
  } catch (const ScenarioError& e) {  // the message names the base file; say which sweep uses it
    throw SweepError(r.where("base") + " = \"" + base + "\": " + e.what());
  }

  if (r.has("set")) {
    const toml::table* set = r.rawTable("set");
    applySet(spec, *set);
  }
  for (TomlReader& a : r.tableArray("axis")) spec.axes.push_back(parseAxis(a, spec.base));

  if (r.has("montecarlo")) {
    TomlReader mc = r.sub("montecarlo");
    mc.only({"count", "param"});
    mc.require("count");
    spec.mc_count = mc.integer64("count", 1, 1, kMaxRuns);
    std::vector<TomlReader> params = mc.tableArray("param");
    if (params.empty())
      throw SweepError(at(source, mc.lineOf()) + ": [montecarlo] needs at least one [[montecarlo.param]] table");
    for (TomlReader& p : params) spec.mc.push_back(parseParam(p, spec.base));
    mc.finish();
  }
  r.finish();

  std::set<std::string> seen;
  for (const auto& key : spec.paramKeys())
    if (!seen.insert(key).second)
      throw SweepError(source + ": key '" + key + "' is swept twice");
  for (const auto& key : spec.set_keys)
    if (seen.count(key))
      throw SweepError(source + ": key '" + key + "' is both in [set] and swept");

  double total = 1.0;  // overflow-safe size check
  for (const auto& a : spec.axes) total *= static_cast<double>(a.values.size());
  total *= static_cast<double>(std::max<int64_t>(spec.mc_count, 1));
  if (total > static_cast<double>(kMaxRuns))
    throw SweepError(source + ": the sweep has " + formatValue(total) + " runs, more than " +
                     std::to_string(kMaxRuns));

  spec.hash = fnv1a64(canonical(spec.base), fnv1a64(canonical(table)));
  return spec;
}

/// Uniform double in [0, 1) from the top 53 bits of a splitmix64 stream.
double nextUniform(uint64_t& state) {
  state += 0x9e3779b97f4a7c15ULL;
  return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

}  // namespace

uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

uint64_t runSeed(uint64_t sweep_seed, int64_t index) {
  return splitmix64(sweep_seed ^ splitmix64(static_cast<uint64_t>(index) + 1));
}

uint64_t fnv1a64(const std::string& bytes, uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

int64_t SweepSpec::gridSize() const {
  int64_t n = 1;
  for (const auto& a : axes) n *= static_cast<int64_t>(a.values.size());
  return n;
}

int64_t SweepSpec::runCount() const { return gridSize() * std::max<int64_t>(mc_count, 1); }

std::vector<std::string> SweepSpec::paramKeys() const {
  std::vector<std::string> keys;
  for (const auto& a : axes) keys.push_back(a.key);
  for (const auto& p : mc) keys.push_back(p.key);
  return keys;
}

ShardSpec ShardSpec::parse(const std::string& text) {
  ShardSpec s;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%d/%d%n", &s.k, &s.n, &consumed) != 2 ||
      consumed != static_cast<int>(text.size()) || s.n < 1 || s.n > 100000 || s.k < 1 ||
      s.k > s.n)
    throw std::invalid_argument("--shard '" + text +
                                "': expected K/N with 1 <= K <= N <= 100000 (K is 1-based)");
  return s;
}

SweepSpec parseSweep(const toml::table& table, const std::string& source) {
  try {
    return parseSweepTable(table, source);
  } catch (const SweepError&) {
    throw;
  } catch (const ScenarioError& e) {
    throw SweepError(e.what());
  }
}

SweepSpec loadSweep(const std::string& path) {
  toml::table table;
  try {
    table = readTomlFile(path);
  } catch (const ScenarioError& e) {
    throw SweepError(e.what());
  }
  return parseSweep(table, path);
}

SweepRun expandRun(const SweepSpec& spec, int64_t index) {
  if (index < 0 || index >= spec.runCount())
    throw std::out_of_range(spec.source + ": run index " + std::to_string(index) +
                            " is outside [0, " + std::to_string(spec.runCount() - 1) + "]");
  SweepRun run;
  run.index = index;
  run.seed = runSeed(spec.seed, index);
  const int64_t m = std::max<int64_t>(spec.mc_count, 1);
  int64_t g = index / m;
  run.values.resize(spec.axes.size() + spec.mc.size());
  for (size_t a = spec.axes.size(); a-- > 0;) {  // last axis fastest
    const auto n = static_cast<int64_t>(spec.axes[a].values.size());
    run.values[a] = spec.axes[a].values[static_cast<size_t>(g % n)];
    g /= n;
  }
  uint64_t state = run.seed;
  for (size_t i = 0; i < spec.mc.size(); ++i) {
    const auto& p = spec.mc[i];
    double v;
    if (p.dist == Distribution::kUniform) {
      v = p.low + (p.high - p.low) * nextUniform(state);
    } else {
      // Box–Muller: z = √(−2 ln u1) cos(2π u2), u1 ∈ (0, 1].
      const double u1 = 1.0 - nextUniform(state);
      const double u2 = nextUniform(state);
      v = p.mean + p.stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
      if (p.clip) v = std::min(std::max(v, p.low), p.high);
    }
    run.values[spec.axes.size() + i] = v;
  }
  return run;
}

std::vector<int64_t> shardIndices(const SweepSpec& spec, const ShardSpec& shard) {
  std::vector<int64_t> out;
  for (int64_t i = shard.k - 1; i < spec.runCount(); i += shard.n) out.push_back(i);
  return out;
}

void setValue(toml::table& table, const std::string& key, const SweepValue& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        setKey(table, key, toml::value<T>(v));
      },
      value);
}

toml::table runTable(const SweepSpec& spec, const SweepRun& run) {
  toml::table t = spec.base;
  const auto keys = spec.paramKeys();
  for (size_t i = 0; i < keys.size(); ++i) setValue(t, keys[i], run.values[i]);
  return t;
}

Scenario runScenarioOf(const SweepSpec& spec, const SweepRun& run) {
  try {
    return parseScenario(runTable(spec, run), spec.base_path);
  } catch (const ScenarioError& e) {
    std::string params;
    const auto keys = spec.paramKeys();
    for (size_t i = 0; i < keys.size(); ++i) {
      if (i) params += ", ";
      params += keys[i] + " = " + formatValue(run.values[i]);
    }
    throw SweepError(spec.source + ": run " + std::to_string(run.index) + " (" + params +
                     "): " + e.what());
  }
}

namespace {

/// A run's scenario read as the run reads it: the scenario and disturbance
/// keys (parseScenario) and the controller's options, without a plant.
void checkRunTable(const toml::table& t, const std::string& base_path) {
  const Scenario s = parseScenario(t, base_path);
  resolveControllerOptions(s);
}

}  // namespace

void validateSweepValues(const SweepSpec& spec) {
  try {
    checkRunTable(spec.base, spec.base_path);
  } catch (const ScenarioError& e) {
    throw SweepError(spec.source + ": base scenario with [set] applied: " + e.what());
  }
  auto check = [&](const std::string& key, const SweepValue& v, int line) {
    toml::table t = spec.base;
    setValue(t, key, v);
    try {
      checkRunTable(t, spec.base_path);
    } catch (const ScenarioError& e) {
      throw SweepError(spec.source + ":" + std::to_string(line) + ": axis '" + key +
                       "' value " + formatValue(v) + " is invalid: " + e.what());
    }
  };
  for (const auto& a : spec.axes) {
    std::set<std::string> tried;  // a list may repeat a value
    for (size_t i = 0; i < a.values.size(); ++i)
      if (tried.insert(formatValue(a.values[i])).second)
        check(a.key, a.values[i], i < a.value_lines.size() ? a.value_lines[i] : a.line);
  }
  for (const auto& p : spec.mc) {
    if (p.dist == Distribution::kUniform || p.clip) {
      check(p.key, p.low, p.line);
      check(p.key, p.high, p.line);
    } else {
      check(p.key, p.mean, p.line);
    }
  }
}

void validateSweepRuns(const SweepSpec& spec, const std::vector<int64_t>& indices) {
  std::vector<int> lines;
  for (const auto& a : spec.axes) lines.push_back(a.line);
  for (const auto& p : spec.mc) lines.push_back(p.line);
  const auto keys = spec.paramKeys();
  for (const int64_t index : indices) {
    const SweepRun run = expandRun(spec, index);
    try {
      checkRunTable(runTable(spec, run), spec.base_path);
    } catch (const ScenarioError& e) {
      std::string params;
      for (size_t i = 0; i < keys.size(); ++i)
        params += fmt::format("{}{} = {} (line {})", i ? ", " : "", keys[i], formatValue(run.values[i]), lines[i]);
      throw SweepError(fmt::format("{}: run {} ({}): {}", spec.source, index, params, e.what()));
    }
  }
}

std::string formatValue(const SweepValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        char buf[64];
        if constexpr (std::is_same_v<T, double>) {
          return fmt::format("{}", v);  // shortest text that reads back as v
        } else if constexpr (std::is_same_v<T, int64_t>) {
          std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
          return buf;
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else {
          return v;
        }
      },
      value);
}

}  // namespace fivelink::harness
