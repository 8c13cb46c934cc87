// The type-keyed list of evaluation facts a controller's builder hands the
// harness (controllers/evaluation_facts.h): each fact is found by its type,
// a type never added is not, and a second fact of one type is refused.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "controllers/evaluation_facts.h"
#include "controllers/walking/gait_fixed_point.h"
#include "controllers/walking/time_scale_replay.h"

namespace fivelink::controllers {
namespace {

struct FactsTestNote {
  std::string text;
};
struct FactsTestNeverAdded {
  int value = 0;
};

TEST(EvaluationFacts, AnEmptyListFindsNothing) {
  const EvaluationFacts facts;
  EXPECT_TRUE(facts.empty());
  EXPECT_EQ(facts.size(), 0u);
  EXPECT_EQ(facts.find<GaitFixedPoint>(), nullptr);
}

TEST(EvaluationFacts, EachFactIsFoundByItsTypeWithItsValue) {
  EvaluationFacts facts;
  facts.add(GaitFixedPoint{1.25});
  facts.add(FactsTestNote{"two"});
  EXPECT_EQ(facts.size(), 2u);
  const GaitFixedPoint* fp = facts.find<GaitFixedPoint>();
  ASSERT_NE(fp, nullptr);
  EXPECT_EQ(fp->zeta0, 1.25);
  const FactsTestNote* note = facts.find<FactsTestNote>();
  ASSERT_NE(note, nullptr);
  EXPECT_EQ(note->text, "two");
  // The list keeps its own copy: the pointer stays valid while it lives.
  EXPECT_EQ(facts.find<GaitFixedPoint>(), fp);
}

TEST(EvaluationFacts, ATypeNotAddedIsNotFound) {
  EvaluationFacts facts;
  facts.add(GaitFixedPoint{1.0});
  facts.add(FactsTestNote{"x"});
  EXPECT_EQ(facts.find<FactsTestNeverAdded>(), nullptr);
  EXPECT_EQ(facts.find<TimeScaleReplay>(), nullptr);
  // A type that holds the same bytes is still another type.
  struct OtherFixedPoint {
    double zeta0 = 0.0;
  };
  EXPECT_EQ(facts.find<OtherFixedPoint>(), nullptr);
}

TEST(EvaluationFacts, ASecondFactOfOneTypeIsRefusedAndTheFirstKept) {
  EvaluationFacts facts;
  facts.add(GaitFixedPoint{1.0});
  EXPECT_THROW(facts.add(GaitFixedPoint{2.0}), std::logic_error);
  EXPECT_EQ(facts.size(), 1u);
  ASSERT_NE(facts.find<GaitFixedPoint>(), nullptr);
  EXPECT_EQ(facts.find<GaitFixedPoint>()->zeta0, 1.0);
}

TEST(EvaluationFacts, MovingTheListMovesItsFacts) {
  EvaluationFacts facts;
  TimeScaleReplay r;
  r.steps = 7;
  facts.add(std::move(r));
  const EvaluationFacts moved = std::move(facts);
  ASSERT_NE(moved.find<TimeScaleReplay>(), nullptr);
  EXPECT_EQ(moved.find<TimeScaleReplay>()->steps, 7);
}

}  // namespace
}  // namespace fivelink::controllers
