// The key table of every [[disturbance]] kind, and reading, checking and
// writing the entries through it.
#include "harness/config/disturbance_spec.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "config/key_suggestion.h"
#include "harness/config/file_paths.h"
#include "harness/config/scenario.h"
#include "harness/config/toml_reader.h"

namespace fivelink::harness {
namespace {

using T = DisturbanceKeyType;

DisturbanceKey num(std::string key, double lo, double hi, std::string unit, std::string meaning,
                   std::optional<double> fallback = std::nullopt, bool lo_open = false,
                   std::string default_doc = "") {
  DisturbanceKey k{.key = std::move(key), .type = T::kNumber, .lo = lo, .hi = hi, .lo_open = lo_open,
                   .unit = std::move(unit), .default_doc = std::move(default_doc), .meaning = std::move(meaning)};
  if (fallback) {
    k.has_default = true;
    k.fallback = *fallback;
  }
  return k;
}

DisturbanceKey integer(std::string key, int64_t lo, int64_t hi, std::string meaning,
                       std::optional<int64_t> fallback = std::nullopt, std::string default_doc = "") {
  DisturbanceKey k{.key = std::move(key), .type = T::kInteger, .lo = double(lo), .hi = double(hi),
                   .default_doc = std::move(default_doc), .meaning = std::move(meaning)};
  if (fallback) {
    k.has_default = true;
    k.fallback = *fallback;
  }
  return k;
}

DisturbanceKey list(std::string key, double lo, double hi, std::string unit, std::string meaning) {
  return DisturbanceKey{.key = std::move(key), .type = T::kNumberList, .lo = lo, .hi = hi, .unit = std::move(unit),
                        .default_doc = "none", .meaning = std::move(meaning)};
}

const std::vector<std::string> kBodies{"torso",       "left_thigh",   "left_shank", "right_thigh",
                                       "right_shank", "stance_shank", "swing_shank"};

std::vector<DisturbanceKind> buildKinds() {
  std::vector<DisturbanceKind> kinds;
  {
    DisturbanceKind k{.kind = "push", .family = "push",
                      .meaning = "a force on one body at its centre of mass for `duration`, through "
                                 "xfrc_applied (added to the Hunt-Crossley ground's own force on a shank). It "
                                 "starts at `start`, or `after_touchdown` = k touchdowns observed by the harness "
                                 "(a foot other than the last stance foot loaded > 20 N for 3 engine steps after "
                                 "10 ms unloaded) plus `delay` s or `phase` × the duration of the step that "
                                 "touchdown ended (its start: the previous touchdown, or t = 0)"};
    k.keys.push_back(num("magnitude", 0.0, 10000.0, "N", "force magnitude", 50.0));
    k.keys.push_back(num("direction_deg", -360.0, 360.0, "deg", "sagittal direction: 0 forward, 90 up", 0.0));
    k.keys.push_back(num("duration", 0.0, 10.0, "s", "how long the force acts", 0.1, true));
    DisturbanceKey body{.key = "body", .type = T::kString, .allowed = kBodies, .has_default = true,
                        .fallback = std::string("torso"),
                        .meaning = "the pushed body; stance_/swing_shank by the harness's own touchdowns at "
                                   "the push's start"};
    k.keys.push_back(body);
    k.keys.push_back(num("start", 0.0, 600.0, "s", "start time since the run began", std::nullopt, false,
                         "1 unless `after_touchdown`"));
    k.keys.push_back(integer("after_touchdown", 1, 10000, "start after the k-th touchdown the harness observes",
                             std::nullopt, "none"));
    k.keys.push_back(num("delay", 0.0, 10.0, "s", "with `after_touchdown`: seconds after it", std::nullopt, false,
                         "0 with `after_touchdown`"));
    k.keys.push_back(num("phase", 0.0, 1.0, "(fraction)",
                         "with `after_touchdown`, instead of `delay`: the fraction of the step it ended",
                         std::nullopt, false, "none"));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "stairs", .family = "terrain",
                      .meaning = "a flight of box steps (MuJoCo boxes): `count` risers of `height` every "
                                 "`tread` from `x_start`, or one riser at each of `positions` up to the tread "
                                 "height of `heights`; the last tread runs on for 20 m. A flight down (heights "
                                 "< 0) lowers the ground plane and starts the robot on a platform at 0"};
    k.keys.push_back(num("x_start", -5.0, 50.0, "m", "the first riser", 0.5));
    k.keys.push_back(num("height", -0.1, 0.1, "m", "rise per step (< 0: down)", 0.02));
    k.keys.push_back(num("tread", 0.0, 5.0, "m", "tread length", 0.4, true));
    k.keys.push_back(integer("count", 1, 100, "number of steps", 3));
    k.keys.push_back(list("positions", -5.0, 100.0, "m", "riser x, increasing (with `heights`, instead of the four above)"));
    k.keys.push_back(list("heights", -1.0, 1.0, "m", "tread height after each riser"));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "step", .family = "terrain",
                      .meaning = "one box step on the ground: `height` > 0 an up-step `length` long from "
                                 "`x_start`; `height` < 0 a down-step: the robot starts on a 20 m platform "
                                 "|height| high that ends at `x_start` (the ground plane stays where it is). "
                                 "[plant.step] is this entry written under [plant]"};
    k.keys.push_back(num("x_start", -5.0, 50.0, "m", "the step edge", 0.5));
    k.keys.push_back(num("height", -0.1, 0.1, "m", "up (> 0) or down (< 0)", 0.02));
    k.keys.push_back(num("length", 0.0, 50.0, "m", "tread length of an up-step", 5.0, true));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "slope",
                      .family = "terrain",
                      .meaning = "a slope from (x_start, 0) after a flat run-in (a box whose top is z = 0): "
                                 "uphill (> 0) the ground plane tilted (its geom_quat) through that point, "
                                 "downhill (a plane cannot end) a 30 m box pitched by the angle, over the plane "
                                 "lowered below it"};
    k.keys.push_back(num("angle_deg", -20.0, 20.0, "deg", "inclination, uphill in +x > 0", 2.0));
    k.keys.push_back(num("x_start", -5.0, 50.0, "m", "where the slope crosses z = 0", 0.0));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "rough",
                      .family = "terrain",
                      .meaning = "blocks of random height on the ground, each `block_length` long, over "
                                 "[x_start, x_start + length]: |N(0, height_std)| or U(0, max_height), seeded "
                                 "(splitmix64). The run compiles its own MJCF with one box per block"};
    k.keys.push_back(integer("seed", 0, 2147483647, "seed of the heights", 1));
    k.keys.push_back(num("height_std", 0.0, 0.05, "m", "σ of the half-normal heights", std::nullopt, false,
                         "0.005 unless `max_height`"));
    k.keys.push_back(num("max_height", 0.0, 0.05, "m", "instead of `height_std`: uniform heights up to this",
                         std::nullopt, true, "none"));
    k.keys.push_back(num("block_length", 0.02, 2.0, "m", "length of one block", 0.1));
    k.keys.push_back(num("x_start", -5.0, 50.0, "m", "start of the rough patch", 0.3));
    k.keys.push_back(num("length", 0.0, 50.0, "m", "length of the rough patch", 5.0, true));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "sensor_noise",
                      .family = "sensing",
                      .meaning = "Gaussian noise on every measured link angle θ and rate θ̇ the controller "
                                 "sees (seeded splitmix64 + Box–Muller, a new draw per control update)"};
    k.keys.push_back(num("angle_std", 0.0, 0.5, "rad", "σ of the angle noise", 0.001));
    k.keys.push_back(num("velocity_std", 0.0, 50.0, "rad/s", "σ of the rate noise", 0.01));
    k.keys.push_back(integer("seed", 0, 2147483647, "noise seed", 1));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "quantization",
                      .family = "sensing",
                      .meaning = "every measured link angle θ rounded to the nearest multiple of "
                                 "2π/counts_per_rev (an encoder); rates are left as measured"};
    k.keys.push_back(integer("counts_per_rev", 4, 1 << 24, "encoder counts per revolution", 4096));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "sensor_delay",
                      .family = "sensing",
                      .meaning = "the controller sees the measurement of `periods` control updates ago "
                                 "(θ, θ̇, hip, foot forces; a delayed state across a touchdown is relabelled "
                                 "onto the current stance leg); the first update repeats the initial state"};
    k.keys.push_back(integer("periods", 0, 1000, "delay in control periods (one period = one engine step "
                                               "without control_rate)", 1));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "torque_limit",
                      .family = "actuation",
                      .meaning = "every joint torque clipped to ±limit (in file order with motor_lag); hip, knee, ankle "
                                 "override it per joint role; at least one of the four is needed"};
    k.keys.push_back(num("limit", 0.0, 10000.0, "N m", "every joint", std::nullopt, true, "none"));
    k.keys.push_back(num("hip", 0.0, 10000.0, "N m", "hip joints", std::nullopt, true, "`limit`"));
    k.keys.push_back(num("knee", 0.0, 10000.0, "N m", "knee joints", std::nullopt, true, "`limit`"));
    k.keys.push_back(num("ankle", 0.0, 10000.0, "N m", "stance ankle (robots with ankles)", std::nullopt, true,
                         "`limit`"));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "motor_lag",
                      .family = "actuation",
                      .meaning = "first-order motors, τ̇ = (τ_cmd − τ)/T, exact per engine step: "
                                 "τ ← τ_cmd + (τ − τ_cmd)·exp(−dt/T), per physical joint"};
    k.keys.push_back(num("time_constant", 0.0, 1.0, "s", "T", 0.005, true));
    kinds.push_back(k);
  }
  {
    DisturbanceKind k{.kind = "control_rate",
                      .family = "actuation",
                      .meaning = "the controller runs at rate_hz and its torque is held (zero-order hold) "
                                 "between updates; rate_hz must divide the engine rate 1/plant.timestep; "
                                 "compute() gets the control period as dt. At most one entry"};
    k.keys.push_back(num("rate_hz", 0.0, 100000.0, "Hz", "controller rate", 1000.0, true));
    kinds.push_back(k);
  }
  return kinds;
}

