#include "model/robot_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include "common/data_paths.h"
#include "common/file_text_cache.h"
#include "config/toml_reader.h"

namespace fivelink::model {
namespace fs = std::filesystem;
namespace {

/// The robot-file view of the strict reader (config/toml_reader.h): keys are
/// dotted from the file's root ("torso.mass"), each table read by its own
/// TomlReader, so an unknown key anywhere names its line and the nearest
/// known key.
class Reader {
 public:
  Reader(const toml::table& root, std::string path) : path_(std::move(path)) {
    tables_.emplace("", config::TomlReader(root, path_)).first->second.only(keysOf(""));
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) {
    throw config::ConfigError(fmt::format("{} {}", tableOf(key).where(leafOf(key)), what));
  }
  bool has(const std::string& key) { return tableOf(key).has(leafOf(key)); }

  double number(const std::string& key, double lo, double hi, bool lo_open, const std::string& unit) {
    config::TomlReader& t = tableOf(key);
    t.require(leafOf(key));
    const toml::node& n = *t.node(leafOf(key));
    const auto v = n.value<double>();
    if (!n.is_number() || !v) fail(key, "must be a number in " + range(lo, hi, lo_open, unit));
    // Not TomlReader::number: a robot file may write inf (torque_limit = inf).
    if (std::isnan(*v) || !(lo_open ? *v > lo : *v >= lo) || *v > hi)
      fail(key, fmt::format("= {} is outside {}", *v, range(lo, hi, lo_open, unit)));
    return *v;
  }
  double numberOr(const std::string& key, double fallback, double lo, double hi, bool lo_open,
                  const std::string& unit) {
    if (has(key)) return number(key, lo, hi, lo_open, unit);
    tableOf(key).take(leafOf(key));
    return fallback;
  }
  template <size_t N>
  std::array<double, N> numbers(const std::string& key, double lo, double hi, const std::string& unit) {
    config::TomlReader& t = tableOf(key);
    t.require(leafOf(key));
    const toml::array* a = t.node(leafOf(key))->as_array();
    if (!a || a->size() != N) fail(key, fmt::format("must be an array of {} numbers ({})", N, unit));
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) {
      const auto v = (*a)[i].value<double>();
      if (!v) fail(key, fmt::format("[{}] must be a number in {}", i, range(lo, hi, false, unit)));
      if (std::isnan(*v) || *v < lo || *v > hi)
        throw config::ConfigError(fmt::format("{}:{}: key '{}[{}]' = {} is outside {}", path_,
                                              (*a)[i].source().begin.line, key, i, *v, range(lo, hi, false, unit)));
      out[i] = *v;
    }
    return out;
  }
  std::string text(const std::string& key, const std::vector<std::string>& allowed) {
    config::TomlReader& t = tableOf(key);
    t.require(leafOf(key));
    const auto v = t.node(leafOf(key))->value_exact<std::string>();
    if (!v) fail(key, "must be a string");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
      fail(key, fmt::format("= \"{}\" is not one of {}", *v, fmt::join(allowed, ", ")));
    return *v;
  }
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& allowed) {
    config::TomlReader& t = tableOf(key);
    t.require(leafOf(key));
    const toml::array* a = t.node(leafOf(key))->as_array();
    if (!a || a->empty()) fail(key, fmt::format("must be a non-empty array of strings ({})", fmt::join(allowed, ", ")));
    std::vector<std::string> out;
    for (const auto& e : *a) {
      const auto v = e.value<std::string>();
      if (!v || std::find(allowed.begin(), allowed.end(), *v) == allowed.end() ||
          std::find(out.begin(), out.end(), *v) != out.end())
        fail(key, fmt::format("must list distinct names of {}", fmt::join(allowed, ", ")));
      out.push_back(*v);
    }
    return out;
  }
  /// Every key present must have been read: the deepest tables first, so a
  /// typo names its full dotted key.
  void finish() const {
    for (auto it = tables_.rbegin(); it != tables_.rend(); ++it) it->second.finish();
  }

