#pragma once
/// JSON and text views of an HZD gait analysis (gait/hzd/hzd_zero_dynamics.h),
/// shared by `fivelink gait analyze` on an HZD gait and `gait optimize
/// --method hzd` (the file's `predicted` block).
#include <string>

#include <nlohmann/json.hpp>

#include "gait/hzd/hzd_zero_dynamics.h"

namespace fivelink::gait {

/// Steps of the restricted map from ζ2⁺ = factor²·ζ2⁺* (σ⁺ = factor·σ⁺*)
/// until σ⁺ is within rel_tol of σ⁺*: {"sigma_plus_over_star", "steps", "converged", "left_domain", "sigma_plus"}.
nlohmann::json hzdConvergenceJson(const HzdAnalysis& a, double factor, double rel_tol);

/// Every quantity of the analysis, the failures of hzdFailures() and "ok".
nlohmann::json hzdAnalysisJson(const HzdAnalysis& a, double mu, double rel_tol = 1e-2);

/// The text block of `gait analyze` for `j` = hzdAnalysisJson(...).
std::string hzdAnalysisText(const nlohmann::json& j);

}  // namespace fivelink::gait
