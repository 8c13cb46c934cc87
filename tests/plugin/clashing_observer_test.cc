// A user's observer file whose name clashes with a key the harness writes in
// metrics stops the program that links it before main(), with one line that
// names the file, the observer and the key; no run is needed to find it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sweep/cli_process.h"

namespace fivelink::testing {
namespace {

TEST(ClashingObserver, AProgramLinkingItStopsBeforeMainNamingTheFileTheObserverAndTheKey) {
  const CliResult r = runCli({});
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.out, "") << "main() ran: the clash went unnoticed";
  EXPECT_THAT(r.err, ::testing::HasSubstr("clashing_observer_program.cc: observer 'zeta0' has the name of a key "
                                          "the harness writes in metrics (metrics.zeta0); choose another name\n"));
}

}  // namespace
}  // namespace fivelink::testing