 private:
  static std::string parentOf(const std::string& key) {
    const auto dot = key.rfind('.');
    return dot == std::string::npos ? "" : key.substr(0, dot);
  }
  static std::string leafOf(const std::string& key) {
    const auto dot = key.rfind('.');
    return dot == std::string::npos ? key : key.substr(dot + 1);
  }
  static std::string range(double lo, double hi, bool lo_open, const std::string& unit) {
    return fmt::format("{}{}, {}] ({})", lo_open ? "(" : "[", lo, hi, unit);
  }
  /// Every key a table of a robot file may hold (docs/robots.md), checked
  /// before any is read: a misspelt key is named as unknown, with the
  /// nearest of these, not as the key it was meant to be missing.
  static std::vector<std::string> keysOf(const std::string& table) {
    static const std::map<std::string, std::vector<std::string>> keys{
        {"", {"format", "name", "description", "gravity", "torso", "thigh", "shank", "foot", "actuators", "contact"}},
        {"torso", {"mass", "length", "inertia", "com", "com_from", "capsule_radius"}},
        {"thigh", {"mass", "length", "inertia", "com", "com_from", "capsule_radius"}},
        {"shank", {"mass", "length", "inertia", "com", "com_from", "capsule_radius", "capsule_end"}},
        {"foot", {"type", "radius", "mass", "heel", "toe", "com", "inertia"}},
        {"actuators", {"joints", "torque_limit", "armature"}},
        {"contact", {"friction", "rigid", "soft"}},
        {"contact.rigid", {"solref", "solimp", "timestep"}},
        {"contact.soft", {"solref", "solimp", "timestep"}}};
    return keys.at(table);
  }
  /// The reader of the table holding `key`, created on first use from its parent's.
  config::TomlReader& tableOf(const std::string& key) {
    const std::string table = parentOf(key);
    auto it = tables_.find(table);
    if (it != tables_.end()) return it->second;
    config::TomlReader sub = tableOf(table).sub(leafOf(table));
    sub.only(keysOf(table));
    return tables_.emplace(table, std::move(sub)).first->second;
  }

  std::string path_;
  std::map<std::string, config::TomlReader> tables_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Reads [link]: mass, length, inertia, com + com_from, capsule_radius.
/// `ends` = {lower end name, upper end name}; the COM is returned from `ends[0]`.
LinkParams readLink(Reader& r, const std::string& link, const std::vector<std::string>& ends,
                    double* radius) {
  LinkParams p;
  p.mass = r.number(link + ".mass", 0.0, 1e3, true, "kg");
  p.length = r.number(link + ".length", 0.0, 10.0, true, "m");
  p.inertia = r.number(link + ".inertia", 0.0, 1e3, true, "kg m^2 about the COM");
  const double com = r.number(link + ".com", 0.0, p.length, false, "m, at most the link's length");
  const std::string from = r.text(link + ".com_from", ends);
  p.com = from == ends[0] ? com : p.length - com;
  *radius = r.number(link + ".capsule_radius", 0.0, 0.5, true, "m");
  return p;
}

RobotDescription robotFromTable(const toml::table& root, const std::string& path);

}  // namespace

bool RobotDescription::anklesActuated() const {
  return std::find(actuated.begin(), actuated.end(), "ankle") != actuated.end();
}

const ContactSpec& RobotDescription::contact(const std::string& family) const {
  if (family == "rigid") return rigid;
  if (family == "soft") return soft;
  throw std::invalid_argument(fmt::format("unknown contact model '{}' (allowed: rigid, soft)", family));
}

RobotDescription loadRobotFile(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw config::ConfigError(fmt::format("{}: robot file not found", path));
  return robotFromTable(config::readTomlFile(path), path);
}

RobotDescription parseRobotText(std::string_view text, const std::string& source) {
  return robotFromTable(config::parseTomlText(text, source), source);
}