/// Reads a variable-length array of numbers in [lo, hi].
std::vector<double> readList(TomlReader& r, const DisturbanceKey& k) {
  const toml::node* n = r.node(k.key);
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || a->empty() || a->size() > 100)
    throw ScenarioError(fmt::format("{} must be a list of 1 to 100 numbers", r.where(k.key)));
  std::vector<double> out;
  for (const auto& e : *a) {
    const auto v = e.value<double>();
    if (!v || !(e.is_floating_point() || e.is_integer()))
      throw ScenarioError(fmt::format("{} must hold numbers only", r.where(k.key)));
    if (!(std::isfinite(*v) && *v >= k.lo && *v <= k.hi))
      throw ScenarioError(fmt::format("{} holds {}, outside [{}, {}] {}", r.where(k.key), *v, k.lo, k.hi, k.unit));
    out.push_back(*v);
  }
  return out;
}

void requireRule(bool ok, const std::string& message) {
  if (!ok) throw ScenarioError(message);
}

/// Rules between the keys of one entry; drops defaults that do not apply.
void applyRules(DisturbanceSpec& d) {
  auto given = [&](const char* k) { return d.given.count(k) > 0; };
  if (d.kind == "push") {
    requireRule(!(given("start") && given("after_touchdown")),
                fmt::format("{}: give either 'start' or 'after_touchdown', not both", d.whereOf("after_touchdown")));
    if (given("after_touchdown")) {
      requireRule(!(given("delay") && given("phase")),
                  fmt::format("{}: give either 'delay' or 'phase' after the touchdown, not both", d.whereOf("phase")));
      if (!given("phase") && !given("delay")) d.values["delay"] = 0.0;
    } else {
      for (const char* k : {"delay", "phase"})
        requireRule(!given(k), fmt::format("{} needs 'after_touchdown'", d.whereOf(k)));
      if (!given("start")) d.values["start"] = 1.0;
    }
  } else if (d.kind == "stairs") {
    requireRule(given("positions") == given("heights"),
                fmt::format("{}: 'positions' and 'heights' go together", d.where));
    if (given("positions")) {
      for (const char* k : {"x_start", "height", "tread", "count"})
        requireRule(!given(k), fmt::format("{}: give 'positions' and 'heights' or the regular flight, not both",
                                           d.whereOf(k)));
      for (const char* k : {"x_start", "height", "tread", "count"}) d.values.erase(k);
      const auto& p = d.list("positions");
      requireRule(p.size() == d.list("heights").size(),
                  fmt::format("{}: {} heights for {} positions", d.whereOf("heights"), d.list("heights").size(),
                              p.size()));
      for (size_t i = 1; i < p.size(); ++i)
        requireRule(p[i] > p[i - 1], fmt::format("{} must increase (position {} is {}, after {})",
                                                 d.whereOf("positions"), i, p[i], p[i - 1]));
    } else {
      requireRule(d.number("height") != 0.0, fmt::format("{} = 0 is no stair", d.whereOf("height")));
    }
  } else if (d.kind == "step") {
    requireRule(d.number("height") != 0.0, fmt::format("{} = 0 is no step", d.whereOf("height")));
  } else if (d.kind == "slope") {
    requireRule(d.number("angle_deg") != 0.0, fmt::format("{} = 0 is flat ground", d.whereOf("angle_deg")));
  } else if (d.kind == "rough") {
    requireRule(!(given("height_std") && given("max_height")),
                fmt::format("{}: give either 'height_std' or 'max_height'", d.whereOf("max_height")));
    if (!given("max_height") && !given("height_std")) d.values["height_std"] = 0.005;
  } else if (d.kind == "torque_limit") {
    requireRule(given("limit") || given("hip") || given("knee") || given("ankle"),
                fmt::format("{}: needs 'limit' or one of 'hip', 'knee', 'ankle'", d.where));
  }
}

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

