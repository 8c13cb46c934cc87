#include "harness/disturbance.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "harness/scenario.h"

namespace fivelink::harness {

DisturbanceRecord Disturbance::record() const {
  DisturbanceRecord r;
  r.kind = spec_.kind;
  r.name = spec_.name;
  r.values = spec_.values;
  return r;
}

std::unique_ptr<Disturbance> makeDisturbance(const DisturbanceSpec& spec, const model::FiveLinkModel& truth) {
  const DisturbanceKind* kind = findDisturbanceKind(spec.kind);
  if (!kind) throw ScenarioError(fmt::format("{}: unknown disturbance kind '{}'", spec.where, spec.kind));
  if (kind->family == "push") return makePush(spec);
  if (kind->family == "terrain") return makeTerrain(spec);
  if (kind->family == "sensing") return makeSensing(spec, truth);
  return makeActuation(spec);
}

std::vector<std::unique_ptr<Disturbance>> makeDisturbances(const std::vector<DisturbanceSpec>& specs,
                                                           const model::FiveLinkModel& truth) {
  std::vector<std::unique_ptr<Disturbance>> out;
  for (const DisturbanceSpec& s : specs) out.push_back(makeDisturbance(s, truth));
  return out;
}

TerrainPlan terrainPlan(const std::vector<DisturbanceSpec>& specs) {
  TerrainPlan plan;
  for (const DisturbanceSpec& s : specs) {
    const DisturbanceKind* kind = findDisturbanceKind(s.kind);
    if (kind && kind->family == "terrain") makeTerrain(s)->addTerrain(plan);
  }
  return plan;
}

double TerrainPlan::heightAt(double x) const {
  double h = ground_z;
  if (slope_angle) h = ground_z + (x - slope_x) * std::tan(*slope_angle);
  for (const TerrainBox& b : boxes)
    if (x >= b.x_start && x < b.x_start + b.length) h = std::max(h, b.z_top);
  return h;
}

}  // namespace fivelink::harness
