#pragma once
/// Builds the controller a scenario names, from the controller registry
/// (controllers/controller_registry.h): the believed model
/// (controller.believed_robot with controller.mismatch applied), the
/// [controller.options] checked against the type's declared keys
/// (harness/config/controller_options.h), and the model-side facts of the
/// plant. A controller may also choose the initial state (e.g. "start on
/// gait G with ζ0 scaled by k").
#include <memory>

#include "controllers/controller_registry.h"
#include "gait/gait_file.h"
#include "harness/config/controller_options.h"
#include "harness/config/scenario.h"
#include "harness/metrics/analytic_replay.h"
#include "harness/run/run_setup.h"
#include "model/types.h"

namespace fivelink::harness {

using controllers::ControllerBuild;

/// The controller from the run's resolved set-up (its robot files, truth
/// model and start state), which it does not compute again.
ControllerBuild buildController(const Scenario& scenario, const RunSetup& setup);

/// The scenario's initial.gait, loaded through the gait-file reader and kept
/// once per process per file text; nullptr when initial.gait is not set.
/// Throws on a bad gait file.
std::shared_ptr<const gait::GaitFile> scenarioGait(const Scenario& scenario);

}  // namespace fivelink::harness
