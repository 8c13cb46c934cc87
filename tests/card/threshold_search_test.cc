// The threshold search (card/threshold_search.h) on predicates whose
// threshold is known: it brackets, bisects to the resolution, never needs
// a grid's probe count, and flags a pass above a fail.
#include <gtest/gtest.h>

#include <cmath>

#include "card/threshold_search.h"

namespace fivelink::card {
namespace {

SearchSpec larger(double start, double hi, double abs_res) {
  SearchSpec s;
  s.harder = Harder::kLarger;
  s.start = start;
  s.lo = 0.0;
  s.hi = hi;
  s.easiest = 0.0;
  s.abs_resolution = abs_res;
  return s;
}

TEST(ThresholdSearch, LargestSurvivedWithinFivePercent) {
  for (const double truth : {0.37, 7.3, 18.1, 150.0}) {
    int calls = 0;
    const SearchResult r = searchThreshold(larger(5.0, 200.0, 0.01), [&](double v) {
      ++calls;
      return v <= truth;
    });
    ASSERT_TRUE(r.last_pass && r.first_fail) << truth;
    EXPECT_LE(*r.last_pass, truth);
    EXPECT_GT(*r.first_fail, truth);
    // The stopping rule: the bracket at most 5 % of the last pass (or 0.01) wide.
    EXPECT_LE(*r.first_fail - *r.last_pass, std::max(0.05 * *r.last_pass, 0.01) + 1e-12) << truth;
    EXPECT_TRUE(r.monotone);
    EXPECT_TRUE(r.resolved);
    // Bracketing doubles, bisection halves: a 5 % grid over [0, 200] would need
    // hundreds of runs; this needs at most ~log2 steps of each.
    EXPECT_LE(calls, 16) << truth;
    EXPECT_EQ(static_cast<size_t>(calls), r.probes.size());
  }
}

TEST(ThresholdSearch, SmallestSurvivedSearchesDownwards) {
  SearchSpec s;
  s.harder = Harder::kSmaller;
  s.start = 40.0;
  s.lo = 0.5;
  s.hi = 10000.0;
  s.easiest = 10000.0;
  s.abs_resolution = 0.5;
  for (const double truth : {16.2, 95.0}) {
    const SearchResult r = searchThreshold(s, [&](double v) { return v >= truth; });
    ASSERT_TRUE(r.last_pass && r.first_fail);
    EXPECT_GE(*r.last_pass, truth);
    EXPECT_LT(*r.first_fail, truth);
    EXPECT_LE(*r.last_pass - *r.first_fail, std::max(0.05 * *r.last_pass, 0.5) + 1e-12);
    EXPECT_TRUE(r.monotone);
  }
}

TEST(ThresholdSearch, PassAboveAFailIsFlagged) {
  // Fails in (3, 5] only: bisection settles near 3, the check probe one
  // doubling past the first fail (~6.x) survives.
  const SearchResult r = searchThreshold(larger(2.0, 200.0, 0.01), [](double v) { return v <= 3.0 || v > 5.0; });
  ASSERT_TRUE(r.last_pass);
  EXPECT_NEAR(*r.last_pass, 3.0, 0.15);
  EXPECT_FALSE(r.monotone);
  EXPECT_EQ(r.probes.back().role, "check");
  EXPECT_TRUE(r.probes.back().survived);
  // The same search on a monotone predicate is not flagged.
  EXPECT_TRUE(searchThreshold(larger(2.0, 200.0, 0.01), [](double v) { return v <= 3.0; }).monotone);
}

TEST(ThresholdSearch, GridStopsWhenTheMidpointSnapsOntoAnEnd) {
  SearchSpec s = larger(2.0, 200.0, 0.0);
  s.snap = [](double v) { return std::round(v); };
  const SearchResult r = searchThreshold(s, [](double v) { return v <= 13.0; });
  ASSERT_TRUE(r.last_pass && r.first_fail);
  EXPECT_EQ(*r.last_pass, 13.0);
  EXPECT_EQ(*r.first_fail, 14.0);
  for (const Probe& p : r.probes) EXPECT_EQ(p.value, std::round(p.value));
}

TEST(ThresholdSearch, WholeRangeAndNothingBeyondTheUndisturbedEnd) {
  const SearchResult all = searchThreshold(larger(5.0, 20.0, 0.1), [](double) { return true; });
  ASSERT_TRUE(all.last_pass);
  EXPECT_EQ(*all.last_pass, 20.0);
  EXPECT_FALSE(all.first_fail);
  const SearchResult none = searchThreshold(larger(5.0, 20.0, 0.1), [](double) { return false; });
  EXPECT_FALSE(none.last_pass);
  ASSERT_TRUE(none.first_fail);
  EXPECT_LE(*none.first_fail, 0.1 + 1e-12);  // bisected down to the undisturbed end
}

}  // namespace
}  // namespace fivelink::card
