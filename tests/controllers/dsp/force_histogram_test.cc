// ForceHistogram: quantiles and tail counts of the DSP force comparison.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/dsp/force_histogram.h"

namespace fivelink::controllers {
namespace {

TEST(ForceHistogram, QuantilesAreBinUpperEdges) {
  ForceHistogram h;
  EXPECT_EQ(h.quantile(0.5), 0.0);  // empty
  for (int i = 0; i < 99; ++i) h.add(1.1);  // bin [1.0, 1.25)
  h.add(180.0);                             // one toe-dropout step
  EXPECT_EQ(h.count, 100);
  EXPECT_DOUBLE_EQ(h.quantile(0.5), 1.25);
  EXPECT_DOUBLE_EQ(h.quantile(0.99), 1.25);  // rank 99 of 100
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 180.25);
  EXPECT_EQ(h.over(10.0), 1);
  EXPECT_EQ(h.over(1.0), 100);
}

TEST(ForceHistogram, OutOfRangeAndNonFiniteGoToTheEnds) {
  ForceHistogram h;
  h.add(-3.0);                 // below 0: first bin
  h.add(1e6);                  // beyond 500 N: open last bin
  h.add(std::nan(""));         // NaN counts as beyond (never hidden as small)
  EXPECT_DOUBLE_EQ(h.quantile(0.0), ForceHistogram::kBinN);
  EXPECT_EQ(h.over(499.0), 2);
  EXPECT_EQ(h.over(1e9), 0);
}

}  // namespace
}  // namespace fivelink::controllers
