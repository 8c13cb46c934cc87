#include "harness/controller_factory.h"

#include <map>

#include <fmt/format.h>

#include "controllers/baseline_controllers.h"

namespace fivelink::harness {
namespace {

ControllerBuild buildPassive(BuildContext& ctx) {
  return {std::make_unique<controllers::PassiveController>(ctx.initial.stance), ctx.initial};
}

ControllerBuild buildPostureCt(BuildContext& ctx) {
  controllers::PostureGains g;
  g.kp = ctx.options.number("kp", g.kp, 0.0, 1e6, "1/s^2", true);
  g.kd = ctx.options.number("kd", g.kd, 0.0, 1e4, "1/s");
  std::vector<double> td(ctx.initial.theta.data(), ctx.initial.theta.data() + 5);
  td = ctx.options.numbers("theta_desired", td, 5, -10.0, 10.0, "rad");
  model::Vec5 theta_d;
  for (int i = 0; i < 5; ++i) theta_d(i) = td[i];
  return {std::make_unique<controllers::PostureComputedTorque>(
              ctx.believed, ctx.initial.stance, theta_d, g, ctx.plant.hasAnkles()),
          ctx.initial};
}

const std::map<std::string, ControllerBuilder>& builders() {
  static const std::map<std::string, ControllerBuilder> table{
      {"passive", buildPassive},
      {"posture_ct", buildPostureCt},
  };
  return table;
}

}  // namespace

std::vector<std::string> controllerTypes() {
  std::vector<std::string> out;
  for (const auto& [k, v] : builders()) out.push_back(k);
  return out;
}

ControllerBuild buildController(const Scenario& s, const engine::Plant& plant,
                                const model::FloatingState& initial) {
  const auto it = builders().find(s.controller.type);
  if (it == builders().end()) {
    throw ScenarioError(fmt::format("{}: key 'controller.type' = \"{}\" is not one of: {}", s.source,
                                    s.controller.type, fmt::join(controllerTypes(), ", ")));
  }
  const model::FiveLinkModel believed(
      model::applyMismatch(model::namedParams(s.controller.believed_params), s.controller.mismatch));
  TomlReader options(s.controller.options, s.source, "controller.options.");
  BuildContext ctx{s, plant, believed, initial, options};
  ControllerBuild build = it->second(ctx);
  options.finish();
  return build;
}

}  // namespace fivelink::harness
