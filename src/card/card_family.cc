#include "card/card_family.h"

#include <cmath>
#include <sstream>

#include "harness/config/disturbance_spec.h"

namespace fivelink::card {
namespace {

using harness::SweepValue;

const toml::table* entryNamed(const toml::table& t, const std::string& name) {
  const toml::array* a = t["disturbance"].as_array();
  if (!a) return nullptr;
  for (const toml::node& n : *a) {
    const toml::table* e = n.as_table();
    if (!e) continue;
    const std::string entry_name = (*e)["name"].value_or((*e)["kind"].value_or(std::string()));
    if (entry_name == name) return e;
  }
  return nullptr;
}

double numberOr(const toml::table& t, const std::string& dotted, double fallback) {
  return numberAt(t, dotted).value_or(fallback);
}

/// A family's name, unit, swept key, search and one-line meaning; the rest
/// at its defaults (no entries, no fixed keys, a lasting disturbance).
Family family(std::string name, std::string unit, std::string swept, SearchSpec search, std::string meaning) {
  Family f;
  f.name = std::move(name);
  f.meaning = std::move(meaning);
  f.unit = std::move(unit);
  f.swept = std::move(swept);
  f.search = std::move(search);
  return f;
}

/// One key a swept value v sets: offset + sign · v / divisor (no offset when
/// it is 0, so that a 0 of the down or backward sign stays -0).
struct LinearKey {
  const char* key;
  double sign = 1.0;
  double divisor = 1.0;
  double offset = 0.0;
};

/// The keys of a family whose value maps linearly to each of `keys`.
std::function<KeyValues(double, const toml::table&)> linearKeys(std::vector<LinearKey> keys) {
  return [keys = std::move(keys)](double v, const toml::table&) {
    KeyValues out;
    for (const LinearKey& k : keys) {
      const double x = k.sign * v / k.divisor;
      out.emplace_back(k.key, k.offset == 0.0 ? x : k.offset + x);
    }
    return out;
  };
}

/// Impulse = force × duration (the force is constant over the push): the
/// push magnitude from the impulse v and the table's push duration.
std::function<KeyValues(double, const toml::table&)> impulseKeys(double default_duration) {
  return [default_duration](double v, const toml::table& t) {
    return KeyValues{{"disturbance.push.magnitude", v / numberOr(t, "disturbance.push.duration", default_duration)}};
  };
}

Family push(bool forward) {
  Family f = family(forward ? "push_forward" : "push_backward", "N s", "disturbance.push.magnitude",
                    {Harder::kLarger, 5.0, 0.0, 200.0, 0.0, 0.05, 0.1, {}},
                    std::string("impulse of a 0.1 s ") + (forward ? "forward" : "backward") +
                        " push on the torso, phase 0.3 of the step after touchdown 3");
  f.recovery = Recovery::kToUndisturbed;
  f.entries = {{"push", "push",
                {{"magnitude", 0.0},
                 {"direction_deg", forward ? 0.0 : 180.0},
                 {"duration", 0.1},
                 {"body", std::string("torso")},
                 {"after_touchdown", int64_t{3}},
                 {"phase", 0.3}}}};
  f.undisturbed = {{"disturbance.push.magnitude", 0.0}};
  f.keys = impulseKeys(0.1);
  return f;
}

/// A push inside one double support (no touchdowns to count from).
Family pushDsp() {
  Family f = family("push_dsp_forward", "N s", "disturbance.push.magnitude",
                    {Harder::kLarger, 0.5, 0.0, 100.0, 0.0, 0.05, 0.01, {}},
                    "impulse of a 10 ms forward push on the torso, 0.02 s into the double support");
  f.entries = {{"push", "push",
                {{"magnitude", 0.0},
                 {"direction_deg", 0.0},
                 {"duration", 0.01},
                 {"body", std::string("torso")},
                 {"start", 0.02}}}};
  f.undisturbed = {{"disturbance.push.magnitude", 0.0}};
  f.keys = impulseKeys(0.01);
  f.in_default = false;
  return f;
}

Family step(bool up) {
  Family f = family(up ? "step_up" : "step_down", "mm", "plant.step.height",
                    {Harder::kLarger, 10.0, 0.0, 100.0, 0.0, 0.05, 1.0, {}},
                    std::string("height of one unexpected stair ") + (up ? "up" : "down") +
                        ", its riser where touchdown 3 lands on the undisturbed walk");
  f.recovery = Recovery::kToUndisturbed;
  f.fixed = {{"plant.step.enabled", true}};
  f.undisturbed = {{"plant.step.enabled", false}};
  f.keys = linearKeys({{"plant.step.height", up ? 1.0 : -1.0, 1000.0}});
  f.riser_from_walk = true;
  f.terrain = TerrainSpan{"plant.step.x_start", "plant.step.length", up};
  return f;
}

Family slope(bool up) {
  Family f = family(up ? "slope_up" : "slope_down", "deg", "disturbance.slope.angle_deg",
                    {Harder::kLarger, 2.0, 0.0, 20.0, 0.0, 0.05, 0.25, {}},
                    std::string(up ? "uphill" : "downhill") + " slope angle, from 0.5 m ahead of the start");
  f.entries = {{"slope", "slope", {{"angle_deg", 0.0}, {"x_start", 0.5}}}};
  f.undisturbed_drops_entries = true;
  f.keys = linearKeys({{"disturbance.slope.angle_deg", up ? 1.0 : -1.0}});
  f.terrain = TerrainSpan{"disturbance.slope.x_start", "disturbance.slope.length", !up};
  return f;
}

double periodsPerMs(const toml::table& t) { return numberOr(t, "disturbance.rate.rate_hz", kDelayControlHz) / 1000.0; }

Family delay() {
  Family f = family("sensor_delay", "ms", "disturbance.delay.periods",
                    {Harder::kLarger, 2.0, 0.0, 200.0, 0.0, 0.05, 0.0, {}},
                    "delay of the whole measurement, the controller at 1 kHz (whole control periods)");
  f.entries = {{"control_rate", "rate", {{"rate_hz", kDelayControlHz}}},
               {"sensor_delay", "delay", {{"periods", int64_t{0}}}}};
  f.undisturbed = {{"disturbance.delay.periods", int64_t{0}}};
  f.keys = [](double v, const toml::table& t) {
    return KeyValues{{"disturbance.delay.periods", static_cast<int64_t>(std::llround(v * periodsPerMs(t)))}};
  };
  f.snap = [](double v, const toml::table& t) {
    const double k = periodsPerMs(t);
    return static_cast<double>(std::llround(v * k)) / k;
  };
  return f;
}

Family noise() {
  Family f = family("sensor_noise", "rad", "disturbance.noise.angle_std",
                    {Harder::kLarger, 0.005, 0.0, 0.5, 0.0, 0.05, 0.0005, {}},
                    "sigma of the Gaussian noise on every measured angle (rates: 10 x that in rad/s)");
  f.entries = {{"sensor_noise", "noise", {{"angle_std", 0.0}, {"velocity_std", 0.0}, {"seed", int64_t{7}}}}};
  f.undisturbed = {{"disturbance.noise.angle_std", 0.0}, {"disturbance.noise.velocity_std", 0.0}};
  f.keys = linearKeys({{"disturbance.noise.angle_std"}, {"disturbance.noise.velocity_std", kNoiseRateRatio}});
  return f;
}

Family torque() {
  Family f = family("torque_limit", "N m", "disturbance.limit.limit",
                    {Harder::kSmaller, 40.0, 0.5, 10000.0, 10000.0, 0.05, 0.5, {}},
                    "every joint torque clipped to +-limit");
  f.entries = {{"torque_limit", "limit", {{"limit", 10000.0}}}};
  f.undisturbed = {{"disturbance.limit.limit", 10000.0}};
  f.keys = linearKeys({{"disturbance.limit.limit"}});
  return f;
}

Family lag() {
  Family f = family("motor_lag", "ms", "disturbance.lag.time_constant",
                    {Harder::kLarger, 5.0, 0.0, 1000.0, 0.0, 0.05, 0.25, {}},
                    "time constant of first-order motors on every joint");
  f.entries = {{"motor_lag", "lag", {{"time_constant", 0.005}}}};
  f.undisturbed_drops_entries = true;
  f.keys = [](double v, const toml::table&) {
    return KeyValues{{"disturbance.lag.time_constant", std::max(v, 1e-3) / 1000.0}};
  };
  return f;
}

Family mass(bool heavier) {
  Family f = family(heavier ? "mass_error_plus" : "mass_error_minus", "1", "controller.mismatch.mass",
                    {Harder::kLarger, 0.1, 0.0, heavier ? 4.0 : 0.75, 0.0, 0.05, 0.01, {}},
                    std::string("every link mass of the controller's model x (1 ") + (heavier ? "+" : "-") + " e)");
  f.undisturbed = {{"controller.mismatch.mass", 1.0}};
  f.keys = linearKeys({{"controller.mismatch.mass", heavier ? 1.0 : -1.0, 1.0, 1.0}});
  return f;
}

Family friction() {
  Family f = family("low_friction", "1", "plant.friction",
                    {Harder::kSmaller, 0.5, 0.001, 5.0, 1.0, 0.05, 0.01, {}},
                    "sliding friction coefficient of every geom");
  f.keys = linearKeys({{"plant.friction"}});
  return f;
}

Family soft() {
  Family f = family("soft_ground", "1/s^2", "plant.contact_stiffness",
                    {Harder::kSmaller, 1000.0, 100.0, 1e6, 1e6, 0.05, 10.0, {}},
                    "contact stiffness (solref -k) of the soft plant");
  f.fixed = {{"plant.contact", std::string("soft")}};
  f.keys = linearKeys({{"plant.contact_stiffness"}});
  return f;
}

}  // namespace

std::optional<double> numberAt(const toml::table& table, const std::string& dotted) {
  const toml::node* n = nullptr;
  if (harness::isDisturbanceKey(dotted)) {
    const size_t a = dotted.find('.'), b = dotted.find('.', a + 1);
    const toml::table* e = entryNamed(table, dotted.substr(a + 1, b - a - 1));
    if (e) n = e->get(dotted.substr(b + 1));
  } else {
    n = table.at_path(dotted).node();
  }
  if (!n) return std::nullopt;
  if (auto d = n->value<double>()) return *d;
  return std::nullopt;
}

const std::vector<Family>& cardFamilies() {
  static const std::vector<Family> all = {push(true),  push(false), step(true),  step(false), slope(true),
                                          slope(false), delay(),    noise(),     torque(),    lag(),
                                          mass(true),  mass(false), friction(), soft(), pushDsp()};
  return all;
}

const Family* findFamily(const std::string& name) {
  for (const Family& f : cardFamilies())
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace fivelink::card
