#include "harness/scenario.h"

#include <filesystem>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "harness/file_paths.h"
#include "harness/toml_reader.h"

namespace fivelink::harness {
namespace fs = std::filesystem;
namespace {

constexpr double kScaleLo = 0.2, kScaleHi = 5.0;  // factors (1 + E)

const std::array<std::string, 5> kLinkKeys{"torso", "left_thigh", "left_shank", "right_thigh",
                                           "right_shank"};

// Keys: <link>_<field> per link, and <field> for every link (multiplied).
model::Mismatch readMismatch(TomlReader r, bool allow_length) {
  model::Mismatch mm;
  std::vector<std::string> fields{"mass", "inertia", "com"};
  if (allow_length) fields.push_back("length");
  for (const auto& f : fields) {
    const double all = r.number(f, 1.0, kScaleLo, kScaleHi, "(factor 1+E)");
    for (int k = 0; k < 5; ++k) {
      const double v = r.number(kLinkKeys[k] + "_" + f, 1.0, kScaleLo, kScaleHi, "(factor 1+E)") * all;
      model::LinkScale& s = mm.link(k);
      if (f == "mass") s.mass = v;
      else if (f == "inertia") s.inertia = v;
      else if (f == "com") s.com = v;
      else s.length = v;
    }
  }
  r.finish();
  return mm;
}

void writeMismatch(toml::table& t, const model::Mismatch& mm, bool with_length) {
  for (int k = 0; k < 5; ++k) {
    const model::LinkScale& s = mm.link(k);
    t.insert_or_assign(kLinkKeys[k] + "_mass", s.mass);
    t.insert_or_assign(kLinkKeys[k] + "_inertia", s.inertia);
    t.insert_or_assign(kLinkKeys[k] + "_com", s.com);
    if (with_length) t.insert_or_assign(kLinkKeys[k] + "_length", s.length);
  }
}

toml::array toArray(const model::Vec5& v) {
  toml::array a;
  for (int i = 0; i < 5; ++i) a.push_back(v(i));
  return a;
}

toml::table resolvedTable(const Scenario& s) {
  toml::table t;
  t.insert("name", s.name);
  t.insert("description", s.description);
  t.insert("suite", s.suite);
  toml::table plant{{"params", s.plant.params}, {"contact", s.plant.contact}, {"mjcf", s.plant.mjcf}};
  if (s.plant.contact_stiffness) plant.insert("contact_stiffness", *s.plant.contact_stiffness);
  if (s.plant.contact_damping) plant.insert("contact_damping", *s.plant.contact_damping);
  // (On hunt_crossley ground plant.friction also sets MuJoCo's μ of the
  // non-foot geoms; hunt_crossley.beta below then repeats the same value.)
  if (s.plant.friction) plant.insert("friction", *s.plant.friction);
  if (s.plant.contact == "hunt_crossley") {
    const engine::HuntCrossleyParams& h = s.plant.hunt_crossley;
    plant.insert("hunt_crossley", toml::table{{"k_v", h.k_v}, {"delta_v", h.delta_v}, {"n", h.n},
                                              {"alpha1", h.alpha1}, {"alpha2", h.alpha2},
                                              {"alpha3", h.alpha3}, {"beta", h.beta}});
  }
  plant.insert("step", toml::table{{"enabled", s.plant.step.enabled},
                                   {"x_start", s.plant.step.x_start},
                                   {"height", s.plant.step.height},
                                   {"length", s.plant.step.length}});
  toml::table pscale;
  writeMismatch(pscale, s.plant.scale, false);
  plant.insert("scale", pscale);
  t.insert("plant", plant);
  toml::table ctrl{{"type", s.controller.type}, {"believed_params", s.controller.believed_params}};
  toml::table cmm;
  writeMismatch(cmm, s.controller.mismatch, true);
  ctrl.insert("mismatch", cmm);
  ctrl.insert("options", s.controller.options);
  t.insert("controller", ctrl);
  toml::table init{{"stance", s.initial.stance}, {"theta", toArray(s.initial.theta)},
                   {"dtheta", toArray(s.initial.dtheta)}, {"base_x", s.initial.base_x},
                   {"zeta_scale", s.initial.zeta_scale}};
  if (!s.initial.gait.empty()) init.insert("gait", s.initial.gait);
  t.insert("initial", init);
  t.insert("stop", toml::table{{"duration", s.stop.duration},
                               {"max_steps", s.stop.max_steps},
                               {"min_hip_height", s.stop.min_hip_height},
                               {"max_torso_angle", s.stop.max_torso_angle},
                               {"non_foot_contact", s.stop.non_foot_contact}});
  t.insert("record", toml::table{{"trace_every", s.record.trace_every},
                                 {"frame_fps", s.record.frame_fps},
                                 {"stick_dt", s.record.stick_dt},
                                 {"width", s.record.width},
                                 {"height", s.record.height},
                                 {"settle_time", s.record.settle_time}});
  if (!s.record.compare_with.empty()) t["record"].as_table()->insert("compare_with", s.record.compare_with);
  return t;
}

/// Applies the path rule of harness/file_paths.h; "" stays "".
std::string resolvePath(const std::string& p, const std::string& source, const std::string& where,
                        const std::string& what) {
  if (p.empty()) return p;
  const FileLookup f = findFile(p, source);
  if (!f.found())
    throw ScenarioError(fmt::format("{}: {} '{}' does not exist (tried {})", where, what, p, f.triedList()));
  return f.path;
}

/// A scenario name (also its run folder): [A-Za-z0-9_-]+.
bool isScenarioName(const std::string& name) {
  static const std::regex kName("[A-Za-z0-9_-]+");
  return std::regex_match(name, kName);
}

/// [plant.hunt_crossley]: seed 002 eqs. (41)-(42) constants (Table 3 defaults).
/// plant.friction is the LuGre beta when hunt_crossley.beta is not given.
engine::HuntCrossleyParams readHuntCrossley(TomlReader& plant, const PlantSpec& spec) {
  engine::HuntCrossleyParams h;
  if (spec.contact != "hunt_crossley") {
    if (plant.has("hunt_crossley"))
      throw ScenarioError(fmt::format("{} needs plant.contact = \"hunt_crossley\" (is \"{}\")",
                                      plant.where("hunt_crossley"), spec.contact));
    return h;
  }
  TomlReader r = plant.sub("hunt_crossley");
  h.k_v = r.number("k_v", h.k_v, 0.0, 1e9, "N/m^n", true);
  h.delta_v = r.number("delta_v", h.delta_v, 0.0, 1e8, "N s/m^(n+1)");
  h.n = r.number("n", h.n, 1.0, 3.0, "(exponent)");
  h.alpha1 = r.number("alpha1", h.alpha1, 0.0, 1e6, "1/m (bristle stiffness)", true);
  h.alpha2 = r.number("alpha2", h.alpha2, 0.0, 1e3, "s/m (bristle damping)");
  h.alpha3 = r.number("alpha3", h.alpha3, 0.0, 10.0, "s/m (viscous friction)");
  h.beta = r.number("beta", spec.friction ? *spec.friction : h.beta, 0.0, 5.0, "(Coulomb)", true);
  // Both given (e.g. a resolved scenario): they must agree.
  if (r.has("beta") && spec.friction && h.beta != *spec.friction)
    throw ScenarioError(fmt::format("{}: give the LuGre beta once, as plant.friction or as {} (here {} and {})",
                                    r.where("beta"), "plant.hunt_crossley.beta", *spec.friction, h.beta));
  r.finish();
  return h;
}

}  // namespace

Scenario parseScenario(const toml::table& table, const std::string& source) {
  TomlReader r(table, source);
  Scenario s;
  s.source = source;
  s.name = r.string("name", fs::path(source).stem().string());
  if (!isScenarioName(s.name))
    throw ScenarioError(fmt::format("{} = \"{}\" must match [A-Za-z0-9_-]+", r.where("name"), s.name));
  s.description = r.string("description", "");
  s.suite = r.boolean("suite", false);

  {
    TomlReader p = r.sub("plant");
    s.plant.params = p.string("params", "dehghani", model::namedParamsList());
    s.plant.contact = p.string("contact", "rigid", {"rigid", "soft", "hunt_crossley"});
    const std::string family = s.plant.contact == "hunt_crossley" ? "rigid" : s.plant.contact;
    const std::string mjcf = p.string("mjcf", "");
    s.plant.mjcf = mjcf.empty() ? common::dataPath("models/" + s.plant.params + "_" + family + ".xml").string()
                                : resolvePath(mjcf, source, p.where("mjcf"), "MJCF file");
    s.plant.contact_stiffness = p.optionalNumber("contact_stiffness", 1e2, 1e8, "1/s^2 (solref -K)");
    s.plant.contact_damping = p.optionalNumber("contact_damping", 0.0, 1e5, "1/s (solref -B)");
    s.plant.friction = p.optionalNumber("friction", 1e-3, 5.0, "(sliding mu; LuGre beta on hunt_crossley)");
    TomlReader st = p.sub("step");
    s.plant.step.enabled = st.boolean("enabled", st.has("height"));
    s.plant.step.x_start = st.number("x_start", 0.5, -5.0, 50.0, "m");
    s.plant.step.height = st.number("height", 0.02, -0.1, 0.1, "m");
    s.plant.step.length = st.number("length", 5.0, 0.0, 50.0, "m", true);
    if (s.plant.step.enabled && s.plant.step.height == 0.0) s.plant.step.enabled = false;
    st.finish();
    s.plant.scale = readMismatch(p.sub("scale"), false);
    s.plant.hunt_crossley = readHuntCrossley(p, s.plant);
    p.finish();
  }
  {
    TomlReader c = r.sub("controller");
    s.controller.type = c.string("type", "passive");
    s.controller.type_where = c.where("type");
    s.controller.believed_params = c.string("believed_params", s.plant.params, model::namedParamsList());
    s.controller.mismatch = readMismatch(c.sub("mismatch"), true);
    if (const toml::table* opts = c.rawTable("options")) {
      s.controller.options = *opts;
      for (const auto& [k, v] : *opts) s.controller.option_lines[std::string(k.str())] = v.source().begin.line;
    }
    s.controller.source = source;
    c.finish();
  }
  {
    TomlReader i = r.sub("initial");
    s.initial.stance = i.string("stance", "left", {"left", "right"});
    const std::vector<double> th = i.numbers("theta", {0.0, 0.0, 0.0, M_PI, M_PI}, 5, -10.0, 10.0, "rad");
    const std::vector<double> dth = i.numbers("dtheta", {0, 0, 0, 0, 0}, 5, -50.0, 50.0, "rad/s");
    for (int k = 0; k < 5; ++k) {
      s.initial.theta(k) = th[k];
      s.initial.dtheta(k) = dth[k];
    }
    s.initial.base_x = i.number("base_x", 0.0, -50.0, 50.0, "m");
    s.initial.gait = resolvePath(i.string("gait", ""), source, i.where("gait"), "gait file");
    s.initial.zeta_scale = i.number("zeta_scale", 1.0, 0.1, 3.0, "(factor)");
    i.finish();
  }
  {
    TomlReader t = r.sub("stop");
    s.stop.duration = t.number("duration", 2.0, 0.0, 600.0, "s", true);
    s.stop.duration_where = t.where("duration");
    s.stop.max_steps = t.integer("max_steps", 0, 0, 10000);
    s.stop.min_hip_height = t.number("min_hip_height", 0.25, 0.0, 2.0, "m");
    s.stop.max_torso_angle = t.number("max_torso_angle", 1.0, 0.0, 3.2, "rad", true);
    s.stop.non_foot_contact = t.boolean("non_foot_contact", true);
    t.finish();
  }
  {
    TomlReader rec = r.sub("record");
    s.record.trace_every = rec.integer("trace_every", 10, 1, 100000);
    s.record.frame_fps = rec.number("frame_fps", 30.0, 0.0, 240.0, "frames/s", true);
    s.record.stick_dt = rec.number("stick_dt", 0.1, 0.0, 10.0, "s", true);
    s.record.width = rec.integer("width", 960, 64, 4096);
    s.record.height = rec.integer("height", 540, 64, 4096);
    s.record.settle_time = rec.number("settle_time", 0.005, 0.0, 1.0, "s");
    s.record.compare_with = rec.string("compare_with", "");
    s.record.compare_with_where = rec.where("compare_with");
    if (!s.record.compare_with.empty() && !isScenarioName(s.record.compare_with))
      throw ScenarioError(fmt::format("{} = \"{}\" must name a scenario ([A-Za-z0-9_-]+)",
                                      rec.where("compare_with"), s.record.compare_with));
    rec.finish();
  }
  r.finish();
  s.resolved = resolvedTable(s);
  return s;
}

toml::table readToml(const std::string& path) {
  if (!fs::exists(path)) throw ScenarioError(fmt::format("{}: file does not exist", path));
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(fmt::format("{}:{}: TOML syntax error: {}", path, e.source().begin.line,
                                    e.description()));
  }
}

Scenario loadScenario(const std::string& path) { return parseScenario(readToml(path), path); }

void setKey(toml::table& table, const std::string& dotted, const toml::node& value) {
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw ScenarioError(fmt::format("bad dotted key '{}'", dotted));
    parts.push_back(part);
  }
  if (parts.empty()) throw ScenarioError("empty key");
  toml::table* t = &table;
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    toml::node* n = t->get(parts[k]);
    if (!n) {
      t->insert(parts[k], toml::table{});
      n = t->get(parts[k]);
    }
    t = n->as_table();
    if (!t) throw ScenarioError(fmt::format("key '{}': '{}' is not a table", dotted, parts[k]));
  }
  value.visit([&](const auto& v) { t->insert_or_assign(parts.back(), v); });
}

}  // namespace fivelink::harness
