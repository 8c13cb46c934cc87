// `fivelink robot mjcf ROBOT --contact rigid|soft --out FILE`: writes the
// MJCF that runs compile for a robot file (engine/mjcf_generator.h, the same
// function the plant set-up calls), so that `check-model ROBOT FILE` and
// `check-dynamics --robot ROBOT --mjcf FILE` can read it, or a user can start
// a hand-written plant (`plant.mjcf`) from it.
#include <cstdio>

#include "cli_options.h"
#include "command_registry.h"
#include "engine/mjcf_generator.h"
#include "harness/output/output_files.h"
#include "model/robot_file.h"

namespace {

struct MjcfArgs {
  std::string robot, contact = "rigid", out;
};

std::function<int()> setupRobot(CLI::App& parent) {
  CLI::App* robot = parent.add_subcommand("robot", "Robot files: write the MJCF a run compiles");
  robot->require_subcommand(1);
  auto args = std::make_shared<MjcfArgs>();
  CLI::App* mjcf = robot->add_subcommand(
      "mjcf",
      "Write the MJCF that runs compile for ROBOT, byte for byte. The Hunt-Crossley plant "
      "(plant.contact = \"hunt_crossley\") is the rigid MJCF with the foot contacts switched off at run "
      "time, its ground forces applied by the harness (docs/contact.md)");
  mjcf->add_option("robot", args->robot, "robot file: a name under models/robots/ or a .toml path")
      ->required()
      ->check(fivelink::apps::robotValidator());
  mjcf->add_option("--contact", args->contact, "contact family: rigid or soft (Hunt-Crossley: rigid)")
      ->check(CLI::IsMember({"rigid", "soft"}))
      ->capture_default_str();
  mjcf->add_option("--out", args->out, "the MJCF file to write (written whole or not at all)")->required();
  return [args]() {
    using namespace fivelink;
    const model::RobotDescription robot = model::loadRobot(args->robot);
    harness::writeFileAtomic(args->out, engine::generateMjcf(robot, args->contact));
    std::fprintf(stderr, "robot mjcf: %s, %s contact -> %s\n", robot.path.c_str(), args->contact.c_str(),
                 args->out.c_str());
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("robot", setupRobot);
