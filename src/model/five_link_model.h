#pragma once
/// A complete analytic robot: physical parameters plus the chain and floating
/// models for either stance leg. A mismatched controller model is one call:
///   FiveLinkModel believed(applyMismatch(namedParams("dehghani"), mm));
#include "model/chain_model.h"
#include "model/floating_model.h"
#include "model/params.h"

namespace fivelink::model {

class FiveLinkModel {
 public:
  explicit FiveLinkModel(const PhysicalParams& params);
  FiveLinkModel(const FiveLinkModel& other);
  FiveLinkModel& operator=(const FiveLinkModel&) = delete;

  const PhysicalParams& params() const { return params_; }
  const ChainModel& chain(Leg stance) const { return chains_[static_cast<int>(stance)]; }
  const FloatingModel& floating(Leg stance) const {
    return floating_[static_cast<int>(stance)];
  }

 private:
  PhysicalParams params_;
  std::array<ChainModel, 2> chains_;
  std::array<FloatingModel, 2> floating_;
};

}  // namespace fivelink::model
