#pragma once
/// What a compiled MJCF plant says about the robot, and where it differs from
/// a robot file: the mismatch between the engine model and the hand-derived
/// analytic model (`fivelink check-model`, the summary of a run with a user MJCF).
#include <string>
#include <vector>

#include "engine/mujoco_runtime.h"
#include "model/params.h"
#include "model/robot_file.h"

namespace fivelink::engine {

/// One quantity that differs: link ("torso", "l_thigh", ..., "l_foot", "world"),
/// quantity ("mass", "inertia", "com", "com_x", "length", "foot_radius", "gravity"),
/// the robot file's value and the MJCF's, in SI units.
struct ModelDifference {
  std::string link, quantity;
  double robot = 0.0, mjcf = 0.0;
  double relative() const;  ///< |mjcf - robot| / max(|robot|, 1e-12)
};

/// The physical parameters held by a plant built to the naming convention of
/// engine/plant.h: body_mass, the out-of-plane (y) inertia about the COM
/// (body_iquat applied), the COM along each link measured from the ends of
/// model/params.h, lengths from the shank body and foot-tip site offsets,
/// gravity from opt.gravity. Flat-foot bodies are not part of PhysicalParams.
/// Throws std::runtime_error naming `label` for a missing body or site.
model::PhysicalParams physicalParamsOfModel(const mjModel_* m, const std::string& label);

/// Every quantity where the compiled MJCF `m` and the robot file `robot`
/// differ by more than `rel_tol` (relative; MJCF text rounding is below 1e-12).
std::vector<ModelDifference> compareModelWithRobot(const mjModel_* m, const std::string& label,
                                                   const model::RobotDescription& robot,
                                                   double rel_tol = 1e-9);

}  // namespace fivelink::engine
