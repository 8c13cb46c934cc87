// The scenario key table itself: one entry per key, in file order.
#include "harness/config/scenario_keys.h"

// The entries use designated initializers; the fields not named keep their
// member defaults on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include <array>
#include <cstdio>
#include <mutex>
#include <set>
#include <cmath>
#include <filesystem>
#include <regex>

#include <fmt/format.h>

#include "harness/config/controller_options.h"
#include "harness/config/file_paths.h"
#include "model/robot_file.h"

namespace fivelink::harness {
namespace {
namespace fs = std::filesystem;

constexpr double kScaleLo = 0.2, kScaleHi = 5.0;  // factors (1 + E)
const char* kFactor = "(factor 1+E)";
const std::array<const char*, 5> kLinks{"torso", "left_thigh", "left_shank", "right_thigh",
                                        "right_shank"};

bool isScenarioName(const std::string& name) {
  static const std::regex kName("[A-Za-z0-9_-]+");
  return std::regex_match(name, kName);
}

template <class T>
const T* as(const KeyRead& r) {
  return std::get_if<T>(&r.value);
}

/// `field` is a generic lambda returning a reference into a Scenario (const or not).
template <class T, class Field>
ScenarioKey bound(ScenarioKey k, Field field) {
  k.store = [field](Scenario& s, const KeyRead& r) {
    if (const T* v = as<T>(r)) field(s) = *v;
  };
  k.resolved = [field](const Scenario& s) -> ScenarioValue { return field(s); };
  return k;
}

template <class Field>
ScenarioKey number(std::string key, double fallback, double lo, double hi, std::string unit,
                   std::string meaning, Field field, bool lo_open = false) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kNumber, .unit = std::move(unit),
                .lo = lo, .hi = hi, .lo_open = lo_open, .fallback = fallback,
                .meaning = std::move(meaning)}};
  return bound<double>(std::move(k), field);
}

template <class Field>
ScenarioKey integer(std::string key, int64_t fallback, int64_t lo, int64_t hi, std::string meaning,
                    Field field) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kInteger, .lo = double(lo), .hi = double(hi),
                .fallback = fallback, .meaning = std::move(meaning)}};
  k.store = [field](Scenario& s, const KeyRead& r) { field(s) = static_cast<int>(std::get<int64_t>(r.value)); };
  k.resolved = [field](const Scenario& s) -> ScenarioValue { return int64_t{field(s)}; };
  return k;
}

template <class Field>
ScenarioKey boolean(std::string key, bool fallback, std::string meaning, Field field) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kBool, .fallback = fallback,
                .meaning = std::move(meaning)}};
  return bound<bool>(std::move(k), field);
}

template <class Field>
ScenarioKey text(std::string key, config::KeyValue fallback, std::vector<std::string> allowed,
                 std::string meaning, Field field) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kString, .allowed = std::move(allowed),
                .fallback = std::move(fallback), .meaning = std::move(meaning)}};
  return bound<std::string>(std::move(k), field);
}

/// An optional number: absent = not set (the MJCF's value is used).
template <class Field>
ScenarioKey optionalNumber(std::string key, double lo, double hi, std::string unit,
                           std::string default_doc, std::string meaning, Field field) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kNumber, .unit = std::move(unit), .lo = lo,
                .hi = hi, .default_doc = std::move(default_doc), .meaning = std::move(meaning)}};
  k.store = [field](Scenario& s, const KeyRead& r) {
    if (const double* v = as<double>(r)) field(s) = *v;
  };
  k.resolved = [field](const Scenario& s) -> ScenarioValue {
    if (field(s)) return *field(s);
    return {};
  };
  return k;
}

ScenarioKey vector5(std::string key, std::vector<double> fallback, double lo, double hi,
                    std::string unit, std::string default_doc, std::string meaning,
                    model::Vec5 InitialSpec::*member, std::string InitialSpec::*where) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kNumberList, .unit = std::move(unit), .lo = lo,
                .hi = hi, .count = 5, .fallback = std::move(fallback), .default_doc = std::move(default_doc),
                .meaning = std::move(meaning)}};
  k.store = [member, where](Scenario& s, const KeyRead& r) {
    const auto& v = std::get<std::vector<double>>(r.value);
    for (int i = 0; i < 5; ++i) (s.initial.*member)(i) = v[i];
    s.initial.*where = r.given ? r.where : std::string();
  };
  // Written only when the file sets it: a controller that starts from its
  // own state refuses a given value, so the resolved file holds the start
  // state only where the run used it (and a default start stays the default).
  k.resolved = [member, where](const Scenario& s) -> ScenarioValue {
    if ((s.initial.*where).empty()) return {};
    std::vector<double> v(5);
    for (int i = 0; i < 5; ++i) v[i] = (s.initial.*member)(i);
    return v;
  };
  return k;
}

