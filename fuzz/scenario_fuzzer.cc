// The scenario reader: TOML text -> parseScenario (every key of the key
// table, cross-key rules, the resolved table).
#include "fuzz_check.h"
#include "harness/config/scenario.h"
#include "harness/config/toml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fivelink;
  const std::string source = fuzzing::inputPath("scenarios/fuzz_input.toml");
  fuzzing::expectOneLineError(source, [&] {
    harness::parseScenario(harness::parseTomlText(fuzzing::bytes(data, size), source), source);
  });
  return 0;
}
