#pragma once
/// HZD gait files (models/gaits/*_hzd*.json; the format is docs/hzd.md
/// "The HZD gait file"):
/// {
///   "format": "fivelink-gait-v1", "method": "hzd",
///   "robot": {"name", "file", "hash"},        // as in every gait file (gait_file.h)
///   "stance_leg": "left", "step_length": 0.35, "mu": 0.5,
///   "phase":   {"c0": 0, "c": [5], "theta_plus": .., "theta_minus": ..},   // rad
///   "outputs": {"h0": [4], "H0": [[5] x 4]},                              // rad, 1
///   "bezier":  {"degree": M, "alpha": [[M+1] x 4]},                        // rad
///   "predicted": {...}, "solver": {...}, "notes": ...   // records, re-derived by `gait analyze`
/// }
/// Only format, method, robot, stance_leg, step_length, mu, phase, outputs and
/// bezier are read back.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "gait/gait_file.h"
#include "gait/hzd/hzd_gait.h"

namespace fivelink::gait {

struct HzdGaitFile {
  GaitRobot robot;
  model::Leg stance = model::Leg::kLeft;
  double step_length = 0.0;  ///< m, recorded
  double mu = 0.5;           ///< μ_s the gait was designed for
  HzdGait gait;
  nlohmann::json record;     ///< predicted / solver / notes blocks as written
};

/// Whether the document says "method": "hzd".
bool isHzdGaitDocument(const nlohmann::json& doc);
/// Reads the JSON of a gait file (throws std::runtime_error "gait file F: invalid JSON").
nlohmann::json readGaitDocument(const std::string& path);

/// Reads and validates; throws std::runtime_error, one line naming the file,
/// the key and the allowed range.
HzdGaitFile loadHzdGaitFile(const std::string& path);
HzdGaitFile parseHzdGait(const nlohmann::json& doc, const std::string& origin);

nlohmann::json hzdGaitToJson(const HzdGaitFile& gait);
/// Writes to a temporary name, then renames; `robot.file` relative to the
/// folder of `path`. Throws on I/O failure.
void saveHzdGaitFile(const std::string& path, const HzdGaitFile& gait);

/// The gait's robot as a time-scale GaitFile shell (only `robot` set), for
/// the robot look-up of gait/gait_robot.h.
GaitFile robotShell(const HzdGaitFile& gait);

}  // namespace fivelink::gait
