#pragma once
// Shared fixture: the committed seed 002 gait and its analysis (loaded once).
#include <string>

#include "gait/timescale/gait_analysis.h"
#include "gait/gait_file.h"
#include "gait/gait_robot.h"
#include "gait/timescale/optimize.h"
#include "gait/posture_spec.h"
#include "model/five_link_model.h"
#include "model/params.h"

namespace fivelink::gait::testing {

inline std::string committedGaitPath() {
  return std::string(FIVELINK_TEST_SOURCE_DIR) + "/models/gaits/dehghani_step035.json";
}

inline std::string table2PosturesPath() {
  return std::string(FIVELINK_TEST_SOURCE_DIR) + "/models/gaits/table2_postures.toml";
}

/// Seed 002 Table 2 postures (models/gaits/table2_postures.toml), loaded once.
inline const PostureSpec& table2() {
  static const PostureSpec s = loadPostureSpec(table2PosturesPath());
  return s;
}

/// The optimiser's defaults with the Table 2 postures (what `gait optimize` runs).
inline OptimizeOptions table2Options() {
  OptimizeOptions o;
  o.postures = table2();
  return o;
}

struct CommittedGait {
  GaitFile file;
  model::FiveLinkModel model;
  GaitAnalysis analysis;
  CommittedGait()
      : file(loadGaitFile(committedGaitPath())),
        model(loadGaitRobot(file, committedGaitPath(), "").params),
        analysis(analyzeGait(model, file.trajectory, AnalysisOptions{200, file.mu})) {}
};

inline const CommittedGait& committed() {
  static const CommittedGait g;
  return g;
}

}  // namespace fivelink::gait::testing
