// A program with a user's observer named like a key the harness writes in
// metrics ("zeta0", the ζ0 list of a walking run), registered with the macro
// as a user's file would. It must stop before main() with the registry's
// message, whichever of this file and the harness's reservation initialises
// first (clashing_observer_test.cc runs it). main() calls the summary writer
// so that its object, the one reserving the harness's names, is linked; it
// is reached only if the clash went unnoticed.
#include <cstdio>
#include <memory>

#include "harness/metrics/observer_registry.h"
#include "harness/output/summary_json.h"

namespace {

std::unique_ptr<fivelink::harness::RegisteredObserver> makeNothing(const fivelink::harness::ObserverInputs&) {
  return nullptr;
}

FIVELINK_REGISTER_OBSERVER("zeta0", "clashes with the harness's zeta0", fivelink::harness::kStepSamples,
                           makeNothing, {"", "", "never written"});

}  // namespace

int main() {
  std::printf("%s\n", fivelink::harness::metricsJson(fivelink::harness::RunSummary{}).dump().c_str());
  return 0;
}
