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

Family push(bool forward) {
  Family f;
  f.name = forward ? "push_forward" : "push_backward";
  f.meaning = std::string("impulse of a 0.1 s ") + (forward ? "forward" : "backward") +
              " push on the torso, phase 0.3 of the step after touchdown 3";
  f.unit = "N s";
  f.swept = "disturbance.push.magnitude";
  f.recovery = Recovery::kToUndisturbed;
  f.search = {Harder::kLarger, 5.0, 0.0, 200.0, 0.0, 0.05, 0.1, {}};
  f.entries = {{"push", "push",
                {{"magnitude", 0.0},
                 {"direction_deg", forward ? 0.0 : 180.0},
                 {"duration", 0.1},
                 {"body", std::string("torso")},
                 {"after_touchdown", int64_t{3}},
                 {"phase", 0.3}}}};
  f.undisturbed = {{"disturbance.push.magnitude", 0.0}};
  // Impulse = force × duration (the force is constant over the push).
  f.keys = [](double v, const toml::table& t) {
    return KeyValues{{"disturbance.push.magnitude", v / numberOr(t, "disturbance.push.duration", 0.1)}};
  };
  return f;
}

/// A push inside one double support (no touchdowns to count from).
Family pushDsp() {
  Family f;
  f.name = "push_dsp_forward";
  f.meaning = "impulse of a 10 ms forward push on the torso, 0.02 s into the double support";
  f.unit = "N s";
  f.swept = "disturbance.push.magnitude";
  f.search = {Harder::kLarger, 0.5, 0.0, 100.0, 0.0, 0.05, 0.01, {}};
  f.entries = {{"push", "push",
                {{"magnitude", 0.0},
                 {"direction_deg", 0.0},
                 {"duration", 0.01},
                 {"body", std::string("torso")},
                 {"start", 0.02}}}};
  f.undisturbed = {{"disturbance.push.magnitude", 0.0}};
  f.keys = [](double v, const toml::table& t) {
    return KeyValues{{"disturbance.push.magnitude", v / numberOr(t, "disturbance.push.duration", 0.01)}};
  };
  f.in_default = false;
  return f;
}

Family step(bool up) {
  Family f;
  f.name = up ? "step_up" : "step_down";
  f.meaning = std::string("height of one unexpected stair ") + (up ? "up" : "down") +
              ", its riser where touchdown 3 lands on the undisturbed walk";
  f.unit = "mm";
  f.swept = "plant.step.height";
  f.recovery = Recovery::kToUndisturbed;
  f.search = {Harder::kLarger, 10.0, 0.0, 100.0, 0.0, 0.05, 1.0, {}};
  f.fixed = {{"plant.step.enabled", true}};
  f.undisturbed = {{"plant.step.enabled", false}};
  f.keys = [up](double v, const toml::table&) {
    return KeyValues{{"plant.step.height", (up ? 1.0 : -1.0) * v / 1000.0}};
  };
  f.riser_from_walk = true;
  return f;
}

Family slope(bool up) {
  Family f;
  f.name = up ? "slope_up" : "slope_down";
  f.meaning = std::string(up ? "uphill" : "downhill") + " slope angle, from 0.5 m ahead of the start";
  f.unit = "deg";
  f.swept = "disturbance.slope.angle_deg";
  f.search = {Harder::kLarger, 2.0, 0.0, 20.0, 0.0, 0.05, 0.25, {}};
  f.entries = {{"slope", "slope", {{"angle_deg", 0.0}, {"x_start", 0.5}}}};
  f.undisturbed_drops_entries = true;
  f.keys = [up](double v, const toml::table&) {
    return KeyValues{{"disturbance.slope.angle_deg", up ? v : -v}};
  };
  return f;
}

double periodsPerMs(const toml::table& t) { return numberOr(t, "disturbance.rate.rate_hz", kDelayControlHz) / 1000.0; }

