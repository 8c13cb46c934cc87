#pragma once
/// The evaluation fact a walking controller's builder adds for the harness
/// (controllers/evaluation_facts.h): the fixed point of its gait's Poincaré
/// map on the plant's (true) model, as the value ζ0* of ζ just after an
/// impact (seed 002 eqs. (19), (21), (31); for an HZD gait σ⁺*, the same
/// quantity: the angular momentum about the new stance foot). The harness
/// compares the ζ0 it measures per step with it (metrics zeta0_predicted
/// and zeta0_offset, harness/metrics/walking_metrics.h).
namespace fivelink::controllers {

struct GaitFixedPoint {
  double zeta0 = 0.0;  ///< ζ0*, kg·m²/s
};

}  // namespace fivelink::controllers
