#include "studies/robustness_map.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "common/data_paths.h"
#include "gait/steps_to_converge.h"
#include "harness/config/key_description.h"
#include "harness/config/toml_reader.h"
#include "harness/output/output_files.h"
#include "harness/output/plot_script.h"
#include "harness/run/runner.h"
#include "harness/sweep/sweep.h"

namespace fivelink::harness {
namespace fs = std::filesystem;

namespace {

std::vector<double> zeta0Of(const nlohmann::json& metrics) {
  std::vector<double> z;
  if (metrics.contains("zeta0") && metrics["zeta0"].is_array())
    for (const auto& v : metrics["zeta0"]) z.push_back(v.is_number() ? v.get<double>() : std::nan(""));
  return z;
}

nlohmann::json toJson(const SweepValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

/// metrics.<dotted> of a run summary (objects only), nullptr if absent.
const nlohmann::json* metricAt(const nlohmann::json& metrics, const std::string& dotted) {
  const nlohmann::json* at = &metrics;
  size_t from = 0;
  while (true) {
    const size_t dot = dotted.find('.', from);
    const std::string part = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
    if (dot == std::string::npos) return at;
    from = dot + 1;
  }
}

bool isMetricPath(const std::string& key) {
  bool ok = !key.empty() && key.front() != '.' && key.back() != '.';
  for (size_t i = 0; ok && i < key.size(); ++i)
    ok = std::isalnum(static_cast<unsigned char>(key[i])) || key[i] == '_' ||
         (key[i] == '.' && key[i + 1] != '.');
  return ok;
}

/// 1-based index of the first limit `metrics` is over (a missing or
/// non-finite value counts as over), 0 if it is within every one.
int firstLimitExceeded(const std::vector<MapLimit>& limits, const nlohmann::json& metrics) {
  for (size_t i = 0; i < limits.size(); ++i) {
    const nlohmann::json* v = metricAt(metrics, limits[i].key);
    const double x = v && v->is_number() ? v->get<double>() : std::nan("");
    if (!(x <= limits[i].max)) return static_cast<int>(i) + 1;
  }
  return 0;
}

/// Every number leaf of [map.limits] as (dotted path, node), in file order
/// (a toml::table iterates by key; the first bound a run is over is named).
/// An unquoted dotted key (foot_lift_mm.left = 2) is a nested table in TOML:
/// its path is the same as the quoted key's.
void collectLimits(const toml::table& t, const std::string& prefix,
                   std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const toml::table* sub = node.as_table()) collectLimits(*sub, key + ".", out);
    else out.emplace_back(key, &node);
  }
}

std::vector<MapLimit> readLimits(const toml::table& map, const std::string& path) {
  std::vector<MapLimit> limits;
  if (!map.contains("limits")) return limits;
  const toml::table* l = map["limits"].as_table();
  if (!l) throw SweepError(path + ": map.limits must be a table of \"metric.path\" = upper bound");
  std::vector<std::pair<std::string, const toml::node*>> entries;
  collectLimits(*l, "", entries);
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto &x = a.second->source().begin, &y = b.second->source().begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });
  for (const auto& [key, n] : entries) {
    const int line = static_cast<int>(n->source().begin.line);
    const std::string at = fmt::format("{}:{}: map.limits.\"{}\"", path, line, key);
    if (!isMetricPath(key))
      throw SweepError(at + " must be a dotted path below the summary's metrics (segments of [A-Za-z0-9_])");
    const auto v = n->value<double>();
    if (!(n->is_floating_point() || n->is_integer()) || !v || !std::isfinite(*v))
      throw SweepError(at + " must be a finite number (the largest value a surviving run may have)");
    limits.push_back({key, *v, line});
  }
  return limits;
}

/// A cell's number from its results.csv text ("" = null).
nlohmann::json number(const std::map<std::string, std::string>& cells, const std::string& col) {
  const auto it = cells.find(col);
  if (it == cells.end() || it->second.empty()) return nullptr;
  return std::stod(it->second);
}

}  // namespace

