#pragma once
// Shared set-up for the DSP tests: true and estimated Mu & Wu models with
// the leading foot as the chain base and the rear foot at L = −0.68 m.
#include "model/dsp_model.h"
#include "model/params.h"

namespace fivelink::testing {

inline constexpr double kStep = 0.68;  // m, seed 000 §IV

/// Seed 000 §IV mismatch: inertia terms (mass, inertia) ×(1 + inertia),
/// dimensions (length, COM offset) ×(1 + dimension), on every link.
inline model::Mismatch uniformMismatch(double inertia, double dimension) {
  model::LinkScale s{1.0 + inertia, 1.0 + dimension, 1.0 + inertia, 1.0 + dimension};
  model::Mismatch mm;
  mm.torso = s;
  mm.thigh = {s, s};
  mm.shank = {s, s};
  return mm;
}

inline model::DspModel muwuDsp(const model::Mismatch& mm = {}) {
  const model::PhysicalParams p = model::applyMismatch(model::namedParams("muwu2004"), mm);
  return model::DspModel(model::ChainModel(model::ChainParams::fromPhysical(p, model::Leg::kLeft)),
                         -kStep);
}

}  // namespace fivelink::testing
