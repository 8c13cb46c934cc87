// `fivelink check-model ROBOT PLANT.xml`: where a (user) MJCF's inertial data
// and geometry differ from a robot file, link by link
// (src/engine/mjcf_robot_check.h). Exit 0 if nothing differs, 3 otherwise.
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_options.h"
#include "command_registry.h"
#include "engine/mjcf_robot_check.h"
#include "engine/mujoco_runtime.h"

namespace {

struct Options {
  std::string robot, mjcf;
  double tol = 1e-9;
  bool json = false;
};

int run(const Options& o) {
  using namespace fivelink;
  const model::RobotDescription robot = model::loadRobot(o.robot);
  const engine::ModelPtr m = engine::loadModel(o.mjcf);
  const auto diffs = engine::compareModelWithRobot(m.get(), o.mjcf, robot, o.tol);
  if (o.json) {
    nlohmann::ordered_json j;
    j["robot"] = robot.path;
    j["mjcf"] = o.mjcf;
    j["relative_tolerance"] = o.tol;
    j["differences"] = nlohmann::json::array();
    for (const auto& d : diffs)
      j["differences"].push_back({{"link", d.link}, {"quantity", d.quantity}, {"robot", d.robot},
                                  {"mjcf", d.mjcf}, {"relative", d.relative()}});
    std::puts(j.dump().c_str());
  } else {
    fmt::print("check-model: robot {} vs MJCF {} (relative tolerance {:g})\n", robot.path, o.mjcf, o.tol);
    if (diffs.empty()) fmt::print("  no differences\n");
    else fmt::print("  {:<8} {:<15} {:>14} {:>14} {:>10}\n", "link", "quantity", "robot file", "MJCF", "rel");
    for (const auto& d : diffs)
      fmt::print("  {:<8} {:<15} {:>14.8g} {:>14.8g} {:>+9.2f}%\n", d.link, d.quantity, d.robot, d.mjcf,
                 100.0 * (d.mjcf - d.robot) / std::max(std::abs(d.robot), 1e-12));
    fmt::print("{}\n", diffs.empty() ? "SAME" : fmt::format("DIFFERENT ({} quantities)", diffs.size()));
  }
  return diffs.empty() ? 0 : 3;
}

FIVELINK_REGISTER_COMMAND("check-model", [](CLI::App& parent) {
  auto opts = std::make_shared<Options>();
  CLI::App* sub = parent.add_subcommand(
      "check-model",
      "List, link by link, where an MJCF's inertial data and geometry differ from a robot file; "
      "exit 3 if anything differs");
  sub->add_option("robot", opts->robot, "robot file: a name under models/robots/ or a .toml path")
      ->required()
      ->check(fivelink::apps::robotValidator());
  sub->add_option("mjcf", opts->mjcf, "MJCF file (engine/plant.h naming)")->required()->check(CLI::ExistingFile);
  sub->add_option("--tol", opts->tol, "relative tolerance, [0, 1]")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  sub->add_flag("--json", opts->json, "print one JSON object");
  return [opts]() { return run(*opts); };
});

}  // namespace
