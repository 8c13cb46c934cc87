#pragma once
/// Builds the controller a scenario names, with its believed model
/// (controller.believed_params with controller.mismatch applied) and its
/// validated controller.options. A controller may also choose the initial
/// state (e.g. "start on gait G with ζ0 scaled by k").
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "engine/plant.h"
#include "harness/analytic_replay.h"
#include "harness/scenario.h"
#include "harness/toml_reader.h"
#include "model/five_link_model.h"

namespace fivelink::harness {

struct ControllerBuild {
  std::unique_ptr<controllers::Controller> controller;
  model::FloatingState initial;  ///< state the run starts from
  /// Model-side facts for the harness's evaluation (never used to control):
  /// the fixed point ζ0* of the tracked gait's Poincaré map, and what the
  /// analytic replay needs.
  std::optional<double> zeta0_predicted;
  std::optional<ReplaySpec> replay;
};

/// Context handed to a controller builder.
struct BuildContext {
  const Scenario& scenario;
  const engine::Plant& plant;
  const model::FiveLinkModel& believed;  ///< the controller's (possibly wrong) model
  const model::FiveLinkModel& truth;     ///< the plant's model, for evaluation facts only
  model::FloatingState initial;          ///< from [initial]; a builder may replace it
  TomlReader& options;                   ///< controller.options, strict
};

using ControllerBuilder = std::function<ControllerBuild(BuildContext&)>;

/// Every known controller type, in a fixed order (for error messages).
std::vector<std::string> controllerTypes();
ControllerBuild buildController(const Scenario& scenario, const engine::Plant& plant,
                                const model::FloatingState& initial);

}  // namespace fivelink::harness