double& scaleField(model::LinkScale& s, const std::string& f) {
  if (f == "mass") return s.mass;
  if (f == "inertia") return s.inertia;
  if (f == "com") return s.com;
  return s.length;
}

/// <field> (every link, multiplied in) and <link>_<field> factor keys.
void addFactors(std::vector<ScenarioKey>& keys, const std::string& prefix, bool with_length,
                model::Mismatch& (*of)(Scenario&), const std::string& meaning) {
  std::vector<std::string> fields{"mass", "inertia", "com"};
  if (with_length) fields.push_back("length");
  const std::string family = fmt::format("`{0}.<field>`, `{0}.<link>_<field>`",
                                         prefix.substr(prefix.find('.') + 1));
  const std::string doc = fmt::format("{}; field = {}; link = {} (the two multiply)", meaning,
                                      fmt::join(fields, ", "), fmt::join(kLinks, ", "));
  bool first = true;
  for (const std::string& f : fields) {
    ScenarioKey all{config::KeySpec{.key = prefix + "." + f, .type = KeyType::kNumber, .unit = kFactor, .lo = kScaleLo,
                    .hi = kScaleHi, .fallback = 1.0, .meaning = doc}};
    all.doc_key = first ? family : "-";
    first = false;
    all.store = [of, f](Scenario& s, const KeyRead& r) {
      for (int k = 0; k < 5; ++k) scaleField(of(s).link(k), f) *= std::get<double>(r.value);
    };
    all.resolved = [](const Scenario&) -> ScenarioValue { return {}; };  // folded into the link keys
    keys.push_back(std::move(all));
  }
  for (const std::string& f : fields) {
    for (int link = 0; link < 5; ++link) {
      ScenarioKey k{config::KeySpec{.key = prefix + "." + kLinks[link] + "_" + f, .type = KeyType::kNumber, .unit = kFactor,
                    .lo = kScaleLo, .hi = kScaleHi, .fallback = 1.0, .meaning = doc}};
      k.doc_key = "-";
      k.store = [of, f, link](Scenario& s, const KeyRead& r) {
        scaleField(of(s).link(link), f) *= std::get<double>(r.value);
      };
      k.resolved = [of, f, link](const Scenario& s) -> ScenarioValue {
        return scaleField(of(const_cast<Scenario&>(s)).link(link), f);
      };
      keys.push_back(std::move(k));
    }
  }
}

model::Mismatch& plantScale(Scenario& s) { return s.plant.scale; }
model::Mismatch& controllerMismatch(Scenario& s) { return s.controller.mismatch; }

/// A [plant.hunt_crossley] constant: only written when the contact is hunt_crossley.
template <class Field>
ScenarioKey huntCrossley(std::string leaf, double fallback, double lo, double hi, std::string unit,
                         std::string meaning, Field field, bool lo_open = false) {
  ScenarioKey k = number("plant.hunt_crossley." + leaf, fallback, lo, hi, std::move(unit), std::move(meaning),
                         field, lo_open);
  k.resolved = [field](const Scenario& s) -> ScenarioValue {
    if (s.plant.contact != "hunt_crossley") return {};
    return field(s);
  };
  return k;
}

/// A path key: the written value is looked up by the rule of file_paths.h.
ScenarioKey path(std::string key, std::string default_doc, std::string meaning, std::string what,
                 std::string& (*field)(Scenario&)) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kPath, .default_doc = std::move(default_doc),
                .meaning = std::move(meaning)}};
  k.store = [field, what](Scenario& s, const KeyRead& r) {
    const std::string* written = as<std::string>(r);
    if (!written || written->empty()) return;
    const FileLookup f = findFile(*written, r.source);
    if (!f.found())
      throw ScenarioError(fmt::format("{}: {} '{}' does not exist (tried {})", r.where, what, *written,
                                      f.triedList()));
    field(s) = f.path;
  };
  k.resolved = [field](const Scenario& s) -> ScenarioValue {
    const std::string& v = field(const_cast<Scenario&>(s));
    if (v.empty()) return {};
    return v;
  };
  return k;
}

