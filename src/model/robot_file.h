#pragma once
/// A robot file (models/robots/<name>.toml, format in docs/robots.md): the
/// physical parameters the analytic model needs plus what the MuJoCo plant
/// needs (foot, actuators, geometry, contact). loadRobotFile() checks every
/// key and range; an error is one line "FILE:LINE: key 'k' = v is outside
/// [lo, hi] (unit)" (std::invalid_argument), unknown keys are errors too.
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/params.h"

namespace fivelink::model {

enum class FootType { kPoint, kFlat };

struct FootSpec {
  FootType type = FootType::kPoint;
  double radius = 0.005;                ///< m, contact sphere(s)
  double mass = 0.0;                    ///< kg (flat foot only)
  double com = 0.0;                     ///< m ahead of the ankle (flat foot only)
  std::array<double, 3> inertia{};      ///< kg·m² about the COM, (x, y planar, z) (flat foot)
  double heel = 0.0, toe = 0.0;         ///< m ahead of the ankle, heel < 0 < toe (flat foot)
};

/// MuJoCo contact parameters of one plant family (rigid or soft).
struct ContactSpec {
  std::array<double, 2> solref{};  ///< direct (−k, −b)
  std::array<double, 5> solimp{};
  double timestep = 0.0;           ///< s
};

struct RobotDescription {
  std::string path;         ///< the file it was read from
  std::string description;  ///< one line
  PhysicalParams params;    ///< COMs converted to params.h's reference ends
  double torso_radius = 0.0, thigh_radius = 0.0, shank_radius = 0.0;  ///< capsules, m
  double shank_capsule_end = 0.0;  ///< m below the knee where the shank capsule ends
  FootSpec foot;
  std::vector<std::string> actuated;  ///< of "hip", "knee", "ankle"
  double torque_limit = 0.0;          ///< N·m, inf = none
  double armature = 0.0;              ///< kg·m² per actuated joint
  std::array<double, 3> friction{};   ///< sliding, torsional, rolling
  ContactSpec rigid, soft;

  bool anklesActuated() const;
  /// The contact family "rigid" or "soft"; throws on another name.
  const ContactSpec& contact(const std::string& family) const;
};

RobotDescription loadRobotFile(const std::string& path);
/// The same reader on text already in memory (`source` names it in errors):
/// what loadRobotFile does after reading the file.
RobotDescription parseRobotText(std::string_view text, const std::string& source);

/// A robot name (a file models/robots/<name>.toml under the data root) or a
/// path to a .toml file (contains '/' or ends in .toml) -> the file's path.
/// Throws std::invalid_argument listing the known names for an unknown name.
std::string robotFilePath(const std::string& name_or_path);
/// loadRobotFile(robotFilePath(name_or_path)), kept once per process per
/// file text (an edited file is read again).
RobotDescription loadRobot(const std::string& name_or_path);
/// The same, shared with the cache (no copy of the description).
std::shared_ptr<const RobotDescription> loadRobotShared(const std::string& name_or_path);
/// Names of the files under <data root>/models/robots, sorted.
std::vector<std::string> robotNames();

}  // namespace fivelink::model