MapSpec loadMap(const std::string& path) {
  toml::table table;
  try {
    table = readTomlFile(path);
  } catch (const ScenarioError& e) {
    throw SweepError(e.what());
  }
  const toml::table* map = table["map"].as_table();
  if (!map) throw SweepError(path + ": a map file needs a [map] table (metric, title, [map.undisturbed])");
  try {
    TomlReader(*map, path, "map.").only({"metric", "title", "undisturbed", "limits"});
  } catch (const ScenarioError& e) {
    throw SweepError(e.what());
  }
  MapSpec spec;
  const std::string metric = (*map)["metric"].value_or(std::string());
  if (metric == "survival") {
    spec.metric = MapMetric::kSurvival;
  } else if (metric == "steps_to_recover") {
    spec.metric = MapMetric::kStepsToReconverge;
  } else {
    throw SweepError(path + ": map.metric = \"" + metric + "\" must be \"survival\" or \"steps_to_recover\"");
  }
  spec.title = (*map)["title"].value_or(std::string());
  if (const toml::table* u = (*map)["undisturbed"].as_table()) {
    for (const auto& [k, node] : *u) {
      const std::string key(k.str());
      if (auto d = node.value_exact<double>()) spec.undisturbed.emplace_back(key, *d);
      else if (auto i = node.value_exact<int64_t>()) spec.undisturbed.emplace_back(key, *i);
      else if (auto b = node.value_exact<bool>()) spec.undisturbed.emplace_back(key, *b);
      else if (auto s = node.value_exact<std::string>()) spec.undisturbed.emplace_back(key, *s);
      else throw SweepError(path + ": map.undisturbed.\"" + key + "\" must be a scalar");
    }
  }
  spec.limits = readLimits(*map, path);
  table.erase("map");
  spec.sweep = parseSweep(table, path);
  if (spec.sweep.axes.size() != 2 || spec.sweep.mc_count != 0)
    throw SweepError(path + ": a map needs exactly two [[axis]] entries (x, then y) and no [montecarlo]");
  return spec;
}

std::string mapTableHeader() {
  return fmt::format("{:<34} {:>6} {:>9} {:>9} {:>11} {:>8} {:>8}  {}\n", "map", "cells", "survived", "survival",
                     "reconverged", "max rec.", "wall [s]", "map");
}