namespace {

RobotDescription robotFromTable(const toml::table& root, const std::string& path) {
  Reader r(root, path);
  RobotDescription d;
  d.path = path;
  r.number("format", 1, 1, false, "format version");
  PhysicalParams& p = d.params;
  p.name = r.text("name", {});
  if (p.name.empty() || p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
    r.fail("name", "must match [a-z0-9_-]+");
  d.description = r.has("description") ? r.text("description", {}) : std::string();
  p.gravity = r.numberOr("gravity", 9.81, 0.0, 100.0, true, "m/s^2");
  p.torso = readLink(r, "torso", {"hip"}, &d.torso_radius);
  const LinkParams thigh = readLink(r, "thigh", {"knee", "hip"}, &d.thigh_radius);
  const LinkParams shank = readLink(r, "shank", {"ankle", "knee"}, &d.shank_radius);
  p.leg = {LegParams{thigh, shank}, LegParams{thigh, shank}};
  d.shank_capsule_end = r.numberOr("shank.capsule_end", shank.length, 0.0, shank.length, true,
                                   "m below the knee, at most the shank's length");

  FootSpec& f = d.foot;
  f.type = r.text("foot.type", {"point", "flat"}) == "flat" ? FootType::kFlat : FootType::kPoint;
  f.radius = r.number("foot.radius", 0.0, 0.1, true, "m");
  if (f.type == FootType::kFlat) {
    f.mass = r.number("foot.mass", 0.0, 1e2, true, "kg");
    f.heel = r.number("foot.heel", -1.0, 0.0, false, "m ahead of the ankle");
    f.toe = r.number("foot.toe", 0.0, 1.0, true, "m ahead of the ankle");
    f.com = r.number("foot.com", f.heel, f.toe, false, "m ahead of the ankle, between heel and toe");
    f.inertia = r.numbers<3>("foot.inertia", 1e-12, 1e2, "kg m^2 about the COM");
  }
  d.actuated = r.texts("actuators.joints", {"hip", "knee", "ankle"});
  for (const char* j : {"hip", "knee"})
    if (std::find(d.actuated.begin(), d.actuated.end(), j) == d.actuated.end())
      r.fail("actuators.joints", "must contain hip and knee (the law needs four joint torques)");
  if (d.anklesActuated() && f.type != FootType::kFlat)
    r.fail("actuators.joints", "lists ankle, which needs foot.type = \"flat\"");
  if (!d.anklesActuated() && f.type == FootType::kFlat)
    r.fail("actuators.joints", "must list ankle with foot.type = \"flat\" (the foot joint is a motor)");
  d.torque_limit = r.numberOr("actuators.torque_limit", kInf, 0.0, kInf, true, "N m, inf = none");
  d.armature = r.numberOr("actuators.armature", 0.0, 0.0, 1e2, false, "kg m^2");
  if (d.armature != 0.0)
    r.fail("actuators.armature", fmt::format("= {} is not supported yet: the analytic model has no rotor inertia (use 0)", d.armature));
  d.friction = r.numbers<3>("contact.friction", 0.0, 10.0, "sliding, torsional, rolling");
  if (d.friction[0] < 1e-3) r.fail("contact.friction", "[0] (sliding mu) must be >= 0.001");
  for (const char* fam : {"rigid", "soft"}) {
    ContactSpec& c = fam[0] == 'r' ? d.rigid : d.soft;
    const std::string k = fmt::format("contact.{}.", fam);
    c.solref = r.numbers<2>(k + "solref", -1e9, -1e-9, "direct (-k 1/s^2, -b 1/s), both negative");
    c.solimp = r.numbers<5>(k + "solimp", 0.0, 10.0, "dmin, dmax, width, midpoint, power");
    if (c.solimp[0] <= 0 || c.solimp[0] >= 1 || c.solimp[1] <= 0 || c.solimp[1] >= 1)
      r.fail(k + "solimp", "dmin and dmax must be in (0, 1)");
    c.timestep = r.number(k + "timestep", 1e-5, 5e-3, false, "s");
  }
  r.finish();
  p.validate();
  return d;
}

}  // namespace

std::string robotFilePath(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".toml");
  if (is_path) return name_or_path;
  const fs::path file = common::dataPath("models/robots/" + name_or_path + ".toml");
  if (!fs::is_regular_file(file)) {
    throw std::invalid_argument(fmt::format("unknown robot '{}' (allowed: {}, or a path to a robot .toml file)",
                                            name_or_path, fmt::join(robotNames(), ", ")));
  }
  return file.string();
}

std::shared_ptr<const RobotDescription> loadRobotShared(const std::string& name_or_path) {
  // Read and checked once per process per file text: every run of a sweep
  // reads the same robot files, and the TOML parse was most of a run's set-up.
  // An edited file is read again; a bad file is never kept.
  static auto* cache = new common::FileTextCache<std::shared_ptr<const RobotDescription>>();  // lives until exit
  return cache->get(robotFilePath(name_or_path), [](const std::string& path) {
    return std::make_shared<const RobotDescription>(loadRobotFile(path));
  });
}

RobotDescription loadRobot(const std::string& name_or_path) { return *loadRobotShared(name_or_path); }

std::vector<std::string> robotNames() {
  std::vector<std::string> out;
  const fs::path dir = common::dataPath("models/robots");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".toml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fivelink::model
