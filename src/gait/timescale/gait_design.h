#pragma once
/// `fivelink gait optimize` as a library call: optimise (optimize.h), analyse
/// the result on a fine grid, and assemble the gait file with its record
/// blocks (predicted quantities, margins, targets, solver status).
#include <string>

#include "gait/timescale/gait_analysis.h"
#include "gait/gait_file.h"
#include "gait/timescale/optimize.h"

namespace fivelink::gait {

struct GaitDesign {
  GaitFile file;
  GaitAnalysis analysis;  ///< on AnalysisOptions{} (200 panels) with options.mu
  OptimizeResult solver;
};

/// `robot_name_or_path`: a robot under models/robots/ or a robot file's path
/// (model::loadRobot); the gait records the robot (gait_robot.h). Deterministic.
GaitDesign designGait(const std::string& robot_name_or_path, const OptimizeOptions& options);

}  // namespace fivelink::gait
