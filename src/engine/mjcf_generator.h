#pragma once
/// The MJCF of a robot file (model/robot_file.h): one description, two plant
/// families. Rigid and soft plants differ only in the default geom's
/// solref/solimp and the timestep (docs/contact.md). The names follow the
/// convention of engine/plant.h (root_x, root_z, root_pitch; <p>_hip,
/// <p>_knee[, <p>_ankle]; <p>_foot_tip; <joint>_motor; step0..3; "stand").
#include <string>

#include "model/robot_file.h"

namespace fivelink::engine {

/// The MJCF document of `robot` with contact family `contact` ("rigid" or
/// "soft"; std::invalid_argument otherwise).
std::string generateMjcf(const model::RobotDescription& robot, const std::string& contact);

}  // namespace fivelink::engine
