// Sweep files: strict parsing, deterministic expansion of run indices into
// parameters (grid/list axes × Monte Carlo), and per-run seeds.
#include "harness/sweep_spec.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "harness/output_files.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kMaxRuns = 100'000'000;  // keeps index arithmetic far from overflow

int lineOf(const toml::node* node) {
  return node ? static_cast<int>(node->source().begin.line) : 0;
}

std::string at(const std::string& source, const toml::node* node) {
  const int line = lineOf(node);
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

std::string describe(const toml::node& node) {
  std::ostringstream os;
  node.visit([&](const auto& v) { os << v; });
  return os.str();
}

/// Throws for any key of `table` outside `allowed`.
void checkKeys(const toml::table& table, const std::set<std::string>& allowed,
               const std::string& source, const std::string& prefix) {
  for (const auto& [k, v] : table) {
    const std::string key(k.str());
    if (allowed.count(key)) continue;
    std::string list;
    for (const auto& a : allowed) {
      if (!list.empty()) list += ", ";
      list += a;
    }
    throw SweepError(at(source, &v) + ": unknown key '" + prefix + key + "' (allowed: " + list +
                     ")");
  }
}

double number(const toml::table& t, const std::string& key, const std::string& source,
              const std::string& prefix, double lo, double hi) {
  const toml::node* n = t.get(key);
  if (!n) throw SweepError(at(source, &t) + ": missing key '" + prefix + key + "'");
  const auto v = n->value<double>();
  if (!v || !(n->is_floating_point() || n->is_integer()))
    throw SweepError(at(source, n) + ": key '" + prefix + key + "' = " + describe(*n) +
                     " must be a number");
  if (!std::isfinite(*v) || *v < lo || *v > hi)
    throw SweepError(at(source, n) + ": key '" + prefix + key + "' = " + describe(*n) +
                     " is outside [" + formatValue(lo) + ", " + formatValue(hi) + "]");
  return *v;
}

int64_t integer(const toml::table& t, const std::string& key, const std::string& source,
                const std::string& prefix, int64_t lo, int64_t hi) {
  const toml::node* n = t.get(key);
  if (!n) throw SweepError(at(source, &t) + ": missing key '" + prefix + key + "'");
  if (!n->is_integer())
    throw SweepError(at(source, n) + ": key '" + prefix + key + "' = " + describe(*n) +
                     " must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  const int64_t v = *n->value<int64_t>();
  if (v < lo || v > hi)
    throw SweepError(at(source, n) + ": key '" + prefix + key + "' = " + std::to_string(v) +
                     " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::string string(const toml::table& t, const std::string& key, const std::string& source,
                   const std::string& prefix) {
  const toml::node* n = t.get(key);
  if (!n) throw SweepError(at(source, &t) + ": missing key '" + prefix + key + "'");
  if (!n->is_string())
    throw SweepError(at(source, n) + ": key '" + prefix + key + "' = " + describe(*n) +
                     " must be a string");
  return *n->value<std::string>();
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

toml::table parseFile(const std::string& path) {
  const std::string text = readText(path);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw SweepError(path + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": " +
                     std::string(e.description()));
  }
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

SweepAxis parseAxis(const toml::table& t, const std::string& source, size_t i) {
  const std::string prefix = "axis[" + std::to_string(i) + "].";
  checkKeys(t, {"key", "values", "grid"}, source, prefix);
  SweepAxis axis;
  axis.line = lineOf(&t);
  axis.key = string(t, "key", source, prefix);
  checkDottedKey(axis.key, at(source, t.get("key")));
  const toml::node* values = t.get("values");
  const toml::node* grid = t.get("grid");
  if ((values != nullptr) == (grid != nullptr))
    throw SweepError(at(source, &t) + ": axis '" + axis.key +
                     "' needs exactly one of 'values' (a list) or 'grid' {from, to, count}");
  if (values) {
    const auto* arr = values->as_array();
    if (!arr || arr->empty() || arr->size() > 100000)
      throw SweepError(at(source, values) + ": key '" + prefix +
                       "values' must be a list of 1 to 100000 scalars");
    for (const auto& v : *arr) {
      auto s = scalar(v);
      if (!s)
        throw SweepError(at(source, &v) + ": axis '" + axis.key + "' value " + describe(v) +
                         " must be a scalar (number, bool or string)");
      axis.values.push_back(*s);
    }
  } else {
    const auto* g = grid->as_table();
    if (!g)
      throw SweepError(at(source, grid) + ": key '" + prefix +
                       "grid' must be a table {from, to, count}");
    const std::string gp = prefix + "grid.";
    checkKeys(*g, {"from", "to", "count"}, source, gp);
    const double big = std::numeric_limits<double>::max();
    const double from = number(*g, "from", source, gp, -big, big);
    const double to = number(*g, "to", source, gp, -big, big);
    const int64_t count = integer(*g, "count", source, gp, 1, 100000);
    // linspace: v_j = from + (to − from)·j/(count − 1); the last value is `to` exactly.
    for (int64_t j = 0; j < count; ++j) {
      const double v = count == 1 ? from
                       : j == count - 1
                           ? to
                           : from + (to - from) * static_cast<double>(j) /
                                        static_cast<double>(count - 1);
      axis.values.emplace_back(v);
    }
  }
  return axis;
}

MonteCarloParam parseParam(const toml::table& t, const std::string& source, size_t i) {
  const std::string prefix = "montecarlo.param[" + std::to_string(i) + "].";
  MonteCarloParam p;
  p.line = lineOf(&t);
  p.key = string(t, "key", source, prefix);
  checkDottedKey(p.key, at(source, t.get("key")));
  const std::string dist = string(t, "dist", source, prefix);
  const double big = std::numeric_limits<double>::max();
  if (dist == "uniform") {
    checkKeys(t, {"key", "dist", "low", "high"}, source, prefix);
    p.dist = Distribution::kUniform;
    p.low = number(t, "low", source, prefix, -big, big);
    p.high = number(t, "high", source, prefix, -big, big);
    if (!(p.high >= p.low))
      throw SweepError(at(source, t.get("high")) + ": key '" + prefix +
                       "high' must be >= low (" + formatValue(p.low) + ")");
  } else if (dist == "normal") {
    checkKeys(t, {"key", "dist", "mean", "stddev", "low", "high"}, source, prefix);
    p.dist = Distribution::kNormal;
    p.mean = number(t, "mean", source, prefix, -big, big);
    p.stddev = number(t, "stddev", source, prefix, 0.0, big);
    const bool has_low = t.contains("low"), has_high = t.contains("high");
    if (has_low != has_high)
      throw SweepError(at(source, &t) + ": '" + prefix +
                       "': a normal clip needs both 'low' and 'high'");
    if (has_low) {
      p.clip = true;
      p.low = number(t, "low", source, prefix, -big, big);
      p.high = number(t, "high", source, prefix, -big, big);
      if (!(p.high >= p.low))
        throw SweepError(at(source, t.get("high")) + ": key '" + prefix +
                         "high' must be >= low (" + formatValue(p.low) + ")");
    }
  } else {
    throw SweepError(at(source, t.get("dist")) + ": key '" + prefix + "dist' = \"" + dist +
                     "\" is not one of uniform, normal");
  }
  return p;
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
  checkKeys(table, {"base", "name", "seed", "set", "axis", "montecarlo"}, source, "");
  SweepSpec spec;
  spec.source = source;

  spec.name = table.contains("name") ? string(table, "name", source, "")
                                      : fs::path(source).stem().string();
  bool name_ok = !spec.name.empty();
  for (char c : spec.name)
    name_ok = name_ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  if (!name_ok)
    throw SweepError(at(source, table.get("name")) + ": key 'name' = \"" + spec.name +
                     "\" must match [A-Za-z0-9_-]+");
  spec.seed = static_cast<uint64_t>(
      integer(table, "seed", source, "", 0, std::numeric_limits<int64_t>::max()));

  const std::string base = string(table, "base", source, "");
  fs::path base_path(base);
  if (base_path.is_relative()) base_path = fs::path(source).parent_path() / base_path;
  spec.base_path = base_path.lexically_normal().string();
  if (!fs::is_regular_file(spec.base_path))
    throw SweepError(at(source, table.get("base")) + ": key 'base' = \"" + base +
                     "\": no such scenario file " + spec.base_path);
  spec.base = parseFile(spec.base_path);

  if (const toml::node* set = table.get("set")) {
    const auto* t = set->as_table();
    if (!t) throw SweepError(at(source, set) + ": key 'set' must be a table of scenario keys");
    std::vector<std::pair<std::string, const toml::node*>> leaves;
    flatten(*t, "", leaves);
    for (const auto& [key, node] : leaves) {
      checkDottedKey(key, at(source, node));
      setKey(spec.base, key, *node);
      spec.set_keys.push_back(key);
    }
  }

  if (const toml::node* axes = table.get("axis")) {
    const auto* arr = axes->as_array();
    if (!arr || !arr->is_array_of_tables())
      throw SweepError(at(source, axes) + ": key 'axis' must be an array of tables [[axis]]");
    for (size_t i = 0; i < arr->size(); ++i)
      spec.axes.push_back(parseAxis(*arr->get(i)->as_table(), source, i));
  }

  if (const toml::node* mc = table.get("montecarlo")) {
    const auto* t = mc->as_table();
    if (!t) throw SweepError(at(source, mc) + ": key 'montecarlo' must be a table");
    checkKeys(*t, {"count", "param"}, source, "montecarlo.");
    spec.mc_count = integer(*t, "count", source, "montecarlo.", 1, kMaxRuns);
    const toml::node* params = t->get("param");
    const auto* arr = params ? params->as_array() : nullptr;
    if (!arr || !arr->is_array_of_tables() || arr->empty())
      throw SweepError(at(source, params ? params : mc) +
                       ": [montecarlo] needs at least one [[montecarlo.param]] table");
    for (size_t i = 0; i < arr->size(); ++i)
      spec.mc.push_back(parseParam(*arr->get(i)->as_table(), source, i));
  }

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

SweepSpec loadSweep(const std::string& path) { return parseSweep(parseFile(path), path); }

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

void validateSweepValues(const SweepSpec& spec) {
  try {
    parseScenario(spec.base, spec.base_path);
  } catch (const ScenarioError& e) {
    throw SweepError(spec.source + ": base scenario with [set] applied: " + e.what());
  }
  auto check = [&](const std::string& key, const SweepValue& v, int line) {
    toml::table t = spec.base;
    setValue(t, key, v);
    try {
      parseScenario(t, spec.base_path);
    } catch (const ScenarioError& e) {
      throw SweepError(spec.source + ":" + std::to_string(line) + ": axis '" + key +
                       "' value " + formatValue(v) + " is invalid: " + e.what());
    }
  };
  for (const auto& a : spec.axes) {
    std::set<std::string> tried;  // a list may repeat a value
    for (const auto& v : a.values)
      if (tried.insert(formatValue(v)).second) check(a.key, v, a.line);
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

std::string formatValue(const SweepValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        char buf[64];
        if constexpr (std::is_same_v<T, double>) {
          std::snprintf(buf, sizeof buf, "%.17g", v);
          return buf;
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
