#pragma once
/// JSON and CSV views of a gait analysis, shared by `fivelink gait optimize`
/// (the file's record blocks) and `fivelink gait analyze` (--json, --plots).
#include <string>

#include <nlohmann/json.hpp>

#include "gait/timescale/gait_analysis.h"

namespace fivelink::gait {

/// Steps-to-converge of the Poincaré map from η0 = factor·η* (rel. tolerance
/// on ζ0), as {"eta0_over_eta_star", "steps", "converged", "left_domain", "zeta0"}.
nlohmann::json convergenceJson(const GaitAnalysis& a, double factor, double rel_tol);

/// Flat report of the seed 002 gait quantities: delta_zeta_sq, eta_star,
/// zeta0_star (ours, > 0), zeta0_star_seed_sign (< 0), phi2_1,
/// max_friction_ratio, min_normal_force, forward_margin, domain_margin, work,
/// steps_to_converge {from_0.5, from_1.5, rel_tol}, and further margins.
nlohmann::json analysisJson(const GaitAnalysis& a, double mu, double rel_tol = 1e-2);

/// Writes DIR/gait_samples.csv (s, q_d, q_d', φ2, ζ, ṡ, s̈, F_t, F_n, u, swing
/// foot) and DIR/return_map.csv (η_k, η_{k+1}) for scripts/plot_gait.py.
void writeGaitCsv(const std::string& dir, const GaitAnalysis& a);

}  // namespace fivelink::gait
