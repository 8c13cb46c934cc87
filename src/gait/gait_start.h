#pragma once
/// Where a walk on a gait starts: just after an impact, at s = 0, seed 002
/// §3 (time-scale gait): θ = q_d(0) and θ̇ = q_d'(0) ṡ, with ṡ = k ṡ0 (k =
/// initial.zeta_scale; at fixed θ, ζ is linear in θ̇, so k scales ζ0 too).
/// Angles absolute (rad, docs/conventions.md), chain order stance shank ..
/// swing shank. Every walking start (law (40), pd_walk, Python controllers,
/// fivelink.Gait.start_state) comes from here.
#include "gait/gait_file.h"
#include "model/types.h"

namespace fivelink::gait {

/// A scenario's [initial] "start on this gait" facts, as a controller's
/// builder sees them: the gait (initial.gait) and k (initial.zeta_scale).
/// A walking controller that names its own gait (hzd: controller.options.gait)
/// still reads k, as σ = k·σ⁺*.
struct GaitStart {
  const GaitFile* gait = nullptr;  ///< initial.gait, loaded; nullptr when unset
  double zeta_scale = 1.0;         ///< k: start with ζ0 = k·ζ0*
};

model::ChainState gaitStartState(const GaitFile& gait, double zeta_scale);

}  // namespace fivelink::gait