Family delay() {
  Family f;
  f.name = "sensor_delay";
  f.meaning = "delay of the whole measurement, the controller at 1 kHz (whole control periods)";
  f.unit = "ms";
  f.swept = "disturbance.delay.periods";
  f.search = {Harder::kLarger, 2.0, 0.0, 200.0, 0.0, 0.05, 0.0, {}};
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
  Family f;
  f.name = "sensor_noise";
  f.meaning = "sigma of the Gaussian noise on every measured angle (rates: 10 x that in rad/s)";
  f.unit = "rad";
  f.swept = "disturbance.noise.angle_std";
  f.search = {Harder::kLarger, 0.005, 0.0, 0.5, 0.0, 0.05, 0.0005, {}};
  f.entries = {{"sensor_noise", "noise", {{"angle_std", 0.0}, {"velocity_std", 0.0}, {"seed", int64_t{7}}}}};
  f.undisturbed = {{"disturbance.noise.angle_std", 0.0}, {"disturbance.noise.velocity_std", 0.0}};
  f.keys = [](double v, const toml::table&) {
    return KeyValues{{"disturbance.noise.angle_std", v}, {"disturbance.noise.velocity_std", kNoiseRateRatio * v}};
  };
  return f;
}

Family torque() {
  Family f;
  f.name = "torque_limit";
  f.meaning = "every joint torque clipped to +-limit";
  f.unit = "N m";
  f.swept = "disturbance.limit.limit";
  f.search = {Harder::kSmaller, 40.0, 0.5, 10000.0, 10000.0, 0.05, 0.5, {}};
  f.entries = {{"torque_limit", "limit", {{"limit", 10000.0}}}};
  f.undisturbed = {{"disturbance.limit.limit", 10000.0}};
  f.keys = [](double v, const toml::table&) { return KeyValues{{"disturbance.limit.limit", v}}; };
  return f;
}

Family lag() {
  Family f;
  f.name = "motor_lag";
  f.meaning = "time constant of first-order motors on every joint";
  f.unit = "ms";
  f.swept = "disturbance.lag.time_constant";
  f.search = {Harder::kLarger, 5.0, 0.0, 1000.0, 0.0, 0.05, 0.25, {}};
  f.entries = {{"motor_lag", "lag", {{"time_constant", 0.005}}}};
  f.undisturbed_drops_entries = true;
  f.keys = [](double v, const toml::table&) {
    return KeyValues{{"disturbance.lag.time_constant", std::max(v, 1e-3) / 1000.0}};
  };
  return f;
}

Family mass(bool heavier) {
  Family f;
  f.name = heavier ? "mass_error_plus" : "mass_error_minus";
  f.meaning = std::string("every link mass of the controller's model x (1 ") + (heavier ? "+" : "-") + " e)";
  f.unit = "1";
  f.swept = "controller.mismatch.mass";
  f.search = {Harder::kLarger, 0.1, 0.0, heavier ? 4.0 : 0.75, 0.0, 0.05, 0.01, {}};
  f.undisturbed = {{"controller.mismatch.mass", 1.0}};
  f.keys = [heavier](double v, const toml::table&) {
    return KeyValues{{"controller.mismatch.mass", heavier ? 1.0 + v : 1.0 - v}};
  };
  return f;
}

Family friction() {
  Family f;
  f.name = "low_friction";
  f.meaning = "sliding friction coefficient of every geom";
  f.unit = "1";
  f.swept = "plant.friction";
  f.search = {Harder::kSmaller, 0.5, 0.001, 5.0, 1.0, 0.05, 0.01, {}};
  f.keys = [](double v, const toml::table&) { return KeyValues{{"plant.friction", v}}; };
  return f;
}

Family soft() {
  Family f;
  f.name = "soft_ground";
  f.meaning = "contact stiffness (solref -k) of the soft plant";
  f.unit = "1/s^2";
  f.swept = "plant.contact_stiffness";
  f.search = {Harder::kSmaller, 1000.0, 100.0, 1e6, 1e6, 0.05, 10.0, {}};
  f.fixed = {{"plant.contact", std::string("soft")}};
  f.keys = [](double v, const toml::table&) { return KeyValues{{"plant.contact_stiffness", v}}; };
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