MapOutcome runMap(const MapSpec& spec, const MapOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const SweepSpec& sw = spec.sweep;
  // The undisturbed run: its fixed point and ζ0 sequence.
  toml::table ut = sw.base;
  for (const auto& [k, v] : spec.undisturbed) setValue(ut, k, v);
  Scenario us;
  try {
    us = parseScenario(ut, sw.base_path);
  } catch (const ScenarioError& e) {
    throw SweepError(sw.source + ": the undisturbed run ([map.undisturbed]): " + e.what());
  }
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult u = runScenario(us, quiet);
  const std::vector<double> zu = zeta0Of(u.metrics);
  const double fixed = u.walk && u.walk->zeta0_converged ? *u.walk->zeta0_converged : std::nan("");
  for (const MapLimit& l : spec.limits) {
    const nlohmann::json* v = metricAt(u.metrics, l.key);
    const std::string at = fmt::format("{}:{}: map.limits.\"{}\"", sw.source, l.line, l.key);
    if (v && v->is_object()) {
      std::vector<std::string> keys;
      for (auto it = v->begin(); it != v->end(); ++it) keys.push_back(it.key());
      throw SweepError(fmt::format("{}: metrics.{} of the undisturbed run is a table; name one of its keys ({})", at,
                                   l.key, fmt::join(keys, ", ")));
    }
    if (!v || !v->is_number())
      throw SweepError(fmt::format("{}: the undisturbed run's summary has no number metrics.{} (e.g. "
                                   "\"min_hip_height\", \"max_abs_torque.l_hip\"; the keys are in its summary.json)",
                                   at, l.key));
  }

  SweepOptions so;
  so.jobs = options.jobs;
  so.progress = options.progress;
  so.replace = true;
  if (!options.out_dir.empty()) so.out_dir = (fs::path(options.out_dir) / sw.name).string();
  so.run = [&](const Scenario& s, const RunOptions& o) {
    RunResult r = runScenario(s, o);
    nlohmann::json rec = nullptr;
    if (r.status == RunStatus::kCompleted && std::isfinite(fixed)) {
      const int k = gait::stepsToReconverge(zeta0Of(r.metrics), zu, fixed, kReconvergeTolerance);
      if (k >= 0) rec = k;
    }
    r.metrics["map"] = {{"steps_to_recover", rec}};
    if (!spec.limits.empty()) {
      const int over = firstLimitExceeded(spec.limits, r.metrics);
      r.metrics["map"]["within_limits"] = over == 0 ? 1 : 0;
      r.metrics["map"]["limit_exceeded"] = over;
    }
    return r;
  };
  const SweepOutcome out = runSweep(sw, so);

  const size_t ny = sw.axes[1].values.size();
  nlohmann::json cells = nlohmann::json::array();
  nlohmann::json points = nlohmann::json::array();  // the cells as a list with their x, y (docs markers)
  for (size_t iy = 0; iy < ny; ++iy) cells.push_back(nlohmann::json::array());
  int survived = 0, reconverged = 0, max_rec = -1;
  for (const ResultRow& row : out.table.rows) {
    const size_t iy = static_cast<size_t>(row.index) % ny;  // index = ix·ny + iy (the last axis fastest)
    const std::string status = row.cells.at("status");
    const nlohmann::json over = spec.limits.empty() ? nlohmann::json(0) : number(row.cells, "map.limit_exceeded");
    const int over_index = over.is_number() ? static_cast<int>(over.get<double>()) : 0;
    const bool ok = status == "completed" && over_index == 0;
    const nlohmann::json rec = number(row.cells, "map.steps_to_recover");
    survived += ok;
    if (ok && rec.is_number()) {  // without limits a count exists only for a completed run
      ++reconverged;
      max_rec = std::max(max_rec, static_cast<int>(rec.get<double>()));
    }
    nlohmann::json c = {{"status", status},
                        {"survived", ok},
                        {"steps", number(row.cells, "steps")},
                        {"steps_to_recover", rec.is_number() ? nlohmann::json(static_cast<int>(rec.get<double>())) : nlohmann::json()},
                        {"fall_category", row.cells.count("fall_category") ? row.cells.at("fall_category") : ""}};
    if (!spec.limits.empty()) {
      c["within_limits"] = over_index == 0;
      c["limit_exceeded"] = over_index > 0 ? spec.limits[static_cast<size_t>(over_index) - 1].key : "";
    }
    // A run that does not survive has no count to draw (without limits its count is null already).
    c["value"] = spec.metric == MapMetric::kSurvival ? nlohmann::json(ok ? 1 : 0)
                 : ok                                 ? c["steps_to_recover"]
                                                      : nlohmann::json();
    nlohmann::json pt = c;
    pt["x"] = toJson(sw.axes[0].values[static_cast<size_t>(row.index) / ny]);
    pt["y"] = toJson(sw.axes[1].values[iy]);
    points.push_back(pt);
    cells[iy].push_back(c);
  }
  auto axisJson = [&sw](const SweepAxis& a) {
    nlohmann::json v = nlohmann::json::array();
    for (const auto& x : a.values) v.push_back(toJson(x));
    // What the key means and its unit, from the key tables (axis labels).
    const KeyDescription d = describeKey(sw.base, a.key);
    return nlohmann::json{{"key", a.key}, {"meaning", d.meaning}, {"unit", d.unit}, {"values", v}};
  };
  nlohmann::json undisturbed_keys = nlohmann::json::object();
  for (const auto& [k, v] : spec.undisturbed) undisturbed_keys[k] = toJson(v);
  const size_t runs = out.table.rows.size();
  MapOutcome m;
  m.map = {{"name", sw.name},
           {"title", spec.title},
           {"metric", spec.metric == MapMetric::kSurvival ? "survival" : "steps_to_recover"},
           {"map_file", sw.source},
           {"base", sw.base_path},
           {"x", axisJson(sw.axes[0])},
           {"y", axisJson(sw.axes[1])},
           {"cells", cells},
           {"points", points},
           {"tolerance", kReconvergeTolerance},
           {"undisturbed", {{"keys", undisturbed_keys},
                            {"status", toString(u.status)},
                            {"steps", u.steps},
                            {"zeta0_fixed", std::isfinite(fixed) ? nlohmann::json(fixed) : nlohmann::json()}}},
           {"runs", runs},
           {"survived", survived},
           {"survival_rate", runs ? static_cast<double>(survived) / static_cast<double>(runs) : 0.0},
           {"reconverged", reconverged},
           {"max_steps_to_recover", max_rec >= 0 ? nlohmann::json(max_rec) : nlohmann::json()},
           {"sweep_dir", so.out_dir}};
  if (!spec.limits.empty()) {
    nlohmann::json limits = nlohmann::json::array();
    for (const MapLimit& l : spec.limits) limits.push_back({{"key", l.key}, {"max", l.max}});
    m.map["limits"] = limits;
  }
  std::string png;
  if (!options.out_dir.empty()) {
    const fs::path json_path = fs::path(options.out_dir) / (sw.name + ".json");
    writeJsonAtomic(json_path.string(), m.map);
    if (options.plot) {
      const fs::path png_path = fs::path(options.out_dir) / (sw.name + ".png");
      const int rc = runPlotScript(json_path, true, common::dataPath("scripts/plot_map.py"),
                                           {png_path.string()});
      if (rc == 0) png = png_path.string();
    }
  }
  m.png = png;
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.text = fmt::format("{:<34} {:>6} {:>9} {:>9.3f} {:>11} {:>8} {:>8.1f}  {}\n", sw.name, runs, survived,
                       m.map["survival_rate"].get<double>(), reconverged,
                       max_rec >= 0 ? std::to_string(max_rec) : std::string("-"), m.wall_s,
                       png.empty() ? std::string("(no png)") : png);
  return m;
}

}  // namespace fivelink::harness
