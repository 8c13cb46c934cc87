#pragma once
// Shared fixture: the committed seed 002 gait and its analysis (loaded once).
#include <string>

#include "gait/gait_analysis.h"
#include "gait/gait_file.h"
#include "model/five_link_model.h"
#include "model/params.h"

namespace fivelink::gait::testing {

inline std::string committedGaitPath() {
  return std::string(FIVELINK_TEST_SOURCE_DIR) + "/models/gaits/dehghani_step035.json";
}

struct CommittedGait {
  GaitFile file;
  model::FiveLinkModel model;
  GaitAnalysis analysis;
  CommittedGait()
      : file(loadGaitFile(committedGaitPath())),
        model(model::namedParams(file.params)),
        analysis(analyzeGait(model, file.trajectory, AnalysisOptions{200, file.mu})) {}
};

inline const CommittedGait& committed() {
  static const CommittedGait g;
  return g;
}

}  // namespace fivelink::gait::testing