/// A deprecated name of a robot key: its value goes to `field`, with one
/// deprecation line per key and process on stderr.
ScenarioKey robotAlias(std::string key, std::string replacement) {
  ScenarioKey k{config::KeySpec{.key = key, .type = KeyType::kString, .default_doc = "-",
                .meaning = fmt::format("deprecated name of `{}`", replacement)}};
  k.doc_key = "-";
  k.store = [key, replacement](Scenario& s, const KeyRead& r) {
    const std::string* v = as<std::string>(r);
    if (!v) return;
    static std::mutex mutex;
    static std::set<std::string> warned;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (warned.insert(key).second)
        std::fprintf(stderr, "%s: deprecated, use '%s' (same values)\n", r.where.c_str(), replacement.c_str());
    }
    s.alias_values[replacement] = {r.where, *v};  // resolved by the key that follows
  };
  k.resolved = [](const Scenario&) -> ScenarioValue { return {}; };
  return k;
}

/// A robot key: a name under models/robots/ or a path (file_paths.h rule),
/// resolved to the name or the absolute path; the robot file must load.
/// Without a value: the alias's value, else `fallback_field` (if given), else "dehghani".
ScenarioKey robotKey(std::string key, std::string default_doc, std::string meaning,
                     std::string& (*field)(Scenario&), std::string& (*fallback_field)(Scenario&),
                     ReadRobot& (*read)(Scenario&), ReadRobot& (*fallback_read)(Scenario&)) {
  ScenarioKey k{config::KeySpec{.key = std::move(key), .type = KeyType::kString, .default_doc = std::move(default_doc),
                .meaning = std::move(meaning)}};
  const std::string name = k.key;
  k.store = [field, fallback_field, read, fallback_read, name](Scenario& s, const KeyRead& r) {
    std::string& out = field(s);
    std::string where = r.where, written;
    if (auto a = s.alias_values.find(name); a != s.alias_values.end()) {
      where = a->second.first;
      written = a->second.second;
      if (r.given) throw ScenarioError(fmt::format("{}: give either this key or its deprecated alias at {}",
                                                   r.where, where));
    }
    if (const std::string* v = as<std::string>(r)) written = *v;
    if (written.empty() && fallback_field) {
      out = fallback_field(s);
      read(s) = fallback_read(s);  // the same file, read once
      return;
    }
    if (written.empty()) written = "dehghani";
    const bool is_path = written.find('/') != std::string::npos ||
                         (written.size() > 5 && written.compare(written.size() - 5, 5, ".toml") == 0);
    if (is_path) {
      const FileLookup f = findFile(written, r.source);
      if (!f.found())
        throw ScenarioError(fmt::format("{}: robot file '{}' does not exist (tried {})", where, written,
                                        f.triedList()));
      written = f.path;
    }
    try {
      read(s) = ReadRobot{.name_or_path = written, .file = model::loadRobotShared(written)};
    } catch (const std::exception& e) {
      throw ScenarioError(fmt::format("{}: {}", where, e.what()));
    }
    out = written;
  };
  k.resolved = [field](const Scenario& s) -> ScenarioValue { return field(const_cast<Scenario&>(s)); };
  return k;
}

