#pragma once
// Shared fixture: HZD gaits fitted to the committed time-scale gaits (gait/hzd/hzd_fit.h).
#include <string>

#include "gait/gait_file.h"
#include "gait/gait_robot.h"
#include "gait/hzd/hzd_fit.h"
#include "model/five_link_model.h"

namespace fivelink::gait::testing {

struct FittedHzd {
  GaitFile source;
  model::FiveLinkModel model;
  HzdGait gait;
  FittedHzd(const std::string& name, int degree)
      : source(loadGaitFile(path(name))),
        model(loadGaitRobot(source, path(name), "").params),
        gait(fitHzdToTimeScale(model, source.trajectory, source.stance, degree)) {}
  static std::string path(const std::string& name) {
    return std::string(FIVELINK_TEST_SOURCE_DIR) + "/models/gaits/" + name + ".json";
  }
};

/// rabbit_step031 (degree 6) and dehghani_step035 (degree 6), fitted once.
inline const FittedHzd& fittedRabbit() {
  static const FittedHzd g("rabbit_step031", 6);
  return g;
}
inline const FittedHzd& fittedDehghani() {
  static const FittedHzd g("dehghani_step035", 6);
  return g;
}

}  // namespace fivelink::gait::testing
