#include "studies/catalog.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/toml_files.h"
#include "controllers/controller_registry.h"
#include "harness/config/disturbance_spec.h"
#include "harness/config/scenario.h"
#include "harness/metrics/observer_registry.h"
#include "model/robot_file.h"
#include "studies/robustness_map.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

/// `text` on one line: line breaks become spaces.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

/// A kind's one line: its registered summary, or the start of its docs
/// paragraph, up to the first '(', ':' or ';'.
std::string disturbanceSummary(const DisturbanceKind& k) {
  if (!k.summary.empty()) return oneLine(k.summary);
  std::string s = k.meaning.substr(0, k.meaning.find_first_of("(:;"));
  while (!s.empty() && (s.back() == ' ' || s.back() == ',')) s.pop_back();
  return oneLine(s);
}

/// The .toml files directly in `dir`, sorted; none when it is not a folder.
std::vector<fs::path> tomlFiles(const fs::path& dir) {
  return fs::is_directory(dir) ? common::tomlFilesIn(dir) : std::vector<fs::path>{};
}

std::vector<CatalogEntry> robots() {
  std::vector<CatalogEntry> out;
  for (const std::string& name : model::robotNames()) {
    CatalogEntry e;
    e.name = name;
    try {
      e.source = model::robotFilePath(name);
      e.summary = oneLine(model::loadRobotFile(e.source).description);
    } catch (const std::exception& err) {
      e.problem = oneLine(err.what());
    }
    out.push_back(std::move(e));
  }
  return out;
}

