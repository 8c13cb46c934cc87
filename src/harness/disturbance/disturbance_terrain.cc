// Terrain kinds: stairs, a single step, slope and rough ground, as boxes and the ground
// plane of a TerrainPlan (plant_setup.cc builds them in MuJoCo).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "harness/disturbance/disturbance.h"

namespace fivelink::harness {
namespace {

constexpr double kRunOn = 20.0;  ///< m, length of a last tread / a run-in platform
constexpr double kSlope = 30.0;  ///< m, length of a downhill slope's face
/// m: a run-in platform reaches back at least this far behind the run's
/// start (its base foot; the other foot is within a step of it), so a slope
/// or a flight down that begins more than kRunOn ahead still has the robot
/// start on the flat run-in, not on the tilted or lowered plane behind it.
constexpr double kRunInBehindStart = 5.0;

/// Where the run-in platform before `x` begins: kRunOn before it, or earlier.
double runInStart(const TerrainPlan& plan, double x) {
  return std::min(x - kRunOn, plan.start_x - kRunInBehindStart);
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

/// One box step from the ground: an up-step of `length` from x_start, or a
/// down-step's platform of kRunOn ending at x_start (the plane stays).
class Step final : public Disturbance {
 public:
  using Disturbance::Disturbance;
  void addTerrain(TerrainPlan& plan) const override {
    const double x = spec().number("x_start"), h = spec().number("height"), z = plan.ground_z;
    if (h > 0.0) plan.boxes.push_back({x, spec().number("length"), z, z + h});
    else plan.boxes.push_back({x - kRunOn, kRunOn, z, z - h});
    if (!plan.first_riser) plan.first_riser = x;
  }
};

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
      // Downhill: a plane cannot end, so the slope is a pitched box of kSlope m
      // from (x0, 0) down, after a flat run-in box, over the plane lowered below both.
      const double low = plan.ground_z + kSlope * std::sin(a) - 1.0, top = plan.ground_z;
      const double from = runInStart(plan, x0);
      plan.boxes.push_back({from, x0 - from, low, top});
      plan.boxes.push_back({x0, kSlope, top - 0.5, top, a});
      plan.ground_z = low;
    }
  }
};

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

}  // namespace

std::unique_ptr<Disturbance> makeTerrain(const DisturbanceSpec& spec) {
  if (spec.kind == "stairs") return std::make_unique<Stairs>(spec);
  if (spec.kind == "step") return std::make_unique<Step>(spec);
  if (spec.kind == "slope") return std::make_unique<Slope>(spec);
  return std::make_unique<Rough>(spec);
}

}  // namespace fivelink::harness
