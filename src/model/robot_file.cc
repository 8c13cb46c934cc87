#include "model/robot_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "common/data_paths.h"

namespace fivelink::model {
namespace fs = std::filesystem;
namespace {

/// Reads one robot file; every key read is recorded so that unknown keys are reported.
class Reader {
 public:
  Reader(const toml::table& root, std::string path) : root_(root), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(fmt::format("{}:{}: key '{}' {}", path_, lineOf(key), key, what));
  }
  int lineOf(const std::string& key) const {
    const toml::node* n = find(key);
    return n ? static_cast<int>(n->source().begin.line) : 1;
  }
  const toml::node* find(const std::string& key) const {
    return root_.at_path(key).node();
  }
  const toml::node& need(const std::string& key) {
    read_.insert(key);
    const toml::node* n = find(key);
    if (!n) throw std::invalid_argument(fmt::format("{}:1: missing key '{}'", path_, key));
    return *n;
  }
  bool has(const std::string& key) const { return find(key) != nullptr; }

  double number(const std::string& key, double lo, double hi, bool lo_open, const std::string& unit) {
    return checked(key, need(key), lo, hi, lo_open, unit);
  }
  double numberOr(const std::string& key, double fallback, double lo, double hi, bool lo_open,
                  const std::string& unit) {
    return has(key) ? number(key, lo, hi, lo_open, unit) : fallback;
  }
  template <size_t N>
  std::array<double, N> numbers(const std::string& key, double lo, double hi, const std::string& unit) {
    const toml::node& n = need(key);
    const toml::array* a = n.as_array();
    if (!a || a->size() != N) fail(key, fmt::format("must be an array of {} numbers ({})", N, unit));
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) out[i] = checked(fmt::format("{}[{}]", key, i), (*a)[i], lo, hi, false, unit, key);
    return out;
  }
  std::string text(const std::string& key, const std::vector<std::string>& allowed) {
    const toml::node& n = need(key);
    const auto v = n.value<std::string>();
    if (!v) fail(key, "must be a string");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
      fail(key, fmt::format("= \"{}\" is not one of {}", *v, fmt::join(allowed, ", ")));
    return *v;
  }
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& allowed) {
    const toml::array* a = need(key).as_array();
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
  /// Every key present must have been read.
  void finish() const { walk(root_, ""); }

 private:
  double checked(const std::string& key, const toml::node& n, double lo, double hi, bool lo_open,
                 const std::string& unit, const std::string& line_key = "") const {
    const auto v = n.value<double>();
    const std::string range = fmt::format("{}{}, {}] ({})", lo_open ? "(" : "[", lo, hi, unit);
    if (!v) fail(line_key.empty() ? key : line_key, "must be a number in " + range);
    const double x = *v;
    const bool ok = !std::isnan(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
    if (!ok) {
      throw std::invalid_argument(fmt::format("{}:{}: key '{}' = {} is outside {}", path_,
                                              n.source().begin.line, key, x, range));
    }
    return x;
  }
  void walk(const toml::table& t, const std::string& prefix) const {
    for (const auto& [k, v] : t) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (read_.count(key)) continue;
      if (const toml::table* sub = v.as_table()) {
        walk(*sub, key);
        continue;
      }
      throw std::invalid_argument(fmt::format("{}:{}: unknown key '{}' (docs/robots.md lists the keys)", path_,
                                              v.source().begin.line, key));
    }
  }

  const toml::table& root_;
  std::string path_;
  std::set<std::string> read_;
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
    throw std::invalid_argument(fmt::format("{}: robot file not found", path));
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}:{}: {}", path, e.source().begin.line, e.description()));
  }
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

RobotDescription loadRobot(const std::string& name_or_path) { return loadRobotFile(robotFilePath(name_or_path)); }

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
