// q_d past s = 1 (a late touchdown, e.g. a down-step): the quadratic
// continuation of the law (40) tracker is C² at s = 1 and grows no faster
// than (s − 1)²; the quintic mode is the gait polynomial itself.
#include <gtest/gtest.h>

#include "controllers/walking/time_scale_tracker.h"
#include "gait/gait_fixture.h"

namespace fivelink::gait::testing {
namespace {

using controllers::PastEnd;
using controllers::TimeScaleTracker;

TEST(PastEnd, QuadraticIsTheGaitUpToOneAndC2AtOne) {
  const auto& g = committed();
  const TimeScaleTracker quad(g.model, g.file.trajectory, {}, PastEnd::kQuadratic);
  for (double s : {0.0, 0.3, 0.999}) {
    const TrajectoryPoint a = quad.desired(s), b = g.file.trajectory.eval(s);
    EXPECT_EQ((a.q - b.q).norm(), 0.0) << s;
  }
  // One-sided values at 1 + h against the gait's Taylor data at 1: the value,
  // slope and curvature jump by O(h), O(h) and 0 (h = 1e-7: rounding ~1e-9).
  const TrajectoryPoint at1 = g.file.trajectory.eval(1.0);
  const TrajectoryPoint past = quad.desired(1.0 + 1e-7);
  EXPECT_LT((past.q - at1.q).norm(), 1e-6);
  EXPECT_LT((past.dq - at1.dq).norm(), 1e-5);
  EXPECT_LT((past.ddq - at1.ddq).norm(), 1e-12);
  // Past 1 the continuation is exactly quadratic: the second difference of q
  // over ds is ddq(1) ds² (1e-12: rounding of ~1 rad values).
  const double ds = 0.1;
  const model::Vec5 second = quad.desired(1.2).q - 2.0 * quad.desired(1.1).q + quad.desired(1.0).q;
  EXPECT_LT((second - at1.ddq * ds * ds).norm(), 1e-12);
}

TEST(PastEnd, QuinticModeExtrapolatesThePolynomial) {
  const auto& g = committed();
  const TimeScaleTracker quintic(g.model, g.file.trajectory, {}, PastEnd::kQuintic);
  const TrajectoryPoint a = quintic.desired(1.3), b = g.file.trajectory.eval(1.3);
  EXPECT_EQ((a.q - b.q).norm(), 0.0);
  EXPECT_EQ((a.ddq - b.ddq).norm(), 0.0);
  // And it differs from the quadratic one there (the s^3..s^5 terms).
  const TimeScaleTracker quad(g.model, g.file.trajectory, {}, PastEnd::kQuadratic);
  EXPECT_GT((quad.desired(1.3).q - b.q).norm(), 1e-3);
}

}  // namespace
}  // namespace fivelink::gait::testing
