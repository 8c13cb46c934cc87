// The robot file reader: TOML text -> parseRobotText (links, foot, actuators,
// contact; every range check of docs/robots.md).
#include "fuzz_check.h"
#include "model/robot_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fivelink;
  const std::string source = fuzzing::inputPath("models/robots/fuzz_input.toml");
  fuzzing::expectOneLineError(source, [&] { model::parseRobotText(fuzzing::bytes(data, size), source); });
  return 0;
}
