#include "harness/disturbance/disturbance.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "harness/config/scenario.h"
#include "harness/disturbance/disturbance_registry.h"

namespace fivelink::harness {

DisturbanceRecord Disturbance::record() const {
  DisturbanceRecord r;
  r.kind = spec_.kind;
  r.name = spec_.name;
  r.values = spec_.values;
  return r;
}

std::unique_ptr<Disturbance> makeDisturbance(const DisturbanceSpec& spec) {
  const DisturbanceFactory make = findDisturbanceFactory(spec.kind);
  if (!make)
    throw ScenarioError(fmt::format("{}: unknown disturbance kind '{}' (registered: {})", spec.where, spec.kind,
                                    fmt::join(disturbanceKindNames(), ", ")));
  return make(spec);
}

std::vector<std::unique_ptr<Disturbance>> makeDisturbances(const std::vector<DisturbanceSpec>& specs) {
  std::vector<std::unique_ptr<Disturbance>> out;
  for (const DisturbanceSpec& s : specs) out.push_back(makeDisturbance(s));
  return out;
}

TerrainPlan terrainPlan(const std::vector<DisturbanceSpec>& specs, double start_x) {
  TerrainPlan plan;
  plan.start_x = start_x;
  for (const DisturbanceSpec& s : specs) makeDisturbance(s)->addTerrain(plan);
  return plan;
}

namespace {
/// The surface at x: (height, inclination).
std::pair<double, double> surfaceAt(const TerrainPlan& p, double x) {
  double h = p.ground_z, a = 0.0;
  if (p.slope_angle) {
    h = p.ground_z + (x - p.slope_x) * std::tan(*p.slope_angle);
    a = *p.slope_angle;
  }
  for (const TerrainBox& b : p.boxes) {
    const double run = b.length * std::cos(b.pitch);
    const double top = b.z_top + (x - b.x_start) * std::tan(b.pitch);
    if (x >= b.x_start && x < b.x_start + run && top >= h) {
      h = top;
      a = b.pitch;
    }
  }
  return {h, a};
}
}  // namespace

double TerrainPlan::heightAt(double x) const { return surfaceAt(*this, x).first; }
double TerrainPlan::angleAt(double x) const { return surfaceAt(*this, x).second; }

}  // namespace fivelink::harness
