#include "model/five_link_model.h"

namespace fivelink::model {

FiveLinkModel::FiveLinkModel(const PhysicalParams& params)
    : params_(params),
      chains_{ChainModel(ChainParams::fromPhysical(params, Leg::kLeft)),
              ChainModel(ChainParams::fromPhysical(params, Leg::kRight))},
      floating_{FloatingModel(chains_[0]), FloatingModel(chains_[1])} {}

// The floating models point at this object's chains, never at other's.
FiveLinkModel::FiveLinkModel(const FiveLinkModel& o)
    : params_(o.params_),
      chains_(o.chains_),
      floating_{FloatingModel(chains_[0]), FloatingModel(chains_[1])} {}

}  // namespace fivelink::model