std::vector<ScenarioKey> buildKeys() {
  std::vector<ScenarioKey> keys;
  auto add = [&](ScenarioKey k) { keys.push_back(std::move(k)); };
  const engine::HuntCrossleyParams hc;

  // ---- top level
  {
    ScenarioKey k = text("name", {}, {}, "`[A-Za-z0-9_-]+`, the run's folder name in the main job",
                         [](auto& s) -> auto& { return s.name; });
    k.default_doc = "file stem";
    k.store = [](Scenario& s, const KeyRead& r) {
      s.name = r.given ? std::get<std::string>(r.value) : fs::path(r.source).stem().string();
      if (!isScenarioName(s.name))
        throw ScenarioError(fmt::format("{} = \"{}\" must match [A-Za-z0-9_-]+", r.where, s.name));
    };
    add(k);
  }
  add(text("description", std::string(), {}, "free text", [](auto& s) -> auto& { return s.description; }));
  add(boolean("suite", false, "part of `fivelink suite`", [](auto& s) -> auto& { return s.suite; }));

  // ---- [plant]
  add(robotAlias("plant.params", "plant.robot"));
  add(robotKey("plant.robot", "dehghani", "the robot file (name under models/robots/, or a path; docs/robots.md): "
               "the plant's MJCF is generated from it unless `mjcf` is given; `params` is its deprecated name",
               [](Scenario& s) -> std::string& { return s.plant.robot; }, nullptr,
               [](Scenario& s) -> ReadRobot& { return s.plant.robot_read; }, nullptr));
  add(text("plant.contact", std::string("rigid"), {"rigid", "soft", "hunt_crossley"},
           "contact family of the robot file (docs/contact.md); hunt_crossley = rigid MJCF, the feet's MuJoCo "
           "contact off, seed 002 eqs. (41)–(42) applied by the harness",
           [](auto& s) -> auto& { return s.plant.contact; }));
  add(path("plant.mjcf", "(generated from `robot`)",
           "own MJCF file (the naming convention of src/engine/plant.h); the harness evaluates with its true "
           "inertial data, `fivelink check-model` lists the differences",
           "MJCF file", [](Scenario& s) -> std::string& { return s.plant.mjcf; }));
  add(optionalNumber("plant.contact_stiffness", 1e2, 1e8, "1/s^2 (solref -K)", "MJCF", "solref −k of every geom",
                     [](auto& s) -> auto& { return s.plant.contact_stiffness; }));
  add(optionalNumber("plant.contact_damping", 0.0, 1e5, "1/s (solref -B)", "MJCF",
                     "solref −b; MuJoCo 2.2's friction rows use it too (a touching-down foot slides about "
                     "v_t·d/b)",
                     [](auto& s) -> auto& { return s.plant.contact_damping; }));
  add(optionalNumber("plant.timestep", 1e-5, 5e-3, "s", "MJCF",
                     "engine timestep (opt.timestep; the controller runs every step); the contact "
                     "parameters stay as they are (physical units), so a large step can break "
                     "the contact's stability limit (docs/results/performance.md)",
                     [](auto& s) -> auto& { return s.plant.timestep; }));
  add(optionalNumber("plant.friction", 1e-3, 5.0, "(sliding mu; LuGre beta on hunt_crossley)", "MJCF (1)",
                     "sliding μ of every geom; on hunt_crossley also the LuGre β",
                     [](auto& s) -> auto& { return s.plant.friction; }));
  {
    ScenarioKey k = boolean("plant.step.enabled", false, "a box step (a stair), unknown to the controller: the [[disturbance]] kind `step` written here",
                            [](auto& s) -> auto& { return s.plant.step.enabled; });
    k.fallback = {};  // derived: true when step.height is given
    k.default_doc = "true if `height` given";
    add(k);
  }
  add(number("plant.step.x_start", 0.5, -5.0, 50.0, "m", "the step edge",
             [](auto& s) -> auto& { return s.plant.step.x_start; }));
  add(number("plant.step.height", 0.02, -0.1, 0.1, "m",
             "up (> 0) or down (< 0: the robot starts on a platform that ends at `x_start`)",
             [](auto& s) -> auto& { return s.plant.step.height; }));
  add(number("plant.step.length", 5.0, 0.0, 200.0, "m",
             "an up-step's tread (its far end steps down again), a down-step's platform (at least 20 m, "
             "and reaching 5 m behind the start)",
             [](auto& s) -> auto& { return s.plant.step.length; }, true));
  addFactors(keys, "plant.scale", false, plantScale, "plant-only factors");
  add(huntCrossley("k_v", hc.k_v, 0.0, 1e9, "N/m^n", "seed 002 Table 3; only with contact = \"hunt_crossley\"",
                   [](auto& s) -> auto& { return s.plant.hunt_crossley.k_v; }, true));
  add(huntCrossley("delta_v", hc.delta_v, 0.0, 1e8, "N s/m^(n+1)", "normal damping",
                   [](auto& s) -> auto& { return s.plant.hunt_crossley.delta_v; }));
  add(huntCrossley("n", hc.n, 1.0, 3.0, "(exponent)", "normal force exponent",
                   [](auto& s) -> auto& { return s.plant.hunt_crossley.n; }));
  add(huntCrossley("alpha1", hc.alpha1, 0.0, 1e6, "1/m (bristle stiffness)", "LuGre bristle stiffness (normalised)",
                   [](auto& s) -> auto& { return s.plant.hunt_crossley.alpha1; }, true));
  add(huntCrossley("alpha2", hc.alpha2, 0.0, 1e3, "s/m (bristle damping)", "bristle damping",
                   [](auto& s) -> auto& { return s.plant.hunt_crossley.alpha2; }));
  add(huntCrossley("alpha3", hc.alpha3, 0.0, 10.0, "s/m (viscous friction)", "viscous friction",
                   [](auto& s) -> auto& { return s.plant.hunt_crossley.alpha3; }));
  {
    ScenarioKey k = huntCrossley("beta", hc.beta, 0.0, 5.0, "(Coulomb)",
                                 "Coulomb coefficient; if both this and `friction` are given they must agree",
                                 [](auto& s) -> auto& { return s.plant.hunt_crossley.beta; }, true);
    k.fallback = {};  // derived: plant.friction, else Table 3
    k.default_doc = fmt::format("`friction`, else {}", hc.beta);
    add(k);
  }

  // ---- [controller]
  {
    ScenarioKey k = text("controller.type", std::string("passive"), {},
                         "the controller (dsp: seed 000, law40: seed 002; each type's options below); checked by the controller factory",
                         [](auto& s) -> auto& { return s.controller.type; });
    k.store = [](Scenario& s, const KeyRead& r) {
      s.controller.type = std::get<std::string>(r.value);
      s.controller.type_where = r.where;
      s.controller.source = r.source;
    };
    add(k);
  }
  add(robotAlias("controller.believed_params", "controller.believed_robot"));
  add(robotKey("controller.believed_robot", "`plant.robot`",
               "the controller's robot file (name or path); `initial.gait` must have been designed for it (same "
               "robot hash, docs/robots.md); a model-mismatch run sets it to the gait's robot and changes "
               "`plant.robot`; `believed_params` is its deprecated name",
               [](Scenario& s) -> std::string& { return s.controller.believed_robot; },
               [](Scenario& s) -> std::string& { return s.plant.robot; },
               [](Scenario& s) -> ReadRobot& { return s.controller.believed_robot_read; },
               [](Scenario& s) -> ReadRobot& { return s.plant.robot_read; }));
  addFactors(keys, "controller.mismatch", true, controllerMismatch, "factors of the controller's model");
  {
    ScenarioKey k{config::KeySpec{.key = "controller.options", .type = KeyType::kTable, .default_doc = "{}",
                  .meaning = "the keys the controller type declares (below)"}};
    k.store = [](Scenario& s, const KeyRead& r) {
      if (const toml::table* t = as<toml::table>(r)) {
        s.controller.options = *t;
        s.controller.option_lines = r.lines;
      }
    };
    k.resolved = [](const Scenario& s) -> ScenarioValue { return resolvedControllerOptions(s); };
    add(k);
  }

  // ---- [initial]
  add(text("initial.stance", std::string("left"), {"left", "right"}, "the chain's base leg",
           [](auto& s) -> auto& { return s.initial.stance; }));
  add(vector5("initial.theta", {0.0, 0.0, 0.0, M_PI, M_PI}, -10.0, 10.0, "rad", "[0, 0, 0, π, π] (upright)",
              "absolute link angles (torso, thighs, shanks); a controller that starts from its own state "
              "(on its gait or reference: dsp, hzd, law40, pd_walk) refuses it", &InitialSpec::theta, &InitialSpec::theta_where));
  add(vector5("initial.dtheta", {0, 0, 0, 0, 0}, -50.0, 50.0, "rad/s", "0",
              "absolute link rates; as `initial.theta`", &InitialSpec::dtheta, &InitialSpec::dtheta_where));
  add(number("initial.base_x", 0.0, -50.0, 50.0, "m", "the base foot's x",
             [](auto& s) -> auto& { return s.initial.base_x; }));
  add(path("initial.gait", "\"\"",
           "a gait JSON file, designed for `controller.believed_robot`; law40: start on the gait at s = 0",
           "gait file",
           [](Scenario& s) -> std::string& { return s.initial.gait; }));
  add(number("initial.zeta_scale", 1.0, 0.1, 3.0, "(factor)", "law40: start with ζ0 = k·ζ0*",
             [](auto& s) -> auto& { return s.initial.zeta_scale; }));

  // ---- [stop]
  {
    ScenarioKey k = number("stop.duration", 2.0, 0.0, 600.0, "s", "simulated time",
                           [](auto& s) -> auto& { return s.stop.duration; }, true);
    k.store = [](Scenario& s, const KeyRead& r) {
      s.stop.duration = std::get<double>(r.value);
      s.stop.duration_where = r.where;
    };
    add(k);
  }
  add(integer("stop.max_steps", 0, 0, 10000, "touchdowns; 0 = no limit",
              [](auto& s) -> auto& { return s.stop.max_steps; }));
  add(number("stop.min_hip_height", 0.25, 0.0, 2.0, "m", "fall: hip below this height above the lower foot",
             [](auto& s) -> auto& { return s.stop.min_hip_height; }));
  add(number("stop.max_torso_angle", 1.0, 0.0, 3.2, "rad", "fall: torso this far from upright",
             [](auto& s) -> auto& { return s.stop.max_torso_angle; }, true));
  add(boolean("stop.non_foot_contact", true, "fall: a link other than a foot touches the ground",
              [](auto& s) -> auto& { return s.stop.non_foot_contact; }));
  add(number("stop.lift_off_force", 0.05, 0.0, 1.0, "(fraction of m g)",
             "walking fall: the stance foot's normal force below this share of the weight for longer than "
             "`stop.lift_off_time` (single support; 0 = off)",
             [](auto& s) -> auto& { return s.stop.lift_off_force; }));
  add(number("stop.lift_off_time", 0.02, 0.0, 1.0, "s", "see `stop.lift_off_force`",
             [](auto& s) -> auto& { return s.stop.lift_off_time; }));
  add(number("stop.lift_off_height", 0.01, 0.0, 1.0, "m",
             "walking fall: the stance foot out of contact this far above its lowest point since its touchdown",
             [](auto& s) -> auto& { return s.stop.lift_off_height; }, true));

  // ---- [record]
  add(integer("record.trace_every", 10, 1, 100000, "engine steps per `trace.csv` row",
              [](auto& s) -> auto& { return s.record.trace_every; }));
  add(number("record.frame_fps", 30.0, 0.0, 240.0, "frames/s", "`--render` frame rate",
             [](auto& s) -> auto& { return s.record.frame_fps; }, true));
  add(number("record.stick_dt", 0.1, 0.0, 10.0, "s", "time between stick-diagram snapshots",
             [](auto& s) -> auto& { return s.record.stick_dt; }, true));
  add(integer("record.width", 960, 64, 4096, "frame width, px", [](auto& s) -> auto& { return s.record.width; }));
  add(integer("record.height", 540, 64, 4096, "frame height, px", [](auto& s) -> auto& { return s.record.height; }));
  add(number("record.settle_time", 0.005, 0.0, 1.0, "s",
             "contact metrics ignore t < settle_time (feet placed at zero penetration)",
             [](auto& s) -> auto& { return s.record.settle_time; }));
  {
    ScenarioKey k = text("record.compare_with", std::string(), {},
                         "another suite scenario's name: `fivelink suite` overlays this run's ground forces on "
                         "that run's (`plots/grf_vs_<name>.png`, seed 002 Fig. 12)",
                         [](auto& s) -> auto& { return s.record.compare_with; });
    k.store = [](Scenario& s, const KeyRead& r) {
      s.record.compare_with = std::get<std::string>(r.value);
      s.record.compare_with_where = r.where;
      if (!s.record.compare_with.empty() && !isScenarioName(s.record.compare_with))
        throw ScenarioError(fmt::format("{} = \"{}\" must name a scenario ([A-Za-z0-9_-]+)", r.where,
                                        s.record.compare_with));
    };
    k.resolved = [](const Scenario& s) -> ScenarioValue {
      if (s.record.compare_with.empty()) return {};
      return s.record.compare_with;
    };
    add(k);
  }
  return keys;
}

}  // namespace

const std::vector<ScenarioKey>& scenarioKeys() {
  static const std::vector<ScenarioKey> keys = buildKeys();
  return keys;
}

}  // namespace fivelink::harness
