// The gait file reader: JSON text -> parseGaitText (format, params, mu,
// coefficients, sdot0).
#include "fuzz_check.h"
#include "gait/gait_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fivelink;
  const std::string source = fuzzing::inputPath("models/gaits/fuzz_input.json");
  fuzzing::expectOneLineError(source, [&] { gait::parseGaitText(fuzzing::bytes(data, size), source); });
  return 0;
}
