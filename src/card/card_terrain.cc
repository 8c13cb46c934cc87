#include "card/card_terrain.h"

#include <algorithm>
#include <cmath>

#include "harness/sweep/sweep_spec.h"

namespace fivelink::card {
namespace {

bool setGives(const CardOptions& o, const std::string& key) {
  return std::any_of(o.sets.begin(), o.sets.end(), [&](const auto& kv) { return kv.first == key; });
}

/// The mean step of the undisturbed walk (m): its touchdown span over its steps; 0 with fewer than 2.
double meanStep(const std::vector<double>& x) {
  return x.size() < 2 ? 0.0 : (x.back() - x.front()) / static_cast<double>(x.size() - 1);
}

nlohmann::json numberOrNull(std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

}  // namespace

double coveringLength(double start_x, const std::vector<double>& x_touchdown) {
  const double reach = x_touchdown.empty() ? 0.0 : x_touchdown.back() - start_x;
  return std::max(1.0, std::ceil(2.0 * reach));
}

void coverProbe(const CardOptions& o, const Family& f, toml::table& t, const Undisturbed& u) {
  if (!f.terrain || setGives(o, f.terrain->length_key) || u.x_touchdown.empty()) return;
  const double start = numberAt(t, f.terrain->start_key).value_or(0.0);
  harness::setValue(t, f.terrain->length_key, coveringLength(start, u.x_touchdown));
}

nlohmann::json terrainJson(const Family& f, const toml::table& t, const Undisturbed& u,
                           std::optional<double> farthest) {
  if (!f.terrain) return nullptr;
  const TerrainSpan& s = *f.terrain;
  const double start = numberAt(t, s.start_key).value_or(0.0);
  const std::optional<double> length = numberAt(t, s.length_key);
  std::optional<double> edge;
  if (s.ends_ahead && length) edge = start + *length;
  const bool covers = !edge || !farthest || *farthest + meanStep(u.x_touchdown) < *edge;
  return {{"start_key", s.start_key},
          {"start_x", start},
          {"length_key", s.length_key},
          {"length", numberOrNull(length)},
          {"far_edge_x", numberOrNull(edge)},
          {"undisturbed_last_touchdown_x",
           numberOrNull(u.x_touchdown.empty() ? std::nullopt : std::optional<double>(u.x_touchdown.back()))},
          {"farthest_touchdown_x", numberOrNull(farthest)},
          {"covers_probe", covers}};
}

}  // namespace fivelink::card