/// One row per entry of a self-registering registry (controller types,
/// observers): a map from name to a type with builtin, source_file and summary.
template <class Registry>
std::vector<CatalogEntry> registeredEntries(const Registry& registry) {
  std::vector<CatalogEntry> out;
  for (const auto& [name, type] : registry) {
    CatalogEntry e;
    e.name = name;
    e.builtin = type.builtin;
    e.source = fmt::format("{} ({})", type.builtin ? "built-in" : "user", type.source_file);
    e.summary = oneLine(type.summary);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<CatalogEntry> controllerEntries() { return registeredEntries(controllers::controllerRegistry()); }

std::vector<CatalogEntry> observerEntries() { return registeredEntries(observerRegistry()); }

/// "control, step, touchdown": the samples an observer subscribes to.
std::string samplesText(unsigned samples) {
  std::vector<std::string> parts;
  if (samples & kControlSamples) parts.push_back("control");
  if (samples & kStepSamples) parts.push_back("step");
  if (samples & kTouchdownEvents) parts.push_back("touchdown");
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::vector<CatalogEntry> disturbanceKindEntries() {
  std::vector<CatalogEntry> out;
  for (const DisturbanceKind& k : disturbanceKinds()) {
    CatalogEntry e;
    e.name = k.kind;
    e.builtin = k.builtin;
    e.source = k.builtin ? "built-in" : fmt::format("user ({})", k.source_file);
    e.summary = fmt::format("{}: {}", k.family, disturbanceSummary(k));
    out.push_back(std::move(e));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

std::vector<CatalogEntry> scenarios() {
  std::vector<CatalogEntry> out;
  for (const fs::path& f : tomlFiles(common::dataPath("scenarios"))) {
    CatalogEntry e;
    e.name = f.stem().string();
    e.source = f.string();
    try {
      const Scenario s = loadScenario(f.string());
      e.name = s.name;
      e.summary = oneLine(s.description);
      e.suite = s.suite;
    } catch (const std::exception& err) {
      e.problem = oneLine(err.what());
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<CatalogEntry> maps() {
  std::vector<CatalogEntry> out;
  for (const fs::path& f : tomlFiles(common::dataPath("scenarios/suite_maps"))) {
    CatalogEntry e;
    e.name = f.stem().string();
    e.source = f.string();
    try {
      const MapSpec m = loadMap(f.string());
      e.name = m.sweep.name;
      e.summary = oneLine(m.title);
    } catch (const std::exception& err) {
      e.problem = oneLine(err.what());
    }
    out.push_back(std::move(e));
  }
  CatalogEntry domain;
  domain.name = "poincare_domain";
  domain.source = "built-in (fivelink map --domain)";
  domain.summary = "the Poincaré domain of the committed gait against the engine, on three grounds";
  out.push_back(std::move(domain));
  return out;
}

std::string markdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

const std::vector<std::string>& catalogKindNames() {
  static const std::vector<std::string> names = {"robots", "controllers", "disturbances", "scenarios", "maps",
                                                 "observers"};
  return names;
}

std::optional<CatalogKind> catalogKindOf(const std::string& name) {
  static const CatalogKind kinds[] = {CatalogKind::kRobots, CatalogKind::kControllers, CatalogKind::kDisturbances,
                                      CatalogKind::kScenarios, CatalogKind::kMaps, CatalogKind::kObservers};
  const auto& names = catalogKindNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return kinds[i];
  return std::nullopt;
}

std::vector<CatalogEntry> catalogEntries(CatalogKind kind) {
  switch (kind) {
    case CatalogKind::kRobots: return robots();
    case CatalogKind::kControllers: return controllerEntries();
    case CatalogKind::kDisturbances: return disturbanceKindEntries();
    case CatalogKind::kScenarios: return scenarios();
    case CatalogKind::kMaps: return maps();
    case CatalogKind::kObservers: return observerEntries();
  }
  return {};
}

nlohmann::ordered_json catalogJson(const std::vector<CatalogEntry>& entries) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const CatalogEntry& e : entries) {
    nlohmann::ordered_json j;
    j["name"] = e.name;
    j["source"] = e.source;
    j["builtin"] = e.builtin;
    j["summary"] = e.summary;
    if (e.suite) j["suite"] = *e.suite;
    if (!e.problem.empty()) j["problem"] = e.problem;
    out.push_back(std::move(j));
  }
  return out;
}

std::string catalogMarkdown(CatalogKind kind) {
  std::string md;
  switch (kind) {
    case CatalogKind::kRobots:
      // By name and file name only: the page must not depend on where the data root is.
      md = "| robot | file | description |\n| --- | --- | --- |\n";
      for (const CatalogEntry& e : robots())
        md += fmt::format("| `{}` | `models/robots/{}.toml` | {} |\n", e.name, e.name,
                          markdownCell(e.problem.empty() ? e.summary : "does not load: " + e.problem));
      return md;
    case CatalogKind::kControllers:
      md = "| `controller.type` | registered in | summary |\n| --- | --- | --- |\n";
      for (const CatalogEntry& e : controllerEntries())
        if (e.builtin)
          md += fmt::format("| `{}` | `controllers/{}` | {} |\n", e.name,
                            controllers::findControllerType(e.name)->source_file, markdownCell(e.summary));
      return md;
    case CatalogKind::kDisturbances:
      md = "| `kind` | family: what it does |\n| --- | --- |\n";
      for (const CatalogEntry& e : disturbanceKindEntries())
        if (e.builtin) md += fmt::format("| `{}` | {} |\n", e.name, markdownCell(e.summary));
      return md;
    case CatalogKind::kObservers:
      md = "| summary.json block | registered in | samples | summary |\n| --- | --- | --- | --- |\n";
      for (const CatalogEntry& e : observerEntries())
        if (e.builtin) {
          const ObserverType& t = observerRegistry().at(e.name);
          md += fmt::format("| `metrics.{}` | `src/harness/metrics/{}` | {} | {} |\n", e.name, t.source_file,
                            samplesText(t.samples), markdownCell(e.summary));
        }
      return md;
    case CatalogKind::kScenarios:
    case CatalogKind::kMaps:
      break;
  }
  throw std::invalid_argument("only robots, controllers, disturbances and observers have a generated docs list");
}

std::string withGeneratedBlocks(const std::string& text, const std::string& file) {
  const std::string begin_mark = "<!-- generated: ";
  std::string out;
  size_t pos = 0;
  while (true) {
    const size_t begin = text.find(begin_mark, pos);
    if (begin == std::string::npos) break;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + begin, '\n'));
    const size_t name_end = text.find_first_of(" \n", begin + begin_mark.size());
    const std::string kind_name = text.substr(begin + begin_mark.size(), name_end - begin - begin_mark.size());
    const std::optional<CatalogKind> kind = catalogKindOf(kind_name);
    if (!kind || *kind == CatalogKind::kScenarios || *kind == CatalogKind::kMaps)
      throw std::invalid_argument(fmt::format("{}:{}: generated block '{}' is not one of: robots, controllers, "
                                              "disturbances, observers", file, line, kind_name));
    const size_t header_end = text.find('\n', begin);
    const std::string end_mark = "<!-- end generated: " + kind_name + " -->";
    const size_t end = header_end == std::string::npos ? std::string::npos : text.find(end_mark, header_end);
    if (end == std::string::npos)
      throw std::invalid_argument(fmt::format("{}:{}: generated block '{}' has no line '{}'", file, line,
                                              kind_name, end_mark));
    out += text.substr(pos, header_end + 1 - pos);
    out += catalogMarkdown(*kind);
    pos = end;
  }
  return out + text.substr(pos);
}

const std::vector<std::string>& filesWithGeneratedBlocks() {
  static const std::vector<std::string> files = {"docs/robots.md", "docs/extending.md", "python/README.md"};
  return files;
}

}  // namespace fivelink::harness
