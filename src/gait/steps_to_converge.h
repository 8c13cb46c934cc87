#pragma once
/// The one counting rule of "steps to converge", used for the Poincaré
/// prediction and for the engine's measured ζ0 alike: the number of
/// touchdowns after which ζ0 stays within a relative tolerance of its fixed
/// point. zeta0[0] is the start (just after the virtual impact at t = 0),
/// zeta0[k] the value just after touchdown k.
#include <vector>

#include "gait/poincare.h"

namespace fivelink::gait {

/// The first index k after which every zeta0[j], j >= k, stays within `tol`
/// (relative) of `target`; -1 if it never does (or zeta0 is empty, target 0).
int stepsToConverge(const std::vector<double>& zeta0, double target, double tol);

/// ζ0 after each of `touchdowns` impacts of the map (seed 002 eq. 18 on
/// ζ0² = Δζ²η: ζ0_{k+1}² = Δζ²(ζ0_k² − φ2(1))), starting from
/// ζ0_0 = zeta_scale·ζ0* (the scenario key initial.zeta_scale). touchdowns + 1
/// entries; the sequence stops early (shorter) once a pre-impact η leaves D_p
/// (eq. 31: the gait would fall or slip there).
std::vector<double> predictedZeta0(const PoincareMap& map, double zeta_scale, int touchdowns);

/// Touchdowns after a disturbance until ζ0 is back, to stay, within `tol`
/// (relative) of `fixed`, the undisturbed run's fixed point. `undisturbed`
/// is the undisturbed run's ζ0 sequence from the same start: the
/// disturbance first shows at k_d, the first index k >= 1 where zeta0[k]
/// differs from undisturbed[k] by more than 1e-9·|fixed| (or where the
/// undisturbed sequence ends). The count is stepsToConverge of
/// zeta0[k_d − 1 ..] (the last undisturbed value, then every touchdown after
/// the disturbance began): 0 if ζ0 never left the band, n if touchdown
/// k_d − 1 + n is the first that stays inside; -1 if it is not back inside
/// by the end of the sequence. A sequence identical to the undisturbed one
/// gives 0 (within the band at its end) or -1.
int stepsToReconverge(const std::vector<double>& zeta0, const std::vector<double>& undisturbed,
                      double fixed, double tol);

struct PredictedSteps {
  int steps = -1;            ///< stepsToConverge of predictedZeta0 to ζ0*, -1 if not
  bool left_domain = false;  ///< a pre-impact η left D_p (steps is then -1)
};
/// Touchdowns from zeta_scale·ζ0* until ζ0 stays within tol of ζ0*
/// (predictedZeta0 over max_touchdowns, then stepsToConverge).
PredictedSteps predictedSteps(const PoincareMap& map, double zeta_scale, double tol,
                              int max_touchdowns = 400);

}  // namespace fivelink::gait
