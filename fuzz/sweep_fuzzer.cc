// The sweep reader: TOML text -> parseSweep (base file, [set], axes, Monte
// Carlo), the per-value checks of `fivelink sweep`, and the first and last
// run's parameters and scenario.
#include "fuzz_check.h"
#include "harness/config/toml_reader.h"
#include "harness/sweep/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fivelink;
  const std::string source = fuzzing::inputPath("scenarios/sweeps/fuzz_input.toml");
  fuzzing::expectOneLineError(source, [&] {
    const harness::SweepSpec spec = harness::parseSweep(harness::parseTomlText(fuzzing::bytes(data, size), source), source);
    // validateSweepValues parses the base scenario once per distinct value:
    // linear in the sweep's size (up to 10^5 values per axis), so only small
    // sweeps are checked here, to keep one input well under -timeout.
    size_t values = 0;
    for (const auto& a : spec.axes) values += a.values.size();
    if (values + 2 * spec.mc.size() <= 64) harness::validateSweepValues(spec);
    for (const int64_t i : {int64_t{0}, spec.runCount() - 1}) harness::runScenarioOf(spec, harness::expandRun(spec, i));
  });
  return 0;
}
