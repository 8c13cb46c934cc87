#pragma once
/// The ground a scenario's terrain disturbances describe, as MuJoCo geometry:
/// axis-aligned boxes (the MJCF's step boxes; more are compiled in when a run
/// needs them) and the ground plane's height and tilt.
#include <optional>
#include <vector>

namespace fivelink::harness {

struct TerrainBox {
  double x_start = 0.0, length = 0.0;  ///< m
  double z_bottom = 0.0, z_top = 0.0;  ///< m
  /// ≠ 0: a box pitched by this angle (rad): its top face runs `length` from
  /// (x_start, z_top) along (cos, sin)(pitch), z_top − z_bottom deep.
  double pitch = 0.0;
};

struct TerrainPlan {
  std::vector<TerrainBox> boxes;
  double ground_z = 0.0;                 ///< height of the plane at slope_x, m
  std::optional<double> slope_angle;     ///< rad, uphill > 0
  double slope_x = 0.0;                  ///< m, the plane's pivot
  std::optional<double> first_riser;     ///< m, x of the first stair riser (walking metrics)
  double start_x = 0.0;                  ///< m, the run's base foot at the start (initial.base_x)
  bool empty() const { return boxes.empty() && !slope_angle && ground_z == 0.0; }
  /// Height of the terrain surface at x (plane or the highest box top over x), m.
  double heightAt(double x) const;
  /// Inclination (rad) of that surface at x.
  double angleAt(double x) const;
};

}  // namespace fivelink::harness
