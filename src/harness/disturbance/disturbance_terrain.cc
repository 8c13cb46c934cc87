// Terrain kinds: stairs, a single step, slope and rough ground, as boxes and the ground
// plane of a TerrainPlan (plant_setup.cc builds them in MuJoCo): their keys,
// rules, run-time classes and registrations.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "harness/disturbance/disturbance_registry.h"

namespace fivelink::harness {
namespace {

constexpr double kRunOn = 20.0;  ///< m, length of a last tread / a run-in platform
/// m: a run-in platform reaches back at least this far behind the run's
/// start (its base foot; the other foot is within a step of it), so a slope
/// or a flight down that begins more than kRunOn ahead still has the robot
/// start on the flat run-in, not on the tilted or lowered plane behind it.
constexpr double kRunInBehindStart = 5.0;

/// Where the run-in platform before `x` begins: `length` (kRunOn) before it, or earlier.
double runInStart(const TerrainPlan& plan, double x, double length = kRunOn) {
  return std::min(x - length, plan.start_x - kRunInBehindStart);
}

class Stairs final : public Disturbance {
 public:
  using Disturbance::Disturbance;
  void addTerrain(TerrainPlan& plan) const override {
    std::vector<double> x, h;
    if (spec().has("positions")) {
      x = spec().list("positions");
      h = spec().list("heights");
    } else {
      const int n = static_cast<int>(spec().integer("count"));
      for (int i = 0; i < n; ++i) {
        x.push_back(spec().number("x_start") + i * spec().number("tread"));
        h.push_back((i + 1) * spec().number("height"));
      }
    }
    const double low = std::min(plan.ground_z, *std::min_element(h.begin(), h.end()));
    if (low < plan.ground_z) {  // a flight down: lower the plane, start on a platform at the old ground
      const double from = runInStart(plan, x.front());
      plan.boxes.push_back({from, x.front() - from, low, plan.ground_z});
      plan.ground_z = low;
    }
    for (size_t i = 0; i < x.size(); ++i) {
      const double len = i + 1 < x.size() ? x[i + 1] - x[i] : kRunOn;
      if (h[i] > low) plan.boxes.push_back({x[i], len, low, h[i]});
    }
    if (!plan.first_riser) plan.first_riser = x.front();
  }
};

/// Positions and heights together, instead of the regular flight; positions increasing.
void stairsRules(DisturbanceSpec& d) {
  auto given = [&](const char* k) { return d.given.count(k) > 0; };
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
}

DisturbanceKind stairsKind() {
  return DisturbanceKind{
      .kind = "stairs",
      .family = "terrain",
      .summary = "a flight of box steps up or down, evenly spaced or at given positions",
      .meaning = "a flight of box steps (MuJoCo boxes): `count` risers of `height` every "
                 "`tread` from `x_start`, or one riser at each of `positions` up to the tread "
                 "height of `heights`; the last tread runs on for 20 m. A flight down (heights "
                 "< 0) lowers the ground plane and starts the robot on a platform at 0",
      .keys = {numberKey("x_start", -5.0, 50.0, "m", "the first riser", 0.5),
               numberKey("height", -0.1, 0.1, "m", "rise per step (< 0: down)", 0.02),
               numberKey("tread", 0.0, 5.0, "m", "tread length", 0.4, true),
               integerKey("count", 1, 100, "number of steps", 3),
               numberListKey("positions", -5.0, 100.0, "m",
                             "riser x, increasing (with `heights`, instead of the four above)"),
               numberListKey("heights", -1.0, 1.0, "m", "tread height after each riser")},
      .rules = stairsRules};
}

/// One box step from the ground: an up-step's tread of `length` from x_start
/// (its far end is a step down of the same height), or a down-step's
/// platform of `length`, at least kRunOn, ending at x_start and reaching
/// back past the run's start (the plane stays, so the ground after the
/// edge does not end).
class Step final : public Disturbance {
 public:
  using Disturbance::Disturbance;
  void addTerrain(TerrainPlan& plan) const override {
    const double x = spec().number("x_start"), h = spec().number("height"), z = plan.ground_z;
    const double length = spec().number("length");
    if (h > 0.0) {
      plan.boxes.push_back({x, length, z, z + h});
    } else {
      const double platform = std::max(length, kRunOn), from = runInStart(plan, x, platform);
      plan.boxes.push_back({from, from == x - platform ? platform : x - from, z, z - h});
    }
    if (!plan.first_riser) plan.first_riser = x;
  }
};

DisturbanceKind stepKind() {
  return DisturbanceKind{
      .kind = "step",
      .family = "terrain",
      .summary = "one box step up or down (what [plant.step] is read as)",
      .meaning = "one box step on the ground: `height` > 0 an up-step `length` long from "
                 "`x_start` (its far end is a step down of the same height: a walk meant to meet "
                 "one step ends before it); `height` < 0 a down-step: the robot starts on a "
                 "platform |height| high, `length` long but at least 20 m (and reaching at least "
                 "5 m behind the start), that ends at `x_start` (the ground plane stays where it is). "
                 "[plant.step] is this entry written under [plant]",
      .keys = {numberKey("x_start", -5.0, 50.0, "m", "the step edge", 0.5),
               numberKey("height", -0.1, 0.1, "m", "up (> 0) or down (< 0)", 0.02),
               numberKey("length", 0.0, 200.0, "m", "an up-step's tread, a down-step's platform (at least 20 m)", 5.0, true)},
      .rules = [](DisturbanceSpec& d) {
        requireRule(d.number("height") != 0.0, fmt::format("{} = 0 is no step", d.whereOf("height")));
      }};
}

class Slope final : public Disturbance {
 public:
  using Disturbance::Disturbance;
  void addTerrain(TerrainPlan& plan) const override {
    const double a = spec().number("angle_deg") * M_PI / 180.0, x0 = spec().number("x_start");
    if (a > 0.0) {
      // Uphill: the plane tilted through (x0, 0), a flat run-in box over it before x0.
      plan.slope_angle = a;
      plan.slope_x = x0;
      const double from = runInStart(plan, x0), len = x0 - from;
      plan.boxes.push_back({from, len, plan.ground_z - len * std::tan(a) - 0.1, plan.ground_z});
    } else {
      // Downhill: a plane cannot end, so the slope is a pitched box whose face
      // runs `length` m in x from (x0, 0) down, after a flat run-in box, over
      // the plane lowered 1 m below the face's far end (a drop a walk meant to
      // meet one slope ends before).
      const double face = spec().number("length") / std::cos(a);
      const double low = plan.ground_z + face * std::sin(a) - 1.0, top = plan.ground_z;
      const double from = runInStart(plan, x0);
      plan.boxes.push_back({from, x0 - from, low, top});
      plan.boxes.push_back({x0, face, top - 0.5, top, a});
      plan.ground_z = low;
    }
  }
};

DisturbanceKind slopeKind() {
  return DisturbanceKind{
      .kind = "slope",
      .family = "terrain",
      .summary = "the ground tilted up or down from a point after a flat run-in",
      .meaning = "a slope from (x_start, 0) after a flat run-in (a box whose top is z = 0): "
                 "uphill (> 0) the ground plane tilted (its geom_quat) through that point, "
                 "without end; downhill (a plane cannot end) a box pitched by the angle whose "
                 "face runs `length` in x, over the plane lowered 1 m below its far end",
      .keys = {numberKey("angle_deg", -20.0, 20.0, "deg", "inclination, uphill in +x > 0", 2.0),
               numberKey("x_start", -5.0, 50.0, "m", "where the slope crosses z = 0", 0.0),
               numberKey("length", 0.0, 200.0, "m", "a downhill slope's length in x (uphill: unused)", 30.0, true)},
      .rules = [](DisturbanceSpec& d) {
        requireRule(d.number("angle_deg") != 0.0, fmt::format("{} = 0 is flat ground", d.whereOf("angle_deg")));
      }};
}

class Rough final : public Disturbance {
 public:
  using Disturbance::Disturbance;
  void addTerrain(TerrainPlan& plan) const override {
    uint64_t state = static_cast<uint64_t>(spec().integer("seed"));
    auto uniform = [&state] {
      uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    const double bl = spec().number("block_length"), x0 = spec().number("x_start");
    const int n = static_cast<int>(std::ceil(spec().number("length") / bl - 1e-9));
    for (int i = 0; i < n; ++i) {
      double h;
      if (spec().has("max_height")) {
        h = spec().number("max_height") * uniform();
      } else {  // |N(0, σ)| by Box–Muller
        const double u1 = 1.0 - uniform(), u2 = uniform();
        h = spec().number("height_std") * std::abs(std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2));
      }
      if (h > 1e-6) plan.boxes.push_back({x0 + i * bl, bl, plan.ground_z, plan.ground_z + h});
    }
  }
};

/// Either half-normal or uniform heights; half-normal of 0.005 m by default.
void roughRules(DisturbanceSpec& d) {
  auto given = [&](const char* k) { return d.given.count(k) > 0; };
  requireRule(!(given("height_std") && given("max_height")),
              fmt::format("{}: give either 'height_std' or 'max_height'", d.whereOf("max_height")));
  if (!given("max_height") && !given("height_std")) d.values["height_std"] = 0.005;
}

DisturbanceKind roughKind() {
  return DisturbanceKind{
      .kind = "rough",
      .family = "terrain",
      .summary = "blocks of random height on the ground over a stretch, seeded",
      .meaning = "blocks of random height on the ground, each `block_length` long, over "
                 "[x_start, x_start + length]: |N(0, height_std)| or U(0, max_height), seeded "
                 "(splitmix64). The run compiles its own MJCF with one box per block",
      .keys = {integerKey("seed", 0, 2147483647, "seed of the heights", 1),
               numberKey("height_std", 0.0, 0.05, "m", "σ of the half-normal heights", std::nullopt, false,
                         "0.005 unless `max_height`"),
               numberKey("max_height", 0.0, 0.05, "m", "instead of `height_std`: uniform heights up to this",
                         std::nullopt, true, "none"),
               numberKey("block_length", 0.02, 2.0, "m", "length of one block", 0.1),
               numberKey("x_start", -5.0, 50.0, "m", "start of the rough patch", 0.3),
               numberKey("length", 0.0, 50.0, "m", "length of the rough patch", 5.0, true)},
      .rules = roughRules};
}

}  // namespace

FIVELINK_REGISTER_DISTURBANCE(Stairs, stairsKind());
FIVELINK_REGISTER_DISTURBANCE(Step, stepKind());
FIVELINK_REGISTER_DISTURBANCE(Slope, slopeKind());
FIVELINK_REGISTER_DISTURBANCE(Rough, roughKind());

}  // namespace fivelink::harness