std::vector<std::string> kindNames() {
  std::vector<std::string> out;
  for (const DisturbanceKind& k : disturbanceKinds()) out.push_back(k.kind);
  return out;
}

/// Reads one key of an entry into `d`.
void readOne(TomlReader& r, const DisturbanceKey& k, DisturbanceSpec& d) {
  d.key_where[k.key] = r.where(k.key);
  if (!r.has(k.key)) {
    if (k.has_default) d.values[k.key] = k.fallback;
    return;
  }
  d.given.insert(k.key);
  switch (k.type) {
    case T::kNumber:
      d.values[k.key] = r.number(k.key, 0.0, k.lo, k.hi, k.unit, k.lo_open);
      break;
    case T::kInteger:
      d.values[k.key] = r.integer64(k.key, 0, static_cast<int64_t>(k.lo), static_cast<int64_t>(k.hi));
      break;
    case T::kString:
      d.values[k.key] = r.string(k.key, "", k.allowed);
      break;
    case T::kNumberList:
      d.values[k.key] = readList(r, k);
      break;
  }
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

const std::vector<DisturbanceKind>& disturbanceKinds() {
  static const std::vector<DisturbanceKind> kinds = buildKinds();
  return kinds;
}

const DisturbanceKind* findDisturbanceKind(const std::string& kind) {
  for (const DisturbanceKind& k : disturbanceKinds())
    if (k.kind == kind) return &k;
  return nullptr;
}

std::vector<DisturbanceSpec> readDisturbances(TomlReader& root) {
  std::vector<DisturbanceSpec> out;
  for (TomlReader& r : root.tableArray("disturbance")) {
    DisturbanceSpec d;
    r.require("kind");
    d.kind = r.string("kind", "", kindNames());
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
    applyRules(d);
    out.push_back(std::move(d));
  }
  int rates = 0;
  for (const DisturbanceSpec& d : out)
    if (d.kind == "control_rate" && ++rates > 1)
      throw ScenarioError(fmt::format("{}: only one control_rate entry is allowed", d.where));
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
      if (it == d.values.end()) continue;
      std::visit(
          [&](const auto& v) {
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, std::vector<double>>) {
              toml::array a;
              for (double x : v) a.push_back(x);
              t.insert(k.key, a);
            } else {
              t.insert(k.key, v);
            }
          },
          it->second);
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

std::string disturbanceKeysMarkdown() {
  std::ostringstream md;
  for (const DisturbanceKind& kind : disturbanceKinds()) {
    md << fmt::format("\n### `kind = \"{}\"` ({})\n\n{}.\n\n", kind.kind, kind.family, kind.meaning);
    md << "| key | default | range / values | meaning |\n| --- | --- | --- | --- |\n";
    for (const DisturbanceKey& k : kind.keys) {
      std::string def = k.default_doc;
      if (def.empty() && k.has_default)
        def = std::visit(
            [](const auto& v) -> std::string {
              using V = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<V, std::vector<double>>) return "";
              else return fmt::format("{}", v);
            },
            k.fallback);
      const std::string unit = k.unit.empty() ? "" : " " + k.unit;
      std::string range;
      switch (k.type) {
        case T::kNumber: range = fmt::format("{}{}, {}]{}", k.lo_open ? "(" : "[", k.lo, k.hi, unit); break;
        case T::kInteger:
          range = fmt::format("[{}, {}]", static_cast<int64_t>(k.lo), static_cast<int64_t>(k.hi));
          break;
        case T::kString: range = fmt::format("{}", fmt::join(k.allowed, ", ")); break;
        case T::kNumberList: range = fmt::format("1 to 100 numbers in [{}, {}]{}", k.lo, k.hi, unit); break;
      }
      md << fmt::format("| `{}` | {} | {} | {} |\n", k.key, def, range, k.meaning);
    }
  }
  return md.str();
}

}  // namespace fivelink::harness
